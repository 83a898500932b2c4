//! `oxotica solve` and `oxotica check`: compose a problem from YAML, solve it, or show it.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use serde::Serialize;

use oxotica::problems::TaskProblem;
use oxotica::problems::goals::{GoalSet, apply_goal_set, apply_goal_set_with, parse_goal_sets};
use oxotica::problems::{Composed, ComposedProblem, Config, EndPoseProblem, Task, TaskKind, TimeIndexedProblem};
use oxotica::solvers::{Problem, SolveResult};
use oxotica_experiments::ik::succeeded;
use oxotica_experiments::stats::median;

#[derive(Debug, clap::Args)]
pub struct SolveArgs {
    /// Problem configuration (YAML; `configs/problems/NAME.yaml` is also found bundled).
    #[arg(value_parser = crate::bundled::parse)]
    pub config: PathBuf,
    /// Use this registered solver instead of the config's (with its default parameters).
    #[arg(long)]
    pub solver: Option<String>,
    /// JSON array of goal sets (`[{"task name": goal, ...}, ...]`), each solved from the start
    /// state in turn.
    #[arg(long, value_name = "FILE.json")]
    pub goals: Option<PathBuf>,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
    /// A folder holding ROS packages for `package://` names, searched before the config's
    /// `robot.package_paths` (repeatable).
    #[arg(long = "package-path", value_name = "DIR")]
    pub package_paths: Vec<PathBuf>,
    /// Also write a run file of the start state and each solve's result (and its replay page
    /// beside it, `.html`) for the viewer.
    #[arg(long, value_name = "FILE.json")]
    pub run_file: Option<PathBuf>,
    /// A time-indexed problem: write its trajectory as CSV (`step,time_s,<joint>...`, the start
    /// state first).
    #[arg(long, value_name = "FILE.csv")]
    pub trajectory: Option<PathBuf>,
}

#[derive(Debug, clap::Args)]
pub struct CheckArgs {
    /// Problem configuration (YAML; `configs/problems/NAME.yaml` is also found bundled).
    #[arg(value_parser = crate::bundled::parse)]
    pub config: PathBuf,
    /// A folder holding ROS packages for `package://` names (repeatable).
    #[arg(long = "package-path", value_name = "DIR")]
    pub package_paths: Vec<PathBuf>,
}

/// Loads a config of any problem type, with the solver swapped when asked and `package_paths`
/// (relative to the working folder) searched first.
pub fn compose(config: &Path, solver: Option<&str>, package_paths: &[PathBuf]) -> Result<Composed> {
    Ok(oxotica::problems::compose(parsed_config(config, solver, package_paths)?, config)?)
}

fn parsed_config(config: &Path, solver: Option<&str>, package_paths: &[PathBuf]) -> Result<Config> {
    let mut parsed = Config::from_file(config)?;
    if let Some(name) = solver {
        parsed = parsed.with_solver(name);
    }
    let here = std::env::current_dir().context("cannot read the working folder")?;
    let given = package_paths.iter().map(|p| here.join(p));
    parsed.robot.package_paths = given.chain(parsed.robot.package_paths).collect();
    Ok(parsed)
}

/// The report of `oxotica solve`.
#[derive(Debug, Serialize)]
pub struct SolveReport {
    pub config: String,
    pub solver: String,
    pub solves: Vec<SolveResult>,
    pub summary: Summary,
    /// A time-indexed problem's trajectories, one per solve.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub trajectories: Vec<TrajectorySummary>,
    /// A shooting problem's solve (then `solves` is empty).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shooting: Option<super::solve_shooting::ShootingReport>,
}

/// What a solved trajectory looks like.
#[derive(Debug, Serialize)]
pub struct TrajectorySummary {
    pub problem: &'static str,
    pub steps: usize,
    pub tau: f64,
    pub joints: usize,
    /// The last state `x_T`.
    pub last: Vec<f64>,
    /// The largest joint speed between consecutive steps, rad/s.
    pub peak_speed: f64,
}

