//! The YAML configuration: one module owns the format (serde_yaml_ng) so it can be swapped.
//!
//! ```yaml
//! robot:
//!   urdf: ../robots/kuka_lwr.urdf        # relative to this file
//!   joints: [lwr_a1, lwr_a2]             # controlled joints (default: all movable, file order)
//!   held: {lwr_a3: 0.2}                  # values of the other joints (default 0)
//!   start: [0.0, 0.5]                    # start state (default zeros)
//!   base: {position: [0, 0, 0], rpy: [0, 0, 0]}
//! scene:
//!   - {name: table, shape: {box: {size: [1, 1, 0.1]}}, pose: {position: [0.6, 0, 0.3]}}
//! problem:
//!   type: EndPose                        # UnconstrainedEndPose | BoundedEndPose | EndPose
//!                                        # | TimeIndexed | BoundedTimeIndexed | ConstrainedTimeIndexed
//!   # time-indexed only: steps (T), tau, transition_weight, acceleration_weight, velocity_limits,
//!   # and per task a schedule: [{final: true, rho: 1e3}, {from: 1, to: 10, goal: [..]}, ...]
//!   cost:
//!     - {map: EffFrame, name: reach, rho: 1.0, goal: {position: [..], quaternion: [..]}, params: {frame: lwr_grasp_frame}}
//!   equality: []
//!   inequality: []
//! solver: {type: Sqp, params: {max_iterations: 50}}
//! ```

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use oxotica_core::params::{immoderate, is_moderate};
use oxotica_core::plugin::{ExampleParams, Plugin, erased_serde};
use oxotica_core::{ParamError, inventory};
use serde::{Deserialize, Serialize};

use crate::end_pose::EndPoseKind;
use crate::time_indexed::TimeIndexedKind;

/// A configuration error: the file, where in it, and what was wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}: {}{message}", file.display(), if path.is_empty() { String::new() } else { format!("{path}: ") })]
pub struct ConfigError {
    pub file: PathBuf,
    /// YAML path: `problem.cost[2].params.frme`; empty for the document as a whole.
    pub path: String,
    pub message: String,
}

impl ConfigError {
    pub fn new(file: &Path, path: impl Into<String>, message: impl Into<String>) -> Self {
        ConfigError { file: file.to_path_buf(), path: path.into(), message: message.into() }
    }
}

/// A problem config: the robot, the scene, the problem block (typed by its `type`) and the
/// solver. Read with [`Config::from_str`] / [`Config::from_file`].
#[derive(Debug, Clone)]
pub struct Config {
    pub robot: RobotConfig,
    pub scene: Vec<ObjectConfig>,
    pub problem: ProblemConfig,
    pub solver: PluginConfig,
}

/// The document as YAML has it: the problem block with every type's keys, sorted out by
/// [`RawProblemConfig::typed`] (one place decides which keys a type takes).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawConfig {
    robot: RobotConfig,
    #[serde(default)]
    scene: Vec<ObjectConfig>,
    problem: RawProblemConfig,
    solver: PluginConfig,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotConfig {
    /// URDF: a path relative to the config file, or `package://NAME/...`.
    pub urdf: String,
    /// Folders holding ROS packages, for `package://` names (relative to the config file);
    /// searched before `ROS_PACKAGE_PATH` and the folders above the URDF.
    #[serde(default)]
    pub package_paths: Vec<PathBuf>,
    /// How collision meshes are used: `hull` (default), `decomposition` or `ignore` (not
    /// loaded: kinematics only).
    #[serde(default)]
    pub meshes: MeshPolicy,
    /// Links whose meshes get a convex decomposition (VHACD) instead of their hull.
    #[serde(default)]
    pub decompose: Vec<String>,
    /// Also load the visual meshes' triangles, for the viewer's run files (off by default: a
    /// problem should not fail on a missing visual file it never uses).
    #[serde(default)]
    pub visual_meshes: bool,
    /// How large meshes may be (`triangles`, `hull_vertices`, `decomposition_triangles`,
    /// `robot_triangles`; see `oxotica_core::mesh::MeshLimits`); the scene's meshes take these too.
    #[serde(default)]
    pub mesh_limits: oxotica_core::mesh::MeshLimits,
    /// An SRDF whose `<disable_collisions>` pairs SelfCollision leaves out (path or `package://`).
    #[serde(default)]
    pub srdf: Option<String>,
    #[serde(default)]
    pub joints: Option<Vec<String>>,
    #[serde(default)]
    pub held: BTreeMap<String, f64>,
    #[serde(default)]
    pub start: Option<Vec<f64>>,
    #[serde(default)]
    pub base: Option<PoseConfig>,
}

/// What a config does with the URDF's collision meshes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeshPolicy {
    #[default]
    Hull,
    Decomposition,
    /// Not loaded: for kinematics alone (the collision maps see no mesh).
    Ignore,
}

/// A pose: `position` plus either `rpy` (fixed-axis roll, pitch, yaw, rad) or `quaternion`
/// (`[x, y, z, w]`); both default to no rotation.
#[derive(Debug, Clone, Default, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct PoseConfig {
    #[serde(default)]
    pub position: [f64; 3],
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rpy: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quaternion: Option<[f64; 4]>,
}

impl PoseConfig {
    /// The pose, or what is wrong with it.
    pub fn to_isometry(&self) -> Result<Isometry3<f64>, String> {
        let rotation = match (self.rpy, self.quaternion) {
            (Some(_), Some(_)) => return Err("give rpy or quaternion, not both".into()),
            (Some([r, p, y]), None) => {
                if let Some(bad) = [r, p, y].into_iter().find(|v| !is_moderate(*v)) {
                    return Err(format!("rpy: {}", immoderate(bad)));
                }
                UnitQuaternion::from_euler_angles(r, p, y)
            }
            (None, Some([x, y, z, w])) => {
                let q = Quaternion::new(w, x, y, z);
                if !q.coords.iter().all(|v| is_moderate(*v)) || q.norm() < 1e-9 {
                    return Err("quaternion [x, y, z, w] must be finite and non-zero".into());
                }
                UnitQuaternion::from_quaternion(q)
            }
            (None, None) => UnitQuaternion::identity(),
        };
        let [x, y, z] = self.position;
        if let Some(bad) = [x, y, z].into_iter().find(|v| !is_moderate(*v)) {
            return Err(format!("position: {}", immoderate(bad)));
        }
        Ok(Isometry3::from_parts(Translation3::new(x, y, z), rotation))
    }
}

