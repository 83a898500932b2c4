//! `oxotica bench motionbenchmaker`: MotionBenchMaker's problems (a scene and a joint-space
//! request each, in MoveIt's YAML, read by `oxotica_experiments::motionbenchmaker`) planned by
//! the config's planner for the config's robot, per scene family: how many are valid (start and
//! goal clear by our exact collision shapes), solved, and solved paths that also pass the
//! re-check at a tenth of the resolution; median and p95 planning + simplification time; path
//! lengths. `--export DIR` writes every problem as an oxotica config (and `index.json`), for
//! `oxotica plan` and for peers run on the same problems (`python/bench/ompl_planning.py`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde::Serialize;

use super::bench_planning::{Summary, Tally};

use oxotica::problems::Composed;
use oxotica::problems::config::{Config, ProblemKind};
use oxotica::solvers::StateSpace;
use oxotica::solvers::planning::PlanStatus;
use oxotica_experiments::motionbenchmaker;

#[derive(Debug, clap::Args)]
pub struct MotionBenchMakerArgs {
    /// The robot's Sampling config: the URDF and SRDF, the planning group as `robot.joints`,
    /// the margin, the resolution and the planner (its scene, start and goal are replaced).
    #[arg(default_value = "benchmarks/motionbenchmaker/ur5/plan.yaml")]
    pub config: PathBuf,
    /// The problems: VAMP's `problems.tar.bz2`, or the folder it unpacks to (default: the
    /// `problems.tar.bz2` beside the config).
    #[arg(long)]
    pub problems: Option<PathBuf>,
    /// Only these scene families (folder names, e.g. `box_ur5,cage_ur5`).
    #[arg(long, value_delimiter = ',')]
    pub families: Vec<String>,
    /// At most this many problems of each family (the first by index).
    #[arg(long, value_parser = crate::commands::count::<1, 100_000>)]
    pub per_family: Option<usize>,
    /// Write each problem as a config `DIR/<family>/<index>.yaml`, and `DIR/index.json`.
    #[arg(long)]
    pub export: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

#[derive(Debug, Serialize)]
pub struct FamilyReport {
    pub family: String,
    #[serde(flatten)]
    pub summary: Summary,
}

/// A problem left out or failed, and why.
#[derive(Debug, Serialize)]
pub struct Unsolved {
    pub family: String,
    pub index: u32,
    /// Not a problem to plan: its start or goal is in collision or outside the limits.
    pub invalid: bool,
    pub why: String,
}

#[derive(Debug, Serialize)]
pub struct MotionBenchMakerReport {
    pub config: String,
    pub problems_file: String,
    pub planner: String,
    pub families: Vec<FamilyReport>,
    pub all: Summary,
    /// Invalid problems (start or goal in collision or outside the limits) and failed plans.
    pub unsolved: Vec<Unsolved>,
}

/// A config as YAML, for `--export`: absolute file names, so it plans from anywhere.
fn export_text(config: &Config, base_file: &Path) -> Result<String> {
    let dir = base_file.parent().unwrap_or(Path::new("."));
    let absolute = |name: &str| -> String {
        if name.starts_with("package://") {
            return name.to_string();
        }
        let path = dir.join(name);
        std::fs::canonicalize(&path).unwrap_or(path).display().to_string()
    };
    let r = &config.robot;
    let ProblemKind::Sampling(sampling) = &config.problem.kind else { anyhow::bail!("not a Sampling config") };
    let mut robot = serde_json::json!({"urdf": absolute(&r.urdf), "joints": r.joints, "start": r.start});
    if let Some(srdf) = &r.srdf {
        robot["srdf"] = absolute(srdf).into();
    }
    if !r.held.is_empty() {
        robot["held"] = serde_json::to_value(&r.held)?;
    }
    // The sections in the order a person writes them.
    let sections = [
        ("robot", robot),
        ("scene", serde_json::to_value(&config.scene)?),
        (
            "problem",
            serde_json::json!({"type": "Sampling", "goal": sampling.goals[0], "margin": sampling.margin,
                               "resolution": sampling.resolution}),
        ),
        ("solver", serde_json::json!({"type": config.solver.kind, "params": config.solver.params})),
    ];
    let mut text = String::new();
    for (key, value) in sections {
        text += &serde_yaml_ng::to_string(&serde_json::json!({ key: value }))?;
    }
    Ok(text)
}

pub fn motionbenchmaker(args: &MotionBenchMakerArgs) -> Result<MotionBenchMakerReport> {
    let base = Config::from_file(&args.config)?;
    let Composed::Sampling(composed) = oxotica::problems::compose(base.clone(), &args.config)? else {
        anyhow::bail!("{}: problem.type must be Sampling", args.config.display());
    };
    let planner_name = composed.planner_name.clone();
    let space = composed.problem;
    let root = {
        let model = space.kinematics().robot().model();
        model.links()[model.root_link()].name().to_string()
    };
    let problems_file = match &args.problems {
        Some(p) => p.clone(),
        None => args.config.parent().unwrap_or(Path::new(".")).join("problems.tar.bz2"),
    };
    let mut problems = motionbenchmaker::read(&problems_file, &root)?;
    if !args.families.is_empty() {
        if let Some(unknown) = args.families.iter().find(|f| !problems.iter().any(|p| &p.family == *f)) {
            let known: std::collections::BTreeSet<&str> = problems.iter().map(|p| p.family.as_str()).collect();
            anyhow::bail!("--families: no family '{unknown}' in {}; it has {known:?}", problems_file.display());
        }
        problems.retain(|p| args.families.contains(&p.family));
    }
    if let Some(n) = args.per_family {
        let mut seen: BTreeMap<String, usize> = BTreeMap::new();
        problems.retain(|p| {
            let count = seen.entry(p.family.clone()).or_default();
            *count += 1;
            *count <= n
        });
    }
    let bar =
        if args.quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(problems.len() as u64) };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg:>24} [{bar:40}] {pos}/{len} problems ({eta})")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    let mut families: BTreeMap<String, Tally> = BTreeMap::new();
    let mut all = Tally::default();
    let mut unsolved = Vec::new();
    let mut index = Vec::new();
    for (k, problem) in problems.iter().enumerate() {
        bar.set_message(problem.family.clone());
        bar.inc(1);
        let tally = families.entry(problem.family.clone()).or_default();
        tally.problems += 1;
        all.problems += 1;
        let mut refuse = |invalid: bool, why: String| {
            unsolved.push(Unsolved { family: problem.family.clone(), index: problem.index, invalid, why })
        };
        let mut config = match motionbenchmaker::config(&base, problem, &space) {
            Ok(config) => config,
            Err(why) => {
                refuse(true, why);
                continue;
            }
        };
        // Each problem its own planner seed.
        config.solver.set_param("seed", k as u64);
        if let Some(dir) = &args.export {
            let file = dir.join(&problem.family).join(format!("{:04}.yaml", problem.index));
            super::create_dir(file.parent().expect("a family folder"))?;
            super::write_file(&file, export_text(&config, &args.config)?)?;
            index.push(serde_json::json!({"family": problem.family, "index": problem.index, "config": file}));
        }
        let composed = match oxotica::problems::compose(config, &args.config).and_then(Composed::sampling) {
            Ok(c) => c,
            Err(e) => {
                refuse(true, e.to_string());
                continue;
            }
        };
        let (mut space, mut planner) = (composed.problem, composed.planner);
        let start = space.start().to_vec();
        let goal = space.goals()[0].clone();
        if let Some(why) = space.why_invalid(&start) {
            refuse(true, format!("start: {why}"));
            continue;
        }
        if let Some(why) = space.why_invalid(&goal) {
            refuse(true, format!("goal: {why}"));
            continue;
        }
        tally.valid += 1;
        all.valid += 1;
        let plan = planner.plan(&mut space, &start, std::slice::from_ref(&goal));
        if plan.status != PlanStatus::Solved {
            refuse(false, format!("{:?} after {} iterations", plan.status, plan.iterations));
            continue;
        }
        let rechecked = super::plan::recheck(&mut space, &plan.path);
        if !rechecked {
            refuse(false, "the path failed the re-check at a tenth of the resolution".into());
        }
        tally.solved(&plan, rechecked);
        all.solved(&plan, rechecked);
    }
    bar.finish_and_clear();
    if let Some(dir) = &args.export {
        super::write_file(&dir.join("index.json"), serde_json::to_string_pretty(&index)?)
            .context("the export's index")?;
    }
    Ok(MotionBenchMakerReport {
        config: args.config.display().to_string(),
        problems_file: problems_file.display().to_string(),
        planner: planner_name,
        families: families.into_iter().map(|(family, t)| FamilyReport { family, summary: t.summary() }).collect(),
        all: all.summary(),
        unsolved,
    })
}

