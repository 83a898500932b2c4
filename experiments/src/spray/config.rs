//! The spraying scenario file (`configs/scenarios/spray.yaml`).

use std::path::PathBuf;

use crate::scenario::ScenarioConfig;
use nalgebra::Vector3;
use oxotica_core::ParamError;
use oxotica_core::params::{finite, positive, unit_vector};
use oxotica_problems::config::{PluginConfig, TaskConfig};
use serde::Deserialize;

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
    pub inequality: TaskConfig,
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

impl WallConfig {
    /// The wall's unit axes: finite, non-zero and orthogonal.
    pub fn unit_axes(&self) -> Result<(Vector3<f64>, Vector3<f64>), ParamError> {
        let u = unit_vector("wall.u_axis", self.u_axis)?;
        let v = unit_vector("wall.v_axis", self.v_axis)?;
        if u.dot(&v).abs() > 1e-6 {
            return Err(ParamError::at("wall.v_axis", "must be orthogonal to u_axis"));
        }
        Ok((u, v))
    }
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
    pub shaper: PluginConfig,
}

/// The largest deposition grid, cells: past it a grid takes gigabytes.
pub const MAX_GRID_CELLS: f64 = 1e7;
/// The longest history delay, cycles.
pub const MAX_HISTORY_DELAY: usize = 1_000_000;

impl ScenarioConfig for SprayConfig {
    fn check(&self) -> Result<(), ParamError> {
        crate::scenario::check_rate(self.rate)?;
        finite("wall.origin", &self.wall.origin)?;
        self.wall.unit_axes()?;
        for (k, &size) in self.wall.size.iter().enumerate() {
            positive(&format!("wall.size[{k}]"), size)?;
        }
        let d = &self.deposition;
        positive("deposition.cell", d.cell)?;
        positive("deposition.standoff", d.standoff)?;
        positive("deposition.cone_half_angle", d.cone_half_angle)?;
        if d.cone_half_angle >= std::f64::consts::FRAC_PI_2 {
            return Err(ParamError::at("deposition.cone_half_angle", "must be below pi/2 (rad)"));
        }
        let [width, height] = self.wall.size;
        if d.cell > width.min(height) {
            let why = format!("{} m is larger than the wall ({width} x {height} m)", d.cell);
            return Err(ParamError::at("deposition.cell", why));
        }
        let cells = (self.wall.size[0] / d.cell).ceil() * (self.wall.size[1] / d.cell).ceil();
        if cells > MAX_GRID_CELLS {
            return Err(ParamError::at(
                "deposition.cell",
                format!(
                    "the wall would take {cells:.3e} cells; at most {MAX_GRID_CELLS:.0e} (a larger cell or a smaller wall)"
                ),
            ));
        }
        let a = &self.target_area;
        finite("target_area.min", &a.min)?;
        finite("target_area.max", &a.max)?;
        if !(a.min[0] < a.max[0] && a.min[1] < a.max[1]) {
            return Err(ParamError::at("target_area", "min must be below max on both axes"));
        }
        // Wall coordinates run from 0 to the wall's size: an area off the wall is never sprayed.
        if (0..2).any(|k| a.min[k] < 0.0 || a.max[k] > self.wall.size[k]) {
            let why = format!(
                "{:?} to {:?} is not on the wall (0 to {:?} in wall coordinates)",
                a.min, a.max, self.wall.size
            );
            return Err(ParamError::at("target_area", why));
        }
        if self.goal_tasks.is_empty() {
            let why = "give at least one task whose goal is the shaped target (look, standoff, cone, ...)";
            return Err(ParamError::at("goal_tasks", why));
        }
        if self.history_delay > MAX_HISTORY_DELAY {
            return Err(ParamError::at("history_delay", format!("at most {MAX_HISTORY_DELAY} cycles")));
        }
        crate::files::check_mode_names(self.modes.iter().map(|m| m.name.as_str()))
    }
}