/// Written back (`Serialize`) as a config reads it, e.g. by `oxotica bench motionbenchmaker --export`.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectConfig {
    pub name: String,
    /// No shape: a marker (a target frame, say). Written as a one-key map: `{box: {size: [..]}}`.
    #[serde(default, with = "serde_yaml_ng::with::singleton_map", skip_serializing_if = "Option::is_none")]
    pub shape: Option<ShapeConfig>,
    #[serde(default)]
    pub pose: PoseConfig,
    /// Whether collision-aware maps see the object (default: true when it has a shape).
    #[serde(default = "yes")]
    pub collides: bool,
}

fn yes() -> bool {
    true
}

/// A primitive shape; cylinders and capsules along the object's z axis.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum ShapeConfig {
    Box {
        size: [f64; 3],
    },
    Sphere {
        radius: f64,
    },
    Cylinder {
        radius: f64,
        length: f64,
    },
    Capsule {
        radius: f64,
        length: f64,
    },
    /// The half-space below the plane through the object's origin, `normal` pointing out.
    Plane {
        normal: [f64; 3],
    },
    /// A mesh file (relative to the config file, or `package://`), made convex.
    Mesh {
        file: String,
        #[serde(default = "unit_scale")]
        scale: [f64; 3],
        #[serde(default)]
        convex: oxotica_core::mesh::Convexity,
    },
}

fn unit_scale() -> [f64; 3] {
    [1.0; 3]
}

/// The problem types a config can name (composition maps each to its domain type).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
pub enum ProblemType {
    /// Cost terms only; no bounds.
    UnconstrainedEndPose,
    /// Cost terms within the joint limits.
    BoundedEndPose,
    /// Cost terms, equality and inequality constraints, joint limits.
    EndPose,
    /// A trajectory of `steps` states: cost terms per step and the transition cost; no bounds.
    TimeIndexed,
    /// ... within the joint limits at every step.
    BoundedTimeIndexed,
    /// ... with equality and inequality tasks per step and joint velocity limits.
    ConstrainedTimeIndexed,
    /// A path through valid states (within the limits, free of collision) to a goal state, for
    /// a sampling-based planner.
    Sampling,
    /// The robot's dynamics over `steps` nodes: state (q, v), control torques, costs per node,
    /// for FDDP / BoxFDDP.
    DynamicTimeIndexedShooting,
}

/// What a problem type is of: an end-pose kind, a time-indexed one, or a sampling problem.
enum Family {
    EndPose(EndPoseKind),
    TimeIndexed(TimeIndexedKind),
    Sampling,
    Shooting,
}

impl ProblemType {
    fn family(self) -> Family {
        match self {
            ProblemType::UnconstrainedEndPose => Family::EndPose(EndPoseKind::Unconstrained),
            ProblemType::BoundedEndPose => Family::EndPose(EndPoseKind::Bounded),
            ProblemType::EndPose => Family::EndPose(EndPoseKind::Constrained),
            ProblemType::TimeIndexed => Family::TimeIndexed(TimeIndexedKind::Unconstrained),
            ProblemType::BoundedTimeIndexed => Family::TimeIndexed(TimeIndexedKind::Bounded),
            ProblemType::ConstrainedTimeIndexed => Family::TimeIndexed(TimeIndexedKind::Constrained),
            ProblemType::Sampling => Family::Sampling,
            ProblemType::DynamicTimeIndexedShooting => Family::Shooting,
        }
    }
}

/// One weight for every joint, or one per joint.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged, expecting = "a number, or a list of one number per controlled joint")]
pub enum PerJoint {
    All(f64),
    Each(Vec<f64>),
}

impl PerJoint {
    /// The values for `n` joints (a list is taken as it is: its length is checked later).
    pub fn for_joints(&self, n: usize) -> Vec<f64> {
        match self {
            PerJoint::All(v) => vec![*v; n],
            PerJoint::Each(values) => values.clone(),
        }
    }
}

/// One entry of a time-indexed task's schedule: the steps it picks (`steps: [..]`, `from`/`to`,
/// `final`: 1 to `T`, the step that solves `x_t`) and what it sets there. Entries apply in order
/// over the task's own `rho` and `goal`, which hold at every step.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScheduleEntry {
    #[serde(default)]
    pub steps: Option<Vec<usize>>,
    #[serde(default)]
    pub from: Option<usize>,
    #[serde(default)]
    pub to: Option<usize>,
    /// The last step alone.
    #[serde(default, rename = "final")]
    pub last: bool,
    /// The cost weight at these steps (0 leaves them out).
    #[serde(default)]
    pub rho: Option<f64>,
    #[serde(default)]
    pub goal: Option<GoalConfig>,
    /// With `goal` a list of numbers: the goal at the last picked step, reached linearly from
    /// `goal` at the first (a stroke along a wall, say).
    #[serde(default)]
    pub goal_to: Option<Vec<f64>>,
    /// Whether the task holds at these steps (a constraint's rows are left out where not).
    #[serde(default)]
    pub active: Option<bool>,
}

