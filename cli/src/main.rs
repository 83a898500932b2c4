//! The `oxotica` command line: clap commands over the facade crate and the experiments, with
//! progress bars. The only crate with clap and indicatif in its dependencies; the commands'
//! logic lives in `commands/`, each a library-like module the CLI tests drive end to end.

use std::process::ExitCode;

mod bundled;
mod commands;
#[cfg(feature = "gamepad")]
mod gamepad;

use clap::{Parser, Subcommand};
use commands::{
    bench, bench_collision, bench_dynamics, bench_ik, bench_instructions, bench_motionbenchmaker, bench_planning,
    bench_trajectory, emit, experiments, jacobians, kinematics, mpc, plan, plugins, solve, view,
};

#[derive(Parser)]
#[command(name = "oxotica", version, about = "Optimisation-based robot motion and shared autonomy")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Print the pose and geometric Jacobian of a frame at one or more joint states, as JSON.
    Kinematics(kinematics::KinematicsArgs),
    /// Solve a problem configuration (YAML), once or for each goal set of a file.
    Solve(solve::SolveArgs),
    /// Validate a problem configuration and print the composed problem.
    Check(solve::CheckArgs),
    /// Model-predictive control of a DynamicTimeIndexedShooting robot, simulated: a moving
    /// reference tracked by re-solving a short horizon each cycle.
    Mpc(mpc::MpcArgs),
    /// Plan a path for a Sampling problem (RRT-Connect by default), simplified and re-checked.
    Plan(plan::PlanArgs),
    /// Run the spraying scenario: every mode on the bundled human path, metrics and table.
    Spray(experiments::SprayArgs),
    /// Run the grasping scenario: every mode over several trials, metrics and table.
    Grasp(experiments::GraspArgs),
    /// Write a run file as a self-contained HTML replay (opens from disk, no network).
    View(view::ViewArgs),
    /// Run the spraying loop live in real time, driven from a browser page (keyboard, gamepad,
    /// dragging on the wall); records the session as a run file.
    Serve(view::ServeArgs),
    /// Write the bundled spraying input path (deterministic) as CSV.
    SprayInput {
        /// Output file.
        #[arg(long, default_value = "configs/inputs/spray_path.csv")]
        out: std::path::PathBuf,
        /// Number of points.
        #[arg(long, default_value_t = 469, value_parser = commands::count::<2, 1_000_000>)]
        points: usize,
    },
    /// Check every registered task map's Jacobian against finite differences.
    Jacobians(jacobians::JacobiansArgs),
    /// List the registered plugins with their docs and example parameters.
    Plugins(plugins::PluginsArgs),
    /// Run a benchmark and print its timings.
    Bench {
        #[command(subcommand)]
        which: BenchCommand,
        /// Print the report as JSON (otherwise a short human summary).
        #[arg(long, global = true)]
        json: bool,
    },
}

