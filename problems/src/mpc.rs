//! Model-predictive control on a shooting problem: each cycle the plant's measured state
//! becomes `x_0`, a point task's goal moves to where the reference is now, the last solution
//! shifted by one node warm-starts a few FDDP iterations, and the first torque is applied to a
//! simulated plant (ABA integrated at a finer step, the torque held over the node). The first
//! cycle solves to convergence (a loop starts from an optimal plan, as on a real robot, where
//! it is computed before the motion starts); its time is reported apart.
//!
//! The reference goes round a horizontal circle (`radius`, `period`) starting at the task's own
//! goal; each node's goal is where the reference will be at that node's time (it is known
//! ahead), so the horizon plans along it rather than towards where it is now.

use std::time::Instant;

use nalgebra::Vector3;
use oxotica_core::{Dynamics, FrameRequest, Kinematics};
use oxotica_solvers::ShootingProblem;
use oxotica_solvers::ddp::{Fddp, FddpSettings};
use serde::Serialize;

use crate::compose::ComposedShooting;
use crate::task_stack::ProblemError;

/// How the loop runs.
#[derive(Debug, Clone)]
pub struct MpcSettings {
    /// The point task whose goal follows the reference, and the frame it moves.
    pub task: String,
    pub frame: String,
    pub radius: f64,
    pub period: f64,
    /// Seconds simulated.
    pub duration: f64,
    /// FDDP iterations per cycle.
    pub iterations: usize,
    /// Plant integration steps per node.
    pub plant_substeps: usize,
    /// Tracking error is averaged after this many seconds (the start-up transient left out).
    pub settle: f64,
}

/// One cycle: when, the reference, where the frame was, the torque applied, how long it took.
#[derive(Debug, Clone, Serialize)]
pub struct MpcCycle {
    pub time: f64,
    pub reference: [f64; 3],
    pub position: [f64; 3],
    pub error: f64,
    pub torque: Vec<f64>,
    /// The plant's state `(q, v)` at the cycle's start.
    pub state: Vec<f64>,
    /// Shift + goal + solve, s.
    pub compute: f64,
}

/// What the loop did.
#[derive(Debug, Clone, Serialize)]
pub struct MpcReport {
    pub horizon: usize,
    pub tau: f64,
    pub iterations_per_cycle: usize,
    /// The first cycle's solve to convergence, s, and its iterations.
    pub first_solve: f64,
    pub first_iterations: usize,
    pub cycles: Vec<MpcCycle>,
    pub median_compute: f64,
    pub p95_compute: f64,
    pub max_compute: f64,
    /// Mean and largest distance between the frame and the reference after `settle`, m.
    pub mean_error: f64,
    pub max_error: f64,
    /// The largest `|u_i| / limit_i` applied (`None` without limits).
    pub peak_torque_ratio: Option<f64>,
    /// The upper control limits, one per actuated joint (`None` without limits).
    pub torque_limits: Option<Vec<f64>>,
}

