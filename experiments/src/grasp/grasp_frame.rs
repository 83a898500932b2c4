//! The task space of grasping, the grasp frame's world position, and the yaw of a top-down grasp.

use nalgebra::{Point3, UnitQuaternion, Vector3};
use oxotica_autonomy::TaskSpace;
use oxotica_core::{FrameId, FrameRequest, Kinematics, KinematicsError};
use oxotica_problems::TaskProblem;

/// The grasp frame's position as the task space.
pub struct GraspPoint {
    frame_name: String,
    frame: Option<FrameId>,
}

impl GraspPoint {
    pub fn new(frame: &str) -> Self {
        GraspPoint { frame_name: frame.into(), frame: None }
    }
}

impl TaskSpace for GraspPoint {
    fn dim(&self) -> usize {
        3
    }
    fn setup(&mut self, problem: &mut dyn TaskProblem) -> Result<(), KinematicsError> {
        self.frame = Some(problem.add_frame(FrameRequest::link(&self.frame_name))?);
        Ok(())
    }
    fn phi(&self, kinematics: &Kinematics, out: &mut [f64]) -> bool {
        out.copy_from_slice(kinematics.pose(self.frame.expect("set up")).translation.vector.as_slice());
        true
    }
    fn task_to_world(&self, p: &[f64]) -> Point3<f64> {
        Point3::new(p[0], p[1], p[2])
    }
    fn world_to_task(&self, p: &Point3<f64>, out: &mut [f64]) {
        out.copy_from_slice(p.coords.as_slice());
    }
}

/// The grasp orientation for a yaw: approach axis (+z of the grasp frame) pointing down.
pub fn grasp_rotation(yaw: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(0.0, 0.0, yaw) * UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0)
}

/// The yaw of a grasp-frame rotation whose approach axis points down.
pub fn yaw_of(rotation: &UnitQuaternion<f64>) -> f64 {
    let x = rotation * Vector3::x();
    x.y.atan2(x.x)
}

/// Smallest angle between two yaws, modulo the object's symmetry (pi/2 for a box seen from
/// the top: the fingers may straddle either pair of faces; any yaw for a cylinder).
pub fn yaw_error(a: f64, b: f64, symmetric: bool) -> f64 {
    if symmetric {
        return 0.0;
    }
    let period = std::f64::consts::FRAC_PI_2;
    let d = (a - b).rem_euclid(period);
    d.min(period - d)
}

/// The yaw nearest to `from` among `yaw + k pi/2`.
pub fn nearest_grasp_yaw(from: f64, yaw: f64) -> f64 {
    let period = std::f64::consts::FRAC_PI_2;
    yaw + ((from - yaw) / period).round() * period
}
