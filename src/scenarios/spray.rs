//! The spraying scenario (paper Sec. V-B, VI-B): the LWR's nozzle follows a human path over a
//! wall, directly or with the input modulated by where it has already sprayed.
//!
//! Task space: 2-D wall coordinates `(a, b)` along the wall's `u` and `v` axes from its
//! origin. `phi(x)` is where the nozzle's approach axis (+z) meets the wall plane.
//!
//! Deposition: each cycle deposits one unit of material at the sprayed point `phi(x_{t+1})`,
//! spread as a Gaussian of standard deviation `sigma = standoff tan(cone_half_angle) / 2`
//! (the cone's footprint radius is two sigmas). A straight stroke at the human path's mean
//! step `ds` lays a centreline thickness `T0 = 1 / (sqrt(2 pi) sigma ds)`: one nominal layer.
//!
//! Metrics over the target area: coverage (share of cells at >= 0.5 T0), overlap (share beyond
//! one nominal layer, > 1.5 T0), homogeneity (coefficient of variation of the thickness),
//! tracking distance (mean `|phi - h|`), and per-cycle timings and iterations.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use nalgebra::{Point3, Vector3};
use serde::{Deserialize, Serialize};

use crate::commands::solve::median;
use crate::problems::config::Config;
use crate::problems::policy::{Cycle, PolicyLoop, RecordedInput, TaskSpace};
use crate::scenarios::mean_sd;
use crate::{FrameId, FrameRequest, Kinematics, KinematicsError};

/// The scenario file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SprayConfig {
    /// The problem (robot, scene, tasks, solver), relative to this file.
    pub problem: PathBuf,
    /// The frame whose +z axis sprays.
    pub nozzle_frame: String,
    pub wall: WallConfig,
    /// CSV of human input points `a,b` (wall coordinates), one per cycle, relative to this file.
    pub input: PathBuf,
    /// Control rate, Hz (the problem's `dt` should be `1 / rate`).
    #[serde(default = "default_rate")]
    pub rate: f64,
    /// Cycles before a sprayed point enters the history.
    pub history_delay: usize,
    /// Tasks whose goal is the shaped target point.
    pub goal_tasks: Vec<String>,
    pub target_area: AreaConfig,
    pub deposition: DepositionConfig,
    pub modes: Vec<ModeConfig>,
    /// The formulation comparison of `oxotica spray --timing` (paper Fig. 7).
    pub timing: Option<TimingConfig>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimingConfig {
    /// The inequality formulation's extra task (an AvoidLookAtSphere row per logged point),
    /// added to the problem and run with the Direct shaper.
    pub inequality: crate::problems::config::TaskConfig,
    /// The mode whose shaper is the modulation formulation.
    pub modulation_mode: String,
}

