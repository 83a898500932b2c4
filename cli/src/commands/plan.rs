//! `oxotica plan`: a `Sampling` problem planned by its planner (RRT-Connect by default), the
//! path simplified, re-checked at a tenth of the config's resolution, and written as waypoints
//! and as a viewer run.

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use serde::Serialize;

use oxotica::problems::{ComposedSampling, SamplingProblem};
use oxotica::solvers::planning::timing::TimedPath;
use oxotica::solvers::planning::{PlanStatus, StateSpace, path_length};

#[derive(Debug, clap::Args)]
pub struct PlanArgs {
    /// A `problem.type: Sampling` configuration (YAML; `configs/problems/NAME.yaml` is also
    /// found bundled).
    #[arg(value_parser = crate::bundled::parse)]
    pub config: PathBuf,
    /// The planner's seed (instead of the config's `solver.params.seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// Write the path's waypoints as CSV (`waypoint,<joint>...`, the start first).
    #[arg(long, value_name = "FILE.csv")]
    pub path: Option<PathBuf>,
    /// Write the path in time as CSV (`time_s,<joint>...` every `--time-step`): rest to rest
    /// at each waypoint within the URDF's velocity and the config's acceleration limits.
    #[arg(long, value_name = "FILE.csv")]
    pub trajectory: Option<PathBuf>,
    /// The trajectory's time step, seconds (also the run file's).
    #[arg(long, default_value_t = 0.02, value_parser = super::seconds)]
    pub time_step: f64,
    /// Write a run file replaying the trajectory (and its page beside it, `.html`).
    #[arg(long, value_name = "FILE.json")]
    pub run_file: Option<PathBuf>,
    /// A folder holding ROS packages for `package://` names (repeatable).
    #[arg(long = "package-path", value_name = "DIR")]
    pub package_paths: Vec<PathBuf>,
    /// Plan, then optimise: the plan seeds this time-indexed template's trajectory (its problem
    /// and solver blocks, with a task named `goal`; see `bench motionbenchmaker --optimise`),
    /// which `--trajectory` and `--run-file` then write, at its own time step.
    #[arg(long, value_name = "TEMPLATE.yaml")]
    pub optimise: Option<PathBuf>,
}

/// With `--optimise`: the trajectory optimised from the plan.
#[derive(Debug, Serialize)]
pub struct OptimisedReport {
    pub status: oxotica::solvers::Status,
    pub reason: String,
    pub iterations: usize,
    /// The solves, motion checks and blends (not the set-up nor the re-check).
    pub optimise_ms: f64,
    pub seed: super::plan_then_optimise::SeedKind,
    /// 1: the optimised motion; 0: its seed; between, a blend of the two.
    pub blend: f64,
    pub tau: f64,
    pub steps: usize,
    pub length: f64,
    pub peak_jerk: f64,
    pub duration_s: f64,
}

/// The report of `oxotica plan`.
#[derive(Debug, Serialize)]
pub struct PlanReport {
    pub config: String,
    pub planner: String,
    pub status: PlanStatus,
    pub iterations: usize,
    pub nodes: usize,
    pub checks: usize,
    pub planning_ms: f64,
    pub simplification_ms: f64,
    /// Joint-space lengths of the path found and of the simplified one.
    pub raw_length: f64,
    pub length: f64,
    /// The simplified path, the start first.
    pub path: Vec<Vec<f64>>,
    /// Whether every segment passed the re-check at a tenth of the resolution.
    pub rechecked: bool,
    /// The timed path's duration, seconds.
    pub duration_s: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub optimised: Option<OptimisedReport>,
}

/// Every segment of `path` valid at a tenth of `problem`'s resolution.
pub fn recheck(problem: &mut SamplingProblem, path: &[Vec<f64>]) -> bool {
    let fine = problem.resolution() / 10.0;
    problem.path_valid_at(path, fine)
}

