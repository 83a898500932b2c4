//! Builds a problem and its solver from a [`Config`]: the robot from its URDF, the scene
//! objects, every task map from the registry, the solver from the registry. Every error names
//! the file and the YAML path of the entry at fault.
//!
//! The built-in task maps are linked here, so a config finds them with no set-up call.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use oxotica_core::mesh::{self, Convexity};
use oxotica_core::package;
use oxotica_core::params::{positive, unit_vector};
use oxotica_core::{Geometry, Goal, MeshOptions, Robot, RobotModel, Scene, TaskMapPlugin};
use oxotica_solvers::{Planner, PlannerPlugin, ShootingSolver, ShootingSolverPlugin, Solver, SolverPlugin};

use crate::config::{
    Config, ConfigError, ControlLimits, EndPoseConfig, GoalConfig, InitialTrajectory, MeshPolicy, PositionBounds,
    ProblemKind, ScheduleEntry, ShapeConfig, ShootingConfig, TaskConfig, VelocityLimits, build_plugin, join_path,
};
use crate::end_pose::EndPoseProblem;
use crate::problem_core::TaskProblem;
use crate::sampling::{SamplingError, SamplingProblem};
use crate::schedule::{self, Picked};
use crate::shooting::{DynamicShootingProblem, ShootingSettings, StateBounds};
use crate::task_stack::{ProblemError, Task, TaskKind};
use crate::time_indexed::{TimeIndexedKind, TimeIndexedProblem, TrajectorySettings};

/// A problem of type `P` ready to solve, with the solver its config names.
pub struct ComposedProblem<P> {
    pub problem: P,
    pub solver: Box<dyn Solver>,
    pub solver_name: String,
    pub config: Config,
    pub file: PathBuf,
}

/// A sampling problem ready to plan, with the planner its config names (`solver:`).
pub struct ComposedSampling {
    pub problem: SamplingProblem,
    pub planner: Box<dyn Planner>,
    pub planner_name: String,
    pub config: Config,
    pub file: PathBuf,
}

/// A shooting problem ready to solve, with the shooting solver its config names.
pub struct ComposedShooting {
    pub problem: DynamicShootingProblem,
    pub solver: Box<dyn ShootingSolver>,
    pub solver_name: String,
    pub config: Config,
    pub file: PathBuf,
}

/// The problem a config describes, of whichever type it names, with its solver.
pub enum Composed {
    EndPose(Box<ComposedProblem<EndPoseProblem>>),
    TimeIndexed(Box<ComposedProblem<TimeIndexedProblem>>),
    Sampling(Box<ComposedSampling>),
    Shooting(Box<ComposedShooting>),
}

impl Composed {
    /// The end-pose problem; a trajectory config is refused, naming its type.
    pub fn end_pose(self) -> Result<ComposedProblem<EndPoseProblem>, ConfigError> {
        match self {
            Composed::EndPose(composed) => Ok(*composed),
            Composed::TimeIndexed(c) => Err(wrong_type(&c.file, c.problem.kind().name(), "a trajectory", "end-pose")),
            Composed::Sampling(c) => Err(wrong_type(&c.file, "Sampling", "a planning", "end-pose")),
            Composed::Shooting(c) => {
                Err(wrong_type(&c.file, "DynamicTimeIndexedShooting", "a dynamics (shooting)", "end-pose"))
            }
        }
    }

    /// The time-indexed problem; an end-pose config is refused, naming its type.
    pub fn time_indexed(self) -> Result<ComposedProblem<TimeIndexedProblem>, ConfigError> {
        match self {
            Composed::TimeIndexed(composed) => Ok(*composed),
            Composed::EndPose(c) => Err(wrong_type(&c.file, c.problem.kind().name(), "an end-pose", "trajectory")),
            Composed::Sampling(c) => Err(wrong_type(&c.file, "Sampling", "a planning", "trajectory")),
            Composed::Shooting(c) => {
                Err(wrong_type(&c.file, "DynamicTimeIndexedShooting", "a dynamics (shooting)", "trajectory"))
            }
        }
    }

    /// The sampling problem; another type is refused, naming it.
    pub fn sampling(self) -> Result<ComposedSampling, ConfigError> {
        match self {
            Composed::Sampling(composed) => Ok(*composed),
            Composed::EndPose(c) => Err(wrong_type(&c.file, c.problem.kind().name(), "an end-pose", "planning")),
            Composed::TimeIndexed(c) => Err(wrong_type(&c.file, c.problem.kind().name(), "a trajectory", "planning")),
            Composed::Shooting(c) => {
                Err(wrong_type(&c.file, "DynamicTimeIndexedShooting", "a dynamics (shooting)", "planning"))
            }
        }
    }

    /// The shooting problem; another type is refused, naming it.
    pub fn shooting(self) -> Result<ComposedShooting, ConfigError> {
        match self {
            Composed::Shooting(composed) => Ok(*composed),
            Composed::EndPose(c) => Err(wrong_type(&c.file, c.problem.kind().name(), "an end-pose", "shooting")),
            Composed::TimeIndexed(c) => Err(wrong_type(&c.file, c.problem.kind().name(), "a trajectory", "shooting")),
            Composed::Sampling(c) => Err(wrong_type(&c.file, "Sampling", "a planning", "shooting")),
        }
    }