#[derive(Debug, Serialize)]
pub struct Summary {
    pub solves: usize,
    /// Share of solves that ended `Converged` with the constraints met.
    pub success_rate: f64,
    pub median_solve_time: f64,
    pub median_iterations: f64,
}

pub fn solve(args: &SolveArgs) -> Result<SolveReport> {
    let mut inputs = vec![("config", args.config.as_path())];
    if let Some(goals) = &args.goals {
        inputs.push(("--goals file", goals.as_path()));
    }
    let outputs: Vec<(&str, &Path)> = [("--trajectory", &args.trajectory), ("--run-file", &args.run_file)]
        .into_iter()
        .filter_map(|(flag, path)| path.as_deref().map(|p| (flag, p)))
        .collect();
    super::check_outputs(&inputs, &outputs)?;
    let mut composed = match compose(&args.config, args.solver.as_deref(), &args.package_paths)? {
        Composed::EndPose(composed) => *composed,
        Composed::TimeIndexed(composed) => return solve_trajectory(args, *composed),
        Composed::Shooting(composed) => {
            let (config, solver) = (args.config.display().to_string(), composed.solver_name.clone());
            let report = super::solve_shooting::solve_shooting(args, *composed)?;
            let success = report.result.status == oxotica::solvers::Status::Converged
                && report.peak_torque_ratio.is_none_or(|r| r <= 1.0);
            let summary = Summary {
                solves: 1,
                success_rate: if success { 1.0 } else { 0.0 },
                median_solve_time: report.result.solve_time.as_secs_f64(),
                median_iterations: report.result.iterations as f64,
            };
            return Ok(SolveReport {
                config,
                solver,
                solves: Vec::new(),
                summary,
                trajectories: Vec::new(),
                shooting: Some(report),
            });
        }
        Composed::Sampling(_) => {
            anyhow::bail!(
                "{}: a Sampling problem is planned, not solved: `oxotica plan {}`",
                args.config.display(),
                args.config.display()
            )
        }
    };
    if let Some(path) = &args.trajectory {
        anyhow::bail!(
            "--trajectory {}: {} is an end-pose problem; only time-indexed ones have a trajectory",
            path.display(),
            args.config.display()
        );
    }
    let (goals_file, goal_sets) = read_goal_sets(args)?;
    let start = composed.problem.start().to_vec();
    let mut solves = Vec::with_capacity(goal_sets.len());
    for (i, set) in goal_sets.iter().enumerate() {
        apply_goal_set(&mut composed.problem, set, goals_file, i)?;
        solves.push(composed.solver.solve(&mut composed.problem, &start));
    }
    if let Some(path) = &args.run_file {
        write_run_file(path, &args.config, &composed, &start, &solves)?;
    }
    let summary = summarise(&solves);
    Ok(SolveReport {
        config: args.config.display().to_string(),
        solver: composed.solver_name.clone(),
        solves,
        summary,
        trajectories: Vec::new(),
        shooting: None,
    })
}

/// The goal sets of `--goals` (one empty set without it) and the file they came from.
fn read_goal_sets(args: &SolveArgs) -> Result<(&Path, Vec<GoalSet>)> {
    Ok(match &args.goals {
        None => (Path::new("--goals"), vec![GoalSet::new()]),
        Some(path) => {
            let text = oxotica::model::files::read_text(path)
                .with_context(|| format!("cannot read --goals '{}'", path.display()))?;
            (path.as_path(), parse_goal_sets(&text, path)?)
        }
    })
}

