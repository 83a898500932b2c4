//! `oxotica bench dynamics`: RNEA, CRBA, ABA and their derivatives per call on a 7-DoF arm
//! (the bundled Panda, its fingers held), over 1024 random states.

use std::hint::black_box;
use std::path::PathBuf;
use std::sync::Arc;

use anyhow::{Context, Result};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use serde::Serialize;

use oxotica::{Dynamics, Robot};

use super::bench::{Timing, time_per_call};

#[derive(Debug, clap::Args)]
pub struct DynamicsBenchArgs {
    /// URDF with inertials (default: the bundled Franka Panda of example-robot-data).
    #[arg(long, default_value = "configs/robots/panda.urdf", value_parser = crate::bundled::parse)]
    pub urdf: PathBuf,
    /// Controlled joints, comma-separated (default: panda_joint1..7 on the Panda; every
    /// independent movable joint of another URDF).
    #[arg(long, value_delimiter = ',')]
    pub joints: Vec<String>,
    /// Number of timed batches.
    #[arg(long, default_value_t = 200, value_parser = crate::commands::count::<1, 10_000>)]
    pub samples: usize,
    /// Calls per batch.
    #[arg(long, default_value_t = 1000, value_parser = crate::commands::count::<1, 100_000>)]
    pub batch: usize,
    /// The shooting problem FDDP solves at each horizon (its `steps` replaced).
    #[arg(long, default_value = "configs/problems/panda_reach_dynamics.yaml", value_parser = crate::bundled::parse)]
    pub shooting: PathBuf,
    /// Horizons `T` FDDP is timed at.
    #[arg(long, value_delimiter = ',', default_values_t = [100usize, 30])]
    pub horizons: Vec<usize>,
    /// Solves timed per horizon (the median is reported).
    #[arg(long, default_value_t = 20, value_parser = crate::commands::count::<1, 10_000>)]
    pub solves: usize,
}

/// FDDP (controls unlimited) on the shooting problem at one horizon.
#[derive(Debug, Serialize)]
pub struct FddpTiming {
    pub horizon: usize,
    pub iterations: usize,
    pub cost: f64,
    pub status: String,
    /// Median over the solves, s.
    pub solve_time: f64,
    pub time_per_iteration: f64,
}

#[derive(Debug, Serialize)]
pub struct DynamicsBenchReport {
    pub benchmark: &'static str,
    pub robot: String,
    pub dof: usize,
    pub samples: usize,
    pub calls_per_sample: usize,
    pub rnea: Timing,
    pub crba: Timing,
    pub aba: Timing,
    pub rnea_derivatives: Timing,
    pub aba_derivatives: Timing,
    pub fddp: Vec<FddpTiming>,
}

