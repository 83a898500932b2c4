//! StandoffDist (paper eq. 11): keep the target point at a standoff distance along the
//! approach axis.
//!
//! `phi = c - p` (3 rows, m), with `p = R^T (t - o)` the target in frame coordinates and
//! `c = (0, 0, delta*)` the point `delta*` ahead of the frame. `phi = 0` places the target
//! exactly `delta*` in front of the frame on its approach axis. Jacobian:
//! `-R^T ([t - o] J_w - J_v)`. Smooth everywhere. Goal: the target point (world).

use nalgebra::{DMatrixViewMut, Point3, Vector3};
use oxotica_core::{EvalContext, FrameId, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin};
use serde::Deserialize;

use crate::common::{frame_request, point, positive, registered, set_target_row, target_in_frame};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StandoffDistParams {
    pub frame: String,
    /// The standoff distance `delta*` (m).
    pub distance: f64,
    /// Initial target point (world).
    #[serde(default)]
    pub target: Option<[f64; 3]>,
}

pub struct StandoffDist {
    frame_name: String,
    standoff: f64,
    target: Point3<f64>,
    frame: Option<FrameId>,
}

impl FromParams for StandoffDist {
    type Params = StandoffDistParams;
    fn from_params(params: StandoffDistParams) -> Result<Self, ParamError> {
        Ok(StandoffDist {
            standoff: positive("distance", params.distance)?,
            target: point("target", params.target.unwrap_or([1.0, 0.0, 0.0]))?,
            frame_name: params.frame,
            frame: None,
        })
    }
}

impl TaskMap for StandoffDist {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.frame = Some(kinematics.add_frame(frame_request(&self.frame_name, None, None))?);
        Ok(())
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        3
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let frame = registered(self.frame);
        let pose = ctx.kinematics.pose(frame);
        let (p, r) = target_in_frame(pose, &self.target);
        phi.copy_from_slice((Vector3::new(0.0, 0.0, self.standoff) - p).as_slice());
        if let Some(mut j) = jacobian {
            let jac = ctx.kinematics.frame_jacobian(frame);
            for (row, w) in [-Vector3::x(), -Vector3::y(), -Vector3::z()].iter().enumerate() {
                set_target_row(&mut j, row, jac, pose, &r, w);
            }
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        self.target = goal.point()?;
        Ok(())
    }
}

inventory::submit! { TaskMapPlugin::new::<StandoffDist>("StandoffDist", "(0, 0, standoff) minus the target point in the frame (3 rows, m).", "frame: lwr_spray_nozzle\ndistance: 0.3\ntarget: [0.9, 0.1, 0.8]\n") }