/// `solve` for a time-indexed problem: each goal set (a goal for every step) solved from the
/// start held at every step; each trajectory written to `--trajectory` (a `goal_set` column) and the run file (a run each).
fn solve_trajectory(args: &SolveArgs, mut composed: ComposedProblem<TimeIndexedProblem>) -> Result<SolveReport> {
    let (goals_file, goal_sets) = read_goal_sets(args)?;
    let problem = &mut composed.problem;
    let start = problem.initial_trajectory();
    let mut solves = Vec::with_capacity(goal_sets.len());
    let mut trajectories = Vec::with_capacity(goal_sets.len());
    for (i, set) in goal_sets.iter().enumerate() {
        apply_goal_set_with(set, goals_file, i, |task, goal| problem.set_goal(task, goal))?;
        let result = composed.solver.solve(problem, &start);
        trajectories.push(TrajectorySummary {
            problem: problem.kind().name(),
            steps: problem.steps(),
            tau: problem.tau(),
            joints: problem.joints(),
            last: problem.state(&result.x, problem.steps()).to_vec(),
            peak_speed: problem.peak_speed(&result.x),
        });
        solves.push(result);
    }
    let motions: Vec<&[f64]> = solves.iter().map(|s| s.x.as_slice()).collect();
    if let Some(path) = &args.trajectory {
        oxotica::model::files::write_atomically(path, trajectory_csv(problem, &motions).as_bytes())
            .with_context(|| format!("cannot write --trajectory '{}'", path.display()))?;
    }
    if let Some(path) = &args.run_file {
        write_trajectory_run_file(path, &args.config, &composed, &motions)?;
    }
    let summary = summarise(&solves);
    Ok(SolveReport {
        config: args.config.display().to_string(),
        solver: composed.solver_name.clone(),
        solves,
        summary,
        trajectories,
        shooting: None,
    })
}

/// The trajectories as CSV, one per goal set: a header `goal_set,step,time_s,<joint names>`,
/// then for each goal set `x_0` (the start) to `x_T`.
pub fn trajectory_csv(problem: &TimeIndexedProblem, trajectories: &[&[f64]]) -> String {
    let robot = problem.kinematics().robot();
    let mut out = format!("goal_set,step,time_s,{}\n", robot.controlled_joint_names().join(","));
    for (set, trajectory) in trajectories.iter().enumerate() {
        for t in 0..=problem.steps() {
            let values: Vec<String> = problem.state(trajectory, t).iter().map(|v| format!("{v:.9}")).collect();
            out += &format!("{set},{t},{:.6},{}\n", t as f64 * problem.tau(), values.join(","));
        }
    }
    out
}

/// A run file with one run per goal set, one cycle per step of its trajectory, replayed at the
/// motion's own rate.
fn write_trajectory_run_file(
    path: &Path,
    config: &Path,
    composed: &ComposedProblem<TimeIndexedProblem>,
    trajectories: &[&[f64]],
) -> Result<()> {
    use oxotica_experiments::run_file::{RunFile, RunView};
    let problem = &composed.problem;
    let title = format!("trajectory: {}", config.display());
    let rate = 1.0 / problem.tau();
    let mut run = RunFile::new("solve", &title, rate, problem.kinematics().robot(), problem.scene());
    for (set, trajectory) in trajectories.iter().enumerate() {
        let cycles = (0..=problem.steps())
            .map(|t| run_cycle(t, problem.state(trajectory, t), format!("step {t} of {}", problem.steps()), 0.0))
            .collect();
        let name = match trajectories.len() {
            1 => composed.solver_name.clone(),
            _ => format!("goal set {set} ({})", composed.solver_name),
        };
        run.runs.push(RunView { name, cycles, metrics: serde_json::Value::Null });
    }
    oxotica_viewer::page::write_run_file(&run, path)?;
    Ok(())
}

/// One run-file cycle showing state `x`.
pub(crate) fn run_cycle(t: usize, x: &[f64], event: String, seconds: f64) -> oxotica_experiments::run_file::CycleView {
    use oxotica_experiments::run_file::{CycleView, round6};
    CycleView {
        t,
        x: x.iter().copied().map(round6).collect(),
        human: None,
        target: None,
        reached: None,
        moved: Vec::new(),
        events: vec![event],
        cycle_us: round6(seconds * 1e6),
    }
}