/// The problem block: what its `type` is, with the keys only that kind of type takes (and
/// their defaults), and the tasks every type has.
#[derive(Debug, Clone)]
pub struct ProblemConfig {
    pub kind: ProblemKind,
    pub cost: Vec<TaskConfig>,
    pub equality: Vec<TaskConfig>,
    pub inequality: Vec<TaskConfig>,
    /// Points already in the environment history `e_{0:t}` (world, m), e.g. sprayed points.
    pub history: Vec<[f64; 3]>,
}

/// A problem type with its own keys.
#[derive(Debug, Clone, PartialEq)]
pub enum ProblemKind {
    EndPose(EndPoseConfig),
    TimeIndexed(TimeIndexedConfig),
    Sampling(SamplingConfig),
    Shooting(ShootingConfig),
}

/// The keys of the shooting type (see `crate::shooting` for the costs they weigh).
#[derive(Debug, Clone, PartialEq)]
pub struct ShootingConfig {
    pub steps: usize,
    pub tau: f64,
    pub integrator: crate::shooting::Integrator,
    /// Running cost on `q - q_start`, on `v`, and on the torques `u`; terminal ones on
    /// `q - q_start` and `v`.
    pub position_weight: PerJoint,
    pub velocity_weight: PerJoint,
    pub control_weight: PerJoint,
    pub terminal_position_weight: PerJoint,
    pub terminal_velocity_weight: PerJoint,
    pub control_limits: ControlLimits,
    pub start_velocity: Option<Vec<f64>>,
    /// The URDF's joint damping in the dynamics (`damping: urdf`; default `none`).
    pub joint_damping: bool,
    /// The URDF's Coulomb friction, smoothed over this speed (`friction: urdf`,
    /// `friction_speed`; default none).
    pub joint_friction: Option<f64>,
    /// The joints the controls drive, by name (`None`: all).
    pub actuated: Option<Vec<String>>,
    /// Position and velocity bounds (by default the URDF's position limits and no velocity
    /// bound) and the barrier's weight.
    pub position_bounds: PositionBounds,
    pub velocity_bounds: VelocityLimits,
    pub state_bound_weight: f64,
}

/// Where a shooting problem's position bounds come from.
#[derive(Debug, Clone, PartialEq)]
pub enum PositionBounds {
    /// The URDF's position limits (`urdf`, the default; continuous joints have none).
    Model,
    Off,
    /// `[lower, upper]` per joint.
    Given(Vec<[f64; 2]>),
}

/// Where a shooting problem's torque limits come from.
#[derive(Debug, Clone, PartialEq)]
pub enum ControlLimits {
    /// The URDF's effort limits (`urdf`, the default).
    Model,
    /// None (`none`).
    Off,
    /// `+-` these, one number or one per joint.
    Symmetric(PerJoint),
}

/// The shooting type's defaults.
pub const DEFAULT_SHOOTING_TAU: f64 = 0.01;
pub const DEFAULT_SHOOTING_VELOCITY_WEIGHT: f64 = 1e-2;
pub const DEFAULT_SHOOTING_CONTROL_WEIGHT: f64 = 1e-4;
pub const DEFAULT_SHOOTING_TERMINAL_VELOCITY_WEIGHT: f64 = 1.0;
/// The speed over which Coulomb friction is smoothed (`f tanh(qd / speed)`), rad/s.
pub const DEFAULT_FRICTION_SPEED: f64 = 0.05;
/// The state bounds' barrier weight: a 1 N m pull past a bound leaves it by ~1e-4 rad.
pub const DEFAULT_STATE_BOUND_WEIGHT: f64 = 1e4;

/// The keys of the sampling type.
#[derive(Debug, Clone, PartialEq)]
pub struct SamplingConfig {
    /// Goal states (`goal: [..]` is one); the planner reaches any of them.
    pub goals: Vec<Vec<f64>>,
    /// The clearance every valid state keeps, m.
    pub margin: f64,
    /// The largest joint step between the states checked along a motion.
    pub resolution: f64,
    /// Joint acceleration limits for the path's time parameterisation, rad/s^2 (or m/s^2).
    pub acceleration_limits: PerJoint,
}

/// The default joint acceleration limit of a planned path's timing, rad/s^2.
pub const DEFAULT_ACCELERATION_LIMIT: f64 = 2.0;

/// The keys of the end-pose types.
#[derive(Debug, Clone, PartialEq)]
pub struct EndPoseConfig {
    pub kind: EndPoseKind,
    /// The policy loop's period, for maps that read it (MotionSmooth), seconds.
    pub dt: f64,
}

/// The keys of the time-indexed types.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeIndexedConfig {
    pub kind: TimeIndexedKind,
    /// `T`, the states solved for after the fixed start (no default).
    pub steps: usize,
    /// Seconds between steps.
    pub tau: f64,
    /// `W`'s diagonal in `(x_t - x_{t-1})^T W (x_t - x_{t-1}) / tau^2`.
    pub transition_weight: PerJoint,
    /// The weight of `|x_{t+1} - 2 x_t + x_{t-1}|^2 / tau^4`.
    pub acceleration_weight: PerJoint,
    /// ConstrainedTimeIndexed: where the joint speed limits (linear rows) come from.
    pub velocity_limits: VelocityLimits,
    /// Where the solve starts.
    pub initial: InitialTrajectory,
}

/// `problem.initial`: the trajectory a time-indexed solve starts from.
#[derive(Debug, Clone, PartialEq)]
pub enum InitialTrajectory {
    /// The start state at every step (`held`, the default).
    Held,
    /// A straight joint-space line from the start to this state (`{straight: [..]}`).
    Straight(Vec<f64>),
    /// A CSV of states, resampled (`{file: path.csv}`: a header naming the joints, a first
    /// column of times or indices, as `oxotica plan --trajectory` or `--path` writes it).
    File(String),
    /// The path a Sampling config's planner finds from this problem's start (`{plan:
    /// config.yaml}`): plan, then optimise.
    Plan(String),
}