    /// The file it was composed from.
    pub fn file(&self) -> &Path {
        match self {
            Composed::EndPose(c) => &c.file,
            Composed::TimeIndexed(c) => &c.file,
            Composed::Sampling(c) => &c.file,
            Composed::Shooting(c) => &c.file,
        }
    }
}

fn wrong_type(file: &Path, name: &str, is: &str, wanted: &str) -> ConfigError {
    ConfigError::new(
        file,
        "problem.type",
        format!(
            "{name} is {is} problem; this takes {wanted} problems (`oxotica solve` solves end-pose, trajectory and shooting problems, `oxotica plan` Sampling ones)"
        ),
    )
}

/// Loads a configuration file and builds the problem and solver it describes.
pub fn load(file: &Path) -> Result<Composed, ConfigError> {
    let config = Config::from_file(file)?;
    compose(config, file)
}

/// Builds the problem and solver of a parsed configuration found at `file` (paths in it are
/// relative to the file's folder).
pub fn compose(config: Config, file: &Path) -> Result<Composed, ConfigError> {
    oxotica_task_maps::link();
    let err = |path: &str, message: String| ConfigError::new(file, path, message);
    let folder = file.parent().unwrap_or(Path::new("."));

    // Robot.
    let r = &config.robot;
    let package_paths: Vec<PathBuf> = r.package_paths.iter().map(|p| folder.join(p)).collect();
    let locate =
        |key: &str, name: &str| package::resolve(name, file, &package_paths).map_err(|e| err(key, e.to_string()));
    let urdf = locate("robot.urdf", &r.urdf)?;
    let mut model = RobotModel::from_urdf_file(&urdf).map_err(|e| err("robot.urdf", e.to_string()))?;
    for (i, link) in r.decompose.iter().enumerate() {
        if model.link_index(link).is_none() {
            return Err(err(&format!("robot.decompose[{i}]"), format!("unknown link '{link}'")));
        }
    }
    if r.visual_meshes && r.meshes == MeshPolicy::Ignore {
        return Err(err("robot.visual_meshes", "needs the meshes loaded; `meshes: ignore` loads none".into()));
    }
    if r.meshes != MeshPolicy::Ignore {
        let convexity = if r.meshes == MeshPolicy::Decomposition { Convexity::Decomposition } else { Convexity::Hull };
        let options = MeshOptions {
            package_paths: package_paths.clone(),
            convexity,
            decompose: r.decompose.clone(),
            visuals: r.visual_meshes,
            limits: r.mesh_limits,
        };
        model = model.with_meshes(&urdf, &options).map_err(|e| err("robot.urdf", e.to_string()))?;
    }
    if let Some(srdf) = &r.srdf {
        model = model.with_srdf(&locate("robot.srdf", srdf)?).map_err(|e| err("robot.srdf", e.to_string()))?;
    }
    let mut robot = Robot::new(model);
    if let Some(joints) = &r.joints {
        robot = robot.with_controlled_joints(joints).map_err(|e| err("robot.joints", e.to_string()))?;
    }
    for (name, &value) in &r.held {
        robot = robot.with_held_value(name, value).map_err(|e| err(&format!("robot.held.{name}"), e.to_string()))?;
    }
    if let Some(base) = &r.base {
        robot = robot.with_base_pose(base.to_isometry().map_err(|e| err("robot.base", e))?);
    }
    let start = config.robot.start.clone().unwrap_or_else(|| vec![0.0; robot.dof()]);
    if let Some(i) = start.iter().position(|v| !v.is_finite()) {
        return Err(err(&format!("robot.start[{i}]"), "must be finite".into()));
    }
    let robot = Arc::new(robot);

    // Scene.
    let load_mesh = |name: &str, scale: [f64; 3], convex: Convexity| {
        let path = package::resolve(name, file, &package_paths).map_err(|e| format!("mesh: {e}"))?;
        let limits = &config.robot.mesh_limits;
        Ok(Geometry::Convex(mesh::convex_mesh(&path, scale.into(), convex, limits).map_err(|e| e.to_string())?))
    };
    let mut scene = Scene::new();
    for (i, object) in config.scene.iter().enumerate() {
        let at = |key: &str| format!("scene[{i}]{key}");
        let pose = object.pose.to_isometry().map_err(|e| err(&at(".pose"), e))?;
        let geometry = match &object.shape {
            None => None,
            Some(shape) => Some(geometry(shape, &load_mesh).map_err(|e| err(&at(".shape"), e))?),
        };
        scene.add(&object.name, pose, geometry, object.collides).map_err(|e| err(&at(".name"), e.to_string()))?;
    }

    // Problem type and its blocks.
    let p = &config.problem;
    if let ProblemKind::EndPose(EndPoseConfig { dt, .. }) = p.kind {
        positive("dt", dt).map_err(|e| err("problem.dt", format!("{} (a time step in seconds)", e.message)))?;
    }
    let mut tasks = Vec::new();
    // Where each task was read: this file's block and index, or an injected entry's origin.
    let mut origins: Vec<(&Path, String)> = Vec::new();
    for (key, kind, list) in [
        ("cost", TaskKind::Cost, &p.cost),
        ("equality", TaskKind::Equality, &p.equality),
        ("inequality", TaskKind::Inequality, &p.inequality),
    ] {
        for (i, entry) in list.iter().enumerate() {
            let (entry_file, at) = match &entry.origin {
                Some(origin) => (origin.file.as_path(), origin.key.clone()),
                None => (file, format!("problem.{key}[{i}]")),
            };
            if entry.loss.is_some() && !matches!(p.kind, ProblemKind::Shooting(_)) {
                return Err(ConfigError::new(
                    entry_file,
                    join_path(&at, "loss"),
                    format!("a robust loss is for DynamicTimeIndexedShooting costs; {} costs are L2", p.kind.name()),
                ));
            }
            tasks.push(build_task(entry, kind, entry_file, &at)?);
            origins.push((entry_file, at));
        }
    }
    let task_err = |index: usize, key: &str, message: String| {
        let (entry_file, at) = &origins[index];
        ConfigError::new(entry_file, join_path(at, key), message)
    };
    let problem_error = |e: ProblemError| match &e {
        ProblemError::DuplicateTask { index, .. } => task_err(*index, "name", e.to_string()),
        ProblemError::Setup { index, source, .. } => task_err(*index, "params", source.to_string()),
        ProblemError::Weight { index: Some(index), rho, .. } => {
            let what = if p.kind.is_time_indexed() { "a weight >= 0" } else { "a positive weight" };
            task_err(*index, "rho", format!("must be {what}, got {rho}"))
        }
        ProblemError::Start(what) => err("robot.start", what.clone()),
        ProblemError::RecentStates { index, .. } => task_err(*index, "map", e.to_string()),
        ProblemError::Constraints { .. } => {
            err(if p.equality.is_empty() { "problem.inequality" } else { "problem.equality" }, e.to_string())
        }
        ProblemError::NoTasks => {
            err("problem", "no tasks: give at least one entry in cost, equality or inequality".into())
        }
        ProblemError::Trajectory { key, why } => err(&format!("problem.{key}"), why.clone()),
        _ => err("problem", e.to_string()),
    };
    let check_history = |i: usize, point: &[f64; 3]| {
        if point.iter().all(|v| v.is_finite()) {
            Ok(nalgebra::Point3::from(*point))
        } else {
            Err(err(&format!("problem.history[{i}]"), "must be finite".into()))
        }
    };
    if let ProblemKind::Sampling(sampling) = &p.kind {
        // A planner, not a solver: the plugin kind the type takes.
        let (plugin, planner) =
            config.solver.build::<PlannerPlugin>().map_err(|e| err(&join_path("solver", &e.path), e.message))?;
        let (goals, margin, resolution) = (sampling.goals.clone(), sampling.margin, sampling.resolution);
        let acceleration = sampling.acceleration_limits.for_joints(robot.dof());
        let problem = SamplingProblem::new(robot, scene, start, goals, margin, resolution, acceleration)
            .map_err(|e: SamplingError| err(&e.key, e.why))?;
        let planner_name = plugin.name.to_string();
        let file = file.to_path_buf();
        return Ok(Composed::Sampling(Box::new(ComposedSampling { problem, planner, planner_name, config, file })));
    }
    if let ProblemKind::Shooting(shooting) = &p.kind {
        return compose_shooting(shooting, robot, scene, tasks, start, config.clone(), file, &origins)
            .map(|c| Composed::Shooting(Box::new(c)));
    }
    if ShootingSolverPlugin::find(&config.solver.kind).is_ok() {
        return Err(err(
            "solver.type",
            format!(
                "{} solves DynamicTimeIndexedShooting problems; this problem is {}: use one of {}",
                config.solver.kind,
                p.kind.name(),
                SolverPlugin::all().iter().map(|s| s.name).collect::<Vec<_>>().join(", ")
            ),
        ));
    }
    let (plugin, solver) =
        config.solver.build::<SolverPlugin>().map_err(|e| err(&join_path("solver", &e.path), e.message))?;
    let solver_name = plugin.name.to_string();
    let file = file.to_path_buf();
    match &p.kind {
        &ProblemKind::EndPose(EndPoseConfig { kind, dt }) => {
            let mut problem = EndPoseProblem::new(kind, robot, scene, tasks, start, dt).map_err(problem_error)?;
            for (i, point) in p.history.iter().enumerate() {
                problem.history_mut().log(check_history(i, point)?);
            }
            solver.supports(&problem).map_err(|e| err("solver.type", e.to_string()))?;
            Ok(Composed::EndPose(Box::new(ComposedProblem { problem, solver, solver_name, config, file })))
        }
        ProblemKind::Sampling(_) | ProblemKind::Shooting(_) => unreachable!("composed above"),
        ProblemKind::TimeIndexed(t) => {
            let (kind, n) = (t.kind, robot.dof());
            let initial = initial_waypoints(&t.initial, &start, &robot, &file, &package_paths)?;
            let settings = TrajectorySettings {
                initial,
                steps: t.steps,
                tau: t.tau,
                velocity_weight: t.transition_weight.for_joints(n),
                acceleration_weight: t.acceleration_weight.for_joints(n),
                velocity_limits: match &t.velocity_limits {
                    // Only a constrained trajectory has linear rows to put the URDF's limits in.
                    VelocityLimits::Model if kind == TimeIndexedKind::Constrained => {
                        Some(robot.velocity_limits()).filter(|v| v.iter().any(|l| l.is_finite()))
                    }
                    VelocityLimits::Model | VelocityLimits::Off => None,
                    VelocityLimits::Given(limits) => Some(limits.for_joints(n)),
                },
            };
            if settings.steps > MAX_STEPS {
                return Err(err("problem.steps", format!("{} steps: at most {MAX_STEPS}", settings.steps)));
            }
            let mut scene = scene;
            for (i, point) in p.history.iter().enumerate() {
                scene.history_mut().log(check_history(i, point)?);
            }
            let mut problem =
                TimeIndexedProblem::new(kind, robot, scene, tasks, start, settings).map_err(problem_error)?;
            apply_base_goals(&mut problem, &config, &origins)?;
            apply_schedules(&mut problem, &config, &origins)?;
            if let Some((task, step)) = problem.goal_gap() {
                let index = config.task_names().position(|name| name == task).expect("a task of the config");
                let (entry_file, at) = &origins[index];
                return Err(ConfigError::new(
                    entry_file,
                    join_path(at, "schedule"),
                    format!("step {step} has no goal: give the task a goal for the steps its schedule leaves out"),
                ));
            }
            solver.supports(&problem).map_err(|e| err("solver.type", e.to_string()))?;
            Ok(Composed::TimeIndexed(Box::new(ComposedProblem { problem, solver, solver_name, config, file })))
        }
    }
}