fn default_rate() -> f64 {
    50.0
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallConfig {
    /// World position of wall coordinate (0, 0).
    pub origin: [f64; 3],
    pub u_axis: [f64; 3],
    pub v_axis: [f64; 3],
    /// Extent along u and v, m.
    pub size: [f64; 2],
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AreaConfig {
    pub min: [f64; 2],
    pub max: [f64; 2],
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DepositionConfig {
    /// Grid cell, m.
    pub cell: f64,
    /// Nozzle-to-wall distance the footprint is computed for, m.
    pub standoff: f64,
    /// Spray cone half-angle, rad.
    pub cone_half_angle: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModeConfig {
    pub name: String,
    pub shaper: ShaperConfig,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaperConfig {
    #[serde(rename = "type")]
    pub kind: String,
    #[serde(default)]
    pub params: serde_yaml_ng::Value,
}

impl SprayConfig {
    pub fn from_file(file: &Path) -> Result<Self> {
        super::read_yaml(file)
    }
}

/// The wall as the task space.
pub struct Wall {
    origin: Point3<f64>,
    u: Vector3<f64>,
    v: Vector3<f64>,
    normal: Vector3<f64>,
    nozzle_frame: String,
    nozzle: Option<FrameId>,
}

impl Wall {
    pub fn new(config: &WallConfig, nozzle_frame: &str) -> Result<Self> {
        let (u, v) = (Vector3::from(config.u_axis), Vector3::from(config.v_axis));
        if u.norm() < 1e-9 || v.norm() < 1e-9 || u.normalize().dot(&v.normalize()).abs() > 1e-6 {
            bail!("wall: u_axis and v_axis must be non-zero and orthogonal");
        }
        let (u, v) = (u.normalize(), v.normalize());
        Ok(Wall {
            origin: Point3::from(config.origin),
            u,
            v,
            normal: u.cross(&v),
            nozzle_frame: nozzle_frame.into(),
            nozzle: None,
        })
    }

    /// The world direction the nozzle should face: into the wall.
    pub fn into_wall(&self) -> Vector3<f64> {
        self.normal
    }
}

impl TaskSpace for Wall {
    fn dim(&self) -> usize {
        2
    }

    fn setup(&mut self, kinematics: &mut Kinematics) -> Result<(), KinematicsError> {
        self.nozzle = Some(kinematics.add_frame(FrameRequest::link(&self.nozzle_frame))?);
        Ok(())
    }

    fn phi(&self, kinematics: &Kinematics, out: &mut [f64]) -> bool {
        let pose = kinematics.pose(self.nozzle.expect("set up"));
        let axis = pose.rotation * Vector3::z();
        let o = pose.translation.vector;
        let facing = axis.dot(&self.normal);
        if facing <= 1e-6 {
            return false;
        }
        let t = (self.origin.coords - o).dot(&self.normal) / facing;
        let hit = o + axis * t;
        out[0] = (hit - self.origin.coords).dot(&self.u);
        out[1] = (hit - self.origin.coords).dot(&self.v);
        t > 0.0
    }

    fn task_to_world(&self, p: &[f64]) -> Point3<f64> {
        self.origin + self.u * p[0] + self.v * p[1]
    }

    fn world_to_task(&self, p: &Point3<f64>, out: &mut [f64]) {
        out[0] = (p - self.origin).dot(&self.u);
        out[1] = (p - self.origin).dot(&self.v);
    }
}

/// Reads the human input: CSV rows `a,b` (a header line is allowed), or, for a `.json` file, an
/// array of `[a, b]` points.
pub fn read_input(file: &Path) -> Result<Vec<Vec<f64>>> {
    if file.extension().is_some_and(|e| e == "json") {
        let text = std::fs::read_to_string(file).with_context(|| format!("cannot read input '{}'", file.display()))?;
        let points: Vec<[f64; 2]> = serde_json::from_str(&text)
            .with_context(|| format!("'{}' must hold a JSON array of [a, b] points", file.display()))?;
        if let Some(i) = points.iter().position(|p| !p.iter().all(|v| v.is_finite())) {
            bail!("'{}': point {i} is not finite", file.display());
        }
        if points.is_empty() {
            bail!("'{}' holds no input point", file.display());
        }
        return Ok(points.into_iter().map(|p| p.to_vec()).collect());
    }
    super::read_csv_rows(file, 2, "a,b")
}

/// The bundled human path, deterministic, shaped like the paper's Fig. 5: a coarse serpentine
/// whose strokes are too close together (two pairs much too close) and stop short of the top of
/// the target area, wobbling like a hand, then a diagonal stroke back across all of them;
/// `count` points equally spaced along it. Tracked directly it over-sprays the middle and leaves
/// the top bare (the paper's Fig. 6a).
pub fn generate_path(count: usize) -> Vec<Vec<f64>> {
    let strokes = [0.12, 0.19, 0.24, 0.33, 0.40, 0.44, 0.52];
    let (left, right) = (0.12, 0.88);
    // A dense polyline first, then resampled by arc length.
    let mut dense: Vec<[f64; 2]> = Vec::new();
    for (i, &b) in strokes.iter().enumerate() {
        let (from, to) = if i % 2 == 0 { (left, right) } else { (right, left) };
        for k in 0..=200 {
            let a = from + (to - from) * k as f64 / 200.0;
            dense.push([a, b + 0.012 * (2.0 * std::f64::consts::PI * a / 0.31 + i as f64).sin()]);
        }
    }
    let (start, end) = (*dense.last().expect("strokes"), [0.2, 0.14]);
    for k in 1..=300 {
        let s = k as f64 / 300.0;
        dense.push([start[0] + (end[0] - start[0]) * s, start[1] + (end[1] - start[1]) * s + 0.02 * (9.0 * s).sin()]);
    }
    resample(&dense, count)
}

fn resample(polyline: &[[f64; 2]], count: usize) -> Vec<Vec<f64>> {
    let mut length = vec![0.0];
    for w in polyline.windows(2) {
        let d = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
        length.push(length.last().expect("non-empty") + d);
    }
    let total = *length.last().expect("non-empty");
    let mut out = Vec::with_capacity(count);
    let mut segment = 0;
    for i in 0..count {
        let s = total * i as f64 / (count - 1).max(1) as f64;
        while segment + 2 < length.len() && length[segment + 1] < s {
            segment += 1;
        }
        let span = (length[segment + 1] - length[segment]).max(1e-12);
        let f = ((s - length[segment]) / span).clamp(0.0, 1.0);
        let (p, q) = (polyline[segment], polyline[segment + 1]);
        out.push(vec![p[0] + (q[0] - p[0]) * f, p[1] + (q[1] - p[1]) * f]);
    }
    out
}

/// Material on a grid over the wall.
pub struct Deposition {
    pub cell: f64,
    pub columns: usize,
    pub rows: usize,
    pub sigma: f64,
    /// Row-major, `rows x columns`, units per m^2.
    pub thickness: Vec<f64>,
}

impl Deposition {
    pub fn new(wall_size: [f64; 2], config: &DepositionConfig) -> Self {
        let columns = (wall_size[0] / config.cell).ceil() as usize;
        let rows = (wall_size[1] / config.cell).ceil() as usize;
        let sigma = config.standoff * config.cone_half_angle.tan() / 2.0;
        Deposition { cell: config.cell, columns, rows, sigma, thickness: vec![0.0; columns * rows] }
    }

    /// Deposits one unit around `p` (cut at four sigmas).
    pub fn deposit(&mut self, p: &[f64]) {
        let reach = (4.0 * self.sigma / self.cell).ceil() as isize;
        let (ci, ri) = ((p[0] / self.cell).floor() as isize, (p[1] / self.cell).floor() as isize);
        let norm = 1.0 / (2.0 * std::f64::consts::PI * self.sigma * self.sigma);
        for r in (ri - reach).max(0)..=(ri + reach).min(self.rows as isize - 1) {
            for c in (ci - reach).max(0)..=(ci + reach).min(self.columns as isize - 1) {
                let (x, y) = ((c as f64 + 0.5) * self.cell, (r as f64 + 0.5) * self.cell);
                let d2 = (x - p[0]).powi(2) + (y - p[1]).powi(2);
                self.thickness[r as usize * self.columns + c as usize] +=
                    norm * (-d2 / (2.0 * self.sigma * self.sigma)).exp();
            }
        }
    }

    /// Cells whose centres lie in the target area.
    fn in_area<'a>(&'a self, area: &'a AreaConfig) -> impl Iterator<Item = f64> + 'a {
        (0..self.rows).flat_map(move |r| {
            (0..self.columns).filter_map(move |c| {
                let (x, y) = ((c as f64 + 0.5) * self.cell, (r as f64 + 0.5) * self.cell);
                let inside = x >= area.min[0] && x <= area.max[0] && y >= area.min[1] && y <= area.max[1];
                inside.then(|| self.thickness[r * self.columns + c])
            })
        })
    }
}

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
    pub max_cycle_time_us: f64,
    pub mean_iterations: f64,
    pub sd_iterations: f64,
    /// Cycles whose solve failed and kept the previous state.
    pub failed_solves: usize,
}

/// Nominal layer: the centreline thickness of a straight stroke at step `ds`.
pub fn nominal_layer(sigma: f64, ds: f64) -> f64 {
    1.0 / ((2.0 * std::f64::consts::PI).sqrt() * sigma * ds)
}

pub fn mean_step(points: &[Vec<f64>]) -> f64 {
    let total: f64 =
        points.windows(2).map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt()).sum();
    total / (points.len().saturating_sub(1)).max(1) as f64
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
        max_cycle_time_us: cycles.iter().map(|c| (c.setup_time + c.solve_time) * 1e6).fold(0.0, f64::max),
        median_setup_time_us: median(&mut setup),
        median_solve_time_us: median(&mut solve),
        mean_iterations: mean_it,
        sd_iterations: sd_it,
        failed_solves: cycles.iter().filter(|c| !c.accepted).count(),
    }
}

/// One mode run: its cycles, deposition and metrics.
pub struct ModeRun {
    pub metrics: SprayMetrics,
    pub cycles: Vec<Cycle>,
    pub deposition: Deposition,
}

/// Runs every mode of a scenario file on its input.
/// A scenario file with its input and problem config read.
pub struct Scenario {
    pub file: PathBuf,
    pub config: SprayConfig,
    pub input: Vec<Vec<f64>>,
    pub problem_file: PathBuf,
    pub problem: Config,
}

impl Scenario {
    pub fn load(file: &Path) -> Result<Self> {
        crate::link_plugins();
        let config = SprayConfig::from_file(file)?;
        let folder = file.parent().unwrap_or(Path::new("."));
        let input = read_input(&folder.join(&config.input))?;
        let problem_file = folder.join(&config.problem);
        let mut problem = Config::from_file(&problem_file)?;
        if !(config.rate.is_finite() && config.rate > 0.0) {
            bail!("{}: rate: must be a positive frequency in Hz, got {}", file.display(), config.rate);
        }
        // The control period is the scenario's: MotionSmooth differentiates over it.
        problem.problem.dt = 1.0 / config.rate;
        Ok(Scenario { file: file.to_path_buf(), config, input, problem_file, problem })
    }

    /// Runs the policy loop over the whole input with `shaper` on `problem`.
    pub fn run_mode(
        &self,
        problem: &Config,
        shaper: &ShaperConfig,
        label: &str,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Vec<Cycle>> {
        let composed = crate::problems::compose(problem.clone(), &self.problem_file)?;
        let plugin = oxotica_core::input_shaper::input_shaper_plugin(&shaper.kind)
            .map_err(|e| anyhow::anyhow!("{}: mode '{label}': shaper.type: {e}", self.file.display()))?;
        let shaper = (plugin.build)(&shaper.params).map_err(|e| {
            anyhow::anyhow!("{}: mode '{label}': shaper.params.{}: {}", self.file.display(), e.path, e.message)
        })?;
        let wall = Wall::new(&self.config.wall, &self.config.nozzle_frame)?;
        let start = composed.problem.start().to_vec();
        let config = &self.config;
        let mut policy =
            PolicyLoop::new(composed.problem, composed.solver, shaper, wall, &config.goal_tasks, config.history_delay)?;
        let mut source = RecordedInput { points: self.input.clone() };
        let total = self.input.len();
        Ok(policy.run(&mut source, &start, total, &mut |c| progress(c.t + 1, total))?)
    }
}

/// Runs every mode of a scenario file on its input.
pub fn run(file: &Path, progress: &mut dyn FnMut(&str, usize, usize)) -> Result<(Scenario, Vec<ModeRun>)> {
    let scenario = Scenario::load(file)?;
    let config = &scenario.config;
    let layer_step = mean_step(&scenario.input);
    let mut runs = Vec::with_capacity(config.modes.len());
    for mode in &config.modes {
        let cycles = scenario
            .run_mode(&scenario.problem, &mode.shaper, &mode.name, &mut |t, total| progress(&mode.name, t, total))?;
        let mut deposition = Deposition::new(config.wall.size, &config.deposition);
        for c in &cycles {
            deposition.deposit(&c.reached);
        }
        let layer = nominal_layer(deposition.sigma, layer_step);
        let metrics = metrics(&mode.name, &cycles, &deposition, &config.target_area, layer);
        runs.push(ModeRun { metrics, cycles, deposition });
    }
    Ok((scenario, runs))
}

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
}

/// Paper Fig. 7: the inequality formulation (an AvoidLookAtSphere row per logged point, direct
/// input) against the modulation formulation, `reps` times each.
pub fn timing(file: &Path, reps: usize, progress: &mut dyn FnMut(&str, usize, usize)) -> Result<Vec<TimingSeries>> {
    let scenario = Scenario::load(file)?;
    let Some(timing) = &scenario.config.timing else {
        bail!("{}: no `timing` section", file.display());
    };
    let mut inequality = scenario.problem.clone();
    inequality.problem.inequality.push(timing.inequality.clone());
    let direct = ShaperConfig { kind: "Direct".into(), params: serde_yaml_ng::Value::Null };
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
        for rep in 0..reps.max(1) {
            let run = scenario
                .run_mode(problem, shaper, label, &mut |t, total| progress(label, rep * total + t, reps * total))?;
            for c in &run {
                setup[c.t].push(c.setup_time * 1e6);
                solve[c.t].push(c.solve_time * 1e6);
                iterations[c.t].push(c.iterations as f64);
                points[c.t] = c.history_points;
                all_iterations.push(c.iterations as f64);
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
