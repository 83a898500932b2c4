//! PointToPlane: signed distance of a point on a frame to a plane.
//!
//! `phi = n . (p(x) - q)` (1 row, m), where `p` is the frame origin plus `offset` (world),
//! `q` a point of the plane and `n` its unit normal: positive on the normal's side. As an
//! inequality `phi <= 0` it keeps the point behind the plane; as a cost with a goal `g` it
//! holds it at height `g`. `J = n^T J_v(p)`. Linear in `p`, never singular.
//! Goal: the signed distance to hold (1 value, default 0).

use nalgebra::{DMatrixViewMut, Point3, Vector3};
use oxotica_core::task_map::set_row;
use oxotica_core::{
    EvalContext, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{FrameRef, point, unit_vector};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PointToPlaneParams {
    pub frame: String,
    #[serde(default)]
    pub offset: Option<[f64; 3]>,
    /// A point of the plane (world).
    pub point: [f64; 3],
    /// The plane's normal (world), normalised.
    pub normal: [f64; 3],
}

pub struct PointToPlane {
    frame: FrameRef,
    plane_point: Point3<f64>,
    normal: Vector3<f64>,
    height: f64,
}

impl FromParams for PointToPlane {
    type Params = PointToPlaneParams;
    fn from_params(params: PointToPlaneParams) -> Result<Self, ParamError> {
        Ok(PointToPlane {
            plane_point: point("point", params.point)?,
            normal: unit_vector("normal", params.normal)?,
            frame: FrameRef::new(&params.frame, params.offset, None)?,
            height: 0.0,
        })
    }
}

impl TaskMap for PointToPlane {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.frame.setup(kinematics)
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        1
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let frame = self.frame.id();
        let p = ctx.kinematics.pose(frame).translation.vector;
        phi[0] = self.normal.dot(&(p - self.plane_point.coords)) - self.height;
        if let Some(mut j) = jacobian {
            set_row(&mut j, 0, ctx.kinematics.frame_jacobian(frame), &self.normal, &Vector3::zeros());
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        self.height = goal.values(1)?[0];
        Ok(())
    }
}

inventory::submit! { TaskMapPlugin::new::<PointToPlane>("PointToPlane", "Signed distance of a frame point to a plane (1 row, m).", "frame: lwr_grasp_frame\npoint: [0.0, 0.0, 0.4]\nnormal: [0.0, 0.0, 1.0]\n") }
