//! `oxotica bench trajectory`: time-indexed solves over T = 25 .. 200 steps, with the config's
//! constraints (collision inequalities, velocity limits) by Sqp (Clarabel's QDLDL and
//! its faer KKT solver) and by AugmentedLagrangian, and without them (the same costs,
//! BoundedTimeIndexed: LevenbergMarquardt), and how the time grows with T (the slope of log
//! time against log T, least squares).

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Result, bail};
use serde::Serialize;

use oxotica::problems::TaskProblem;
use oxotica::problems::config::{PerJoint, ScheduleEntry};
use oxotica::problems::{Composed, Config, ProblemKind, TimeIndexedKind, VelocityLimits, compose};
use oxotica::solvers::{Problem, Status};
use oxotica_experiments::stats::median;

#[derive(Debug, clap::Args)]
pub struct TrajectoryBenchArgs {
    /// A time-indexed problem (default: the bundled reach between the grasping posts).
    #[arg(default_value = "configs/problems/lwr_posts_trajectory.yaml", value_parser = crate::bundled::parse)]
    pub config: PathBuf,
    /// Trajectory lengths T to time (the config's motion in T steps: its schedules rescaled).
    #[arg(long, value_delimiter = ',', default_values_t = [25, 50, 100, 200],
          value_parser = crate::commands::count::<1, { oxotica::problems::compose::MAX_STEPS }>)]
    pub steps: Vec<usize>,
    /// Solves per T (the median is reported).
    #[arg(long, default_value_t = 5, value_parser = crate::commands::count::<1, 1000>)]
    pub reps: usize,
    /// Samples per step of the collision check between the steps.
    #[arg(long, default_value_t = 10, value_parser = crate::commands::count::<1, 1000>)]
    pub check_resolution: usize,
    /// The variants to time (default: all).
    #[arg(long, value_delimiter = ',', value_enum)]
    pub variants: Vec<Variant>,
    /// Also draw the config's own trajectory with and without its constraints: the path of
    /// `--frame` from above among the round obstacles, and its height (PNG).
    #[arg(long, value_name = "FILE.png")]
    pub figure: Option<PathBuf>,
    /// The frame the figure follows.
    #[arg(long, default_value = "lwr_grasp_frame")]
    pub frame: String,
}

/// How a trajectory problem is solved in the benchmark.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Variant {
    /// The config's constraints, Sqp with our sparse interior-point QPs.
    SqpInteriorPoint,
    /// ... with Clarabel's QPs, its default KKT solver (QDLDL).
    SqpQdldl,
    /// ... with Clarabel's faer KKT solver.
    SqpFaer,
    /// The config's constraints, AugmentedLagrangian.
    AugmentedLagrangian,
    /// No constraints (BoundedTimeIndexed), LevenbergMarquardt.
    Unconstrained,
}

impl Variant {
    const ALL: [Variant; 5] = [
        Variant::SqpInteriorPoint,
        Variant::SqpQdldl,
        Variant::SqpFaer,
        Variant::AugmentedLagrangian,
        Variant::Unconstrained,
    ];

    fn label(self) -> &'static str {
        match self {
            Variant::SqpInteriorPoint => "sqp-interior-point",
            Variant::SqpQdldl => "sqp-qdldl",
            Variant::SqpFaer => "sqp-faer",
            Variant::AugmentedLagrangian => "augmented-lagrangian",
            Variant::Unconstrained => "unconstrained",
        }
    }

    /// The config changed for this variant.
    fn apply(self, mut config: Config) -> Config {
        match self {
            Variant::SqpInteriorPoint | Variant::SqpQdldl | Variant::SqpFaer => {
                config = config.with_solver("Sqp");
                let mut params = match config.solver.params.clone() {
                    serde_yaml_ng::Value::Mapping(m) => m,
                    _ => serde_yaml_ng::Mapping::new(),
                };
                if self == Variant::SqpInteriorPoint {
                    params.insert("qp_solver".into(), "interior_point".into());
                } else {
                    params.insert("qp_solver".into(), "clarabel".into());
                    let solver = if self == Variant::SqpFaer { "faer" } else { "qdldl" };
                    params.insert("qp_linear_solver".into(), solver.into());
                }
                config.solver.params = serde_yaml_ng::Value::Mapping(params);
                config
            }
            Variant::AugmentedLagrangian => config.with_solver("AugmentedLagrangian"),
            Variant::Unconstrained => {
                if let ProblemKind::TimeIndexed(t) = &mut config.problem.kind {
                    t.kind = TimeIndexedKind::Bounded;
                    t.velocity_limits = VelocityLimits::Off;
                }
                config.problem.inequality.clear();
                config.problem.equality.clear();
                config.with_solver("LevenbergMarquardt")
            }
        }
    }
}