/// A `DynamicTimeIndexedShooting` problem and its shooting solver (FDDP, BoxFDDP).
#[allow(clippy::too_many_arguments)]
fn compose_shooting(
    shooting: &ShootingConfig,
    robot: Arc<Robot>,
    scene: Scene,
    tasks: Vec<Task>,
    start: Vec<f64>,
    config: Config,
    file: &Path,
    origins: &[(&Path, String)],
) -> Result<ComposedShooting, ConfigError> {
    let err = |path: &str, message: String| ConfigError::new(file, path, message);
    let n = robot.dof();
    if shooting.steps > MAX_STEPS {
        return Err(err("problem.steps", format!("{} steps: at most {MAX_STEPS}", shooting.steps)));
    }
    let names = robot.controlled_joint_names();
    let actuated: Vec<usize> = match &shooting.actuated {
        None => (0..n).collect(),
        Some(list) => {
            let mut picked = Vec::with_capacity(list.len());
            for (i, name) in list.iter().enumerate() {
                let at = format!("problem.actuated[{i}]");
                let Some(j) = names.iter().position(|c| c == name) else {
                    return Err(err(&at, format!("'{name}' is not a controlled joint; they are {}", names.join(", "))));
                };
                if picked.contains(&j) {
                    return Err(err(&at, format!("'{name}' is listed twice")));
                }
                picked.push(j);
            }
            if picked.is_empty() {
                return Err(err("problem.actuated", "lists no joint: a shooting problem needs a control".into()));
            }
            // `u` in state order, whatever order the list gave.
            picked.sort_unstable();
            picked
        }
    };
    let na = actuated.len();
    let sized = |key: &str, values: &crate::config::PerJoint, len: usize, what: &str| {
        let values = values.for_joints(len);
        match values.len() == len {
            true => Ok(values),
            false => Err(err(&format!("problem.{key}"), format!("{} values; the robot {what}", values.len()))),
        }
    };
    let per_joint =
        |key: &str, values: &crate::config::PerJoint| sized(key, values, n, &format!("controls {n} joints"));
    let per_actuated = |key: &str, values: &crate::config::PerJoint| {
        sized(
            key,
            values,
            na,
            &format!("actuates {na} joints ({})", actuated.iter().map(|&j| names[j]).collect::<Vec<_>>().join(", ")),
        )
    };
    let weights = |key: &str, values: &crate::config::PerJoint| {
        let values = if key == "control_weight" { per_actuated(key, values)? } else { per_joint(key, values)? };
        match values.iter().position(|w| !(w.is_finite() && *w >= 0.0)) {
            Some(i) => {
                Err(err(&format!("problem.{key}[{i}]"), format!("a weight must be finite and >= 0, got {}", values[i])))
            }
            None => Ok(values),
        }
    };
    let state = |position: &str, p, velocity: &str, v| -> Result<Vec<f64>, ConfigError> {
        Ok(weights(position, p)?.into_iter().chain(weights(velocity, v)?).collect())
    };
    let control_limits = match &shooting.control_limits {
        ControlLimits::Off => None,
        ControlLimits::Model => {
            let joints = robot.controlled_joints();
            let dynamics_limits: Vec<f64> =
                actuated.iter().map(|&a| robot.model().joints()[joints[a]].effort_limit()).collect();
            dynamics_limits
                .iter()
                .any(|l| l.is_finite())
                .then(|| (dynamics_limits.iter().map(|l| -l).collect(), dynamics_limits))
        }
        ControlLimits::Symmetric(values) => {
            let upper = per_actuated("control_limits", values)?;
            if let Some(i) = upper.iter().position(|l| l.is_nan() || *l < 0.0) {
                return Err(err(&format!("problem.control_limits[{i}]"), format!("must be >= 0, got {}", upper[i])));
            }
            Some((upper.iter().map(|l| -l).collect(), upper))
        }
    };
    let settings = ShootingSettings {
        steps: shooting.steps,
        tau: shooting.tau,
        integrator: shooting.integrator,
        state_weight: state(
            "position_weight",
            &shooting.position_weight,
            "velocity_weight",
            &shooting.velocity_weight,
        )?,
        control_weight: weights("control_weight", &shooting.control_weight)?,
        terminal_state_weight: state(
            "terminal_position_weight",
            &shooting.terminal_position_weight,
            "terminal_velocity_weight",
            &shooting.terminal_velocity_weight,
        )?,
        control_limits,
        start_velocity: shooting.start_velocity.clone().unwrap_or_else(|| vec![0.0; n]),
        joint_damping: shooting.joint_damping,
        joint_friction: shooting.joint_friction,
        state_bounds: state_bounds(shooting, &robot).map_err(|(key, why)| err(&format!("problem.{key}"), why))?,
        actuated,
    };
    let mut problem = DynamicShootingProblem::new(robot, scene, tasks, start, settings).map_err(|e| match &e {
        // The dynamics read the URDF's inertials: an error there is the URDF's.
        ProblemError::Trajectory { key, why } if key == "robot" => err("robot.urdf", why.clone()),
        ProblemError::Trajectory { key, why } => err(&format!("problem.{key}"), why.clone()),
        ProblemError::Start(what) => err("robot.start", what.clone()),
        ProblemError::Setup { index, source, .. } => {
            let (entry_file, at) = &origins[*index];
            ConfigError::new(entry_file, join_path(at, "params"), source.to_string())
        }
        _ => err("problem", e.to_string()),
    })?;
    for (entry, (entry_file, at)) in config.problem.cost.iter().zip(origins) {
        if let Some(loss) = entry.loss {
            // set_loss checks delta; its reason alone, under this entry's key.
            problem.set_loss(entry.task_name(), loss).map_err(|e| {
                let why = match e {
                    ProblemError::Trajectory { why, .. } => why,
                    other => other.to_string(),
                };
                ConfigError::new(entry_file, join_path(at, "loss"), why)
            })?;
        }
    }
    // Schedules: weights per node (step s of 1..=T is the node at x_s, `final` the terminal).
    for (entry, (entry_file, at)) in config.problem.cost.iter().zip(origins) {
        for (k, item) in entry.schedule.iter().enumerate() {
            let item_err = |key: &str, message: String| {
                ConfigError::new(entry_file, join_path(&format!("{at}.schedule[{k}]"), key), message)
            };
            if item.goal.is_some() || item.goal_to.is_some() || item.active.is_some() {
                return Err(item_err(
                    "",
                    "a shooting problem's schedule sets rho per node (goals per node are not supported)".into(),
                ));
            }
            let Some(rho) = item.rho else { return Err(item_err("rho", "sets nothing: give rho".into())) };
            let picked = schedule_steps(item, shooting.steps).map_err(|(key, why)| item_err(key, why))?;
            let nodes: Vec<usize> = match picked {
                Picked::Range { from, to } => (from..=to).collect(),
                Picked::List(list) => list,
            };
            for node in nodes {
                problem.set_weight_at(entry.task_name(), node, rho).map_err(|e| item_err("rho", e.to_string()))?;
            }
        }
    }
    let (plugin, solver) = match config.solver.build::<ShootingSolverPlugin>() {
        Ok(built) => built,
        Err(e) if SolverPlugin::find(&config.solver.kind).is_ok() => {
            return Err(err(
                "solver.type",
                format!(
                    "{} solves kinematic problems; DynamicTimeIndexedShooting takes one of {} ({})",
                    config.solver.kind,
                    ShootingSolverPlugin::all().iter().map(|s| s.name).collect::<Vec<_>>().join(", "),
                    e.message
                ),
            ));
        }
        Err(e) => return Err(err(&join_path("solver", &e.path), e.message)),
    };
    let solver_name = plugin.name.to_string();
    Ok(ComposedShooting { problem, solver, solver_name, config, file: file.to_path_buf() })
}

