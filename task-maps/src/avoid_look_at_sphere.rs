//! AvoidLookAtSphere (paper eq. 14): keep the approach axis away from every point of the
//! environment history.
//!
//! One row per visible history point `e_k` (the dimension grows as points are logged):
//! `phi_k = r^2 - d_k^2` (m^2), an inequality `phi <= 0`, where `d_k` is the distance from
//! `e_k` to the frame's approach-axis line: with `p_k = R^T (e_k - o)`, `d_k^2 = p_x^2 + p_y^2`.
//! Jacobian row: `-(2 p_x, 2 p_y, 0) . R^T ([e_k - o] J_w - J_v)`. Smooth everywhere (the
//! gradient vanishes for a point on the axis).

use nalgebra::{DMatrixViewMut, Vector3};
use oxotica_core::{EvalContext, FromParams, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin};
use serde::Deserialize;

use crate::common::{FrameRef, positive, set_target_row, target_in_frame};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AvoidLookAtSphereParams {
    pub frame: String,
    /// Radius `r` of the sphere around each point (m).
    pub radius: f64,
}

pub struct AvoidLookAtSphere {
    frame: FrameRef,
    radius_squared: f64,
}

impl FromParams for AvoidLookAtSphere {
    type Params = AvoidLookAtSphereParams;
    fn from_params(params: AvoidLookAtSphereParams) -> Result<Self, ParamError> {
        Ok(AvoidLookAtSphere {
            radius_squared: positive("radius", params.radius)?.powi(2),
            frame: FrameRef::link(&params.frame),
        })
    }
}

impl TaskMap for AvoidLookAtSphere {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.frame.setup(kinematics)
    }

    fn dim(&self, ctx: &EvalContext) -> usize {
        ctx.scene.history().points().len()
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], mut jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let frame = self.frame.id();
        let pose = ctx.kinematics.pose(frame);
        let jac = ctx.kinematics.frame_jacobian(frame);
        for (k, point) in ctx.scene.history().points().iter().enumerate() {
            let (p, r) = target_in_frame(pose, point);
            phi[k] = self.radius_squared - p.x * p.x - p.y * p.y;
            if let Some(j) = jacobian.as_mut() {
                set_target_row(j, k, jac, pose, &r, &Vector3::new(-2.0 * p.x, -2.0 * p.y, 0.0));
            }
        }
    }
}

inventory::submit! { TaskMapPlugin::new::<AvoidLookAtSphere>("AvoidLookAtSphere", "r^2 - (distance from the approach axis to e_k)^2, one row per history point.", "frame: lwr_spray_nozzle\nradius: 0.05\n") }
