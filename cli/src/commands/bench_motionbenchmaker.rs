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
use super::plan_then_optimise::{Optimised, Optimiser, SeedKind};

use oxotica::problems::Composed;
use oxotica::problems::config::{Config, ProblemKind};
use oxotica::solvers::planning::timing::{TimedPath, peak_jerk};
use oxotica::solvers::planning::{Plan, PlanStatus};
use oxotica::solvers::{StateSpace, Status};
use oxotica_experiments::motionbenchmaker;
use oxotica_experiments::stats::{median, quantile};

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
    /// Plan, then optimise: each solved plan seeds this time-indexed config's trajectory
    /// (its problem and solver blocks; the robot and scene are the problem's), re-checked like
    /// the plans (see `plan_then_optimise`).
    #[arg(long, value_name = "CONFIG.yaml")]
    pub optimise: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

#[derive(Debug, Serialize)]
pub struct FamilyReport {
    pub family: String,
    #[serde(flatten)]
    pub summary: Summary,
    /// With `--optimise`: the trajectories seeded by the solved plans.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub optimised: Option<OptimisedSummary>,
}

/// The optimised trajectories of a set of problems, beside their plans.
#[derive(Debug, Default, Serialize)]
pub struct OptimisedSummary {
    /// Plans (solved and re-checked) given to the optimiser (a problem it could not set up
    /// counts, as a failure).
    pub seeded: usize,
    /// Trajectories at the goal, within the velocity limits, passing the re-check.
    pub succeeded: usize,
    /// Of those, the solves that converged (the others stopped short of a margin).
    pub converged: usize,
    /// How the solves ended (the solver's status and reason, every seeded problem).
    pub statuses: BTreeMap<String, usize>,
    /// Seeds (the plans timed from rest to rest) that pass the re-check on their own.
    pub seeds_rechecked: usize,
    /// Successes whose optimised motion failed the planner's motion check: pulled back part of
    /// the way to the seed, or all of it; and successes from the resting seed (the flowing
    /// one failed).
    pub blended: usize,
    pub seed_returned: usize,
    pub from_resting_seed: usize,
    /// The solves with the motion checks and blends, and the solves alone.
    pub median_optimise_ms: f64,
    pub p95_optimise_ms: f64,
    pub median_solve_ms: f64,
    /// Planning + simplification + optimisation.
    pub median_total_ms: f64,
    pub median_iterations: f64,
    /// Joint-space lengths: the optimised trajectory's and its plan's.
    pub median_length: f64,
    pub median_plan_length: f64,
    /// Peak joint jerk (rad/s^3, rest to rest, at the trajectory's time step): the optimised
    /// trajectory's and the plan timed rest to rest at each waypoint, sampled at the same step.
    pub median_peak_jerk: f64,
    pub median_plan_peak_jerk: f64,
    /// Durations, s: the optimised trajectory's and the timed plan's.
    pub median_duration_s: f64,
    pub median_plan_duration_s: f64,
}

/// Collects optimised trajectories into an [`OptimisedSummary`].
#[derive(Debug, Default)]
struct OptimisedTally {
    seeded: usize,
    succeeded: usize,
    converged: usize,
    statuses: BTreeMap<String, usize>,
    seeds_rechecked: usize,
    blended: usize,
    seed_returned: usize,
    from_resting_seed: usize,
    /// One row per success: optimise ms, total ms, iterations, length, plan length, jerk,
    /// plan jerk, duration, plan duration, solve ms.
    rows: Vec<[f64; 10]>,
}

impl OptimisedTally {
    fn add(&mut self, plan: &Plan, optimised: &Optimised, timed_plan: &TimedPath) {
        self.seeded += 1;
        *self.statuses.entry(format!("{:?}: {}", optimised.status, optimised.reason)).or_default() += 1;
        self.seeds_rechecked += usize::from(optimised.seed_rechecked);
        if !optimised.succeeded() {
            return;
        }
        self.succeeded += 1;
        self.converged += usize::from(optimised.status == Status::Converged);
        self.blended += usize::from(optimised.blend > 0.0 && optimised.blend < 1.0);
        self.seed_returned += usize::from(optimised.blend == 0.0);
        self.from_resting_seed += usize::from(optimised.seed == SeedKind::Resting);
        let ms = optimised.time.as_secs_f64() * 1e3;
        let planning = (plan.planning_time + plan.simplification_time).as_secs_f64() * 1e3;
        self.rows.push([
            ms,
            planning + ms,
            optimised.iterations as f64,
            optimised.length,
            plan.length(),
            optimised.peak_jerk,
            peak_jerk(&timed_plan.states, optimised.tau),
            optimised.duration_s,
            timed_plan.duration,
            optimised.solve_time.as_secs_f64() * 1e3,
        ]);
    }