/// The start state, then each solve's result, one cycle each (replayed at two a second).
fn write_run_file(
    path: &Path,
    config: &Path,
    composed: &ComposedProblem<EndPoseProblem>,
    start: &[f64],
    solves: &[SolveResult],
) -> Result<()> {
    use oxotica_experiments::run_file::{RunFile, RunView};
    let problem = &composed.problem;
    let title = format!("solve: {}", config.display());
    let mut run = RunFile::new("solve", &title, 2.0, problem.kinematics().robot(), problem.scene());
    let cycle = run_cycle;
    let mut cycles = vec![cycle(0, start, "start state".into(), 0.0)];
    for (i, s) in solves.iter().enumerate() {
        let event = format!("goal set {i}: {:?} after {} iterations ({})", s.status, s.iterations, s.reason);
        cycles.push(cycle(i + 1, &s.x, event, s.solve_time.as_secs_f64()));
    }
    run.runs.push(RunView { name: composed.solver_name.clone(), cycles, metrics: serde_json::Value::Null });
    oxotica_viewer::page::write_run_file(&run, path)?;
    Ok(())
}

fn summarise(solves: &[SolveResult]) -> Summary {
    let mut times: Vec<f64> = solves.iter().map(|s| s.solve_time.as_secs_f64()).collect();
    let mut iterations: Vec<f64> = solves.iter().map(|s| s.iterations as f64).collect();
    Summary {
        solves: solves.len(),
        success_rate: solves.iter().filter(|s| succeeded(s)).count() as f64 / solves.len().max(1) as f64,
        median_solve_time: median(&mut times),
        median_iterations: median(&mut iterations),
    }
}

pub fn solve_text(report: &SolveReport) -> String {
    if let Some(shooting) = &report.shooting {
        return super::solve_shooting::text(&report.config, &report.solver, shooting);
    }
    let mut out = format!("{} with {}\n", report.config, report.solver);
    for (i, s) in report.solves.iter().enumerate() {
        out += &format!(
            "solve {i}: {:?} ({}) after {} iterations, cost {:.3e}, max violation {:.2e}, set-up {:.1} us, solve {:.1} us\n",
            s.status,
            s.reason,
            s.iterations,
            s.cost,
            s.max_violation,
            s.setup_time.as_secs_f64() * 1e6,
            s.solve_time.as_secs_f64() * 1e6,
        );
        let values = |x: &[f64]| x.iter().map(|v| format!("{v:.5}")).collect::<Vec<_>>().join(", ");
        out += &match report.trajectories.get(i) {
            Some(t) => format!(
                "    {}: {} steps of {} joints, tau {} s; peak joint speed {:.3} rad/s\n    x_T = [{}]\n",
                t.problem,
                t.steps,
                t.joints,
                t.tau,
                t.peak_speed,
                values(&t.last)
            ),
            None => format!("    x = [{}]\n", values(&s.x)),
        };
    }
    let m = &report.summary;
    out += &format!(
        "{} solves, success rate {:.1}%, median solve {:.1} us, median iterations {}",
        m.solves,
        100.0 * m.success_rate,
        m.median_solve_time * 1e6,
        m.median_iterations
    );
    out
}

