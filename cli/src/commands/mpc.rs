//! `oxotica mpc`: model-predictive control of a shooting problem's robot, simulated: the
//! cycle's time, how closely the frame follows a moving reference, the torques against their
//! limits (see `oxotica_problems::mpc`).

use std::path::PathBuf;

use anyhow::{Context, Result};

use oxotica::problems::mpc::{MpcReport, MpcSettings, run_mpc};
use oxotica::problems::{Config, ProblemKind};

#[derive(Debug, clap::Args)]
pub struct MpcArgs {
    /// A DynamicTimeIndexedShooting config (default: the Panda reach).
    #[arg(default_value = "configs/problems/panda_reach_dynamics.yaml", value_parser = crate::bundled::parse)]
    pub config: PathBuf,
    /// Nodes of the receding horizon (replaces the config's steps).
    #[arg(long, default_value_t = 30, value_parser = crate::commands::count::<1, 10_000>)]
    pub horizon: usize,
    /// FDDP iterations per cycle.
    #[arg(long, default_value_t = 1, value_parser = crate::commands::count::<1, 1000>)]
    pub iterations: usize,
    /// Seconds simulated.
    #[arg(long, default_value_t = 4.0, value_parser = crate::commands::seconds)]
    pub duration: f64,
    /// The reference circle's radius, m, and period, s.
    #[arg(long, default_value_t = 0.1)]
    pub radius: f64,
    #[arg(long, default_value_t = 2.0, value_parser = crate::commands::seconds)]
    pub period: f64,
    /// The point task whose goal moves, and the frame it moves.
    #[arg(long, default_value = "reach")]
    pub task: String,
    #[arg(long, default_value = "panda_hand_tcp")]
    pub frame: String,
    /// Plant integration steps per node.
    #[arg(long, default_value_t = 10, value_parser = crate::commands::count::<1, 1000>)]
    pub substeps: usize,
    /// Write every cycle as CSV (time, reference, position, error, compute time, torques).
    #[arg(long, value_name = "FILE.csv")]
    pub log: Option<PathBuf>,
    /// Also write a run file of the plant's motion with the reference point (and its replay
    /// page beside it) for the viewer.
    #[arg(long, value_name = "FILE.json")]
    pub run_file: Option<PathBuf>,
    /// Draw the loop as a PNG: tracking error, cycle time and torques over time.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Print JSON (without the cycles) instead of text.
    #[arg(long)]
    pub json: bool,
}

pub fn mpc(args: &MpcArgs) -> Result<MpcReport> {
    if !(args.radius.is_finite() && (0.0..=10.0).contains(&args.radius)) {
        anyhow::bail!("--radius {}: give 0 to 10 m", args.radius);
    }
    let mut config = Config::from_file(&args.config)?;
    match &mut config.problem.kind {
        ProblemKind::Shooting(shooting) => shooting.steps = args.horizon,
        other => anyhow::bail!(
            "{}: a {} problem; mpc runs DynamicTimeIndexedShooting ones",
            args.config.display(),
            other.name()
        ),
    }
    let mut composed = oxotica::problems::compose(config, &args.config)?.shooting()?;
    let settings = MpcSettings {
        task: args.task.clone(),
        frame: args.frame.clone(),
        radius: args.radius,
        period: args.period,
        duration: args.duration,
        iterations: args.iterations,
        plant_substeps: args.substeps,
        settle: args.period.min(args.duration / 2.0),
    };
    let report = run_mpc(&mut composed, &settings).with_context(|| format!("{}", args.config.display()))?;
    if let Some(path) = &args.run_file {
        use oxotica_experiments::run_file::{CycleView, RunFile, RunView, round6};
        let (core, n) = (composed.problem.core(), composed.problem.dof());
        let title = format!("mpc: {}", args.config.display());
        let mut run = RunFile::new("mpc", &title, 1.0 / report.tau, core.kinematics().robot(), core.scene());
        let cycles = report
            .cycles
            .iter()
            .enumerate()
            .map(|(t, c)| CycleView {
                t,
                x: c.state[..n].iter().copied().map(round6).collect(),
                human: None,
                target: Some(c.reference),
                reached: Some(c.position),
                moved: Vec::new(),
                events: vec![format!("{:.1} mm behind", c.error * 1e3)],
                cycle_us: round6(c.compute * 1e6),
            })
            .collect();
        run.runs.push(RunView {
            name: format!("MPC, T = {}", report.horizon),
            cycles,
            metrics: serde_json::Value::Null,
        });
        oxotica_viewer::page::write_run_file(&run, path)?;
    }
    if let Some(path) = &args.plot {
        let title = format!("MPC of {}, T = {} nodes of {} s", args.config.display(), report.horizon, report.tau);
        oxotica_experiments::plots::mpc_cycles(path, &title, &report)?;
    }
    if let Some(path) = &args.log {
        oxotica::model::files::write_atomically(path, csv(&report).as_bytes())
            .with_context(|| format!("cannot write --log '{}'", path.display()))?;
    }
    Ok(report)
}

fn csv(report: &MpcReport) -> String {
    let joints = report.cycles.first().map_or(0, |c| c.torque.len());
    let mut out = String::from("time_s,ref_x,ref_y,ref_z,x,y,z,error_m,compute_s");
    for i in 0..joints {
        out += &format!(",tau_{i}");
    }
    out.push('\n');
    for c in &report.cycles {
        out += &format!("{:.4}", c.time);
        for v in c.reference.iter().chain(&c.position).chain([c.error, c.compute].iter()).chain(&c.torque) {
            out += &format!(",{v:.9}");
        }
        out.push('\n');
    }
    out
}

pub fn text(report: &MpcReport) -> String {
    let limits = match report.peak_torque_ratio {
        Some(r) => format!("peak torque {:.1}% of the limit", 100.0 * r),
        None => "no torque limits".into(),
    };
    format!(
        "MPC: {} cycles of {} s, horizon {} nodes, {} FDDP iteration(s) a cycle (the first solved to convergence: {} iterations, {:.1} ms)\n  cycle (shift + solve): median {:.3} ms, p95 {:.3} ms, max {:.3} ms\n  tracking after the start-up: mean {:.1} mm, max {:.1} mm; {limits}",
        report.cycles.len(),
        report.tau,
        report.horizon,
        report.iterations_per_cycle,
        report.first_iterations,
        report.first_solve * 1e3,
        report.median_compute * 1e3,
        report.p95_compute * 1e3,
        report.max_compute * 1e3,
        report.mean_error * 1e3,
        report.max_error * 1e3
    )
}
