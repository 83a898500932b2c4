//! The `oxotica` command line: clap commands over the facade crate and the experiments, with
//! progress bars. The only crate with clap and indicatif in its dependencies; the commands'
//! logic lives in `commands/`, each a library-like module the CLI tests drive end to end.

use std::process::ExitCode;

use clap::{Parser, Subcommand};
mod commands;
#[cfg(feature = "gamepad")]
mod gamepad;

use commands::{bench, bench_ik, jacobians, kinematics, plugins, solve};
use oxotica_experiments::plots;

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
    /// Run the spraying scenario: every mode on the bundled human path, metrics and table.
    Spray(SprayArgs),
    /// Run the grasping scenario: every mode over several trials, metrics and table.
    Grasp {
        /// Scenario file.
        #[arg(default_value = "configs/scenarios/grasp.yaml")]
        config: std::path::PathBuf,
        #[arg(long, default_value_t = 5)]
        trials: usize,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Folder for metrics.json and the figures.
        #[arg(long, default_value = "out/grasp")]
        out: std::path::PathBuf,
        /// Also write each mode's first-trial commands as `<mode>_input.csv` (replayable with
        /// a mode's `input:` key).
        #[arg(long)]
        record: bool,
        /// Drive one trial of this mode live with a connected gamepad (feature `gamepad`).
        #[arg(long, value_name = "MODE")]
        gamepad: Option<String>,
    },
    /// Write the bundled spraying input path (deterministic) as CSV.
    SprayInput {
        /// Output file.
        #[arg(long, default_value = "configs/inputs/spray_path.csv")]
        out: std::path::PathBuf,
        /// Number of points.
        #[arg(long, default_value_t = 469)]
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

#[derive(clap::Args)]
struct SprayArgs {
    /// Scenario file.
    #[arg(default_value = "configs/scenarios/spray.yaml")]
    config: std::path::PathBuf,
    /// Folder for metrics.json and the per-mode cycle logs.
    #[arg(long, default_value = "out/spray")]
    out: std::path::PathBuf,
    /// Compare the inequality and modulation formulations' timings instead (paper Fig. 7).
    #[arg(long)]
    timing: bool,
    /// Repetitions of each formulation for --timing.
    #[arg(long, default_value_t = 20)]
    reps: usize,
    /// Also write every cycle of every mode (`<mode>_cycles.json`).
    #[arg(long)]
    cycles: bool,
}

#[derive(Subcommand)]
enum BenchCommand {
    /// Forward kinematics of every link plus the tip Jacobian, per call.
    Kinematics(bench::KinematicsBenchArgs),
    /// One evaluation of the spraying set of task maps (phi and J, 469 history points).
    TaskMaps(bench::TaskMapsBenchArgs),
    /// Pose IK on random reachable targets with each solver, and SQP with K sphere rows.
    Ik(bench_ik::IkBenchArgs),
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
        Command::Spray(args) => spray(&args)?,
        Command::Grasp { config, out, gamepad: Some(mode), .. } => grasp_live(&config, &mode, &out)?,
        Command::Grasp { config, trials, seed, out, record, gamepad: None } => {
            let (scenario, trials, summaries) = oxotica_experiments::grasp::run(&config, trials, seed)?;
            std::fs::create_dir_all(&out).map_err(|e| anyhow::anyhow!("cannot create '{}': {e}", out.display()))?;
            let path = out.join("metrics.json");
            let json = serde_json::json!({ "summary": summaries, "trials": trials });
            std::fs::write(&path, serde_json::to_string_pretty(&json)?)
                .map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", path.display()))?;
            plots::grasp_times(&out.join("completion_times.png"), &summaries)?;
            for s in summaries.iter().filter(|_| record) {
                if let Some(t) = trials.iter().find(|t| t.mode == s.mode) {
                    let file = out.join(format!("{}_input.csv", s.mode));
                    std::fs::write(&file, oxotica_experiments::grasp::commands_csv(&t.commands))
                        .map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", file.display()))?;
                }
            }
            let first: Vec<&oxotica_experiments::grasp::Trial> =
                summaries.iter().filter_map(|s| trials.iter().find(|t| t.mode == s.mode)).collect();
            plots::grasp_paths(&out.join("paths.png"), &first, &scenario.initial_state()?, &scenario.config.bin)?;
            emit(&oxotica_experiments::grasp::table(&summaries));
            emit(&format!("wrote {}, completion_times.png and paths.png", path.display()));
        }
        Command::SprayInput { out, points } => {
            let path = oxotica_experiments::spray::generate_path(points);
            let mut text = String::from("a,b\n");
            for p in &path {
                text += &format!("{:.6},{:.6}\n", p[0], p[1]);
            }
            std::fs::write(&out, text).map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", out.display()))?;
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
        Command::Bench { which: BenchCommand::Ik(args), json } => {
            let runs = oxotica_experiments::ik::ik(&args.settings())?;
            if json {
                emit(&serde_json::to_string_pretty(&runs)?);
            } else {
                emit(&oxotica_experiments::ik::table(&runs));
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

/// Prints one block of output; a closed pipe (`oxotica plugins | head`) ends quietly.
fn emit(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    if let Err(e) = writeln!(out, "{text}")
        && e.kind() != std::io::ErrorKind::BrokenPipe
    {
        eprintln!("error: cannot write output: {e}");
        std::process::exit(1);
    }
}

fn spray(args: &SprayArgs) -> anyhow::Result<()> {
    use oxotica_experiments::spray;
    std::fs::create_dir_all(&args.out).map_err(|e| anyhow::anyhow!("cannot create '{}': {e}", args.out.display()))?;
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg:>20} [{bar:40}] {pos}/{len} cycles ({eta})")
            .expect("a valid template")
            .progress_chars("=> "),
    );
    let mut progress = |label: &str, done: usize, total: usize| {
        if bar.length() != Some(total as u64) || bar.message() != label {
            bar.set_length(total as u64);
            bar.set_message(label.to_string());
        }
        bar.set_position(done as u64);
    };
    if args.timing {
        let series = spray::timing(&args.config, args.reps, &mut progress)?;
        bar.finish_and_clear();
        let path = args.out.join("timing.csv");
        std::fs::write(&path, spray::timing_csv(&series))
            .map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", path.display()))?;
        for s in &series {
            let last = s.points.len().saturating_sub(1);
            emit(&format!(
                "{:<11} iterations {:.2} ± {:.2}; at {} points: set-up {:.2} us, solve {:.1} us (first cycle: {:.2} us, {:.1} us)",
                s.formulation,
                s.mean_iterations,
                s.sd_iterations,
                s.points[last],
                s.setup_us[last],
                s.solve_us[last],
                s.setup_us[0],
                s.solve_us[0]
            ));
        }
        for phase in ["setup", "solve"] {
            let png = args.out.join(format!("timing_{phase}.png"));
            plots::timing_plot(&png, &series, phase)?;
        }
        emit(&format!("wrote {} and timing_setup.png, timing_solve.png", path.display()));
        return Ok(());
    }
    let (scenario, runs) = spray::run(&args.config, &mut progress)?;
    bar.finish_and_clear();
    let metrics: Vec<&spray::SprayMetrics> = runs.iter().map(|r| &r.metrics).collect();
    let path = args.out.join("metrics.json");
    std::fs::write(&path, serde_json::to_string_pretty(&metrics)?)
        .map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", path.display()))?;
    for r in runs.iter().filter(|_| args.cycles) {
        let path = args.out.join(format!("{}_cycles.json", r.metrics.mode));
        std::fs::write(&path, serde_json::to_string(&r.cycles)?)
            .map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", path.display()))?;
    }
    let layer = spray::nominal_layer(runs[0].deposition.sigma, spray::mean_step(&scenario.input));
    let heatmaps = args.out.join("heatmaps.png");
    plots::spray_heatmaps(&heatmaps, &runs, &scenario.input, scenario.config.wall.size, layer)?;
    emit(&spray::table(&runs));
    emit(&format!("wrote {} and {}", args.out.join("metrics.json").display(), heatmaps.display()));
    Ok(())
}

#[cfg(feature = "gamepad")]
fn grasp_live(config: &std::path::Path, mode: &str, out: &std::path::Path) -> anyhow::Result<()> {
    use oxotica_experiments::grasp;
    let scenario = grasp::GraspScenario::load(config)?;
    let mode =
        scenario.config.modes.iter().find(|m| m.name == mode).ok_or_else(|| anyhow::anyhow!("no mode '{mode}'"))?;
    let (dt, operator) = (1.0 / scenario.config.rate, &scenario.config.operator);
    let mut pad = gamepad::Gamepad::connect(operator.speed, operator.yaw_rate, 0.0)?;
    let start = std::time::Instant::now();
    let mut live = |t: usize| {
        // Real time: wait for this cycle's slot.
        let due = start + std::time::Duration::from_secs_f64(t as f64 * dt);
        if let Some(wait) = due.checked_duration_since(std::time::Instant::now()) {
            std::thread::sleep(wait);
        }
        let v = pad.read(dt);
        Some([v[0], v[1], v[2], pad.yaw])
    };
    let (trial, _) = scenario.trial_with(mode, 0, Some(&mut live))?;
    std::fs::create_dir_all(out).map_err(|e| anyhow::anyhow!("cannot create '{}': {e}", out.display()))?;
    let file = out.join(format!("{}_gamepad_input.csv", trial.mode));
    std::fs::write(&file, grasp::commands_csv(&trial.commands))
        .map_err(|e| anyhow::anyhow!("cannot write '{}': {e}", file.display()))?;
    emit(&format!(
        "{}: {} objects placed in {:.1} s, {} collision cycles; wrote {}",
        trial.mode,
        trial.placed,
        trial.completion_time,
        trial.collision_cycles,
        file.display()
    ));
    Ok(())
}

#[cfg(not(feature = "gamepad"))]
fn grasp_live(_config: &std::path::Path, _mode: &str, _out: &std::path::Path) -> anyhow::Result<()> {
    anyhow::bail!("this build has no gamepad support: rebuild with `--features gamepad` (needs Debian's libudev-dev)")
}
