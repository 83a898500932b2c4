//! `oxotica bench instructions`: a fixed set of workloads counted in **instructions** under
//! callgrind, checked against the committed baseline `benchmarks/instructions.json`.
//!
//! A clock on a shared machine moves with the load; an instruction count does not: the same
//! binary on the same inputs executes the same instructions (to a few parts in a million, from
//! the environment's size). Each workload sets itself up uncounted and runs its measured part
//! inside [`counted`], the one function callgrind collects in (`--toggle-collect`), in a child
//! process of this binary (`--run NAME`). `.ci/run` fails when a count rises more than
//! `--tolerance` over the baseline; `--write` rewrites the baseline when a change is meant to
//! move it (its commit says why). Counts belong to a build and an instruction set: `core::dense`
//! picks AVX2/FMA at run time, so a baseline is the machine class's that wrote it.

use std::collections::BTreeMap;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;

use anyhow::{Context, Result, bail};
use serde::{Deserialize, Serialize};

use oxotica::problems::TaskProblem;
use oxotica::solvers::ShootingProblem;

#[derive(Debug, clap::Args)]
pub struct InstructionsArgs {
    /// The baseline the counts are checked against (or written to with --write).
    #[arg(long, default_value = "benchmarks/instructions.json")]
    pub baseline: PathBuf,
    /// Rewrite the baseline with this run's counts instead of checking them.
    #[arg(long)]
    pub write: bool,
    /// The largest rise over the baseline that passes, as a fraction.
    #[arg(long, default_value_t = 0.10)]
    pub tolerance: f64,
    /// Only these workloads (comma-separated; default all).
    #[arg(long, value_delimiter = ',')]
    pub only: Vec<String>,
    /// Runs one workload natively: what the callgrind child does.
    #[arg(long, hide = true)]
    pub run: Option<String>,
}

/// A workload: its name, what it counts, and the function that sets it up and runs it.
struct Workload {
    name: &'static str,
    what: &'static str,
    run: fn() -> Result<()>,
}

const WORKLOADS: &[Workload] = &[
    Workload {
        name: "kinematics",
        what: "LWR: FK of every link + the flange's Jacobian at 1000 random states",
        run: kinematics,
    },
    Workload {
        name: "pose_ik",
        what: "LWR pose IK (lwr_reach.yaml, Levenberg-Marquardt): 20 random reachable targets",
        run: pose_ik,
    },
    Workload {
        name: "collision_ik",
        what: "LWR reach past a post (lwr_collision_reach.yaml, SQP), from its start",
        run: collision_ik,
    },
    Workload { name: "dynamics", what: "Panda: RNEA + ABA + ABA derivatives at 200 random states", run: dynamics },
    Workload {
        name: "fddp",
        what: "Panda tracking (panda_track_dynamics.yaml, T = 30): one Box-FDDP solve to convergence",
        run: fddp,
    },
    Workload {
        name: "planning",
        what: "LWR among posts (lwr_posts_plan.yaml): RRT-Connect + simplification, seeds 0-4",
        run: planning,
    },
];

/// The baseline file: a count per workload and how it was made.
#[derive(Debug, Serialize, Deserialize)]
pub struct Baseline {
    pub note: String,
    pub instructions: BTreeMap<String, u64>,
}

/// One workload's count against its baseline.
#[derive(Debug, Serialize)]
pub struct Counted {
    pub name: String,
    /// What the count is of.
    pub what: String,
    pub instructions: u64,
    pub baseline: Option<u64>,
    /// `instructions / baseline - 1`.
    pub change: Option<f64>,
}

#[derive(Debug, Serialize)]
pub struct InstructionsReport {
    pub tolerance: f64,
    pub workloads: Vec<Counted>,
    pub written: bool,
}

