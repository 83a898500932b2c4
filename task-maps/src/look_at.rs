//! LookAt (paper eq. 9): point the frame's approach axis (+z) at a target point.
//!
//! With the target `t` in frame coordinates `p = R^T (t - o)`, its orthogonal projection on the
//! approach axis is `a = (0, 0, p_z)`, and `phi = p - a = (p_x, p_y)` (2 rows, m; the third
//! component of `p - a` is identically zero and is left out). `||phi||` is the distance from
//! the target to the axis line. Jacobian rows: `dp/dx = R^T ([t - o] J_w - J_v)`, rows x and y.
//! Smooth everywhere; `phi = 0` also holds for a target behind the frame, which GazeAt's
//! in-front row excludes. Goal: the target point `p_t` (world), e.g. `phi_t + u_t`.

use nalgebra::{DMatrixViewMut, Vector3};
use oxotica_core::{
    EvalContext, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{FrameRef, FrameTarget};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LookAtParams {
    pub frame: String,
    #[serde(default)]
    pub offset: Option<[f64; 3]>,
    /// Initial target point (world).
    #[serde(default)]
    pub target: Option<[f64; 3]>,
}

pub struct LookAt(FrameTarget);

impl FromParams for LookAt {
    type Params = LookAtParams;
    fn from_params(params: LookAtParams) -> Result<Self, ParamError> {
        let mut view = FrameTarget::new(&params.frame, params.target)?;
        view.frame = FrameRef::new(&params.frame, params.offset, None)?;
        Ok(LookAt(view))
    }
}

impl TaskMap for LookAt {
    fn goal_param(&self) -> Option<&'static str> {
        self.0.goal_param()
    }

    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.0.frame.setup(kinematics)
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        2
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let view = self.0.view(ctx);
        phi[0] = view.p.x;
        phi[1] = view.p.y;
        if let Some(mut j) = jacobian {
            view.set_row(&mut j, 0, &Vector3::x());
            view.set_row(&mut j, 1, &Vector3::y());
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        self.0.set_goal(goal)
    }
}

inventory::submit! { TaskMapPlugin::new::<LookAt>("LookAt", "Target point in the frame minus its projection on the approach axis (2 rows, m).", "frame: lwr_spray_nozzle\ntarget: [0.9, 0.1, 0.8]\n") }