/// One T of one variant.
#[derive(Debug, Serialize)]
pub struct TrajectoryRow {
    pub variant: &'static str,
    pub steps: usize,
    /// Seconds between steps (the motion's duration over `steps`).
    pub tau: f64,
    pub variables: usize,
    pub solver: String,
    pub status: Status,
    pub iterations: usize,
    pub cost: f64,
    pub max_violation: f64,
    /// Median over the reps, ms.
    pub median_solve_ms: f64,
    /// One evaluation of every row and the sparse Jacobians, ms.
    pub evaluation_ms: f64,
    /// The largest task inequality value of the constrained problem between the steps
    /// (`check_resolution` samples per step), for either variant's trajectory; <= 0 is
    /// collision-free.
    pub worst_between_steps: f64,
}

#[derive(Debug, Serialize)]
pub struct TrajectoryBenchReport {
    pub config: String,
    pub rows: Vec<TrajectoryRow>,
    /// Slope of log(median solve time) against log(T), per variant.
    pub slopes: Vec<(&'static str, f64)>,
}

pub fn trajectory(args: &TrajectoryBenchArgs) -> Result<TrajectoryBenchReport> {
    let base = Config::from_file(&args.config)?;
    if !base.problem.kind.is_time_indexed() {
        bail!("{}: problem.type must be a time-indexed type", args.config.display());
    }
    let variants = if args.variants.is_empty() { Variant::ALL.to_vec() } else { args.variants.clone() };
    let mut rows = Vec::new();
    for &variant in &variants {
        for &steps in &args.steps {
            let config = refined(&base, steps);
            // The constrained problem checks every variant's trajectory between its steps.
            let Composed::TimeIndexed(mut checker) = compose(config.clone(), &args.config)? else {
                bail!("not a time-indexed problem");
            };
            let Composed::TimeIndexed(mut composed) = compose(variant.apply(config), &args.config)? else {
                bail!("not a time-indexed problem");
            };
            let problem = &mut composed.problem;
            let start = problem.initial_trajectory();
            let mut times = Vec::with_capacity(args.reps);
            let mut last = None;
            for _ in 0..args.reps {
                let result = composed.solver.solve(problem, &start);
                times.push(result.solve_time.as_secs_f64() * 1e3);
                last = Some(result);
            }
            let result = last.expect("reps >= 1");
            let mut evaluations = Vec::new();
            for _ in 0..20 {
                let clock = Instant::now();
                problem.evaluate(&result.x, true)?;
                evaluations.push(clock.elapsed().as_secs_f64() * 1e3);
            }
            let worst = checker.problem.worst_between_steps(&result.x, args.check_resolution)?;
            rows.push(TrajectoryRow {
                variant: variant.label(),
                steps,
                tau: problem.tau(),
                variables: problem.dof(),
                solver: composed.solver_name.clone(),
                status: result.status,
                iterations: result.iterations,
                cost: result.cost,
                max_violation: result.max_violation,
                median_solve_ms: median(&mut times),
                evaluation_ms: median(&mut evaluations),
                worst_between_steps: worst,
            });
        }
    }
    let slopes = variants
        .iter()
        .map(|variant| {
            let variant = variant.label();
            let points: Vec<(f64, f64)> = rows
                .iter()
                .filter(|r| r.variant == variant)
                .map(|r| ((r.steps as f64).ln(), r.median_solve_ms.ln()))
                .collect();
            (variant, slope(&points))
        })
        .collect();
    if let Some(figure) = &args.figure {
        draw_figure(args, &base, figure)?;
    }
    Ok(TrajectoryBenchReport { config: args.config.display().to_string(), rows, slopes })
}

/// The config's trajectory solved with its constraints (the config's solver) and with the
/// costs alone, drawn as `args.frame`'s path.
fn draw_figure(args: &TrajectoryBenchArgs, base: &Config, figure: &std::path::Path) -> Result<()> {
    use oxotica::model::{FrameRequest, Kinematics};
    use oxotica_experiments::plots::{FramePath, Post, trajectory_paths};
    let mut paths = Vec::new();
    let mut posts = Vec::new();
    for (label, colour, config) in [
        ("with the inequalities", [200, 40, 40], base.clone()),
        ("the costs alone", [40, 90, 200], Variant::Unconstrained.apply(base.clone())),
    ] {
        let Composed::TimeIndexed(mut composed) = compose(config, &args.config)? else {
            bail!("not a time-indexed problem");
        };
        let start = composed.problem.initial_trajectory();
        let result = composed.solver.solve(&mut composed.problem, &start);
        let problem = &composed.problem;
        let mut kinematics = Kinematics::new(problem.kinematics().robot().clone());
        let frame = kinematics.add_frame(FrameRequest::link(args.frame.as_str()))?;
        let mut points = Vec::with_capacity(problem.steps() + 1);
        for t in 0..=problem.steps() {
            kinematics.update(problem.state(&result.x, t))?;
            let p = kinematics.pose(frame).translation.vector;
            points.push([p.x, p.y, p.z]);
        }
        paths.push(FramePath {
            label: format!("{label} ({:?}, cost {:.4})", result.status, result.cost),
            colour,
            points,
        });
        if posts.is_empty() {
            for (_, object) in problem.scene().objects() {
                let Some(shape) = object.shape().filter(|_| object.collides()) else { continue };
                if shape.radius > 0.0 {
                    let pose = object.pose() * shape.local;
                    let top = shape.shape.compute_aabb(&oxotica::model::collision::to_parry_pose(&pose)).maxs.z
                        + shape.radius;
                    let c = object.pose().translation.vector;
                    posts.push(Post { centre: [c.x, c.y], radius: shape.radius, top });
                }
            }
        }
    }
    let steps = match &base.problem.kind {
        ProblemKind::TimeIndexed(t) => t.steps,
        ProblemKind::EndPose(_) | ProblemKind::Sampling(_) | ProblemKind::Shooting(_) => 0,
    };
    let title = format!("{}: {steps} steps", args.config.display());
    trajectory_paths(figure, &title, &paths, &posts)
}

/// The config's motion (its `steps x tau` seconds) in `steps` steps: `tau` shortened, the
/// transition and acceleration weights scaled so that their sums approximate the same
/// integrals (`sum |dx|^2 / tau^2 ~ (1/tau) int |x'|^2`, `sum |ddx|^2 / tau^4 ~ (1/tau^3)
/// int |x''|^2`), and every schedule's steps moved to the same times ([`rescaled`]): a finer
/// discretisation of the same problem.
fn refined(base: &Config, steps: usize) -> Config {
    let mut config = base.clone();
    let ProblemKind::TimeIndexed(t) = &mut config.problem.kind else { return config };
    let base_steps = t.steps;
    let p = &mut config.problem;
    for entry in p.cost.iter_mut().chain(&mut p.equality).chain(&mut p.inequality) {
        for item in &mut entry.schedule {
            rescaled(item, base_steps, steps);
        }
    }
    let ProblemKind::TimeIndexed(t) = &mut config.problem.kind else { return config };
    let tau0 = t.tau;
    let tau = tau0 * t.steps as f64 / steps as f64;
    let scale = |weights: &mut PerJoint, factor: f64| match weights {
        PerJoint::All(w) => *w *= factor,
        PerJoint::Each(ws) => ws.iter_mut().for_each(|w| *w *= factor),
    };
    scale(&mut t.transition_weight, tau / tau0);
    scale(&mut t.acceleration_weight, (tau / tau0).powi(3));
    t.steps = steps;
    t.tau = tau;
    config
}

/// A schedule entry of a `from`-step motion moved to `to` steps, by time. Step `t` stands for
/// the interval `((t - 1) tau, t tau]`: a range keeps the new steps that end within its
/// interval (at least one), a listed step becomes the new step nearest its time, `final`
/// stays the last.
fn rescaled(item: &mut ScheduleEntry, from: usize, to: usize) {
    let ratio = to as f64 / from as f64;
    if let Some(list) = &mut item.steps {
        list.iter_mut().for_each(|t| *t = ((*t as f64 * ratio).round() as usize).clamp(1, to));
        list.dedup();
    }
    if item.from.is_some() || item.to.is_some() {
        let (first, last) = (item.from.unwrap_or(1), item.to.unwrap_or(from));
        let first = (((first - 1) as f64 * ratio).floor() as usize + 1).min(to);
        let last = ((last as f64 * ratio).floor() as usize).clamp(first, to);
        (item.from, item.to) = (item.from.map(|_| first), item.to.map(|_| last));
    }
}

/// The least-squares slope of `y` against `x`.
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (mx, my) = (points.iter().map(|p| p.0).sum::<f64>() / n, points.iter().map(|p| p.1).sum::<f64>() / n);
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    if sxx > 0.0 { sxy / sxx } else { f64::NAN }
}

