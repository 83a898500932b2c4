//! The formulation comparison of `oxotica spray --timing` (paper Fig. 7).

use std::path::Path;

use anyhow::{Context, Result, bail};
use oxotica_problems::config::PluginConfig;
use serde::Serialize;

use super::metrics::SprayMetrics;
use super::run::Scenario;
use crate::stats::{mean_sd, median};

/// Per-cycle medians over the repetitions of one formulation.
#[derive(Debug, Clone, Serialize)]
pub struct TimingSeries {
    pub formulation: String,
    /// History points visible in each cycle.
    pub points: Vec<usize>,
    pub setup_us: Vec<f64>,
    pub solve_us: Vec<f64>,
    pub iterations: Vec<f64>,
    /// Over every cycle of every repetition.
    pub mean_iterations: f64,
    pub sd_iterations: f64,
    /// The QP solver's iterations per SQP iteration, over every cycle of every repetition.
    pub qp_iterations_per_iteration: f64,
    /// The first repetition's spraying metrics (coverage, overlap, ...): what each formulation
    /// gets done, beside what it costs.
    pub metrics: SprayMetrics,
}

/// Paper Fig. 7: the inequality formulation (an AvoidLookAtSphere row per logged point, direct
/// input) against the modulation formulation, `reps` times each.
pub fn timing(file: &Path, reps: usize, progress: &mut dyn FnMut(&str, usize, usize)) -> Result<Vec<TimingSeries>> {
    if reps == 0 {
        bail!("reps: give at least 1");
    }
    let scenario = Scenario::load(file)?;
    let Some(timing) = &scenario.config.timing else {
        bail!("{}: no `timing` section", file.display());
    };
    let mut inequality = scenario.problem.clone();
    inequality.problem.inequality.push(timing.inequality.clone().injected_from(file, "timing.inequality"));
    let direct = PluginConfig::new("Direct");
    let modulation = scenario.config.modes.iter().find(|m| m.name == timing.modulation_mode).with_context(|| {
        format!("{}: timing.modulation_mode '{}' is not a mode", file.display(), timing.modulation_mode)
    })?;
    let mut series = Vec::new();
    for (label, problem, shaper) in
        [("inequality", &inequality, &direct), ("modulation", &scenario.problem, &modulation.shaper)]
    {
        let cycles = scenario.input.len();
        // Per cycle, one sample per repetition; the series keeps their medians (one slow cycle
        // on a shared machine must not move the curve).
        let (mut setup, mut solve, mut iterations) =
            (vec![Vec::new(); cycles], vec![Vec::new(); cycles], vec![Vec::new(); cycles]);
        let mut points = vec![0; cycles];
        let mut all_iterations = Vec::new();
        let mut qp_iterations = 0;
        let mut scored = None;
        for rep in 0..reps {
            let run = scenario
                .run_mode(problem, shaper, label, &mut |t, total| progress(label, rep * total + t, reps * total))?;
            for c in &run {
                setup[c.t].push(c.setup_time * 1e6);
                solve[c.t].push(c.solve_time * 1e6);
                iterations[c.t].push(c.iterations as f64);
                points[c.t] = c.history_points;
                all_iterations.push(c.iterations as f64);
                qp_iterations += c.qp_iterations;
            }
            if rep == 0 {
                scored = Some(scenario.scored(label, run).metrics);
            }
        }
        let medians = |samples: &mut Vec<Vec<f64>>| samples.iter_mut().map(|v| median(v)).collect::<Vec<f64>>();
        let (setup, solve, iterations) = (medians(&mut setup), medians(&mut solve), medians(&mut iterations));
        let (mean_iterations, sd_iterations) = mean_sd(&all_iterations);
        series.push(TimingSeries {
            formulation: label.into(),
            points,
            setup_us: setup,
            solve_us: solve,
            iterations,
            mean_iterations,
            sd_iterations,
            qp_iterations_per_iteration: qp_iterations as f64 / all_iterations.iter().sum::<f64>().max(1.0),
            metrics: scored.expect("reps >= 1"),
        });
    }
    Ok(series)
}

/// `cycle,points,<formulation>_setup_us,<formulation>_solve_us,<formulation>_iterations,...`
pub fn timing_csv(series: &[TimingSeries]) -> String {
    let mut out = String::from("cycle");
    for s in series {
        out += &format!(",{0}_points,{0}_setup_us,{0}_solve_us,{0}_iterations", s.formulation);
    }
    out.push('\n');
    for t in 0..series.first().map_or(0, |s| s.points.len()) {
        out += &t.to_string();
        for s in series {
            out += &format!(",{},{:.3},{:.3},{:.2}", s.points[t], s.setup_us[t], s.solve_us[t], s.iterations[t]);
        }
        out.push('\n');
    }
    out
}