/// `problem.velocity_limits`: a ConstrainedTimeIndexed problem's joint speed limits.
#[derive(Debug, Clone, PartialEq)]
pub enum VelocityLimits {
    /// The URDF's `<limit velocity>` of every joint that gives one (`urdf`, the default; a
    /// joint without one is unlimited). Other time-indexed types have no linear rows and take
    /// none.
    Model,
    /// No speed limits (`none`).
    Off,
    /// These, rad/s (m/s for prismatic joints): one for every joint or one per joint; `.inf`
    /// leaves a joint unlimited.
    Given(PerJoint),
}

/// What `initial:` may hold before it is typed: `held`, or a map of one key.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged, expecting = "`held`, {straight: [..]}, {file: path.csv} or {plan: config.yaml}")]
enum RawInitial {
    Word(String),
    Map {
        #[serde(default)]
        straight: Option<Vec<f64>>,
        #[serde(default)]
        file: Option<String>,
        #[serde(default)]
        plan: Option<String>,
    },
}

impl RawInitial {
    fn typed(self) -> Result<InitialTrajectory, String> {
        match self {
            RawInitial::Word(word) if word == "held" => Ok(InitialTrajectory::Held),
            RawInitial::Word(word) => {
                Err(format!("'{word}': give held, {{straight: [..]}}, {{file: ..}} or {{plan: ..}}"))
            }
            RawInitial::Map { straight: Some(goal), file: None, plan: None } => Ok(InitialTrajectory::Straight(goal)),
            RawInitial::Map { straight: None, file: Some(file), plan: None } => Ok(InitialTrajectory::File(file)),
            RawInitial::Map { straight: None, file: None, plan: Some(plan) } => Ok(InitialTrajectory::Plan(plan)),
            RawInitial::Map { .. } => Err("give one of straight, file or plan".into()),
        }
    }
}

/// What `velocity_limits:` may hold before it is typed: a word or numbers.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged, expecting = "a number, a list of one number per controlled joint, `urdf` or `none`")]
enum RawVelocityLimits {
    Word(String),
    Values(PerJoint),
}

impl RawVelocityLimits {
    /// Numbers as given, `urdf` the model's, `none` none; another word is handed back.
    fn typed(self) -> Result<VelocityLimits, String> {
        match self {
            RawVelocityLimits::Values(values) => Ok(VelocityLimits::Given(values)),
            RawVelocityLimits::Word(word) => {
                urdf_or_none(&word, VelocityLimits::Model, VelocityLimits::Off).ok_or(word)
            }
        }
    }
}

/// A key's source of limits by name: `urdf` is `model`, `none` is `off`, another word `None`.
fn urdf_or_none<T>(word: &str, model: T, off: T) -> Option<T> {
    match word {
        "urdf" => Some(model),
        "none" => Some(off),
        _ => None,
    }
}

/// What `state_bounds:` may hold before it is typed: `urdf`, `none`, or per part.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged, expecting = "`urdf`, `none`, or {position: .., velocity: ..}")]
enum RawStateBounds {
    Word(String),
    Parts(RawStateBoundParts),
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStateBoundParts {
    #[serde(default)]
    position: Option<RawPositionBounds>,
    #[serde(default)]
    velocity: Option<RawVelocityLimits>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(untagged, expecting = "`urdf`, `none`, or [lower, upper] per controlled joint")]
enum RawPositionBounds {
    Word(String),
    Pairs(Vec<[f64; 2]>),
}

impl EndPoseConfig {
    pub fn new(kind: EndPoseKind) -> Self {
        EndPoseConfig { kind, dt: DEFAULT_DT }
    }
}

impl TimeIndexedConfig {
    /// `steps` states with every other key at its default.
    pub fn new(kind: TimeIndexedKind, steps: usize) -> Self {
        TimeIndexedConfig {
            kind,
            steps,
            tau: DEFAULT_TAU,
            transition_weight: PerJoint::All(DEFAULT_TRANSITION_WEIGHT),
            acceleration_weight: PerJoint::All(DEFAULT_ACCELERATION_WEIGHT),
            velocity_limits: VelocityLimits::Model,
            initial: InitialTrajectory::Held,
        }
    }
}

impl ProblemKind {
    /// The type's name in a config.
    pub fn name(&self) -> &'static str {
        match self {
            ProblemKind::EndPose(e) => e.kind.name(),
            ProblemKind::TimeIndexed(t) => t.kind.name(),
            ProblemKind::Sampling(_) => "Sampling",
            ProblemKind::Shooting(_) => "DynamicTimeIndexedShooting",
        }
    }
    pub fn is_time_indexed(&self) -> bool {
        matches!(self, ProblemKind::TimeIndexed(_))
    }
}

/// The problem block as YAML has it (every type's keys optional).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawProblemConfig {
    #[serde(rename = "type")]
    kind: ProblemType,
    #[serde(default)]
    dt: Option<f64>,
    #[serde(default)]
    cost: Vec<TaskConfig>,
    #[serde(default)]
    equality: Vec<TaskConfig>,
    #[serde(default)]
    inequality: Vec<TaskConfig>,
    #[serde(default)]
    history: Vec<[f64; 3]>,
    #[serde(default)]
    steps: Option<usize>,
    #[serde(default)]
    tau: Option<f64>,
    #[serde(default)]
    transition_weight: Option<PerJoint>,
    #[serde(default)]
    acceleration_weight: Option<PerJoint>,
    #[serde(default)]
    velocity_limits: Option<RawVelocityLimits>,
    #[serde(default)]
    initial: Option<RawInitial>,
    #[serde(default)]
    goal: Option<Vec<f64>>,
    #[serde(default)]
    goals: Option<Vec<Vec<f64>>>,
    #[serde(default)]
    margin: Option<f64>,
    #[serde(default)]
    resolution: Option<f64>,
    #[serde(default)]
    acceleration_limits: Option<PerJoint>,
    #[serde(default)]
    integrator: Option<String>,
    #[serde(default)]
    position_weight: Option<PerJoint>,
    #[serde(default)]
    velocity_weight: Option<PerJoint>,
    #[serde(default)]
    control_weight: Option<PerJoint>,
    #[serde(default)]
    terminal_position_weight: Option<PerJoint>,
    #[serde(default)]
    terminal_velocity_weight: Option<PerJoint>,
    #[serde(default)]
    control_limits: Option<RawVelocityLimits>,
    #[serde(default)]
    start_velocity: Option<Vec<f64>>,
    #[serde(default)]
    damping: Option<String>,
    #[serde(default)]
    friction: Option<String>,
    #[serde(default)]
    friction_speed: Option<f64>,
    #[serde(default)]
    actuated: Option<Vec<String>>,
    #[serde(default)]
    state_bounds: Option<RawStateBounds>,
    #[serde(default)]
    state_bound_weight: Option<f64>,
}