/// The state bounds a shooting config asks for (`None` when no joint has one); errors name
/// the key below `problem`.
fn state_bounds(shooting: &ShootingConfig, robot: &Robot) -> Result<Option<StateBounds>, (String, String)> {
    let n = robot.dof();
    let (mut lower, mut upper) = (vec![f64::NEG_INFINITY; 2 * n], vec![f64::INFINITY; 2 * n]);
    match &shooting.position_bounds {
        PositionBounds::Off => {}
        PositionBounds::Model => {
            let (lo, hi) = robot.position_limits();
            lower[..n].copy_from_slice(&lo);
            upper[..n].copy_from_slice(&hi);
        }
        PositionBounds::Given(pairs) => {
            if pairs.len() != n {
                let why = format!("{} pairs; give [lower, upper] for each of the {n} controlled joints", pairs.len());
                return Err(("state_bounds.position".into(), why));
            }
            for (i, [lo, hi]) in pairs.iter().enumerate() {
                (lower[i], upper[i]) = (*lo, *hi);
            }
        }
    }
    let velocity = match &shooting.velocity_bounds {
        VelocityLimits::Off => None,
        VelocityLimits::Model => Some(robot.velocity_limits()),
        VelocityLimits::Given(values) => Some(values.for_joints(n)),
    };
    if let Some(velocity) = velocity {
        if velocity.len() != n {
            let why = format!("{} values; give one number or one per controlled joint ({n})", velocity.len());
            return Err(("state_bounds.velocity".into(), why));
        }
        if let Some(i) = velocity.iter().position(|v| v.is_nan() || *v < 0.0) {
            return Err((format!("state_bounds.velocity[{i}]"), format!("must be >= 0, got {}", velocity[i])));
        }
        for (i, v) in velocity.iter().enumerate() {
            (lower[n + i], upper[n + i]) = (-v, *v);
        }
    }
    let weight = shooting.state_bound_weight;
    if !(weight.is_finite() && weight > 0.0) {
        return Err(("state_bound_weight".into(), format!("must be positive, got {weight}")));
    }
    let any = lower.iter().chain(&upper).any(|b| b.is_finite());
    Ok(any.then_some(StateBounds { lower, upper, weight }))
}