#[derive(Subcommand)]
enum BenchCommand {
    /// Forward kinematics of every link plus the tip Jacobian, per call.
    Kinematics(bench::KinematicsBenchArgs),
    /// RNEA, CRBA, ABA and their derivatives per call (the bundled Panda by default).
    Dynamics(bench_dynamics::DynamicsBenchArgs),
    /// One evaluation of the spraying set of task maps (phi and J, 469 history points).
    TaskMaps(bench::TaskMapsBenchArgs),
    /// Pose IK on random reachable targets with each solver, and SQP with K sphere rows.
    Ik(bench_ik::IkBenchArgs),
    /// Self-collision and collision distances on capsules and mesh hulls, and mesh loading.
    Collision(bench_collision::CollisionBenchArgs),
    /// Time-indexed solves over T = 25 .. 200, with and without the collision constraints.
    Trajectory(bench_trajectory::TrajectoryBenchArgs),
    /// A planner on a family of problems: the config's start to random valid goal states.
    Planning(bench_planning::PlanningBenchArgs),
    /// Fixed workloads counted in instructions under callgrind, checked against the committed
    /// baseline (the CI's performance guard; --write rewrites it).
    Instructions(bench_instructions::InstructionsArgs),
    /// MotionBenchMaker's problems (VAMP's archives of MoveIt scenes and requests), per family.
    Motionbenchmaker(bench_motionbenchmaker::MotionBenchMakerArgs),
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {}", oxotica::model::error::chain_text(err.as_ref()));
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Kinematics(args) => emit(&kinematics::run(&args)?),
        Command::Solve(args) => {
            let report = solve::solve(&args)?;
            if args.json {
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                emit(&solve::solve_text(&report));
            }
        }
        Command::Check(args) => emit(&solve::check(&args)?),
        Command::Mpc(args) => {
            let mut report = mpc::mpc(&args)?;
            if args.json {
                report.cycles.clear();
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                emit(&mpc::text(&report));
            }
        }
        Command::Plan(args) => {
            let report = plan::plan(&args)?;
            if args.json {
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                emit(&plan::text(&report));
            }
        }
        Command::Spray(args) => experiments::spray(&args)?,
        Command::Serve(args) => view::serve(&args)?,
        Command::View(args) => {
            let out = view::view(&args)?;
            emit(&format!("wrote {}", out.display()));
        }
        Command::Grasp(args) => experiments::grasp(&args)?,
        Command::SprayInput { out, points } => {
            let path = oxotica_experiments::spray::generate_path(points);
            commands::write_file(&out, oxotica_experiments::spray::input_csv(path.iter().map(Vec::as_slice)))?;
            emit(&format!("wrote {} points to {}", path.len(), out.display()));
        }
        Command::Jacobians(args) => {
            let checks = jacobians::check(&args)?;
            if args.json {
                emit(&serde_json::to_string_pretty(&checks)?);
            } else {
                emit(&jacobians::table(&checks));
            }
            let failed = checks.iter().filter(|c| !c.passed).count();
            if failed > 0 {
                anyhow::bail!("{failed} task map(s) failed the Jacobian check");
            }
        }
        Command::Plugins(args) => {
            let list = plugins::list();
            if args.json {
                emit(&serde_json::to_string_pretty(&list)?);
            } else if args.defaults {
                emit(&plugins::defaults_markdown(&list));
            } else {
                emit(&plugins::text(&list));
            }
        }
        Command::Bench { which: BenchCommand::Kinematics(args), json } => {
            let report = bench::kinematics(&args)?;
            if json {
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                let t = &report.fk_all_frames_and_tip_jacobian;
                emit(&format!(
                    "{} ({} dof, {} frames): FK of all frames + {} Jacobian: median {:.0} ns (p10 {:.0}, p90 {:.0}); FK alone: median {:.0} ns",
                    report.robot,
                    report.dof,
                    report.frames,
                    report.jacobian_frame,
                    t.median_ns,
                    t.p10_ns,
                    t.p90_ns,
                    report.fk_all_frames.median_ns
                ));
            }
        }
        Command::Bench { which: BenchCommand::Dynamics(args), json } => {
            let report = bench_dynamics::dynamics(&args)?;
            if json {
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                emit(&bench_dynamics::text(&report));
            }
        }
        Command::Bench { which: BenchCommand::Ik(args), json } => {
            let runs = oxotica_experiments::ik::ik(&args.settings())?;
            if json {
                emit(&serde_json::to_string_pretty(&runs)?);
            } else {
                emit(&oxotica_experiments::ik::table(&runs));
            }
        }
        Command::Bench { which: BenchCommand::Collision(args), json } => {
            let report = bench_collision::collision(&args)?;
            if json {
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                emit(&bench_collision::text(&report));
            }
        }
        Command::Bench { which: BenchCommand::Trajectory(args), json } => {
            let report = bench_trajectory::trajectory(&args)?;
            if json {
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                emit(&bench_trajectory::text(&report));
            }
        }
        Command::Bench { which: BenchCommand::Motionbenchmaker(args), json } => {
            let report = bench_motionbenchmaker::motionbenchmaker(&args)?;
            if json {
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                emit(&bench_motionbenchmaker::text(&report));
            }
        }
        Command::Bench { which: BenchCommand::Instructions(args), json } => {
            if let Some(name) = &args.run {
                return bench_instructions::run_one(name);
            }
            let report = bench_instructions::instructions(&args)?;
            if json {
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                emit(&bench_instructions::text(&report));
            }
            let slower = bench_instructions::regressions(&report);
            if !slower.is_empty() {
                let names: Vec<&str> = slower.iter().map(|w| w.name.as_str()).collect();
                anyhow::bail!(
                    "{} rose more than {:.0}% in instructions over {}: find the cause, or rewrite the baseline with --write and say why in the commit",
                    names.join(", "),
                    100.0 * report.tolerance,
                    args.baseline.display()
                );
            }
        }
        Command::Bench { which: BenchCommand::Planning(args), json } => {
            let report = bench_planning::planning(&args)?;
            if json {
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                emit(&bench_planning::text(&report));
            }
        }
        Command::Bench { which: BenchCommand::TaskMaps(args), json } => {
            let report = bench::task_maps(&args)?;
            if json {
                emit(&serde_json::to_string_pretty(&report)?);
            } else {
                let t = &report.evaluation;
                emit(&format!(
                    "spraying set ({} maps, {} rows with {} history points): median {:.2} us (p10 {:.2}, p90 {:.2})",
                    report.maps.len(),
                    report.rows,
                    report.history_points,
                    t.median_ns / 1e3,
                    t.p10_ns / 1e3,
                    t.p90_ns / 1e3
                ));
            }
        }
    }
    Ok(())
}