impl RawProblemConfig {
    /// The block typed by its `type`: a key the type does not take is an error naming it.
    fn typed(self, file: &Path) -> Result<ProblemConfig, ConfigError> {
        let refuse = |key: &str, why: &str| Err(ConfigError::new(file, format!("problem.{key}"), why));
        let sampling_keys = [
            ("goal", self.goal.is_some()),
            ("goals", self.goals.is_some()),
            ("margin", self.margin.is_some()),
            ("resolution", self.resolution.is_some()),
            ("acceleration_limits", self.acceleration_limits.is_some()),
        ];
        let family = self.kind.family();
        if !matches!(family, Family::Shooting)
            && let Some((key, _)) = self.shooting_keys().iter().find(|(_, given)| *given)
        {
            return refuse(key, "only the DynamicTimeIndexedShooting type takes it (the dynamics' weights and limits)");
        }
        if !matches!(family, Family::Sampling)
            && let Some((key, _)) = sampling_keys.iter().find(|(_, given)| *given)
        {
            return refuse(
                key,
                "only the Sampling type takes it (a planner's goal states, margin, resolution and timing)",
            );
        }
        let kind = match family {
            Family::Sampling => return self.sampling(file),
            Family::Shooting => return self.shooting(file),
            Family::EndPose(kind) => {
                if let Some((key, _)) = self.trajectory_keys().iter().find(|(_, given)| *given) {
                    return refuse(
                        key,
                        "only time-indexed types (TimeIndexed, BoundedTimeIndexed, ConstrainedTimeIndexed) take it",
                    );
                }
                for (block, list) in
                    [("cost", &self.cost), ("equality", &self.equality), ("inequality", &self.inequality)]
                {
                    if let Some(i) = list.iter().position(|entry| !entry.schedule.is_empty()) {
                        return refuse(
                            &format!("{block}[{i}].schedule"),
                            "a schedule sets a task per step: only time-indexed types take it",
                        );
                    }
                }
                ProblemKind::EndPose(EndPoseConfig { kind, dt: self.dt.unwrap_or(DEFAULT_DT) })
            }
            Family::TimeIndexed(kind) => {
                if self.dt.is_some() {
                    return refuse(
                        "dt",
                        "a trajectory's time step is tau; dt is the policy loop's period (end-pose types)",
                    );
                }
                let Some(steps) = self.steps else {
                    return refuse("steps", &format!("{} needs steps: T, the states to solve for", kind.name()));
                };
                let defaults = TimeIndexedConfig::new(kind, steps);
                let velocity_limits = match self.velocity_limits.map(RawVelocityLimits::typed) {
                    None => defaults.velocity_limits.clone(),
                    Some(Ok(limits)) => limits,
                    Some(Err(word)) => {
                        return refuse(
                            "velocity_limits",
                            &format!("'{word}': give a number, one per joint, `urdf` (the default) or `none`"),
                        );
                    }
                };
                let initial = match self.initial.clone().map(RawInitial::typed) {
                    None => InitialTrajectory::Held,
                    Some(Ok(initial)) => initial,
                    Some(Err(why)) => return refuse("initial", &why),
                };
                ProblemKind::TimeIndexed(TimeIndexedConfig {
                    velocity_limits,
                    initial,
                    tau: self.tau.unwrap_or(defaults.tau),
                    transition_weight: self.transition_weight.unwrap_or(defaults.transition_weight),
                    acceleration_weight: self.acceleration_weight.unwrap_or(defaults.acceleration_weight),
                    ..defaults
                })
            }
        };
        let RawProblemConfig { cost, equality, inequality, history, .. } = self;
        Ok(ProblemConfig { kind, cost, equality, inequality, history })
    }