/// The waypoints `problem.initial` names (`None`: the start held), the start first.
fn initial_waypoints(
    initial: &InitialTrajectory,
    start: &[f64],
    robot: &Robot,
    file: &Path,
    package_paths: &[PathBuf],
) -> Result<Option<Vec<Vec<f64>>>, ConfigError> {
    let err = |key: &str, message: String| ConfigError::new(file, format!("problem.initial.{key}"), message);
    let locate =
        |key: &str, name: &str| package::resolve(name, file, package_paths).map_err(|e| err(key, e.to_string()));
    Ok(Some(match initial {
        InitialTrajectory::Held => return Ok(None),
        InitialTrajectory::Straight(goal) => vec![start.to_vec(), goal.clone()],
        InitialTrajectory::File(name) => {
            let path = locate("file", name)?;
            let text =
                oxotica_core::files::read_text(&path).map_err(|e| err("file", format!("'{}': {e}", path.display())))?;
            let mut rows =
                waypoints_csv(&text, robot).map_err(|e| err("file", format!("'{}': {e}", path.display())))?;
            // The solve starts at the start: the file's first state leads there.
            rows.insert(0, start.to_vec());
            rows
        }
        InitialTrajectory::Plan(name) => {
            let path = locate("plan", name)?;
            let mut planning = load(&path)?.sampling()?;
            if planning.problem.start() != start {
                return Err(err(
                    "plan",
                    format!("'{}' plans from another robot.start than this problem's", path.display()),
                ));
            }
            let goals = planning.problem.goals().to_vec();
            let plan = planning.planner.plan(&mut planning.problem, start, &goals);
            if plan.status != oxotica_solvers::PlanStatus::Solved {
                return Err(err("plan", format!("'{}': the planner ended {:?}", path.display(), plan.status)));
            }
            plan.path
        }
    }))
}

