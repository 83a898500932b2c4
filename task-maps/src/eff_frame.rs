//! EffFrame: position and orientation error of a frame against a goal pose.
//!
//! `phi = [p(x) - p*; log(R*^T R(x))]` (6 rows: m, then rad): EffPos stacked on EffOri, and so
//! is the Jacobian, `[J_v; J_l^-1(phi_w) R*^T J_w]`. Singular where the orientation error angle
//! is pi. Goal: a pose.

use nalgebra::{DMatrixViewMut, Point3};
use oxotica_core::{
    EvalContext, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{FrameRef, point};
use crate::eff_ori::{EffOri, rpy_param};
use crate::eff_pos::EffPos;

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
    position: EffPos,
    orientation: EffOri,
    /// The params' key that gave (part of) the goal pose.
    goal_param: Option<&'static str>,
}

impl FromParams for EffFrame {
    type Params = EffFrameParams;
    fn from_params(params: EffFrameParams) -> Result<Self, ParamError> {
        let frame = || FrameRef::new(&params.frame, params.offset, params.relative_to.as_deref());
        Ok(EffFrame {
            position: EffPos::new(frame()?, point("target", params.target.unwrap_or([0.0; 3]))?),
            orientation: EffOri::new(frame()?, rpy_param("target_rpy", params.target_rpy)?),
            goal_param: match (params.target, params.target_rpy) {
                (Some(_), _) => Some("target"),
                (None, Some(_)) => Some("target_rpy"),
                (None, None) => None,
            },
        })
    }
}

impl TaskMap for EffFrame {
    fn goal_param(&self) -> Option<&'static str> {
        self.goal_param
    }

    fn setup(&mut self, kinematics: &mut Kinematics, scene: &Scene) -> Result<(), TaskMapError> {
        // Both halves register the same frame; the kinematics keep one copy.
        self.position.setup(kinematics, scene)?;
        self.orientation.setup(kinematics, scene)
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        6
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let (top, bottom) = phi.split_at_mut(3);
        match jacobian {
            Some(mut j) => {
                self.position.update(ctx, top, Some(j.rows_mut(0, 3)));
                self.orientation.update(ctx, bottom, Some(j.rows_mut(3, 3)));
            }
            None => {
                self.position.update(ctx, top, None);
                self.orientation.update(ctx, bottom, None);
            }
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        match goal {
            Goal::Pose(pose) => {
                let position = Point3::from(pose.translation.vector);
                self.position.set_goal(Goal::Values(position.coords.as_slice()))?;
                self.orientation.set_goal(Goal::Pose(pose))
            }
            Goal::Values(_) => Err(GoalError::Shape("EffFrame needs a pose goal (position and orientation)".into())),
        }
    }

    fn differentiable_at(&self, ctx: &EvalContext) -> bool {
        self.orientation.differentiable_at(ctx)
    }
}

inventory::submit! { TaskMapPlugin::new::<EffFrame>("EffFrame", "Frame position and orientation error against a goal pose (6 rows: m, rad).", "frame: lwr_grasp_frame\ntarget: [0.5, 0.0, 0.5]\ntarget_rpy: [3.14159, 0.0, 0.0]\n") }
