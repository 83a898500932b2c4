//! EffOri (paper eq. 8): orientation error of a frame against its goal orientation.
//!
//! `phi = log(R*^T R(x))` (3 rows, rad): the rotation vector taking the goal orientation `R*`
//! to the frame's `R`, in the goal's axes. Its exact Jacobian is
//! `J = J_l^-1(phi) R*^T J_w`, with `J_l^-1` the inverse left Jacobian of SO(3) and `J_w` the
//! frame's angular Jacobian (see `common::rotation_residual`). Singular where the error angle
//! is pi (the logarithm jumps); those states are declared non-differentiable. Goal: an
//! orientation (a pose, or a quaternion `[x, y, z, w]`).

use nalgebra::{DMatrixViewMut, UnitQuaternion, Vector3};
use oxotica_core::task_map::set_row;
use oxotica_core::{
    EvalContext, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{FrameRef, LOG_SINGULARITY_MARGIN, finite, rotation_residual};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EffOriParams {
    pub frame: String,
    #[serde(default)]
    pub relative_to: Option<String>,
    /// Initial goal orientation as roll, pitch, yaw (rad, fixed axes as in URDF).
    #[serde(default)]
    pub target_rpy: Option<[f64; 3]>,
}

pub struct EffOri {
    frame: FrameRef,
    target: UnitQuaternion<f64>,
    /// Whether the params gave the target orientation.
    target_given: bool,
}

impl EffOri {
    pub(crate) fn new(frame: FrameRef, target: UnitQuaternion<f64>) -> Self {
        EffOri { frame, target, target_given: false }
    }
}

/// `UnitQuaternion` from a `[roll, pitch, yaw]` parameter (rad, fixed axes as in URDF).
pub(crate) fn rpy_param(path: &str, rpy: Option<[f64; 3]>) -> Result<UnitQuaternion<f64>, ParamError> {
    let [r, p, y] = rpy.unwrap_or([0.0; 3]);
    finite(path, &[r, p, y])?;
    Ok(UnitQuaternion::from_euler_angles(r, p, y))
}

impl FromParams for EffOri {
    type Params = EffOriParams;
    fn from_params(params: EffOriParams) -> Result<Self, ParamError> {
        let frame = FrameRef::new(&params.frame, None, params.relative_to.as_deref())?;
        let target_given = params.target_rpy.is_some();
        Ok(EffOri { target_given, ..EffOri::new(frame, rpy_param("target_rpy", params.target_rpy)?) })
    }
}

impl TaskMap for EffOri {
    fn goal_param(&self) -> Option<&'static str> {
        self.target_given.then_some("target_rpy")
    }

    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.frame.setup(kinematics)
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        3
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let frame = self.frame.id();
        let (residual, m) = rotation_residual(&self.target, &ctx.kinematics.pose(frame).rotation);
        phi.copy_from_slice(residual.as_slice());
        if let Some(mut j) = jacobian {
            let jac = ctx.kinematics.frame_jacobian(frame);
            for row in 0..3 {
                set_row(&mut j, row, jac, &Vector3::zeros(), &m.row(row).transpose());
            }
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        self.target = goal.rotation()?;
        Ok(())
    }

    fn differentiable_at(&self, ctx: &EvalContext) -> bool {
        let rotation = ctx.kinematics.pose(self.frame.id()).rotation;
        self.target.angle_to(&rotation) < std::f64::consts::PI - LOG_SINGULARITY_MARGIN
    }
}

inventory::submit! { TaskMapPlugin::new::<EffOri>("EffOri", "Orientation error log(R*^T R) of a frame (3 rows, rad), exact Jacobian.", "frame: lwr_grasp_frame\ntarget_rpy: [3.14159, 0.0, 0.5]\n") }