fn compose(args: &PlanArgs) -> Result<ComposedSampling> {
    let mut config = oxotica::problems::Config::from_file(&args.config)?;
    if let Some(seed) = args.seed {
        config.solver.set_param("seed", seed);
    }
    let here = std::env::current_dir()?;
    let given = args.package_paths.iter().map(|p| here.join(p));
    config.robot.package_paths = given.chain(config.robot.package_paths).collect();
    Ok(oxotica::problems::compose(config, &args.config)?.sampling()?)
}

pub fn plan(args: &PlanArgs) -> Result<PlanReport> {
    let outputs: Vec<(&str, &Path)> =
        [("--path", &args.path), ("--trajectory", &args.trajectory), ("--run-file", &args.run_file)]
            .into_iter()
            .filter_map(|(flag, path)| path.as_deref().map(|p| (flag, p)))
            .collect();
    let inputs: Vec<(&str, &Path)> =
        [("config", Some(args.config.as_path())), ("--optimise", args.optimise.as_deref())]
            .into_iter()
            .filter_map(|(what, path)| path.map(|p| (what, p)))
            .collect();
    super::check_outputs(&inputs, &outputs)?;
    let mut composed = compose(args)?;
    // A template that cannot be used is reported before anything is planned.
    let optimiser = args.optimise.as_deref().map(super::plan_then_optimise::Optimiser::new).transpose()?;
    let (start, goals) = (composed.problem.start().to_vec(), composed.problem.goals().to_vec());
    let plan = composed.planner.plan(&mut composed.problem, &start, &goals);
    let rechecked = plan.status == PlanStatus::Solved && recheck(&mut composed.problem, &plan.path);
    let report = PlanReport {
        config: args.config.display().to_string(),
        planner: composed.planner_name.clone(),
        status: plan.status.clone(),
        iterations: plan.iterations,
        nodes: plan.nodes,
        checks: plan.checks,
        planning_ms: plan.planning_time.as_secs_f64() * 1e3,
        simplification_ms: plan.simplification_time.as_secs_f64() * 1e3,
        raw_length: path_length(&plan.raw_path),
        length: plan.length(),
        path: plan.path.clone(),
        rechecked,
        duration_s: 0.0,
        optimised: None,
    };
    let mut report = report;
    match &report.status {
        PlanStatus::Solved => {}
        PlanStatus::Timeout => bail!(
            "{}: no path within the budget ({} iterations, {:.0} ms; raise solver.params.max_iterations or time_budget)",
            args.config.display(),
            report.iterations,
            report.planning_ms
        ),
        PlanStatus::InvalidStart(why) => bail!("{}: robot.start is invalid: {why}", args.config.display()),
        PlanStatus::InvalidGoal(why) => bail!("{}: problem.goal is invalid: {why}", args.config.display()),
    }
    if !report.rechecked {
        bail!(
            "{}: the path failed its re-check at a tenth of problem.resolution: lower the resolution",
            args.config.display()
        );
    }
    let mut timed = composed
        .problem
        .timed(&report.path, args.time_step)
        .map_err(|e| anyhow::anyhow!("{}: {e}", args.config.display()))?;
    report.duration_s = timed.duration;
    let mut time_step = args.time_step;
    if let (Some(optimiser), Some(template)) = (&optimiser, &args.optimise) {
        let goal = plan.path.last().expect("a solved path").clone();
        let result = optimiser.optimise(&composed.config, &args.config, &plan, &goal, &mut composed.problem)?;
        if !result.succeeded() {
            bail!(
                "{}: the optimised trajectory ({:?}: {}) does not {}",
                template.display(),
                result.status,
                result.reason,
                if result.rechecked { "end at the goal within the velocity limits" } else { "pass the re-check" }
            );
        }
        time_step = result.tau;
        timed = TimedPath {
            times: (0..result.states.len()).map(|t| t as f64 * result.tau).collect(),
            duration: result.duration_s,
            states: result.states.clone(),
        };
        report.optimised = Some(OptimisedReport {
            status: result.status,
            reason: result.reason,
            iterations: result.iterations,
            optimise_ms: result.time.as_secs_f64() * 1e3,
            seed: result.seed,
            blend: result.blend,
            tau: result.tau,
            steps: result.states.len() - 1,
            length: result.length,
            peak_jerk: result.peak_jerk,
            duration_s: result.duration_s,
        });
    }
    if let Some(path) = &args.path {
        super::write_file(path, path_csv(&composed.problem, &report.path))?;
    }
    if let Some(path) = &args.trajectory {
        super::write_file(path, trajectory_csv(&composed.problem, &timed))?;
    }
    if let Some(path) = &args.run_file {
        write_run_file(path, &args.config, &composed, &timed, time_step)?;
    }
    Ok(report)
}

