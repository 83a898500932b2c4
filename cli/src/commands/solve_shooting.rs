//! `oxotica solve` on a `DynamicTimeIndexedShooting` config: FDDP / Box-FDDP from the start
//! held under gravity-compensating torques, the result's summary, its trajectory as CSV.

use anyhow::{Context, Result};
use serde::Serialize;

use oxotica::problems::compose::ComposedShooting;
use oxotica::solvers::ShootingProblem;
use oxotica::solvers::ddp::ShootingResult;

use super::solve::SolveArgs;

/// What a shooting solve gave.
#[derive(Debug, Serialize)]
pub struct ShootingReport {
    pub steps: usize,
    pub tau: f64,
    pub joints: usize,
    /// The joints the controls drive (all unless the config's `actuated` picks some).
    pub actuated: usize,
    pub result: ShootingResult,
    /// Solve time over iterations, s.
    pub time_per_iteration: f64,
    /// The largest `|u_i| / limit_i` over the nodes (`None` without limits).
    pub peak_torque_ratio: Option<f64>,
    /// The largest amount a node's state leaves its bounds by (`None` without state bounds:
    /// they are a penalty, so a motion pressed against one exceeds it slightly).
    pub state_bound_excess: Option<f64>,
    /// The last node's state `(q, v)`.
    pub last: Vec<f64>,
}

pub fn solve_shooting(args: &SolveArgs, mut composed: ComposedShooting) -> Result<ShootingReport> {
    if args.goals.is_some() {
        anyhow::bail!(
            "{}: a shooting problem takes no --goals (yet); --trajectory writes its states and torques",
            args.config.display()
        );
    }
    let problem = &mut composed.problem;
    let gravity = problem.gravity_controls().context("gravity compensation at the start")?;
    let us = vec![gravity; problem.horizon()];
    let result = composed.solver.solve(problem, &[], &us, false);
    let n = problem.control_dim();
    let peak_torque_ratio = problem.control_bounds().map(|(_, upper)| {
        let ratio = |u: &Vec<f64>| (0..n).map(|i| u[i].abs() / upper[i]).fold(0.0, f64::max);
        result.us.iter().map(ratio).fold(0.0, f64::max)
    });
    if let Some(path) = &args.trajectory {
        let joints = problem.core().kinematics().robot().controlled_joint_names();
        let table = csv(&joints, &problem.actuated_joint_names(), problem.settings().tau, &result);
        oxotica::model::files::write_atomically(path, table.as_bytes())
            .with_context(|| format!("cannot write --trajectory '{}'", path.display()))?;
    }
    if let Some(path) = &args.run_file {
        let title = format!("dynamics: {}", args.config.display());
        write_run_file(path, &title, &composed.solver_name, &composed.problem, &result.xs)?;
    }
    let problem = &composed.problem;
    Ok(ShootingReport {
        steps: problem.horizon(),
        tau: problem.settings().tau,
        joints: problem.dof(),
        actuated: n,
        state_bound_excess: problem
            .settings()
            .state_bounds
            .as_ref()
            .map(|_| result.xs.iter().map(|x| problem.state_bound_violation(x)).fold(0.0, f64::max)),
        time_per_iteration: result.solve_time.as_secs_f64() / result.iterations.max(1) as f64,
        peak_torque_ratio,
        last: result.xs.last().cloned().unwrap_or_default(),
        result,
    })
}

/// A run file replaying the states' positions node by node, at the problem's own rate (and its
/// replay page beside it).
pub fn write_run_file(
    path: &std::path::Path,
    title: &str,
    name: &str,
    problem: &oxotica::problems::DynamicShootingProblem,
    xs: &[Vec<f64>],
) -> Result<()> {
    use oxotica_experiments::run_file::{RunFile, RunView};
    let (core, n) = (problem.core(), problem.dof());
    let mut run = RunFile::new("solve", title, 1.0 / problem.settings().tau, core.kinematics().robot(), core.scene());
    let last = xs.len().saturating_sub(1);
    let cycles = xs
        .iter()
        .enumerate()
        .map(|(t, x)| super::solve::run_cycle(t, &x[..n], format!("node {t} of {last}"), 0.0))
        .collect();
    run.runs.push(RunView { name: name.to_string(), cycles, metrics: serde_json::Value::Null });
    oxotica_viewer::page::write_run_file(&run, path)?;
    Ok(())
}

/// `node,time_s,q_<joint>...,v_<joint>...,tau_<actuated joint>...` (the last node has no
/// torque).
fn csv(joints: &[&str], actuated: &[&str], tau: f64, result: &ShootingResult) -> String {
    let mut out = String::from("node,time_s");
    for (prefix, names) in [("q", joints), ("v", joints), ("tau", actuated)] {
        for name in names {
            out += &format!(",{prefix}_{name}");
        }
    }
    out.push('\n');
    for (t, x) in result.xs.iter().enumerate() {
        out += &format!("{t},{:.6}", t as f64 * tau);
        let u = result.us.get(t);
        for v in x.iter().chain(u.into_iter().flatten()) {
            out += &format!(",{v:.9}");
        }
        if u.is_none() {
            out += &",".repeat(actuated.len());
        }
        out.push('\n');
    }
    out
}

pub fn text(config: &str, solver: &str, r: &ShootingReport) -> String {
    let s = &r.result;
    let values = |x: &[f64]| x.iter().map(|v| format!("{v:.5}")).collect::<Vec<_>>().join(", ");
    let limits = match r.peak_torque_ratio {
        Some(ratio) => format!("peak torque {:.1}% of the limit", 100.0 * ratio),
        None => "no torque limits".into(),
    };
    let bounds = match r.state_bound_excess {
        Some(excess) => format!("state bounds exceeded by at most {excess:.1e}"),
        None => "no state bounds".into(),
    };
    let joints = match r.actuated == r.joints {
        true => format!("{} joints", r.joints),
        false => format!("{} joints ({} actuated)", r.joints, r.actuated),
    };
    format!(
        "{config} with {solver}\n{:?} ({}) after {} iterations, cost {:.9e}, expected improvement {:.2e}, largest gap {:.1e}\n    {} nodes of {} s, {joints}; solve {:.2} ms ({:.1} us per iteration); {limits}; {bounds}\n    x_T = [{}]",
        s.status,
        s.message,
        s.iterations,
        s.cost,
        s.stop,
        s.max_gap,
        r.steps,
        r.tau,
        s.solve_time.as_secs_f64() * 1e3,
        r.time_per_iteration * 1e6,
        values(&r.last)
    )
}
