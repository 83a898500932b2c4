//! `oxotica spray` and `oxotica grasp`: the experiments of `oxotica-experiments` with progress
//! bars, their files and figures.

use oxotica_experiments::plots;

use super::{create_dir, emit, write_file};

#[derive(clap::Args)]
pub struct SprayArgs {
    /// Scenario file.
    #[arg(default_value = "configs/scenarios/spray.yaml", value_parser = crate::bundled::parse)]
    pub config: std::path::PathBuf,
    /// Folder for metrics.json and the per-mode cycle logs.
    #[arg(long, default_value = "out/spray")]
    pub out: std::path::PathBuf,
    /// Compare the inequality and modulation formulations' timings instead (paper Fig. 7).
    #[arg(long)]
    pub timing: bool,
    /// Repetitions of each formulation for --timing.
    #[arg(long, default_value_t = 20, value_parser = crate::commands::count::<1, 1000>)]
    pub reps: usize,
    /// Also write every cycle of every mode (`<mode>_cycles.json`).
    #[arg(long)]
    pub cycles: bool,
    /// Also write the run file (`run.json`) and its replay page (`run.html`, opens from disk)
    /// of every mode.
    #[arg(long)]
    pub view: bool,
}

#[derive(clap::Args)]
pub struct GraspArgs {
    /// Scenario file.
    #[arg(default_value = "configs/scenarios/grasp.yaml", value_parser = crate::bundled::parse)]
    pub config: std::path::PathBuf,
    #[arg(long, default_value_t = 5, value_parser = crate::commands::count::<1, 10_000>)]
    pub trials: usize,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Folder for metrics.json and the figures.
    #[arg(long, default_value = "out/grasp")]
    pub out: std::path::PathBuf,
    /// Also write each mode's first-trial commands as `<mode>_input.csv` (replayable with
    /// a mode's `input:` key).
    #[arg(long)]
    pub record: bool,
    /// Also write the run file (`run.json`) of each mode's first trial and its replay page
    /// (`run.html`, opens from disk).
    #[arg(long)]
    pub view: bool,
    /// Drive one trial of this mode live with a connected gamepad (feature `gamepad`).
    #[arg(long, value_name = "MODE")]
    pub gamepad: Option<String>,
}

pub fn grasp(args: &GraspArgs) -> anyhow::Result<()> {
    if let Some(mode) = &args.gamepad {
        return grasp_live(&args.config, mode, &args.out);
    }
    let (scenario, trials, summaries) = oxotica_experiments::grasp::run(&args.config, args.trials, args.seed)?;
    create_dir(&args.out)?;
    let path = args.out.join("metrics.json");
    let json = serde_json::json!({ "summary": summaries, "trials": trials });
    write_file(&path, serde_json::to_string_pretty(&json)?)?;
    plots::grasp_times(&args.out.join("completion_times.png"), &summaries)?;
    for s in summaries.iter().filter(|_| args.record) {
        if let Some(t) = trials.iter().find(|t| t.mode == s.mode) {
            let file = args.out.join(format!("{}_input.csv", s.mode));
            write_file(&file, oxotica_experiments::grasp::commands_csv(&t.commands))?;
        }
    }
    let first: Vec<&oxotica_experiments::grasp::Trial> =
        summaries.iter().filter_map(|s| trials.iter().find(|t| t.mode == s.mode)).collect();
    plots::grasp_paths(&args.out.join("paths.png"), &first, &scenario.initial_state()?, &scenario.config.bin)?;
    emit(&oxotica_experiments::grasp::table(&summaries));
    if args.view {
        // The first trial of each mode again, now keeping its cycles (trials are deterministic
        // per seed: the same trial as in metrics.json).
        let replays = scenario
            .config
            .modes
            .iter()
            .map(|mode| scenario.trial(mode, args.seed))
            .collect::<anyhow::Result<Vec<_>>>()?;
        let json = args.out.join("run.json");
        let page = oxotica_viewer::page::write_run_file(&scenario.run_file(&replays)?, &json)?;
        emit(&format!("wrote {} and {}", json.display(), page.display()));
    }
    emit(&format!("wrote {}, completion_times.png and paths.png", path.display()));
    Ok(())
}