/// The part callgrind counts. Never inlined: its symbol is what `--toggle-collect` names.
#[inline(never)]
fn counted<T>(work: impl FnOnce() -> T) -> T {
    black_box(work())
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

fn kinematics() -> Result<()> {
    use rand::SeedableRng;
    let robot = Arc::new(oxotica::Robot::from_urdf_str(oxotica::KUKA_LWR_URDF)?);
    let mut kin = oxotica::Kinematics::with_all_links(robot.clone());
    let tip = kin.add_frame(oxotica::FrameRequest::link(oxotica::KUKA_LWR_FLANGE))?;
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    let states: Vec<Vec<f64>> = (0..1000).map(|_| oxotica::testing::random_state(&robot, &mut rng)).collect();
    let mut jacobian = nalgebra::Matrix6xX::zeros(robot.dof());
    counted(|| {
        for state in &states {
            kin.update(black_box(state)).expect("sampled states are valid");
            kin.jacobian(tip, &mut jacobian);
            black_box(&jacobian);
        }
    });
    Ok(())
}

fn pose_ik() -> Result<()> {
    let file = repo("configs/problems/lwr_reach.yaml");
    let mut config = oxotica::problems::Config::from_file(&file)?;
    // Its 10 ms budget would bind under callgrind's 50x slowdown: a count must not hang on a clock.
    let params = config.solver.params.as_mapping_mut().context("lwr_reach.yaml's solver params")?;
    params.remove("time_budget");
    let targets = oxotica_experiments::ik::targets(&config, &file, 20, 1)?;
    let mut composed = oxotica::problems::compose(config, &file)?.end_pose()?;
    let reach = composed.problem.task_id("reach")?;
    let start = composed.problem.start().to_vec();
    counted(|| {
        for target in &targets {
            composed.problem.set_goal_of(reach, oxotica::model::Goal::Pose(&target.pose)).expect("a pose goal");
            black_box(composed.solver.solve(&mut composed.problem, &start));
        }
    });
    Ok(())
}

fn collision_ik() -> Result<()> {
    let mut composed = oxotica::problems::load(&repo("configs/problems/lwr_collision_reach.yaml"))?.end_pose()?;
    let start = composed.problem.start().to_vec();
    counted(|| black_box(composed.solver.solve(&mut composed.problem, &start)));
    Ok(())
}

fn dynamics() -> Result<()> {
    use rand::SeedableRng;
    let composed = oxotica::problems::load(&repo("configs/problems/panda_reach_dynamics.yaml"))?.shooting()?;
    let mut dynamics = composed.problem.dynamics().clone();
    let robot = composed.problem.core().kinematics().robot().clone();
    let mut rng = rand::rngs::StdRng::seed_from_u64(3);
    let states: Vec<Vec<f64>> = (0..200).map(|_| oxotica::testing::random_state(&robot, &mut rng)).collect();
    let n = robot.dof();
    let (v, tau) = (vec![0.3; n], vec![1.0; n]);
    counted(|| {
        for q in &states {
            black_box(dynamics.rnea(q, &v, &tau).expect("finite").as_slice().first().copied());
            black_box(dynamics.aba(q, &v, &tau).expect("finite").as_slice().first().copied());
            black_box(dynamics.aba_derivatives(q, &v, &tau).expect("finite").ddq_dq[(0, 0)]);
        }
    });
    Ok(())
}

fn fddp() -> Result<()> {
    let mut composed = oxotica::problems::load(&repo("configs/problems/panda_track_dynamics.yaml"))?.shooting()?;
    let us = vec![composed.problem.gravity_controls()?; composed.problem.horizon()];
    counted(|| black_box(composed.solver.solve(&mut composed.problem, &[], &us, false).iterations));
    Ok(())
}

fn planning() -> Result<()> {
    let file = repo("configs/problems/lwr_posts_plan.yaml");
    let mut planners = Vec::new();
    for seed in 0..5u64 {
        let mut config = oxotica::problems::Config::from_file(&file)?;
        let params = config.solver.params.as_mapping_mut().context("lwr_posts_plan.yaml's solver params")?;
        params.insert("seed".into(), seed.into());
        planners.push(oxotica::problems::compose(config, &file)?.sampling()?);
    }
    counted(|| {
        for composed in &mut planners {
            let (start, goals) = (composed.problem.start().to_vec(), composed.problem.goals().to_vec());
            black_box(composed.planner.plan(&mut composed.problem, &start, &goals).path.len());
        }
    });
    Ok(())
}

/// `--run NAME`: one workload, natively (callgrind's child).
pub fn run_one(name: &str) -> Result<()> {
    match WORKLOADS.iter().find(|w| w.name == name) {
        Some(workload) => (workload.run)(),
        None => bail!("no workload '{name}': they are {}", names().join(", ")),
    }
}

fn names() -> Vec<&'static str> {
    WORKLOADS.iter().map(|w| w.name).collect()
}