pub fn text(report: &TrajectoryBenchReport) -> String {
    let mut out = format!("{}\n", report.config);
    out += &format!(
        "{:<21} {:>5} {:>6} {:<20} {:<15} {:>6} {:>10} {:>10} {:>10} {:>8} {:>11}\n",
        "variant", "T", "vars", "solver", "status", "iters", "cost", "violation", "solve ms", "eval ms", "worst 10x"
    );
    for r in &report.rows {
        out += &format!(
            "{:<21} {:>5} {:>6} {:<20} {:<15} {:>6} {:>10.3e} {:>10.2e} {:>10.2} {:>8.3} {:>11}\n",
            r.variant,
            r.steps,
            r.variables,
            r.solver,
            format!("{:?}", r.status),
            r.iterations,
            r.cost,
            r.max_violation,
            r.median_solve_ms,
            r.evaluation_ms,
            format!("{:.4}", r.worst_between_steps)
        );
    }
    for (variant, slope) in &report.slopes {
        out += &format!("{variant}: log-log slope of solve time against T {slope:.2}\n");
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(text: &str) -> ScheduleEntry {
        serde_yaml_ng::from_str(text).unwrap()
    }

    #[test]
    fn schedules_move_to_the_same_times_in_another_number_of_steps() {
        // Steps 11..=40 of 40 (the last three quarters) are steps 21..=80 of 80 and 6..=20 of 20.
        let mut range = entry("{from: 11, to: 40, rho: 1}");
        rescaled(&mut range, 40, 80);
        assert_eq!((range.from, range.to), (Some(21), Some(80)));
        let mut range = entry("{from: 11, to: 40, rho: 1}");
        rescaled(&mut range, 40, 20);
        assert_eq!((range.from, range.to), (Some(6), Some(20)));
        // A range keeps at least one step, an open end stays open.
        let mut narrow = entry("{from: 3, to: 3, rho: 1}");
        rescaled(&mut narrow, 40, 10);
        assert_eq!((narrow.from, narrow.to), (Some(1), Some(1)));
        let mut open = entry("{to: 10, rho: 1}");
        rescaled(&mut open, 40, 80);
        assert_eq!((open.from, open.to), (None, Some(20)));
        // Listed steps go to the nearest step of their time; final stays final.
        let mut list = entry("{steps: [1, 20, 21, 40], rho: 1}");
        rescaled(&mut list, 40, 10);
        assert_eq!(list.steps, Some(vec![1, 5, 10]));
        let mut last = entry("{final: true, rho: 1}");
        rescaled(&mut last, 40, 7);
        assert!(last.last && last.steps.is_none() && last.from.is_none());
    }

    #[test]
    fn the_bundled_trajectories_compose_at_every_benchmarked_length() {
        for config in ["configs/problems/lwr_posts_trajectory.yaml", "configs/problems/spray_stroke_trajectory.yaml"] {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(config);
            let base = Config::from_file(&path).unwrap();
            for steps in [7, 25, 50, 100, 200] {
                compose(refined(&base, steps), &path).unwrap_or_else(|e| panic!("{config} at T = {steps}: {e}"));
            }
        }
    }
}