    /// The time-indexed types' own keys, with whether each is given.
    fn trajectory_keys(&self) -> [(&'static str, bool); 6] {
        [
            ("steps", self.steps.is_some()),
            ("tau", self.tau.is_some()),
            ("transition_weight", self.transition_weight.is_some()),
            ("acceleration_weight", self.acceleration_weight.is_some()),
            ("velocity_limits", self.velocity_limits.is_some()),
            ("initial", self.initial.is_some()),
        ]
    }

    /// The shooting type's own keys, with whether each is given.
    fn shooting_keys(&self) -> [(&'static str, bool); 14] {
        [
            ("integrator", self.integrator.is_some()),
            ("position_weight", self.position_weight.is_some()),
            ("velocity_weight", self.velocity_weight.is_some()),
            ("control_weight", self.control_weight.is_some()),
            ("terminal_position_weight", self.terminal_position_weight.is_some()),
            ("terminal_velocity_weight", self.terminal_velocity_weight.is_some()),
            ("control_limits", self.control_limits.is_some()),
            ("start_velocity", self.start_velocity.is_some()),
            ("damping", self.damping.is_some()),
            ("friction", self.friction.is_some()),
            ("friction_speed", self.friction_speed.is_some()),
            ("actuated", self.actuated.is_some()),
            ("state_bounds", self.state_bounds.is_some()),
            ("state_bound_weight", self.state_bound_weight.is_some()),
        ]
    }

    /// A `DynamicTimeIndexedShooting` block: steps, tau, the integrator, weights, limits and
    /// cost tasks; no constraints (yet), no other type's keys.
    fn shooting(self, file: &Path) -> Result<ProblemConfig, ConfigError> {
        let refuse = |key: &str, why: &str| Err(ConfigError::new(file, format!("problem.{key}"), why));
        let others = [
            ("equality", !self.equality.is_empty()),
            ("inequality", !self.inequality.is_empty()),
            ("dt", self.dt.is_some()),
            ("transition_weight", self.transition_weight.is_some()),
            ("acceleration_weight", self.acceleration_weight.is_some()),
            ("velocity_limits", self.velocity_limits.is_some()),
            ("initial", self.initial.is_some()),
            ("goal", self.goal.is_some()),
            ("goals", self.goals.is_some()),
            ("margin", self.margin.is_some()),
            ("resolution", self.resolution.is_some()),
            ("acceleration_limits", self.acceleration_limits.is_some()),
        ];
        if let Some((key, _)) = others.iter().find(|(_, given)| *given) {
            return refuse(
                key,
                "a DynamicTimeIndexedShooting problem takes steps, tau, integrator, the position, velocity and \
                 control weights (and terminal ones), control_limits, state_bounds, state_bound_weight, \
                 actuated, start_velocity, damping, friction, friction_speed and cost tasks",
            );
        }
        let Some(steps) = self.steps else {
            return refuse("steps", "DynamicTimeIndexedShooting needs steps: T, the nodes (controls) to solve for");
        };
        let integrator = match self.integrator.as_deref() {
            None | Some("semi_implicit_euler") => crate::shooting::Integrator::SemiImplicitEuler,
            Some("rk4") => crate::shooting::Integrator::RungeKutta4,
            Some(other) => {
                return refuse(
                    "integrator",
                    &format!("'{other}' is not an integrator: give semi_implicit_euler or rk4"),
                );
            }
        };
        let control_limits = match self.control_limits.map(RawVelocityLimits::typed) {
            None | Some(Ok(VelocityLimits::Model)) => ControlLimits::Model,
            Some(Ok(VelocityLimits::Off)) => ControlLimits::Off,
            Some(Ok(VelocityLimits::Given(values))) => ControlLimits::Symmetric(values),
            Some(Err(word)) => {
                return refuse(
                    "control_limits",
                    &format!("'{word}': give a number, one per joint, `urdf` (the default) or `none`"),
                );
            }
        };
        let joint_damping = match self.damping.as_deref() {
            None | Some("none") => false,
            Some("urdf") => true,
            Some(other) => {
                return refuse("damping", &format!("'{other}': give urdf (the URDF's <dynamics damping>) or none"));
            }
        };
        let joint_friction = match (self.friction.as_deref(), self.friction_speed) {
            (None | Some("none"), None) => None,
            (None | Some("none"), Some(_)) => {
                return refuse("friction_speed", "smooths the URDF's friction: give friction: urdf as well");
            }
            (Some("urdf"), speed) => Some(speed.unwrap_or(DEFAULT_FRICTION_SPEED)),
            (Some(other), _) => {
                return refuse(
                    "friction",
                    &format!("'{other}': give urdf (the URDF's <dynamics friction>, smoothed) or none"),
                );
            }
        };
        let (position_bounds, velocity_bounds) = match self.state_bounds {
            // Velocity bounds are asked for: a stiff penalty on them destabilised the Panda's
            // one-iteration MPC (0.1 mm tracking became 250 mm).
            None => (PositionBounds::Model, VelocityLimits::Off),
            Some(RawStateBounds::Word(word)) => {
                let both = (PositionBounds::Model, VelocityLimits::Model);
                let Some(bounds) = urdf_or_none(&word, both, (PositionBounds::Off, VelocityLimits::Off)) else {
                    return refuse(
                        "state_bounds",
                        &format!("'{word}': give urdf (the default), none, or {{position: .., velocity: ..}}"),
                    );
                };
                bounds
            }
            Some(RawStateBounds::Parts(parts)) => {
                let position = match parts.position {
                    None => PositionBounds::Model,
                    Some(RawPositionBounds::Pairs(pairs)) => PositionBounds::Given(pairs),
                    Some(RawPositionBounds::Word(word)) => {
                        let Some(bounds) = urdf_or_none(&word, PositionBounds::Model, PositionBounds::Off) else {
                            let why = format!("'{word}': give urdf, none or [lower, upper] per joint");
                            return refuse("state_bounds.position", &why);
                        };
                        bounds
                    }
                };
                let velocity = match parts.velocity.map(RawVelocityLimits::typed) {
                    None => VelocityLimits::Off,
                    Some(Ok(limits)) => limits,
                    Some(Err(word)) => {
                        let why = format!("'{word}': give urdf, none, a number or one per joint");
                        return refuse("state_bounds.velocity", &why);
                    }
                };
                (position, velocity)
            }
        };
        let all = |value: Option<PerJoint>, default: f64| value.unwrap_or(PerJoint::All(default));
        let kind = ProblemKind::Shooting(ShootingConfig {
            steps,
            tau: self.tau.unwrap_or(DEFAULT_SHOOTING_TAU),
            integrator,
            position_weight: all(self.position_weight, 0.0),
            velocity_weight: all(self.velocity_weight, DEFAULT_SHOOTING_VELOCITY_WEIGHT),
            control_weight: all(self.control_weight, DEFAULT_SHOOTING_CONTROL_WEIGHT),
            terminal_position_weight: all(self.terminal_position_weight, 0.0),
            terminal_velocity_weight: all(self.terminal_velocity_weight, DEFAULT_SHOOTING_TERMINAL_VELOCITY_WEIGHT),
            control_limits,
            start_velocity: self.start_velocity,
            joint_damping,
            joint_friction,
            actuated: self.actuated,
            position_bounds,
            velocity_bounds,
            state_bound_weight: self.state_bound_weight.unwrap_or(DEFAULT_STATE_BOUND_WEIGHT),
        });
        let RawProblemConfig { cost, history, .. } = self;
        Ok(ProblemConfig { kind, cost, equality: Vec::new(), inequality: Vec::new(), history })
    }

    /// A `Sampling` block: goal states, margin and resolution; no tasks, no other type's keys.
    fn sampling(self, file: &Path) -> Result<ProblemConfig, ConfigError> {
        let refuse = |key: &str, why: &str| Err(ConfigError::new(file, format!("problem.{key}"), why));
        let others = [
            ("cost", !self.cost.is_empty()),
            ("equality", !self.equality.is_empty()),
            ("inequality", !self.inequality.is_empty()),
            ("history", !self.history.is_empty()),
            ("dt", self.dt.is_some()),
        ];
        if let Some((key, _)) = others.iter().chain(&self.trajectory_keys()).find(|(_, given)| *given) {
            return refuse(
                key,
                "a Sampling problem takes goal (or goals), margin, resolution and acceleration_limits only",
            );
        }
        let goals = match (self.goal, self.goals) {
            (Some(goal), None) => vec![goal],
            (None, Some(goals)) if !goals.is_empty() => goals,
            (None, Some(_)) => return refuse("goals", "lists no goal state"),
            (Some(_), Some(_)) => return refuse("goals", "give goal (one state) or goals (several), not both"),
            (None, None) => return refuse("goal", "Sampling needs a goal state: goal: [..] (or goals: [[..], ..])"),
        };
        let margin = self.margin.unwrap_or(0.0);
        let resolution = self.resolution.unwrap_or(crate::sampling::DEFAULT_RESOLUTION);
        let acceleration_limits = self.acceleration_limits.unwrap_or(PerJoint::All(DEFAULT_ACCELERATION_LIMIT));
        let kind = ProblemKind::Sampling(SamplingConfig { goals, margin, resolution, acceleration_limits });
        Ok(ProblemConfig { kind, cost: Vec::new(), equality: Vec::new(), inequality: Vec::new(), history: Vec::new() })
    }
}

/// The defaults of the problem block, each in one place.
pub const DEFAULT_DT: f64 = 0.02;
pub const DEFAULT_TAU: f64 = 0.05;
pub const DEFAULT_TRANSITION_WEIGHT: f64 = 1.0;
pub const DEFAULT_ACCELERATION_WEIGHT: f64 = 0.0;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TaskConfig {
    /// Registered task-map name.
    pub map: String,
    /// Name for setting goals and weights at run time (default: the map name).
    #[serde(default)]
    pub name: Option<String>,
    /// Weight of a cost term (default 1; constraints ignore it).
    #[serde(default)]
    pub rho: Option<f64>,
    #[serde(default)]
    pub goal: Option<GoalConfig>,
    /// The map's own parameters.
    #[serde(default)]
    pub params: serde_yaml_ng::Value,
    /// Time-indexed problems: the task's weight, goal and activity per step.
    #[serde(default)]
    pub schedule: Vec<ScheduleEntry>,
    /// Shooting problems: a robust loss on the task's residual (L2 by default).
    #[serde(default)]
    pub loss: Option<crate::robust_loss::RobustLoss>,
    /// Set when another file (a scenario, a benchmark) adds this entry to a problem: errors
    /// about it then name that file and key, not the problem file.
    #[serde(skip)]
    pub origin: Option<EntryOrigin>,
}

/// The file and YAML key an injected entry was read from.
#[derive(Debug, Clone)]
pub struct EntryOrigin {
    pub file: PathBuf,
    pub key: String,
}

impl TaskConfig {
    /// The name goals and weights are set by: `name`, else the map's.
    pub fn task_name(&self) -> &str {
        self.name.as_deref().unwrap_or(&self.map)
    }

    /// The same entry, marked as read at `key` of `file`.
    pub fn injected_from(mut self, file: &Path, key: impl Into<String>) -> Self {
        self.origin = Some(EntryOrigin { file: file.to_path_buf(), key: key.into() });
        self
    }
}

/// A goal in YAML or JSON: a list of numbers, or a pose `{position, rpy | quaternion}`.
#[derive(Debug, Clone, Deserialize)]
#[serde(
    untagged,
    expecting = "a list of numbers or a pose {position: [x, y, z], rpy: [r, p, y] | quaternion: [x, y, z, w]}"
)]
pub enum GoalConfig {
    Values(Vec<f64>),
    Pose(PoseConfig),
}