pub fn spray(args: &SprayArgs) -> anyhow::Result<()> {
    use oxotica_experiments::spray;
    create_dir(&args.out)?;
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
        write_file(&path, spray::timing_csv(&series))?;
        for s in &series {
            let last = s.points.len().saturating_sub(1);
            emit(&format!(
                "{:<11} iterations {:.2} ± {:.2} ({:.2} QP iterations each); at {} points: set-up {:.2} us, solve {:.1} us (first cycle: {:.2} us, {:.1} us)",
                s.formulation,
                s.mean_iterations,
                s.sd_iterations,
                s.qp_iterations_per_iteration,
                s.points[last],
                s.setup_us[last],
                s.solve_us[last],
                s.setup_us[0],
                s.solve_us[0]
            ));
        }
        emit("what each formulation gets done (first repetition):");
        for s in &series {
            let m = &s.metrics;
            emit(&format!(
                "{:<11} coverage {:.1}%, overlap {:.1}%, CV {:.3}, tracking {:.1} mm, cycle median {:.1} us / max {:.1} us",
                s.formulation,
                100.0 * m.coverage,
                100.0 * m.overlap,
                m.thickness_cv,
                1e3 * m.mean_tracking_distance,
                m.median_cycle_time_us,
                m.max_cycle_time_us
            ));
        }
        let metrics_path = args.out.join("timing_metrics.json");
        write_file(
            &metrics_path,
            serde_json::to_string_pretty(&series.iter().map(|s| &s.metrics).collect::<Vec<_>>())?,
        )?;
        for phase in ["setup", "solve"] {
            let png = args.out.join(format!("timing_{phase}.png"));
            plots::timing_plot(&png, &series, phase)?;
        }
        emit(&format!("wrote {}, {} and timing_setup.png, timing_solve.png", path.display(), metrics_path.display()));
        return Ok(());
    }
    let (scenario, runs) = spray::run(&args.config, &mut progress)?;
    bar.finish_and_clear();
    let metrics: Vec<&spray::SprayMetrics> = runs.iter().map(|r| &r.metrics).collect();
    let path = args.out.join("metrics.json");
    write_file(&path, serde_json::to_string_pretty(&metrics)?)?;
    for r in runs.iter().filter(|_| args.cycles) {
        let path = args.out.join(format!("{}_cycles.json", r.metrics.mode));
        write_file(&path, serde_json::to_string(&r.cycles)?)?;
    }
    let layer = spray::nominal_layer(runs[0].deposition.sigma, spray::mean_step(&scenario.input));
    let heatmaps = args.out.join("heatmaps.png");
    plots::spray_heatmaps(&heatmaps, &runs, &scenario.input, scenario.config.wall.size, layer)?;
    emit(&spray::table(&runs));
    emit(&format!("wrote {} and {}", args.out.join("metrics.json").display(), heatmaps.display()));
    if args.view {
        let json = args.out.join("run.json");
        let page = oxotica_viewer::page::write_run_file(&scenario.run_file(&runs)?, &json)?;
        emit(&format!("wrote {} and {}", json.display(), page.display()));
    }
    Ok(())
}

#[cfg(feature = "gamepad")]
fn grasp_live(config: &std::path::Path, mode: &str, out: &std::path::Path) -> anyhow::Result<()> {
    use oxotica_experiments::grasp;
    let scenario = grasp::GraspScenario::load(config)?;
    let mode =
        scenario.config.modes.iter().find(|m| m.name == mode).ok_or_else(|| anyhow::anyhow!("no mode '{mode}'"))?;
    let (dt, operator) = (1.0 / scenario.config.rate, &scenario.config.operator);
    let mut pad = crate::gamepad::Gamepad::connect(operator.speed, operator.yaw_rate, scenario.start_yaw()?)?;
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
    let (trial, _) = scenario.trial_with(mode, 0, Some(&mut live), &mut |_, _| {})?;
    create_dir(out)?;
    let file = out.join(format!("{}_gamepad_input.csv", trial.mode));
    write_file(&file, grasp::commands_csv(&trial.commands))?;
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