pub fn dynamics(args: &DynamicsBenchArgs) -> Result<DynamicsBenchReport> {
    let mut robot = Robot::from_urdf_file(&args.urdf)?;
    let joints: Vec<String> = match (args.joints.is_empty(), robot.model().name()) {
        (true, "panda") => (1..=7).map(|i| format!("panda_joint{i}")).collect(),
        (true, _) => Vec::new(),
        (false, _) => args.joints.clone(),
    };
    if !joints.is_empty() {
        robot = robot.with_controlled_joints(&joints)?;
    }
    let mut dynamics = Dynamics::new(Arc::new(robot.clone()))
        .with_context(|| format!("{}: cannot build the dynamics", args.urdf.display()))?;
    let n = dynamics.dof();
    let mut rng = StdRng::seed_from_u64(7);
    let states: Vec<[Vec<f64>; 3]> = (0..1024)
        .map(|_| {
            let q = oxotica::testing::random_state(&robot, &mut rng);
            let mut uniform = |scale: f64| (0..n).map(|_| scale * (2.0 * rng.random::<f64>() - 1.0)).collect();
            [q, uniform(2.0), uniform(5.0)]
        })
        .collect();
    let taus: Vec<Vec<f64>> =
        states.iter().map(|[q, v, a]| Ok(dynamics.rnea(q, v, a)?.as_slice().to_vec())).collect::<Result<_>>()?;
    let (samples, batch) = (args.samples, args.batch);
    let state = |i: usize| &states[i % states.len()];
    let rnea = time_per_call(samples, batch, |i| {
        let [q, v, a] = state(i);
        black_box(dynamics.rnea(black_box(q), v, a).expect("checked states"));
    });
    let crba = time_per_call(samples, batch, |i| {
        black_box(dynamics.mass_matrix(black_box(&state(i)[0])).expect("checked states"));
    });
    let aba = time_per_call(samples, batch, |i| {
        let [q, v, _] = state(i);
        black_box(dynamics.aba(black_box(q), v, &taus[i % taus.len()]).expect("checked states"));
    });
    let rnea_derivatives = time_per_call(samples, batch, |i| {
        let [q, v, a] = state(i);
        black_box(dynamics.rnea_derivatives(black_box(q), v, a).expect("checked states").dtau_dq);
    });
    let aba_derivatives = time_per_call(samples, batch, |i| {
        let [q, v, _] = state(i);
        black_box(dynamics.aba_derivatives(black_box(q), v, &taus[i % taus.len()]).expect("checked states").ddq_dq);
    });
    let fddp = args.horizons.iter().map(|&t| fddp_timing(&args.shooting, t, args.solves)).collect::<Result<_>>()?;
    Ok(DynamicsBenchReport {
        benchmark: "dynamics",
        robot: robot.model().name().to_string(),
        dof: n,
        samples,
        calls_per_sample: batch,
        rnea,
        crba,
        aba,
        rnea_derivatives,
        aba_derivatives,
        fddp,
    })
}

/// FDDP from the start held under gravity compensation, `solves` times at horizon `steps`.
fn fddp_timing(config: &std::path::Path, steps: usize, solves: usize) -> Result<FddpTiming> {
    use oxotica::problems::{Config, ProblemKind};
    use oxotica::solvers::ShootingProblem;
    let mut parsed = Config::from_file(config)?.with_solver("FDDP");
    match &mut parsed.problem.kind {
        ProblemKind::Shooting(shooting) => shooting.steps = steps,
        _ => anyhow::bail!("{}: not a DynamicTimeIndexedShooting problem", config.display()),
    }
    let mut composed = oxotica::problems::compose(parsed, config)?.shooting()?;
    let gravity = composed.problem.gravity_controls()?;
    let us = vec![gravity; composed.problem.horizon()];
    let mut times = Vec::with_capacity(solves);
    let mut last = None;
    for _ in 0..solves {
        let result = composed.solver.solve(&mut composed.problem, &[], &us, false);
        times.push(result.solve_time.as_secs_f64());
        last = Some(result);
    }
    let result = last.expect("at least one solve");
    let solve_time = oxotica_experiments::stats::median(&mut times);
    Ok(FddpTiming {
        horizon: steps,
        iterations: result.iterations,
        cost: result.cost,
        status: format!("{:?}", result.status),
        solve_time,
        time_per_iteration: solve_time / result.iterations.max(1) as f64,
    })
}

pub fn text(report: &DynamicsBenchReport) -> String {
    let row = |name: &str, t: &Timing| {
        format!("  {name:<18} median {:>8.0} ns (p10 {:.0}, p90 {:.0})\n", t.median_ns, t.p10_ns, t.p90_ns)
    };
    let mut out = format!("{} ({} dof), per call:\n", report.robot, report.dof);
    out += &row("RNEA", &report.rnea);
    out += &row("CRBA", &report.crba);
    out += &row("ABA", &report.aba);
    out += &row("RNEA derivatives", &report.rnea_derivatives);
    out += &row("ABA derivatives", &report.aba_derivatives);
    for f in &report.fddp {
        out += &format!(
            "FDDP, T = {}: {} ({} iterations, cost {:.9e}): median solve {:.2} ms, {:.1} us per iteration\n",
            f.horizon,
            f.status,
            f.iterations,
            f.cost,
            f.solve_time * 1e3,
            f.time_per_iteration * 1e6
        );
    }
    out
}