impl GoalConfig {
    /// Calls `f` with the goal as a task map takes it; an error when the pose is bad.
    pub fn with_goal<R>(&self, f: impl FnOnce(oxotica_core::Goal<'_>) -> R) -> Result<R, String> {
        Ok(match self {
            GoalConfig::Values(values) => f(oxotica_core::Goal::Values(values)),
            GoalConfig::Pose(pose) => f(oxotica_core::Goal::Pose(&pose.to_isometry()?)),
        })
    }
}

/// A plugin named in a config: `{type: Name, params: {...}}` (the solver, a mode's shaper).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PluginConfig {
    /// Registered plugin name.
    #[serde(rename = "type")]
    pub kind: String,
    /// Its parameter block (absent: every key at its default).
    #[serde(default)]
    pub params: serde_yaml_ng::Value,
}

/// A plugin ([`Plugin`] of any kind: a solver, an input shaper) built by name from `type` and
/// `params`; an error's path is `type` or `params.<key>`, below the entry.
impl PluginConfig {
    pub fn new(kind: &str) -> Self {
        PluginConfig { kind: kind.into(), params: serde_yaml_ng::Value::Null }
    }

    /// Sets one parameter (`seed` from a command line), keeping the others; a `params` that is
    /// not a mapping is replaced by one (building it would have failed anyway).
    pub fn set_param(&mut self, key: &str, value: impl Into<serde_yaml_ng::Value>) {
        let mut params = match &self.params {
            serde_yaml_ng::Value::Mapping(m) => m.clone(),
            _ => Default::default(),
        };
        params.insert(key.into(), value.into());
        self.params = serde_yaml_ng::Value::Mapping(params);
    }