fn path_csv(problem: &SamplingProblem, path: &[Vec<f64>]) -> String {
    let names = problem.kinematics().robot().controlled_joint_names().join(",");
    let mut out = format!("waypoint,{names}\n");
    for (k, x) in path.iter().enumerate() {
        let values: Vec<String> = x.iter().map(|v| format!("{v:.9}")).collect();
        out += &format!("{k},{}\n", values.join(","));
    }
    out
}

fn trajectory_csv(problem: &SamplingProblem, timed: &TimedPath) -> String {
    let names = problem.kinematics().robot().controlled_joint_names().join(",");
    let mut out = format!("time_s,{names}\n");
    for (t, x) in timed.times.iter().zip(&timed.states) {
        let values: Vec<String> = x.iter().map(|v| format!("{v:.9}")).collect();
        out += &format!("{t:.6},{}\n", values.join(","));
    }
    out
}

/// The timed path replayed at its own speed: a cycle per time step.
fn write_run_file(path: &Path, config: &Path, composed: &ComposedSampling, timed: &TimedPath, dt: f64) -> Result<()> {
    use oxotica_experiments::run_file::{CycleView, RunFile, RunView, round6};
    let problem = &composed.problem;
    let title = format!("plan: {}", config.display());
    let mut run = RunFile::new("solve", &title, 1.0 / dt, problem.kinematics().robot(), problem.scene());
    let last = timed.states.len() - 1;
    let cycles = timed
        .states
        .iter()
        .enumerate()
        .map(|(t, x)| CycleView {
            t,
            x: x.iter().copied().map(round6).collect(),
            human: None,
            target: None,
            reached: None,
            moved: Vec::new(),
            events: match t {
                0 => vec!["start".into()],
                t if t == last => vec![format!("goal at {:.2} s", timed.duration)],
                _ => Vec::new(),
            },
            cycle_us: 0.0,
        })
        .collect();
    run.runs.push(RunView { name: composed.planner_name.clone(), cycles, metrics: serde_json::Value::Null });
    oxotica_viewer::page::write_run_file(&run, path)?;
    Ok(())
}

pub fn text(report: &PlanReport) -> String {
    let optimised = report.optimised.as_ref().map_or(String::new(), |o| {
        format!(
            "\noptimised: {:?} after {} iterations ({}), {:.2} ms; {} steps of {:.3} s, length {:.3}, \
             peak jerk {:.3} rad/s^3, {:.2} s; from the {} seed, blend {}, re-checked",
            o.status,
            o.iterations,
            o.reason,
            o.optimise_ms,
            o.steps,
            o.tau,
            o.length,
            o.peak_jerk,
            o.duration_s,
            format!("{:?}", o.seed).to_lowercase(),
            o.blend
        )
    });
    let planned = format!(
        "{} with {}: {:?} after {} iterations ({} states in the trees, {} validity checks)\n\
         planning {:.2} ms, simplification {:.2} ms; path length {:.3} (found {:.3}), {} waypoints, \
         re-checked at a tenth of the resolution; {:.2} s at the velocity and acceleration limits",
        report.config,
        report.planner,
        report.status,
        report.iterations,
        report.nodes,
        report.checks,
        report.planning_ms,
        report.simplification_ms,
        report.length,
        report.raw_length,
        report.path.len(),
        report.duration_s
    );
    planned + &optimised
}
