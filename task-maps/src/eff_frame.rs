//! EffFrame: position and orientation error of a frame against a goal pose.
//!
//! `phi = [p(x) - p*; log(R*^T R(x))]` (6 rows: m, then rad). Jacobian: `J_v` on top,
//! `J_l^-1(phi_w) R*^T J_w` below (the EffPos and EffOri Jacobians stacked). Singular where the
//! orientation error angle is pi. Goal: a pose.

use nalgebra::{DMatrixViewMut, Isometry3, Translation3, UnitQuaternion, Vector3};
use oxotica_core::task_map::set_row;
use oxotica_core::{EvalContext, FrameId, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin};
use serde::Deserialize;

use crate::common::{LOG_SINGULARITY_MARGIN, finite, frame_request, registered, rotation_residual};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EffFrameParams {
    pub frame: String,
    #[serde(default)]
    pub offset: Option<[f64; 3]>,
    #[serde(default)]
    pub relative_to: Option<String>,
    /// Initial goal position.
    #[serde(default)]
    pub target: Option<[f64; 3]>,
    /// Initial goal orientation, roll-pitch-yaw (rad).
    #[serde(default)]
    pub target_rpy: Option<[f64; 3]>,
}

pub struct EffFrame {
    params: EffFrameParams,
    target: Isometry3<f64>,
    frame: Option<FrameId>,
}

impl FromParams for EffFrame {
    type Params = EffFrameParams;
    fn from_params(params: EffFrameParams) -> Result<Self, ParamError> {
        let [x, y, z] = params.target.unwrap_or([0.0; 3]);
        let [r, p, w] = params.target_rpy.unwrap_or([0.0; 3]);
        finite("target", &[x, y, z])?;
        finite("target_rpy", &[r, p, w])?;
        let target = Isometry3::from_parts(Translation3::new(x, y, z), UnitQuaternion::from_euler_angles(r, p, w));
        Ok(EffFrame { params, target, frame: None })
    }
}

impl TaskMap for EffFrame {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        let p = &self.params;
        self.frame = Some(kinematics.add_frame(frame_request(&p.frame, p.offset, p.relative_to.as_deref()))?);
        Ok(())
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        6
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let frame = registered(self.frame);
        let pose = ctx.kinematics.pose(frame);
        let (residual, m) = rotation_residual(&self.target.rotation, &pose.rotation);
        phi[..3].copy_from_slice((pose.translation.vector - self.target.translation.vector).as_slice());
        phi[3..].copy_from_slice(residual.as_slice());
        if let Some(mut j) = jacobian {
            let jac = ctx.kinematics.frame_jacobian(frame);
            j.fixed_rows_mut::<3>(0).copy_from(&jac.fixed_rows::<3>(0));
            for row in 0..3 {
                set_row(&mut j, 3 + row, jac, &Vector3::zeros(), &m.row(row).transpose());
            }
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        match goal {
            Goal::Pose(pose) => {
                self.target = *pose;
                Ok(())
            }
            Goal::Values(_) => Err(GoalError::Shape("EffFrame needs a pose goal (position and orientation)".into())),
        }
    }

    fn differentiable_at(&self, ctx: &EvalContext) -> bool {
        let rotation = ctx.kinematics.pose(registered(self.frame)).rotation;
        self.target.rotation.angle_to(&rotation) < std::f64::consts::PI - LOG_SINGULARITY_MARGIN
    }
}

inventory::submit! { TaskMapPlugin::new::<EffFrame>("EffFrame", "Frame position and orientation error against a goal pose (6 rows: m, rad).", "frame: lwr_grasp_frame\ntarget: [0.5, 0.0, 0.5]\ntarget_rpy: [3.14159, 0.0, 0.0]\n") }
