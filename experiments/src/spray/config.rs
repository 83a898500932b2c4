//! The spraying scenario file (`configs/scenarios/spray.yaml`).

use std::path::{Path, PathBuf};

use anyhow::Result;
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

impl SprayConfig {
    pub fn from_file(file: &Path) -> Result<Self> {
        Ok(oxotica_problems::config::read_yaml(file)?)
    }
}
