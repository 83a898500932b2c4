//! StandoffDist (paper eq. 11): keep the target point at a standoff distance along the
//! approach axis.
//!
//! `phi = c - p` (3 rows, m), with `p = R^T (t - o)` the target in frame coordinates and
//! `c = (0, 0, delta*)` the point `delta*` ahead of the frame. `phi = 0` places the target
//! exactly `delta*` in front of the frame on its approach axis. Jacobian:
//! `-R^T ([t - o] J_w - J_v)`. Smooth everywhere. Goal: the target point (world).

use nalgebra::{DMatrixViewMut, Vector3};
use oxotica_core::{
    EvalContext, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{FrameTarget, positive};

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
    view: FrameTarget,
    standoff: f64,
}

impl FromParams for StandoffDist {
    type Params = StandoffDistParams;
    fn from_params(params: StandoffDistParams) -> Result<Self, ParamError> {
        Ok(StandoffDist {
            standoff: positive("distance", params.distance)?,
            view: FrameTarget::new(&params.frame, params.target)?,
        })
    }
}

impl TaskMap for StandoffDist {
    fn goal_param(&self) -> Option<&'static str> {
        self.view.goal_param()
    }

    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.view.frame.setup(kinematics)
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        3
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let view = self.view.view(ctx);
        phi.copy_from_slice((Vector3::new(0.0, 0.0, self.standoff) - view.p).as_slice());
        if let Some(mut j) = jacobian {
            for (row, w) in [-Vector3::x(), -Vector3::y(), -Vector3::z()].iter().enumerate() {
                view.set_row(&mut j, row, w);
            }
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        self.view.set_goal(goal)
    }
}

inventory::submit! { TaskMapPlugin::new::<StandoffDist>("StandoffDist", "(0, 0, standoff) minus the target point in the frame (3 rows, m).", "frame: lwr_spray_nozzle\ndistance: 0.3\ntarget: [0.9, 0.1, 0.8]\n") }