/// States from CSV text: a header (a first column of times or indices, then joint names, in
/// any order, every controlled joint among them), then one row of numbers per state.
fn waypoints_csv(text: &str, robot: &Robot) -> Result<Vec<Vec<f64>>, String> {
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<&str> = lines.next().ok_or("no header line")?.split(',').map(str::trim).collect();
    let columns: Vec<usize> = robot
        .controlled_joint_names()
        .iter()
        .map(|joint| {
            header
                .iter()
                .skip(1)
                .position(|h| h == joint)
                .map(|c| c + 1)
                .ok_or_else(|| format!("no column for joint '{joint}'"))
        })
        .collect::<Result<_, _>>()?;
    let rows: Vec<Vec<f64>> = lines
        .enumerate()
        .map(|(i, line)| {
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != header.len() {
                return Err(format!("line {}: {} values for {} columns", i + 2, cells.len(), header.len()));
            }
            columns
                .iter()
                .map(|&c| match cells[c].parse::<f64>() {
                    Ok(v) if v.is_finite() => Ok(v),
                    _ => Err(format!("line {}: '{}' is not a finite number", i + 2, cells[c])),
                })
                .collect()
        })
        .collect::<Result<_, _>>()?;
    if rows.is_empty() {
        return Err("no states".into());
    }
    Ok(rows)
}

/// The most steps a trajectory may have (a 7-joint arm's 70 000 states: some 100 MB of rows).
pub const MAX_STEPS: usize = 10_000;

