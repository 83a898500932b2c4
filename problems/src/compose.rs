//! Builds a problem and its solver from a [`Config`]: the robot from its URDF, the scene
//! objects, every task map from the registry, the solver from the registry. Every error names
//! the file and the YAML path of the entry at fault.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use oxotica_core::task_map::task_map_plugin;
use oxotica_core::{Geometry, Goal, Kinematics, ParamError, Robot, Scene};
use oxotica_solvers::{Solver, solver_plugin};

use crate::config::{Config, ConfigError, GoalConfig, ProblemType, ShapeConfig, TaskConfig};
use crate::end_pose::{EndPoseProblem, Task, TaskKind};

/// A problem ready to solve, with the solver its config names.
pub struct Composed {
    pub problem: EndPoseProblem,
    pub solver: Box<dyn Solver>,
    pub solver_name: String,
    pub config: Config,
    pub file: PathBuf,
}

/// Loads a configuration file and builds everything it describes.
pub fn load(file: &Path) -> Result<Composed, ConfigError> {
    let config = Config::from_file(file)?;
    compose(config, file)
}

/// Builds the problem and solver of a parsed configuration found at `file` (paths in it are
/// relative to the file's folder).
pub fn compose(config: Config, file: &Path) -> Result<Composed, ConfigError> {
    let err = |path: &str, message: String| ConfigError::new(file, path, message);
    let folder = file.parent().unwrap_or(Path::new("."));

    // Robot.
    let urdf = folder.join(&config.robot.urdf);
    let mut robot = Robot::from_urdf_file(&urdf).map_err(|e| err("robot.urdf", e.to_string()))?;
    if let Some(joints) = &config.robot.joints {
        robot = robot.with_controlled_joints(joints).map_err(|e| err("robot.joints", e.to_string()))?;
    }
    for (name, &value) in &config.robot.held {
        robot = robot.with_held_value(name, value).map_err(|e| err(&format!("robot.held.{name}"), e.to_string()))?;
    }
    if let Some(base) = &config.robot.base {
        robot = robot.with_base_pose(base.to_isometry().map_err(|e| err("robot.base", e))?);
    }
    let start = match &config.robot.start {
        Some(start) => {
            if start.len() != robot.dof() {
                return Err(err(
                    "robot.start",
                    format!(
                        "{} values given, the robot controls {} joints ({})",
                        start.len(),
                        robot.dof(),
                        robot.controlled_joint_names().join(", ")
                    ),
                ));
            }
            if let Some(i) = start.iter().position(|v| !v.is_finite()) {
                return Err(err(&format!("robot.start[{i}]"), "must be finite".into()));
            }
            start.clone()
        }
        None => vec![0.0; robot.dof()],
    };
    let robot = Arc::new(robot);

    // Scene.
    let mut scene = Scene::new();
    for (i, object) in config.scene.iter().enumerate() {
        let at = |key: &str| format!("scene[{i}]{key}");
        let pose = object.pose.to_isometry().map_err(|e| err(&at(".pose"), e))?;
        let geometry = match &object.shape {
            None => None,
            Some(shape) => Some(geometry(shape).map_err(|e| err(&at(".shape"), e))?),
        };
        scene.add(&object.name, pose, geometry, object.collides).map_err(|e| err(&at(".name"), e.to_string()))?;
    }

    // Problem type and its blocks.
    let p = &config.problem;
    if !(p.dt.is_finite() && p.dt > 0.0) {
        return Err(err("problem.dt", format!("must be a positive time step in seconds, got {}", p.dt)));
    }
    if p.kind != ProblemType::EndPose {
        for (key, list) in [("equality", &p.equality), ("inequality", &p.inequality)] {
            if !list.is_empty() {
                return Err(err(
                    &format!("problem.{key}"),
                    format!("{:?} takes no constraints; use type EndPose", p.kind),
                ));
            }
        }
    }
    if p.cost.is_empty() && p.equality.is_empty() && p.inequality.is_empty() {
        return Err(err("problem", "no tasks: give at least one entry in cost, equality or inequality".into()));
    }
    let mut kinematics = Kinematics::new(robot.clone());
    let mut tasks = Vec::new();
    for (key, kind, list) in [
        ("cost", TaskKind::Cost, &p.cost),
        ("equality", TaskKind::Equality, &p.equality),
        ("inequality", TaskKind::Inequality, &p.inequality),
    ] {
        for (i, entry) in list.iter().enumerate() {
            let at = format!("problem.{key}[{i}]");
            let task = build_task(entry, kind, &mut kinematics, &scene)
                .map_err(|(sub, message)| err(&format!("{at}{sub}"), message))?;
            if tasks.iter().any(|t: &Task| t.name == task.name) {
                return Err(err(
                    &format!("{at}.name"),
                    format!("task name '{}' is used twice; give each task its own name", task.name),
                ));
            }
            tasks.push(task);
        }
    }
    let mut problem = EndPoseProblem::new(p.kind, kinematics, scene, tasks, start, p.dt);
    for (i, point) in p.history.iter().enumerate() {
        if !point.iter().all(|v| v.is_finite()) {
            return Err(err(&format!("problem.history[{i}]"), "must be finite".into()));
        }
        problem.history_mut().log(nalgebra::Point3::from(*point));
    }

    // Solver.
    let plugin = solver_plugin(&config.solver.kind).map_err(|e| err("solver.type", e.to_string()))?;
    let solver =
        (plugin.build)(&config.solver.params).map_err(|e| err(&param_path("solver.params", &e), e.message.clone()))?;
    solver.supports(&problem).map_err(|e| err("solver.type", e.to_string()))?;
    Ok(Composed { problem, solver, solver_name: plugin.name.to_string(), config, file: file.to_path_buf() })
}

