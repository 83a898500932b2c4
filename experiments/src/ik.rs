//! The IK benchmark (`oxotica bench ik`): pose IK on random reachable targets of the config's
//! `reach` task (its frame's pose at random states; `lwr_reach.yaml`, `panda_reach.yaml`,
//! `ur5_reach.yaml`) with LevenbergMarquardt, and with Sqp carrying K AvoidLookAtSphere rows on
//! that frame (points placed so that most are inactive; K = 0 is the plain pose problem), all
//! rows or screened.

use std::path::Path;

use anyhow::Result;
use nalgebra::Isometry3;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use serde::Serialize;

use oxotica_core::{FrameRequest, Kinematics};
use oxotica_problems::config::{Config, TaskConfig};
use oxotica_solvers::{Problem, SolveResult, Status};

use crate::stats::{median, quantile};
use oxotica_problems::TaskProblem;

/// What one benchmark run compares.
#[derive(Debug, Clone)]
pub struct IkBenchSettings {
    /// The pose-reaching config whose `reach` task gets each target.
    pub config: std::path::PathBuf,
    /// Random reachable targets per run.
    pub targets: usize,
    pub seed: u64,
    /// AvoidLookAtSphere row counts for the SQP runs.
    pub rows: Vec<usize>,
    /// Random restarts the SQP may take after a local minimum ...
    pub sqp_restarts: usize,
    /// ... within this budget per solve, seconds.
    pub sqp_budget: f64,
    /// Further Sqp settings for every SQP run (`qp_solver: clarabel`, `hessian: ...`).
    pub sqp_settings: Vec<(String, serde_yaml_ng::Value)>,
    /// Solve each target from a random state (seeded) instead of the config's start.
    pub random_starts: bool,
}

/// A solve succeeds when it converged and meets the constraints.
pub fn succeeded(result: &SolveResult) -> bool {
    result.status == Status::Converged && result.max_violation <= 1e-6
}

/// The SQP variants each K-row case runs: (QP row cap, relaxed start).
const SQP_VARIANTS: [(Option<usize>, bool); 3] = [(None, false), (Some(16), false), (Some(16), true)];

/// Success: position error below 1e-4 m and orientation error below 1e-3 rad.
pub const POSITION_TOLERANCE: f64 = 1e-4;
pub const ORIENTATION_TOLERANCE: f64 = 1e-3;

#[derive(Debug, Serialize)]
pub struct IkRun {
    pub solver: String,
    /// Whether each target was solved from a random state of its own (else the config's start).
    pub random_starts: bool,
    /// AvoidLookAtSphere rows in the problem (0: the plain pose problem).
    pub sphere_rows: usize,
    /// Rows the SQP's QPs take (screening), when capped.
    pub qp_inequality_cap: Option<usize>,
    /// Whether the SQP first solved the cost alone (`relaxed_start`).
    pub relaxed_start: bool,
    /// The further SQP settings of the run (`key=value`, comma-separated; empty for defaults).
    pub settings: String,
    pub targets: usize,
    pub success_rate: f64,
    /// Share of targets whose exact pose satisfies the constraints (its generating state does).
    pub attainable_rate: f64,
    /// Success rate over those targets.
    pub success_on_attainable: f64,
    pub median_time_us: f64,
    pub p90_time_us: f64,
    pub median_iterations: f64,
    /// The QP solver's iterations per SQP iteration, over every solve.
    pub qp_iterations_per_iteration: f64,
    /// Share of solves that also satisfy every inequality row (for the K-row runs).
    pub feasible_rate: f64,
}

/// A random reachable target: the reach frame's pose at a random state, and that state.
#[derive(Debug, Clone)]
pub struct Target {
    pub pose: Isometry3<f64>,
    pub state: Vec<f64>,
    /// Where the solve starts (`None`: the config's start).
    pub start: Option<Vec<f64>>,
}

/// The frame of the config's cost task named `reach` (its `params.frame`).
pub fn reach_frame(config: &Config) -> Result<String> {
    let reach = config.problem.cost.iter().find(|t| t.name.as_deref() == Some("reach"));
    let frame = reach.and_then(|t| t.params.get("frame")).and_then(|f| f.as_str());
    frame
        .map(str::to_string)
        .ok_or_else(|| anyhow::anyhow!("the config needs a cost task named 'reach' with params.frame"))
}

/// The robot of an end-pose config, as its problem composes it (joints, start, base).
fn robot_of(config: &Config, file: &Path) -> Result<std::sync::Arc<oxotica_core::Robot>> {
    let composed = oxotica_problems::compose(config.clone(), file).and_then(oxotica_problems::Composed::end_pose)?;
    Ok(composed.problem.kinematics().robot().clone())
}