/// Runs the loop on `composed`'s problem with Box-FDDP when the problem has control limits
/// (FDDP otherwise).
pub fn run_mpc(composed: &mut ComposedShooting, settings: &MpcSettings) -> Result<MpcReport, ProblemError> {
    let problem = &mut composed.problem;
    let task = problem.task_id(&settings.task)?;
    let robot = problem.core().kinematics().robot().clone();
    let mut kinematics = Kinematics::new(robot);
    let frame = kinematics
        .add_frame(FrameRequest::link(&settings.frame))
        .map_err(|e| ProblemError::Trajectory { key: "frame".into(), why: e.to_string() })?;
    let (t, n, tau) = (problem.horizon(), problem.dof(), problem.settings().tau);
    let limits = problem.control_bounds().map(|(lo, hi)| (lo.to_vec(), hi.to_vec()));
    let mut solver = match limits.is_some() {
        true => Fddp::with_box_limits(FddpSettings::default()),
        false => Fddp::new(FddpSettings::default()),
    };
    let (mut first_solve, mut first_iterations) = (0.0, 0);
    let mut plant: Dynamics = problem.dynamics().clone();
    let mut x = problem.initial_state().to_vec();
    kinematics.update(&x[..n]).map_err(|e| ProblemError::Start(e.to_string()))?;
    // The circle's centre: the task's goal as configured, read back as the point it pulls to.
    let centre = centre_of(problem, task, &x, &mut kinematics, frame)?;
    let gravity = problem.gravity_controls().map_err(|e| ProblemError::Start(e.to_string()))?;
    let us: Vec<Vec<f64>> = vec![gravity; t];
    let mut u = vec![0.0; problem.control_dim()];
    // Round the circle from the centre's side: the reference starts at the task's goal.
    let reference_at = |time: f64| {
        let angle = std::f64::consts::TAU * time / settings.period;
        centre + Vector3::new(angle.cos() - 1.0, angle.sin(), 0.0) * settings.radius
    };
    let cycles_count = (settings.duration / tau).round() as usize;
    let mut cycles = Vec::with_capacity(cycles_count);
    let h = tau / settings.plant_substeps as f64;
    let mut joint_torques = vec![0.0; n];
    for k in 0..cycles_count {
        let time = k as f64 * tau;
        let reference = reference_at(time);
        let started = Instant::now();
        problem.set_initial_state(&x)?;
        // The reference where it will be at each node of the horizon: it is known ahead.
        for node in 0..=t {
            problem.set_goal_at(task, node, reference_at(time + node as f64 * tau).as_slice())?;
        }
        let iterations = match k {
            // From the start held under gravity compensation, to convergence.
            0 => solver.solve(problem, &[], &us, false).iterations,
            // From the last solution shifted by one node: nothing allocated.
            _ => solver.solve_shifted(problem, settings.iterations).iterations,
        };
        u.copy_from_slice(solver.us()[0].as_slice());
        let compute = started.elapsed().as_secs_f64();
        if k == 0 {
            (first_solve, first_iterations) = (compute, iterations);
        }
        kinematics.update(&x[..n]).map_err(|e| ProblemError::Start(e.to_string()))?;
        let position = kinematics.pose(frame).translation.vector;
        cycles.push(MpcCycle {
            time,
            reference: [reference.x, reference.y, reference.z],
            position: [position.x, position.y, position.z],
            error: (position - reference).norm(),
            torque: u.clone(),
            state: x.clone(),
            compute,
        });
        // The plant: the torque held over the node (on the actuated joints), ABA at the finer step.
        problem.joint_torques_of(&u, &mut joint_torques);
        for _ in 0..settings.plant_substeps {
            let (q, v) = x.split_at(n);
            let a = plant.aba(q, v, &joint_torques).map_err(|e| ProblemError::Start(format!("the plant: {e}")))?;
            for i in 0..n {
                x[n + i] += h * a[i];
                x[i] += h * x[n + i];
            }
        }
    }
    let mut compute: Vec<f64> = cycles.iter().skip(1).map(|c| c.compute).collect();
    compute.sort_by(f64::total_cmp);
    let at = |p: f64| compute.get(((compute.len().max(1) - 1) as f64 * p).round() as usize).copied().unwrap_or(0.0);
    let settled: Vec<f64> = cycles.iter().filter(|c| c.time >= settings.settle).map(|c| c.error).collect();
    let peak_torque_ratio = limits.as_ref().map(|(_, upper)| {
        let ratio = |c: &MpcCycle| (0..upper.len()).map(|i| c.torque[i].abs() / upper[i]).fold(0.0, f64::max);
        cycles.iter().map(ratio).fold(0.0, f64::max)
    });
    Ok(MpcReport {
        horizon: t,
        tau,
        iterations_per_cycle: settings.iterations,
        first_solve,
        first_iterations,
        median_compute: at(0.5),
        p95_compute: at(0.95),
        max_compute: compute.last().copied().unwrap_or(0.0),
        mean_error: settled.iter().sum::<f64>() / settled.len().max(1) as f64,
        max_error: settled.iter().copied().fold(0.0, f64::max),
        peak_torque_ratio,
        torque_limits: limits.map(|(_, upper)| upper),
        cycles,
    })
}

/// The point a point task pulls its frame to: its goal, found by evaluating it where the frame
/// is (`phi = p - p*`).
fn centre_of(
    problem: &mut crate::shooting::DynamicShootingProblem,
    task: crate::task_stack::TaskId,
    x: &[f64],
    kinematics: &mut Kinematics,
    frame: oxotica_core::FrameId,
) -> Result<Vector3<f64>, ProblemError> {
    let n = problem.dof();
    let residual = problem.task_residual(task, &x[..n])?;
    if residual.len() != 3 {
        return Err(ProblemError::Trajectory {
            key: "task".into(),
            why: format!("the reference moves a point task (3 rows, as EffPos); this one has {}", residual.len()),
        });
    }
    kinematics.update(&x[..n]).map_err(|e| ProblemError::Start(e.to_string()))?;
    let p = kinematics.pose(frame).translation.vector;
    Ok(p - Vector3::new(residual[0], residual[1], residual[2]))
}