/// The config's own goal of each task, at every step (the steps a schedule gives no goal).
fn apply_base_goals(
    problem: &mut TimeIndexedProblem,
    config: &Config,
    origins: &[(&Path, String)],
) -> Result<(), ConfigError> {
    let p = &config.problem;
    for (entry, (entry_file, at)) in p.cost.iter().chain(&p.equality).chain(&p.inequality).zip(origins) {
        let err = |message: String| ConfigError::new(entry_file, join_path(at, "goal"), message);
        if let Some(goal) = &entry.goal {
            goal.with_goal(|goal| problem.set_goal(entry.task_name(), goal))
                .map_err(err)?
                .map_err(|e| err(e.to_string()))?;
        }
    }
    Ok(())
}

/// Applies every task's schedule as if in order, each step set once ([`schedule::resolve`]);
/// errors name the entry (`problem.cost[1].schedule[0].to`).
fn apply_schedules(
    problem: &mut TimeIndexedProblem,
    config: &Config,
    origins: &[(&Path, String)],
) -> Result<(), ConfigError> {
    let p = &config.problem;
    let steps = problem.steps();
    let entries = p.cost.iter().map(|e| (e, TaskKind::Cost)).chain(p.equality.iter().map(|e| (e, TaskKind::Equality)));
    let entries = entries.chain(p.inequality.iter().map(|e| (e, TaskKind::Inequality)));
    for ((entry, kind), (entry_file, at)) in entries.zip(origins) {
        let name = entry.task_name();
        let err = |k: usize, key: &str, message: String| {
            ConfigError::new(entry_file, join_path(&format!("{at}.schedule[{k}]"), key), message)
        };
        // Each item checked in order, its goals converted once; then each field resolved.
        let mut picks = Vec::with_capacity(entry.schedule.len());
        let (mut rho, mut goals, mut active) = (Vec::new(), Vec::new(), Vec::new());
        for (k, item) in entry.schedule.iter().enumerate() {
            let picked = schedule_steps(item, steps).map_err(|(key, why)| err(k, key, why))?;
            if item.rho.is_none() && item.goal.is_none() && item.goal_to.is_none() && item.active.is_none() {
                return Err(err(k, "", "sets nothing at its steps: give rho, goal (with goal_to) or active".into()));
            }
            if let Some(value) = item.rho {
                if kind != TaskKind::Cost {
                    return Err(err(
                        k,
                        "rho",
                        "a constraint has no weight; use active: false to leave steps out".into(),
                    ));
                }
                if !(value.is_finite() && value >= 0.0) {
                    return Err(err(k, "rho", format!("must be >= 0 and finite, got {value}")));
                }
                rho.push((k, value));
            }
            let first = picked.first();
            if let Some(end) = &item.goal_to {
                let Some(GoalConfig::Values(begin)) = &item.goal else {
                    return Err(err(k, "goal_to", "needs goal: a list of numbers to move from".into()));
                };
                if begin.len() != end.len() {
                    return Err(err(k, "goal_to", format!("{} values; goal has {}", end.len(), begin.len())));
                }
                for ends in [begin, end] {
                    problem
                        .set_goal_at(name, first, Goal::Values(ends))
                        .map_err(|e| err(k, "goal_to", e.to_string()))?;
                }
                goals.push((k, ScheduledGoal::Along { begin: begin.clone(), end: end.clone() }));
            } else if let Some(goal) = &item.goal {
                let goal = match goal {
                    GoalConfig::Values(values) => ScheduledGoal::Values(values.clone()),
                    GoalConfig::Pose(pose) => ScheduledGoal::Pose(pose.to_isometry().map_err(|e| err(k, "goal", e))?),
                };
                problem.set_goal_at(name, first, goal.at(0, 1).as_goal()).map_err(|e| err(k, "goal", e.to_string()))?;
                goals.push((k, goal));
            }
            if let Some(value) = item.active {
                active.push((k, value));
            }
            picks.push(picked);
        }
        schedule::resolve(steps, &picks_of(&picks, &rho), |c, t, _| {
            problem.set_rho_at(name, t, rho[c].1).map_err(|e| err(rho[c].0, "rho", e.to_string()))
        })?;
        schedule::resolve(steps, &picks_of(&picks, &goals), |c, t, position| {
            let (k, goal) = &goals[c];
            let goal = goal.at(position, picks[*k].len());
            problem.set_goal_at(name, t, goal.as_goal()).map_err(|e| err(*k, "goal", e.to_string()))
        })?;
        schedule::resolve(steps, &picks_of(&picks, &active), |c, t, _| {
            problem.set_active_at(name, t, active[c].1).map_err(|e| err(active[c].0, "active", e.to_string()))
        })?;
    }
    Ok(())
}

/// The steps of the items (`(item, value)`) that set one field.
fn picks_of<'a, T>(picks: &'a [Picked], claims: &[(usize, T)]) -> Vec<&'a Picked> {
    claims.iter().map(|(k, _)| &picks[*k]).collect()
}

/// A schedule entry's goal as given: fixed, or moving from `begin` to `end` over its steps.
enum ScheduledGoal {
    Values(Vec<f64>),
    Pose(nalgebra::Isometry3<f64>),
    Along { begin: Vec<f64>, end: Vec<f64> },
}