/// `prefix.path` for a plugin's parameter error.
fn param_path(prefix: &str, e: &ParamError) -> String {
    if e.path.is_empty() { prefix.to_string() } else { format!("{prefix}.{}", e.path) }
}

/// Builds one task; errors carry the path below the entry (`.params.frame`) and the message.
fn build_task(
    entry: &TaskConfig,
    kind: TaskKind,
    kinematics: &mut Kinematics,
    scene: &Scene,
) -> Result<Task, (String, String)> {
    let plugin = task_map_plugin(&entry.map).map_err(|e| (".map".to_string(), e.message))?;
    let mut map = (plugin.build)(&entry.params).map_err(|e| (param_path(".params", &e), e.message.clone()))?;
    map.setup(kinematics, scene).map_err(|e| (".params".to_string(), e.to_string()))?;
    if let Some(goal) = &entry.goal {
        let isometry;
        let goal = match goal {
            GoalConfig::Values(values) => Goal::Values(values),
            GoalConfig::Pose(pose) => {
                isometry = pose.to_isometry().map_err(|e| (".goal".to_string(), e))?;
                Goal::Pose(&isometry)
            }
        };
        map.set_goal(goal).map_err(|e| (".goal".to_string(), e.to_string()))?;
    }
    let rho = entry.rho.unwrap_or(1.0);
    if !(rho.is_finite() && rho > 0.0) {
        return Err((".rho".to_string(), format!("must be a positive weight, got {rho}")));
    }
    Ok(Task {
        name: entry.name.clone().unwrap_or_else(|| entry.map.clone()),
        map_name: plugin.name.to_string(),
        kind,
        rho,
        map,
    })
}

fn geometry(shape: &ShapeConfig) -> Result<Geometry, String> {
    let positive = |name: &str, v: f64| {
        if v.is_finite() && v > 0.0 { Ok(v) } else { Err(format!("{name} must be positive, got {v}")) }
    };
    Ok(match *shape {
        ShapeConfig::Box { size } => {
            for v in size {
                positive("box size", v)?;
            }
            Geometry::Box { size: size.into() }
        }
        ShapeConfig::Sphere { radius } => Geometry::Sphere { radius: positive("radius", radius)? },
        ShapeConfig::Cylinder { radius, length } => {
            Geometry::Cylinder { radius: positive("radius", radius)?, length: positive("length", length)? }
        }
        ShapeConfig::Capsule { radius, length } => {
            Geometry::Capsule { radius: positive("radius", radius)?, length: positive("length", length)? }
        }
        ShapeConfig::Plane { normal } => {
            let n = nalgebra::Vector3::from(normal);
            if !n.iter().all(|v| v.is_finite()) || n.norm() < 1e-9 {
                return Err("plane normal must be a finite non-zero vector".into());
            }
            Geometry::HalfSpace { normal: n.normalize() }
        }
    })
}