/// Uniformly random states within the limits, and the reach frame's pose at each.
pub fn targets(config: &Config, file: &Path, count: usize, seed: u64) -> Result<Vec<Target>> {
    let robot = robot_of(config, file)?;
    let mut kin = Kinematics::new(robot.clone());
    let frame = kin.add_frame(FrameRequest::link(&reach_frame(config)?))?;
    let mut rng = StdRng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(count);
    for _ in 0..count {
        let state = oxotica_core::testing::random_state(&robot, &mut rng);
        kin.update(&state)?;
        out.push(Target { pose: *kin.pose(frame), state, start: None });
    }
    Ok(out)
}

/// Gives every target a start of its own: a uniformly random state, drawn apart from the
/// targets' (seeded).
pub fn with_random_starts(goals: &mut [Target], config: &Config, file: &Path, seed: u64) -> Result<()> {
    let robot = robot_of(config, file)?;
    let mut rng = StdRng::seed_from_u64(seed ^ 0x5eed_0f57_a7a7);
    for goal in goals {
        goal.start = Some(oxotica_core::testing::random_state(&robot, &mut rng));
    }
    Ok(())
}

/// History points for the K-row runs: scattered 1.5-2.5 m from the base, where an approach
/// axis through a reachable target rarely passes within the 5 cm radius.
fn sphere_points(count: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let (azimuth, elevation) = (rng.random::<f64>() * std::f64::consts::TAU, (rng.random::<f64>() - 0.3) * 1.2);
            let radius = 1.5 + rng.random::<f64>();
            [
                radius * elevation.cos() * azimuth.cos(),
                radius * elevation.cos() * azimuth.sin(),
                0.3 + radius * elevation.sin(),
            ]
        })
        .collect()
}

pub fn run(config: &Config, file: &Path, goals: &[Target], sphere_rows: usize, cap: Option<usize>) -> Result<IkRun> {
    let mut composed =
        oxotica_problems::compose(config.clone(), file).and_then(oxotica_problems::Composed::end_pose)?;
    let start = composed.problem.start().to_vec();
    let reach = composed.problem.task_id("reach")?;
    let (mut times, mut iterations) = (Vec::new(), Vec::new());
    let mut qp_iterations = 0;
    let (mut successes, mut feasible, mut attainable, mut attained) = (0, 0, 0, 0);
    let frame_name = reach_frame(config)?;
    let frame = composed
        .problem
        .kinematics()
        .frame_id(&frame_name)
        .ok_or_else(|| anyhow::anyhow!("no frame {frame_name} in the problem"))?;
    for target in goals {
        let goal = &target.pose;
        composed.problem.set_goal_of(reach, oxotica_core::Goal::Pose(goal))?;
        // The exact pose can only be reached where the constraints allow it.
        composed.problem.evaluate(&target.state, false)?;
        let pose_is_feasible = composed.problem.max_violation() <= 0.0;
        let result = composed.solver.solve(&mut composed.problem, target.start.as_deref().unwrap_or(&start));
        composed.problem.evaluate(&result.x, false)?;
        let pose = composed.problem.kinematics().pose(frame);
        let position_error = (pose.translation.vector - goal.translation.vector).norm();
        let orientation_error = pose.rotation.angle_to(&goal.rotation);
        let feasible_now = succeeded(&result) || result.max_violation <= 1e-6;
        let success = position_error < POSITION_TOLERANCE && orientation_error < ORIENTATION_TOLERANCE && feasible_now;
        successes += usize::from(success);
        attainable += usize::from(pose_is_feasible);
        attained += usize::from(pose_is_feasible && success);
        if composed.problem.max_violation() <= 1e-6 {
            feasible += 1;
        }
        times.push(result.solve_time.as_secs_f64() * 1e6);
        iterations.push(result.iterations as f64);
        qp_iterations += result.qp_iterations;
    }
    let n = goals.len() as f64;
    Ok(IkRun {
        solver: composed.solver_name.clone(),
        random_starts: goals.iter().any(|g| g.start.is_some()),
        sphere_rows,
        qp_inequality_cap: cap,
        relaxed_start: false,
        settings: String::new(),
        targets: goals.len(),
        success_rate: successes as f64 / n,
        attainable_rate: attainable as f64 / n,
        success_on_attainable: attained as f64 / attainable.max(1) as f64,
        median_time_us: median(&mut times.clone()),
        p90_time_us: quantile(&mut times, 0.9),
        qp_iterations_per_iteration: qp_iterations as f64 / iterations.iter().sum::<f64>().max(1.0),
        median_iterations: median(&mut iterations),
        feasible_rate: feasible as f64 / n,
    })
}

