//! The `oxotica` command line.

use std::process::ExitCode;

use clap::{Parser, Subcommand};
use oxotica::commands::{bench, kinematics};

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
}

fn main() -> ExitCode {
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {err:#}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Kinematics(args) => println!("{}", kinematics::run(&args)?),
        Command::Bench { which: BenchCommand::Kinematics(args), json } => {
            let report = bench::kinematics(&args)?;
            if json {
                println!("{}", serde_json::to_string_pretty(&report)?);
            } else {
                let t = &report.fk_all_frames_and_tip_jacobian;
                println!(
                    "{} ({} dof, {} frames): FK of all frames + {} Jacobian: median {:.0} ns (p10 {:.0}, p90 {:.0}); FK alone: median {:.0} ns",
                    report.robot, report.dof, report.frames, report.jacobian_frame, t.median_ns, t.p10_ns, t.p90_ns,
                    report.fk_all_frames.median_ns
                );
            }
        }
    }
    Ok(())
}
