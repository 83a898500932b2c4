//! The grasping scenario file (`configs/scenarios/grasp.yaml`).

use std::path::PathBuf;

use crate::scenario::ScenarioConfig;
use oxotica_core::ParamError;
use oxotica_core::params::{finite, non_negative, positive};
use oxotica_problems::config::{PluginConfig, TaskConfig};
use serde::Deserialize;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspConfig {
    /// The problem (robot, scene, tasks, solver), relative to this file.
    pub problem: PathBuf,
    pub grasp_frame: String,
    #[serde(default = "default_rate")]
    pub rate: f64,
    /// Seconds before a trial is called off.
    pub time_limit: f64,
    /// The EffPos task that takes `phi + u`, and the EffOri task that takes the grasp orientation.
    pub reach_task: String,
    pub orient_task: String,
    pub objects: Vec<ObjectConfig>,
    /// The operator's order (object names).
    pub order: Vec<String>,
    pub posts: Vec<String>,
    pub bin: BinConfig,
    pub tolerance: ToleranceConfig,
    pub operator: OperatorConfig,
    pub modes: Vec<GraspModeConfig>,
}

fn default_rate() -> f64 {
    50.0
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectConfig {
    /// A scene object of the problem.
    pub name: String,
    /// RGB, for the figures.
    pub colour: [u8; 3],
    /// The gripper's yaw for a grasp (rad); `symmetric: true` objects take any yaw.
    #[serde(default)]
    pub grasp_yaw: f64,
    #[serde(default)]
    pub symmetric: bool,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BinConfig {
    pub centre: [f64; 2],
    pub half_size: [f64; 2],
    /// The gripper releases over the bin below this height.
    pub release_height: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToleranceConfig {
    pub position: f64,
    pub yaw: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperatorConfig {
    /// Top speed, m/s.
    pub speed: f64,
    /// Proportional gain towards the waypoint, 1/s.
    pub gain: f64,
    /// Standard deviation of the velocity noise, m/s.
    pub noise: f64,
    /// The operator sees the robot this late, s.
    pub reaction_delay: f64,
    /// Height crossed at when careful, m.
    pub transit_height: f64,
    /// Careful: full speed only this far from a post, m.
    pub careful_clearance: f64,
    /// Careful: how fast the operator turns the gripper, rad/s.
    pub yaw_rate: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspModeConfig {
    pub name: String,
    pub shaper: PluginConfig,
    /// Assisted: collision repulsion, intent prediction, the operator heads straight.
    pub assisted: bool,
    /// Extra cost terms for this mode (CollisionDistance).
    #[serde(default)]
    pub extra_costs: Vec<TaskConfig>,
    /// Repulsion reach, m (assisted).
    #[serde(default = "default_repulsion_radius")]
    pub repulsion_radius: f64,
    /// Replay recorded commands (CSV `vx,vy,vz,yaw` per cycle, as `oxotica grasp --record`
    /// writes them, relative to the scenario file) instead of the synthetic operator.
    #[serde(default)]
    pub input: Option<PathBuf>,
}

fn default_repulsion_radius() -> f64 {
    0.1
}

/// The longest trial, seconds.
pub const MAX_TIME_LIMIT: f64 = 86_400.0;

impl ScenarioConfig for GraspConfig {
    fn check(&self) -> Result<(), ParamError> {
        crate::scenario::check_rate(self.rate)?;
        positive("time_limit", self.time_limit)?;
        if self.time_limit > MAX_TIME_LIMIT {
            return Err(ParamError::at("time_limit", format!("at most {MAX_TIME_LIMIT} s")));
        }
        let o = &self.operator;
        positive("operator.speed", o.speed)?;
        positive("operator.gain", o.gain)?;
        non_negative("operator.noise", o.noise)?;
        non_negative("operator.reaction_delay", o.reaction_delay)?;
        if o.reaction_delay > self.time_limit {
            let why = format!("{} s is longer than the trial's time_limit ({} s)", o.reaction_delay, self.time_limit);
            return Err(ParamError::at("operator.reaction_delay", why));
        }
        finite("operator.transit_height", &[o.transit_height])?;
        positive("operator.careful_clearance", o.careful_clearance)?;
        positive("operator.yaw_rate", o.yaw_rate)?;
        positive("tolerance.position", self.tolerance.position)?;
        positive("tolerance.yaw", self.tolerance.yaw)?;
        finite("bin.centre", &self.bin.centre)?;
        for (k, &h) in self.bin.half_size.iter().enumerate() {
            positive(&format!("bin.half_size[{k}]"), h)?;
        }
        finite("bin.release_height", &[self.bin.release_height])?;
        for (i, mode) in self.modes.iter().enumerate() {
            positive(&format!("modes[{i}].repulsion_radius"), mode.repulsion_radius)?;
        }
        for (i, object) in self.objects.iter().enumerate() {
            finite(&format!("objects[{i}].grasp_yaw"), &[object.grasp_yaw])?;
            if self.objects[..i].iter().any(|o| o.name == object.name) {
                return Err(ParamError::at(format!("objects[{i}].name"), format!("'{}' is listed twice", object.name)));
            }
        }
        crate::files::check_mode_names(self.modes.iter().map(|m| m.name.as_str()))
    }
}