/// Counts every workload under callgrind, then checks them against the baseline or writes it.
pub fn instructions(args: &InstructionsArgs) -> Result<InstructionsReport> {
    if !(args.tolerance.is_finite() && args.tolerance >= 0.0) {
        bail!("--tolerance {}: give a fraction >= 0 (0.1 is 10 %)", args.tolerance);
    }
    if let Some(unknown) = args.only.iter().find(|n| !names().contains(&n.as_str())) {
        bail!("--only {unknown}: no such workload; they are {}", names().join(", "));
    }
    let valgrind = Command::new("valgrind").arg("--version").output();
    if !valgrind.is_ok_and(|o| o.status.success()) {
        bail!("valgrind is not installed (callgrind counts the instructions): apt-get install valgrind");
    }
    let baseline: Option<Baseline> = match std::fs::read_to_string(&args.baseline) {
        Ok(text) => {
            Some(serde_json::from_str(&text).with_context(|| format!("{}: not a baseline", args.baseline.display()))?)
        }
        Err(_) if args.write => None,
        Err(e) => bail!("cannot read the baseline '{}': {e} (make it with --write)", args.baseline.display()),
    };
    let exe = std::env::current_exe().context("the running binary")?;
    let scratch = std::env::temp_dir().join(format!("oxotica-instructions-{}", std::process::id()));
    std::fs::create_dir_all(&scratch)?;
    let mut workloads = Vec::new();
    for Workload { name, what, .. } in
        WORKLOADS.iter().filter(|w| args.only.is_empty() || args.only.iter().any(|o| o == w.name))
    {
        let out = scratch.join(format!("{name}.callgrind"));
        let status = Command::new("valgrind")
            .args(["--tool=callgrind", "--collect-atstart=no", "--toggle-collect=*bench_instructions::counted*"])
            .arg(format!("--callgrind-out-file={}", out.display()))
            .arg(&exe)
            .args(["bench", "instructions", "--run", name])
            .output()
            .with_context(|| format!("running {name} under callgrind"))?;
        if !status.status.success() {
            bail!("workload {name} failed under callgrind:\n{}", String::from_utf8_lossy(&status.stderr));
        }
        let instructions = total_instructions(&out)?;
        std::fs::remove_file(&out).ok();
        if instructions == 0 {
            bail!("workload {name}: callgrind counted nothing in `counted` (was the symbol renamed?)");
        }
        let before = baseline.as_ref().and_then(|b| b.instructions.get(*name).copied());
        let change = before.map(|b| instructions as f64 / b as f64 - 1.0);
        workloads.push(Counted {
            name: name.to_string(),
            what: what.to_string(),
            instructions,
            baseline: before,
            change,
        });
    }
    std::fs::remove_dir(&scratch).ok();
    if args.write {
        let mut counts = baseline.map(|b| b.instructions).unwrap_or_default();
        for w in &workloads {
            counts.insert(w.name.clone(), w.instructions);
        }
        let note = "Instructions per workload of `oxotica bench instructions` (callgrind, release build, the CI \
                    machine class: AVX2/FMA); rewritten with --write when a change is meant to move them."
            .to_string();
        let text = serde_json::to_string_pretty(&Baseline { note, instructions: counts })? + "\n";
        oxotica::model::files::write_atomically(&args.baseline, text.as_bytes())?;
    }
    Ok(InstructionsReport { tolerance: args.tolerance, workloads, written: args.write })
}

/// The `totals:` (or `summary:`) line of a callgrind output file: instructions executed.
fn total_instructions(path: &Path) -> Result<u64> {
    let text = std::fs::read_to_string(path).with_context(|| format!("callgrind wrote no '{}'", path.display()))?;
    let line = text
        .lines()
        .find(|l| l.starts_with("totals:"))
        .or_else(|| text.lines().find(|l| l.starts_with("summary:")))
        .with_context(|| format!("'{}' has no totals line", path.display()))?;
    let count = line.split_whitespace().nth(1).unwrap_or("0");
    count.parse().with_context(|| format!("'{}': totals '{count}' is not a count", path.display()))
}

/// The regressions past the tolerance (the command fails on any).
pub fn regressions(report: &InstructionsReport) -> Vec<&Counted> {
    match report.written {
        true => Vec::new(),
        false => report.workloads.iter().filter(|w| w.change.is_some_and(|c| c > report.tolerance)).collect(),
    }
}

pub fn text(report: &InstructionsReport) -> String {
    let mut out = format!("{:<14} {:>16} {:>16} {:>9}\n", "workload", "instructions", "baseline", "change");
    for w in &report.workloads {
        let (baseline, change) = match (w.baseline, w.change) {
            (Some(b), Some(c)) => (b.to_string(), format!("{:+.2}%", 100.0 * c)),
            _ => ("-".into(), "new".into()),
        };
        let flag = if w.change.is_some_and(|c| c > report.tolerance) { "  REGRESSION" } else { "" };
        out += &format!("{:<14} {:>16} {:>16} {:>9}{flag}\n", w.name, w.instructions, baseline, change);
    }
    out += &match report.written {
        true => "baseline written".to_string(),
        false => format!("tolerance +{:.0}%", 100.0 * report.tolerance),
    };
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_totals_line_is_read_and_a_rise_past_the_tolerance_is_a_regression() {
        let dir = std::env::temp_dir().join(format!("oxotica-instructions-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("out.callgrind");
        std::fs::write(&file, "version: 1\nevents: Ir\nfn=(1) main\n3 100\nsummary: 1234\ntotals: 1234\n").unwrap();
        assert_eq!(total_instructions(&file).unwrap(), 1234);
        std::fs::write(&file, "events: Ir\n").unwrap();
        assert!(total_instructions(&file).unwrap_err().to_string().contains("no totals line"));
        std::fs::remove_dir_all(&dir).ok();
        let counted = |name: &str, instructions: u64, baseline: u64| Counted {
            name: name.into(),
            what: String::new(),
            instructions,
            baseline: Some(baseline),
            change: Some(instructions as f64 / baseline as f64 - 1.0),
        };
        let report = InstructionsReport {
            tolerance: 0.1,
            workloads: vec![counted("same", 100, 100), counted("within", 109, 100), counted("slower", 111, 100)],
            written: false,
        };
        let slower: Vec<&str> = regressions(&report).iter().map(|w| w.name.as_str()).collect();
        assert_eq!(slower, vec!["slower"]);
        assert!(text(&report).contains("slower") && text(&report).contains("REGRESSION"));
    }
}
