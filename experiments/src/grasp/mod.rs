//! The grasping scenario (paper Sec. V-A, VI-A): an operator clears five objects from a table
//! into a bin, in a colour order only they know, past posts standing between the objects.
//!
//! Task space: the grasp frame's world position. The operator commands end-effector velocities
//! (50 Hz); the input is the point `phi_t + v_t dt`, so `Direct` gives `u_t = alpha_H v_t dt`.
//! * `direct`: the operator alone keeps clear of the posts (slowing down near them, rising to a
//!   transit height before crossing) and turns the gripper to each object's grasp angle
//!   (at a limited rate) before descending.
//! * `modulation`: the same operator heads straight for the waypoints; the shaper repels the
//!   target point from the closest points of the posts and the other objects (eq. 3 with
//!   `beta < 0`, from parry distances), intent prediction sets the orientation goal to the
//!   closest object's grasp orientation (paper eq. 8), and a CollisionDistance cost keeps the
//!   arm's links clear (null-space motion).
//!
//! An object attaches when the grasp frame is within `tolerance` of its grasp pose, moves with
//! the gripper, and is released (and leaves the scene) over the bin. A trial ends when every
//! object is in the bin or at the time limit.

mod config;
mod grasp_frame;
mod hooks;
mod metrics;
mod objects;
mod operator;
mod run;
mod view;

pub use config::{BinConfig, GraspConfig, GraspModeConfig, ObjectConfig, OperatorConfig, ToleranceConfig};
pub use grasp_frame::{GraspPoint, grasp_rotation, nearest_grasp_yaw, yaw_error, yaw_of};
pub use hooks::Hooks;
pub use metrics::{ModeSummary, Trial, summarise, table};
pub use objects::{GraspState, TrackedObject};
pub use operator::{Commands, Operator, commands_csv, read_commands};
pub use run::{GraspScenario, run};