    /// Finds the plugin named by `type` and builds it from `params`.
    pub fn build<P: Plugin + inventory::Collect>(&self) -> Result<(&'static P, Box<P::Object>), ParamError> {
        let plugin = oxotica_core::plugin::find::<P>(&self.kind).map_err(|e| ParamError::at("type", e.message))?;
        let built =
            build_plugin(plugin, &self.params).map_err(|e| ParamError::at(join_path("params", &e.path), e.message))?;
        Ok((plugin, built))
    }
}

/// `prefix.path`, or `prefix` for an error about the whole block.
pub fn join_path(prefix: &str, path: &str) -> String {
    match (prefix.is_empty(), path.is_empty()) {
        (_, true) => prefix.to_string(),
        (true, false) => path.to_string(),
        (false, false) => format!("{prefix}.{path}"),
    }
}

/// Builds a plugin from a YAML parameter block (absent or `null`: every key at its default).
pub fn build_plugin<P: Plugin>(plugin: &P, params: &serde_yaml_ng::Value) -> Result<Box<P::Object>, ParamError> {
    plugin.build(&mut <dyn erased_serde::Deserializer>::erase(&*params_or_empty(params)))
}

/// A parameter block as plugins read it: an absent one (`params:` left out) is empty.
pub fn params_or_empty(params: &serde_yaml_ng::Value) -> std::borrow::Cow<'_, serde_yaml_ng::Value> {
    if params.is_null() {
        std::borrow::Cow::Owned(serde_yaml_ng::Value::Mapping(Default::default()))
    } else {
        std::borrow::Cow::Borrowed(params)
    }
}

/// A plugin's example parameter block as YAML.
pub fn example_value<P: Plugin>(plugin: &P) -> Result<serde_yaml_ng::Value, ParamError> {
    let not_yaml =
        |e: serde_yaml_ng::Error| ParamError::at("", format!("example params of {} are not YAML: {e}", plugin.name()));
    match plugin.example() {
        ExampleParams::Text(text) => serde_yaml_ng::from_str(text).map_err(not_yaml),
        ExampleParams::Defaults(defaults) => serde_yaml_ng::to_value(&*defaults()).map_err(not_yaml),
    }
}

/// Builds a plugin from its own example parameters.
pub fn build_example<P: Plugin>(plugin: &P) -> Result<Box<P::Object>, ParamError> {
    build_plugin(plugin, &example_value(plugin)?)
}

/// A plugin's example parameter block as YAML text.
pub fn example_text<P: Plugin>(plugin: &P) -> String {
    match plugin.example() {
        ExampleParams::Text(text) => text.to_string(),
        ExampleParams::Defaults(_) => match example_value(plugin) {
            Ok(value) => serde_yaml_ng::to_string(&value).unwrap_or_default(),
            Err(e) => e.to_string(),
        },
    }
}

impl Config {
    /// Parses configuration text; `file` names it in errors.
    pub fn from_str(text: &str, file: &Path) -> Result<Config, ConfigError> {
        let RawConfig { robot, scene, problem, solver } = parse_yaml(text, file)?;
        Ok(Config { robot, scene, problem: problem.typed(file)?, solver })
    }

    /// Reads and parses a configuration file.
    pub fn from_file(file: &Path) -> Result<Config, ConfigError> {
        Self::from_str(&read_text(file)?, file)
    }

    /// The names of every task (cost, equality and inequality), in file order.
    pub fn task_names(&self) -> impl Iterator<Item = &str> {
        let p = &self.problem;
        p.cost.iter().chain(&p.equality).chain(&p.inequality).map(TaskConfig::task_name)
    }

    /// The same config with solver `name` at its default settings (unchanged if it already
    /// names that solver).
    pub fn with_solver(mut self, name: &str) -> Config {
        if self.solver.kind != name {
            self.solver = PluginConfig::new(name);
        }
        self
    }
}

/// Parses YAML text into any config type; `file` names it in errors, with the YAML path.
pub fn parse_yaml<T: serde::de::DeserializeOwned>(text: &str, file: &Path) -> Result<T, ConfigError> {
    // A UTF-8 byte-order mark (editors on Windows write one) is not part of the document.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let document = serde_yaml_ng::Deserializer::from_str(text);
    serde_path_to_error::deserialize(document).map_err(|e| {
        let path = e.path().to_string();
        let path = if path == "." { String::new() } else { shorten_path(path) };
        ConfigError::new(file, path, e.into_inner().to_string())
    })
}

/// A YAML path of a deeply nested document, cut to its first levels: the error must stay
/// readable when the nesting is what is wrong.
fn shorten_path(path: String) -> String {
    const KEEP: usize = 120;
    if path.len() <= KEEP {
        return path;
    }
    let cut = (0..=KEEP).rev().find(|&i| path.is_char_boundary(i)).unwrap_or(0);
    let levels = path.matches(['.', '[']).count();
    format!("{}... ({levels} levels deep)", &path[..cut])
}

/// Reads and parses a YAML file into any config type (a problem, a scenario).
pub fn read_yaml<T: serde::de::DeserializeOwned>(file: &Path) -> Result<T, ConfigError> {
    parse_yaml(&read_text(file)?, file)
}

/// A config file's text; the error names the file.
pub fn read_text(file: &Path) -> Result<String, ConfigError> {
    oxotica_core::files::read_text(file).map_err(|e| ConfigError::new(file, "", format!("cannot read: {e}")))
}
