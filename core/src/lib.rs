//! oxotica-core: the robot model from URDF and its kinematics with analytic Jacobians, the
//! scene (objects and the environment history `e_{0:t}` as plain data), the parry3d collision
//! boundary, the [`TaskMap`] contract, the one plugin mechanism every kind uses
//! ([`plugin`]), and the finite-difference Jacobian suite ([`testing`]).
//!
//! It depends on no other oxotica crate and on no file format beyond URDF: plugin parameters
//! arrive through serde (any format), never as YAML values. Problems, solvers, shared autonomy
//! and command-line code live in the crates above it.
//!
//! ```no_run
//! use std::sync::Arc;
//! use oxotica_core::{FrameRequest, Kinematics, Robot};
//! let robot = Arc::new(Robot::from_urdf_file("configs/robots/kuka_lwr.urdf")?);
//! let mut kin = Kinematics::new(robot.clone());
//! let tip = kin.add_frame(FrameRequest::link("lwr_flange"))?;
//! kin.update(&[0.0; 7])?;
//! let mut jac = nalgebra::Matrix6xX::zeros(robot.dof());
//! kin.jacobian(tip, &mut jac);
//! println!("{}", kin.pose(tip).translation.vector);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod collision;
pub mod dense;
pub mod dynamics;
pub mod error;
pub mod files;
pub mod kinematics;
pub mod mesh;
pub mod package;
pub mod params;
pub mod plugin;
pub mod robot;
pub mod scene;
pub mod task_map;
pub mod testing;
mod urdf_scan;

pub use dynamics::{Dynamics, DynamicsError};
pub use error::{KinematicsError, ModelError, ParamError};
pub use kinematics::{FrameId, FrameRequest, Kinematics};
pub use plugin::{ExampleParams, FromParams, Plugin};
pub use robot::{
    CollisionShape, Geometry, Inertial, Joint, JointDrive, JointKind, Link, MeshOptions, Mimic, Robot, RobotModel,
    VisualShape,
};
pub use scene::{EnvironmentHistory, ObjectId, Scene, SceneError, SceneObject};
pub use task_map::{EvalContext, Goal, GoalError, RecentStates, TaskMap, TaskMapError, TaskMapPlugin};

/// Re-exported so that plugin crates register with the same `inventory` as the registry.
pub use inventory;