/// A goal at one step, ready to set.
enum GoalAt<'a> {
    Values(std::borrow::Cow<'a, [f64]>),
    Pose(&'a nalgebra::Isometry3<f64>),
}

impl GoalAt<'_> {
    fn as_goal(&self) -> Goal<'_> {
        match self {
            GoalAt::Values(values) => Goal::Values(values),
            GoalAt::Pose(pose) => Goal::Pose(pose),
        }
    }
}

impl ScheduledGoal {
    /// The goal at the `position`-th of `count` picked steps (`goal_to`: evenly from `begin`
    /// at the first to `end` at the last; one step alone takes `end`).
    fn at(&self, position: usize, count: usize) -> GoalAt<'_> {
        match self {
            ScheduledGoal::Values(values) => GoalAt::Values(values.as_slice().into()),
            ScheduledGoal::Pose(pose) => GoalAt::Pose(pose),
            ScheduledGoal::Along { begin, end } => {
                let f = if count > 1 { position as f64 / (count - 1) as f64 } else { 1.0 };
                GoalAt::Values(begin.iter().zip(end).map(|(a, b)| a + f * (b - a)).collect::<Vec<_>>().into())
            }
        }
    }
}

/// The steps (`1..=steps`) a schedule entry picks, or the key at fault and why.
fn schedule_steps(item: &ScheduleEntry, steps: usize) -> Result<Picked, (&'static str, String)> {
    let ranged = item.from.is_some() || item.to.is_some();
    let ways = [item.steps.is_some(), ranged, item.last].iter().filter(|&&w| w).count();
    if ways != 1 {
        return Err(("", "pick the steps one way: steps: [..], from/to, or final: true".into()));
    }
    let check = |key: &'static str, t: usize| {
        if (1..=steps).contains(&t) {
            Ok(t)
        } else {
            Err((key, format!("step {t} is outside the trajectory's 1 to {steps}")))
        }
    };
    if let Some(list) = &item.steps {
        if list.is_empty() {
            return Err(("steps", "lists no step".into()));
        }
        return list.iter().map(|&t| check("steps", t)).collect::<Result<_, _>>().map(Picked::List);
    }
    if item.last {
        return Ok(Picked::Range { from: steps, to: steps });
    }
    let from = check("from", item.from.unwrap_or(1))?;
    let to = check("to", item.to.unwrap_or(steps))?;
    if from > to {
        return Err(("to", format!("{to} is before from ({from})")));
    }
    Ok(Picked::Range { from, to })
}

/// Checks a task entry that another file (a scenario) adds to a problem: its map exists and
/// takes its parameters and goal. Errors name `file` and the key below `at`.
pub fn check_task(entry: &TaskConfig, file: &Path, at: &str) -> Result<(), ConfigError> {
    build_task(entry, TaskKind::Cost, file, at).map(drop)
}

/// Builds the map of the entry at YAML path `at` and sets its goal; errors name the key below
/// the entry (`problem.cost[2].params.frame`). The map is set up by the problem.
fn build_task(entry: &TaskConfig, kind: TaskKind, file: &Path, at: &str) -> Result<Task, ConfigError> {
    let err = |key: &str, message: String| ConfigError::new(file, join_path(at, key), message);
    let params_error = |e: oxotica_core::ParamError| err(&join_path("params", &e.path), e.message);
    // Link-time and run-time maps (a Python class) alike: one registry.
    let plugin = TaskMapPlugin::find(&entry.map).map_err(|e| err("map", e.message))?;
    let (map_name, mut map) = (plugin.name.to_string(), build_plugin(plugin, &entry.params).map_err(params_error)?);
    if let Some(goal) = &entry.goal {
        // One way to give a task its goal: here, or in the map's parameters, not both.
        if let Some(key) = map.goal_param() {
            let why = format!("the goal is given twice: here and as params.{key}; give it once");
            return Err(err("goal", why));
        }
        goal.with_goal(|goal| map.set_goal(goal))
            .map_err(|e| err("goal", e))?
            .map_err(|e| err("goal", e.to_string()))?;
    }
    Ok(Task::new(entry.task_name(), &map_name, kind, entry.rho.unwrap_or(1.0), map))
}

/// A mesh file's convex shape, from its name, scale and convexity.
type MeshLoader<'a> = &'a dyn Fn(&str, [f64; 3], Convexity) -> Result<Geometry, String>;

fn geometry(shape: &ShapeConfig, load_mesh: MeshLoader) -> Result<Geometry, String> {
    let geometry = match *shape {
        ShapeConfig::Box { size } => Geometry::Box { size: size.into() },
        ShapeConfig::Sphere { radius } => Geometry::Sphere { radius },
        ShapeConfig::Cylinder { radius, length } => Geometry::Cylinder { radius, length },
        ShapeConfig::Capsule { radius, length } => Geometry::Capsule { radius, length },
        ShapeConfig::Mesh { ref file, scale, convex } => {
            Geometry::Mesh { filename: file.clone(), scale: scale.into() }.check()?;
            load_mesh(file, scale, convex)?
        }
        ShapeConfig::Plane { normal } => Geometry::HalfSpace {
            normal: unit_vector("normal", normal).map_err(|e| format!("plane normal {}", e.message))?,
        },
    };
    geometry.check()?;
    Ok(geometry)
}