    fn summary(&self) -> OptimisedSummary {
        let column = |k: usize| -> Vec<f64> { self.rows.iter().map(|r| r[k]).collect() };
        let m = |k: usize| median(&mut column(k));
        OptimisedSummary {
            seeded: self.seeded,
            succeeded: self.succeeded,
            converged: self.converged,
            statuses: self.statuses.clone(),
            seeds_rechecked: self.seeds_rechecked,
            blended: self.blended,
            seed_returned: self.seed_returned,
            from_resting_seed: self.from_resting_seed,
            median_optimise_ms: m(0),
            p95_optimise_ms: quantile(&mut column(0), 0.95),
            median_solve_ms: m(9),
            median_total_ms: m(1),
            median_iterations: m(2),
            median_length: m(3),
            median_plan_length: m(4),
            median_peak_jerk: m(5),
            median_plan_peak_jerk: m(6),
            median_duration_s: m(7),
            median_plan_duration_s: m(8),
        }
    }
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
    #[serde(skip_serializing_if = "Option::is_none")]
    pub all_optimised: Option<OptimisedSummary>,
    /// The `--optimise` config.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub optimise: Option<String>,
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
    let optimiser = args.optimise.as_deref().map(Optimiser::new).transpose()?;
    let mut families: BTreeMap<String, Tally> = BTreeMap::new();
    let mut optimised: BTreeMap<String, OptimisedTally> = BTreeMap::new();
    let mut all = Tally::default();
    let mut all_optimised = OptimisedTally::default();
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
        let composed = match oxotica::problems::compose(config.clone(), &args.config).and_then(Composed::sampling) {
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
        if let (Some(optimiser), true) = (&optimiser, rechecked) {
            let family = optimised.entry(problem.family.clone()).or_default();
            let result = match optimiser.optimise(&config, &args.config, &plan, &goal, &mut space) {
                Ok(result) => result,
                Err(e) => {
                    family.seeded += 1;
                    all_optimised.seeded += 1;
                    refuse(false, format!("optimise: {e:#}"));
                    continue;
                }
            };
            let timed = space.timed(&plan.path, result.tau).map_err(anyhow::Error::msg)?;
            if !result.succeeded() {
                let why = format!(
                    "optimised: {:?}, violation {:.2e}, {:.2e} from the goal, {:.3} of the speed limit, motions {}, re-check {}",
                    result.status,
                    result.max_violation,
                    result.goal_error,
                    result.speed_ratio,
                    match (result.failing_step, result.motions_valid) {
                        (None, _) => "valid".to_string(),
                        (Some(t), true) => format!("valid once blended (the optimised one failed from step {t})"),
                        (Some(t), false) => format!("failing from step {t} to {}, blends too", t + 1),
                    },
                    if result.rechecked { "passed" } else { "failed" },
                );
                refuse(false, why);
            }
            family.add(&plan, &result, &timed);
            all_optimised.add(&plan, &result, &timed);
        }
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
        families: families
            .into_iter()
            .map(|(family, t)| {
                let optimised = optimiser.as_ref().map(|_| optimised.remove(&family).unwrap_or_default().summary());
                FamilyReport { family, summary: t.summary(), optimised }
            })
            .collect(),
        all: all.summary(),
        all_optimised: optimiser.as_ref().map(|_| all_optimised.summary()),
        optimise: args.optimise.as_ref().map(|p| p.display().to_string()),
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
    if let Some(all) = &r.all_optimised {
        out += &format!(
            "\nplan, then optimise with {}\n{:<24} {:>6} {:>8} {:>8} {:>8} {:>8} {:>8} {:>5} {:>15} {:>19} {:>13}\n",
            r.optimise.as_deref().unwrap_or(""),
            "family",
            "seeded",
            "success",
            "opt ms",
            "p95 ms",
            "solve ms",
            "total ms",
            "iters",
            "length (plan)",
            "peak jerk (plan)",
            "duration s"
        );
        let row = |name: &str, o: &OptimisedSummary| {
            format!(
                "{:<24} {:>6} {:>7.1}% {:>8.2} {:>8.2} {:>8.2} {:>8.2} {:>5.0} {:>6.3} ({:>6.3}) {:>8.3e} ({:>8.3e}) {:>5.2} ({:>5.2})\n",
                name,
                o.seeded,
                100.0 * o.succeeded as f64 / o.seeded.max(1) as f64,
                o.median_optimise_ms,
                o.p95_optimise_ms,
                o.median_solve_ms,
                o.median_total_ms,
                o.median_iterations,
                o.median_length,
                o.median_plan_length,
                o.median_peak_jerk,
                o.median_plan_peak_jerk,
                o.median_duration_s,
                o.median_plan_duration_s
            )
        };
        for f in &r.families {
            if let Some(o) = &f.optimised {
                out += &row(&f.family, o);
            }
        }
        out += &row("all", all);
    }
    let failed = r.unsolved.iter().filter(|u| !u.invalid).count();
    out += &format!(
        "{} invalid problems left out, {} valid problems unsolved or failing the re-check (--json lists them)",
        r.unsolved.len() - failed,
        failed
    );
    out
}