/// What `oxotica check` prints: the composed problem (either kind).
pub fn check(args: &CheckArgs) -> Result<String> {
    let composed = compose(&args.config, None, &args.package_paths)?;
    let mut out = format!("{}: ok\n", args.config.display());
    let (problem_text, solver_name) = match composed {
        Composed::EndPose(mut composed) => {
            let start = composed.problem.start().to_vec();
            composed.problem.evaluate(&start, false)?;
            let problem = &composed.problem;
            out += &robot_and_scene(problem.kinematics().robot(), problem.scene());
            let mut text = format!(
                "problem: {}, start cost {:.4e}, start violation {:.3e}\n",
                problem.kind().name(),
                problem.cost(),
                problem.max_violation()
            );
            let rhos = problem.tasks().iter().map(|task| format!("{}", task.rho()));
            text += &task_table(problem.tasks(), problem.task_rows(), rhos);
            (text, composed.solver_name)
        }
        Composed::TimeIndexed(mut composed) => {
            let start = composed.problem.initial_trajectory();
            composed.problem.evaluate(&start, false)?;
            let problem = &composed.problem;
            out += &robot_and_scene(problem.kinematics().robot(), problem.scene());
            let mut text = format!(
                "problem: {}, {} steps of {} s; the initial trajectory: cost {:.4e}, violation {:.3e}; rows: {} cost, {} equality, {} inequality\n",
                problem.kind().name(),
                problem.steps(),
                problem.tau(),
                problem.cost(),
                problem.max_violation(),
                problem.cost_residual().len(),
                problem.equality().len(),
                problem.inequality().len()
            );
            let rhos = problem.tasks().iter().map(|task| {
                let id = problem.task_id(task.name()).expect("a task of the problem");
                let weights = (1..=problem.steps()).map(|t| problem.rho_at(id, t));
                let (low, high) = weights.fold((f64::INFINITY, 0.0f64), |(lo, hi), w| (lo.min(w), hi.max(w)));
                if low == high { format!("{low}") } else { format!("{low}..{high}") }
            });
            text += &task_table(problem.tasks(), problem.task_rows(), rhos);
            (text, composed.solver_name)
        }
        Composed::Shooting(composed) => {
            let problem = &composed.problem;
            out += &robot_and_scene(problem.core().kinematics().robot(), problem.core().scene());
            let s = problem.settings();
            let limits = match &s.control_limits {
                Some((_, upper)) => format!("torque limits {:?}", upper),
                None => "no torque limits".into(),
            };
            let mut text = format!(
                "problem: DynamicTimeIndexedShooting, {} nodes of {} s, state (q, v) of {}, {:?}; {limits}\n",
                s.steps,
                s.tau,
                2 * problem.dynamics().dof(),
                s.integrator
            );
            let rhos = problem.core().tasks().iter().map(|task| format!("{}", task.rho()));
            text += &task_table(problem.core().tasks(), &vec![0; problem.core().tasks().len()], rhos);
            (text, composed.solver_name)
        }
        Composed::Sampling(mut composed) => {
            use oxotica::solvers::StateSpace;
            let problem = &mut composed.problem;
            out += &robot_and_scene(problem.kinematics().robot(), problem.scene());
            let (bodies, obstacles, pairs) = problem.sizes();
            let mut text = format!(
                "problem: Sampling, {bodies} robot shapes against {obstacles} obstacles and {pairs} self pairs, margin {} m, resolution {} (motions proven clear down to pieces sweeping at most {:.4} m)\n",
                problem.margin(),
                problem.resolution(),
                problem.sweep_per_step() * problem.resolution()
            );
            let start = problem.start().to_vec();
            text += &format!("start: {}\n", problem.why_invalid(&start).unwrap_or_else(|| "valid".into()));
            for (i, goal) in problem.goals().to_vec().iter().enumerate() {
                text += &format!("goal {i}: {}\n", problem.why_invalid(goal).unwrap_or_else(|| "valid".into()));
            }
            (text, composed.planner_name)
        }
    };
    out += &problem_text;
    out += &format!("solver: {solver_name}");
    Ok(out)
}

fn robot_and_scene(robot: &oxotica::Robot, scene: &oxotica::model::Scene) -> String {
    let objects: Vec<String> = scene
        .objects()
        .map(|(_, o)| format!("{}{}", o.name(), if o.collides() { "" } else { " (no collision)" }))
        .collect();
    format!(
        "robot: {} ({} controlled joints: {})\nscene: {}\n",
        robot.model().name(),
        robot.dof(),
        robot.controlled_joint_names().join(", "),
        if objects.is_empty() { "(empty)".into() } else { objects.join(", ") }
    )
}

/// One line per task: its block, name, map, rows (per step, for a trajectory) and weight.
fn task_table(tasks: &[Task], rows: &[usize], rhos: impl Iterator<Item = String>) -> String {
    let mut out = format!("  {:<11} {:<20} {:<18} {:>5} {:>8}\n", "block", "task", "map", "rows", "rho");
    for ((task, rows), rho) in tasks.iter().zip(rows).zip(rhos) {
        let rho = if task.kind() == TaskKind::Cost { rho } else { "-".into() };
        out += &format!(
            "  {:<11} {:<20} {:<18} {:>5} {:>8}\n",
            task.kind().label(),
            task.name(),
            task.map_name(),
            rows,
            rho
        );
    }
    out
}
