//! EffPos (paper eq. 7): position of a frame minus its goal.
//!
//! `phi = p(x) - p*` (3 rows, metres), where `p` is the frame origin (plus `offset`) in world
//! axes, or in the `relative_to` link's frame. `J = J_v`, the linear rows of the frame's
//! geometric Jacobian (in the same axes). Never singular. Goal: a point `[x, y, z]` (or the
//! position of a pose).

use nalgebra::{DMatrixViewMut, Point3};
use oxotica_core::{
    EvalContext, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{FrameRef, point};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EffPosParams {
    /// Link whose position is controlled.
    pub frame: String,
    /// Point on the link, in its frame.
    #[serde(default)]
    pub offset: Option<[f64; 3]>,
    /// Express the position in this link's frame instead of the world.
    #[serde(default)]
    pub relative_to: Option<String>,
    /// Initial goal position.
    #[serde(default)]
    pub target: Option<[f64; 3]>,
}

pub struct EffPos {
    frame: FrameRef,
    target: Point3<f64>,
    /// Whether the params gave the target.
    target_given: bool,
}

impl EffPos {
    pub(crate) fn new(frame: FrameRef, target: Point3<f64>) -> Self {
        EffPos { frame, target, target_given: false }
    }
}

impl FromParams for EffPos {
    type Params = EffPosParams;
    fn from_params(params: EffPosParams) -> Result<Self, ParamError> {
        let target = point("target", params.target.unwrap_or([0.0; 3]))?;
        let frame = FrameRef::new(&params.frame, params.offset, params.relative_to.as_deref())?;
        Ok(EffPos { frame, target, target_given: params.target.is_some() })
    }
}

impl TaskMap for EffPos {
    fn goal_param(&self) -> Option<&'static str> {
        self.target_given.then_some("target")
    }

    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.frame.setup(kinematics)
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        3
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let frame = self.frame.id();
        let p = ctx.kinematics.pose(frame).translation.vector;
        phi.copy_from_slice((p - self.target.coords).as_slice());
        if let Some(mut j) = jacobian {
            j.copy_from(&ctx.kinematics.frame_jacobian(frame).fixed_rows::<3>(0));
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        self.target = goal.point()?;
        Ok(())
    }
}

inventory::submit! { TaskMapPlugin::new::<EffPos>("EffPos", "Frame position minus the goal point (3 rows, m).", "frame: lwr_grasp_frame\ntarget: [0.5, 0.2, 0.6]\n") }