pub fn ik(args: &IkBenchSettings) -> Result<Vec<IkRun>> {
    let base = Config::from_file(&args.config)?;
    let mut goals = targets(&base, &args.config, args.targets, args.seed)?;
    if args.random_starts {
        with_random_starts(&mut goals, &base, &args.config, args.seed)?;
    }
    let frame = reach_frame(&base)?;
    // LM with the config's own settings (its restarts and budget).
    let mut lm = base.clone();
    lm.solver.kind = "LevenbergMarquardt".into();
    let mut runs = vec![run(&lm, &args.config, &goals, 0, None)?];
    for &rows in &args.rows {
        for (cap, relaxed) in SQP_VARIANTS {
            if rows == 0 && cap.is_some() {
                continue; // nothing to screen
            }
            let mut config = base.clone();
            if let oxotica_problems::ProblemKind::EndPose(end_pose) = &mut config.problem.kind {
                end_pose.kind = oxotica_problems::EndPoseKind::Constrained; // (with the sphere rows)
            }
            config.problem.history = sphere_points(rows, args.seed + 1);
            config.problem.inequality.push(
                TaskConfig {
                    map: "AvoidLookAtSphere".into(),
                    name: Some("spheres".into()),
                    rho: None,
                    goal: None,
                    params: serde_yaml_ng::from_str(&format!("{{frame: {frame}, radius: 0.05}}"))?,
                    schedule: Vec::new(),
                    loss: None,
                    origin: None,
                }
                .injected_from(
                    Path::new("oxotica bench ik"),
                    format!("--rows {rows} (AvoidLookAtSphere rows on {frame})"),
                ),
            );
            config.solver.kind = "Sqp".into();
            let mut params = serde_yaml_ng::Mapping::new();
            params.insert("restarts".into(), args.sqp_restarts.into());
            params.insert("time_budget".into(), args.sqp_budget.into());
            params.insert("relaxed_start".into(), relaxed.into());
            if let Some(cap) = cap {
                params.insert("max_qp_inequalities".into(), cap.into());
            }
            for (key, value) in &args.sqp_settings {
                params.insert(key.as_str().into(), value.clone());
            }
            config.solver.params = params.into();
            let mut result = run(&config, &args.config, &goals, rows, cap)?;
            result.relaxed_start = relaxed;
            result.settings = settings_label(&args.sqp_settings);
            runs.push(result);
        }
    }
    Ok(runs)
}

fn settings_label(settings: &[(String, serde_yaml_ng::Value)]) -> String {
    let value = |v: &serde_yaml_ng::Value| serde_yaml_ng::to_string(v).unwrap_or_default().trim().to_string();
    settings.iter().map(|(k, v)| format!("{k}={}", value(v))).collect::<Vec<_>>().join(",")
}

pub fn table(runs: &[IkRun]) -> String {
    let from = if runs.iter().any(|r| r.random_starts) { "random starts" } else { "the config's start" };
    let mut out = format!("from {from}\n");
    out += &format!(
        "{:<20} {:>6} {:>7} {:>8} {:>8} {:>9} {:>11} {:>11} {:>11} {:>10} {:>10} {:>8}\n",
        "solver",
        "rows",
        "qp cap",
        "relaxed",
        "targets",
        "success",
        "attainable",
        "succ./att.",
        "median us",
        "p90 us",
        "median it",
        "QP it/it"
    );
    for r in runs {
        out += &format!(
            "{:<20} {:>6} {:>7} {:>8} {:>8} {:>8.1}% {:>10.1}% {:>10.1}% {:>11.1} {:>10.1} {:>10} {:>8.2}\n",
            r.solver,
            r.sphere_rows,
            r.qp_inequality_cap.map_or("all".to_string(), |c| c.to_string()),
            if r.relaxed_start { "yes" } else { "no" },
            r.targets,
            100.0 * r.success_rate,
            100.0 * r.attainable_rate,
            100.0 * r.success_on_attainable,
            r.median_time_us,
            r.p90_time_us,
            r.median_iterations,
            r.qp_iterations_per_iteration
        );
        if !r.settings.is_empty() {
            out.insert_str(out.len() - 1, &format!("  {}", r.settings));
        }
    }
    out.trim_end().to_string()
}
