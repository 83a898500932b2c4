//! Metrics of a spraying run over the target area: coverage (share of cells at >= 0.5 T0),
//! overlap (share beyond one nominal layer, > 1.5 T0), homogeneity (coefficient of variation of
//! the thickness), tracking distance (mean `|phi - h|`), path roughness, per-cycle timings and
//! iterations; and the table `oxotica spray` prints.

use oxotica_autonomy::Cycle;
use serde::Serialize;

use super::config::AreaConfig;
use super::deposition::Deposition;
use super::run::ModeRun;
use crate::stats::{mean_sd, median};

/// One mode's results.
#[derive(Debug, Clone, Serialize)]
pub struct SprayMetrics {
    pub mode: String,
    pub cycles: usize,
    /// Share of the target area at >= half a nominal layer.
    pub coverage: f64,
    /// Share of the target area beyond one nominal layer (> 1.5 T0).
    pub overlap: f64,
    /// Coefficient of variation of the thickness over the target area.
    pub thickness_cv: f64,
    /// Mean distance between the sprayed point and the human's, m.
    pub mean_tracking_distance: f64,
    /// Mean second difference of the sprayed point, m per cycle^2: how much the nozzle jitters.
    pub path_roughness: f64,
    pub median_setup_time_us: f64,
    pub max_setup_time_us: f64,
    pub median_solve_time_us: f64,
    pub max_solve_time_us: f64,
    /// A cycle: shaping, goals and the solve.
    pub median_cycle_time_us: f64,
    pub max_cycle_time_us: f64,
    pub mean_iterations: f64,
    pub sd_iterations: f64,
    /// Cycles whose solve failed and kept the previous state.
    pub failed_solves: usize,
}

pub fn metrics(mode: &str, cycles: &[Cycle], deposition: &Deposition, area: &AreaConfig, layer: f64) -> SprayMetrics {
    let cells: Vec<f64> = deposition.in_area(area).collect();
    let n = cells.len().max(1) as f64;
    let (mean, sd) = mean_sd(&cells);
    let tracking: f64 =
        cycles.iter().map(|c| ((c.reached[0] - c.h[0]).powi(2) + (c.reached[1] - c.h[1]).powi(2)).sqrt()).sum::<f64>()
            / cycles.len().max(1) as f64;
    let mut setup: Vec<f64> = cycles.iter().map(|c| c.setup_time * 1e6).collect();
    let mut solve: Vec<f64> = cycles.iter().map(|c| c.solve_time * 1e6).collect();
    let cycle: Vec<f64> = cycles.iter().map(|c| c.time_us()).collect();
    let iterations: Vec<f64> = cycles.iter().map(|c| c.iterations as f64).collect();
    let (mean_it, sd_it) = mean_sd(&iterations);
    SprayMetrics {
        mode: mode.to_string(),
        cycles: cycles.len(),
        coverage: cells.iter().filter(|&&t| t >= 0.5 * layer).count() as f64 / n,
        overlap: cells.iter().filter(|&&t| t > 1.5 * layer).count() as f64 / n,
        thickness_cv: if mean > 0.0 { sd / mean } else { f64::NAN },
        mean_tracking_distance: tracking,
        path_roughness: cycles
            .windows(3)
            .map(|w| {
                let (a, b, c) = (&w[0].reached, &w[1].reached, &w[2].reached);
                ((c[0] - 2.0 * b[0] + a[0]).powi(2) + (c[1] - 2.0 * b[1] + a[1]).powi(2)).sqrt()
            })
            .sum::<f64>()
            / cycles.len().saturating_sub(2).max(1) as f64,
        max_setup_time_us: setup.iter().copied().fold(0.0, f64::max),
        max_solve_time_us: solve.iter().copied().fold(0.0, f64::max),
        median_cycle_time_us: median(&mut cycle.clone()),
        max_cycle_time_us: cycle.iter().copied().fold(0.0, f64::max),
        median_setup_time_us: median(&mut setup),
        median_solve_time_us: median(&mut solve),
        mean_iterations: mean_it,
        sd_iterations: sd_it,
        failed_solves: cycles.iter().filter(|c| !c.accepted).count(),
    }
}

pub fn table(runs: &[ModeRun]) -> String {
    let mut out = format!(
        "{:<22} {:>8} {:>8} {:>7} {:>11} {:>11} {:>10} {:>11} {:>9} {:>7}\n",
        "mode", "coverage", "overlap", "CV", "tracking mm", "rough. mm", "solve us", "max cycle", "iters", "failed"
    );
    for r in runs {
        let m = &r.metrics;
        out += &format!(
            "{:<22} {:>7.1}% {:>7.1}% {:>7.3} {:>11.1} {:>11.2} {:>10.1} {:>11.1} {:>4.1}±{:<4.1} {:>7}\n",
            m.mode,
            100.0 * m.coverage,
            100.0 * m.overlap,
            m.thickness_cv,
            1e3 * m.mean_tracking_distance,
            1e3 * m.path_roughness,
            m.median_solve_time_us,
            m.max_cycle_time_us,
            m.mean_iterations,
            m.sd_iterations,
            m.failed_solves
        );
    }
    out.trim_end().to_string()
}