pub fn text(r: &MotionBenchMakerReport) -> String {
    let mut out = format!(
        "{} on {} with {}\n{:<24} {:>5} {:>5} {:>7} {:>8} {:>9} {:>9} {:>9} {:>9} {:>7}\n",
        r.problems_file,
        r.config,
        r.planner,
        "family",
        "all",
        "valid",
        "solved",
        "recheck",
        "median ms",
        "p95 ms",
        "plan ms",
        "simpl ms",
        "length"
    );
    let row = |name: &str, s: &Summary| {
        format!(
            "{:<24} {:>5} {:>5} {:>6.1}% {:>8} {:>9.3} {:>9.3} {:>9.3} {:>9.3} {:>7.3}\n",
            name,
            s.problems,
            s.valid,
            100.0 * s.solved as f64 / s.valid.max(1) as f64,
            s.recheck_failures,
            s.median_ms,
            s.p95_ms,
            s.median_planning_ms,
            s.median_simplification_ms,
            s.median_length
        )
    };
    for f in &r.families {
        out += &row(&f.family, &f.summary);
    }
    out += &row("all", &r.all);
    let failed = r.unsolved.iter().filter(|u| !u.invalid).count();
    out += &format!(
        "{} invalid problems left out, {} valid problems unsolved or failing the re-check (--json lists them)",
        r.unsolved.len() - failed,
        failed
    );
    out
}
