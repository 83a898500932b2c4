//! GazeAt (paper eq. 15): keep the target point inside the frame's cone about +z.
//!
//! With `p = R^T (t - o)` the target in frame coordinates and `psi` the cone half-angle,
//! `phi = [p_x^2 + p_y^2 - tan(psi)^2 p_z^2, -p_z]` (2 rows: m^2, m), an inequality
//! `phi <= 0`: the first row is negative inside the double cone, the second keeps the target in
//! front. Jacobian from `dp/dx = R^T ([t - o] J_w - J_v)`:
//! row 1 is `(2 p_x, 2 p_y, -2 tan^2 psi p_z) . dp/dx`, row 2 is `-dp_z/dx`. Smooth everywhere.
//! Goal: the target point (world).

use nalgebra::{DMatrixViewMut, Vector3};
use oxotica_core::{
    EvalContext, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{FrameTarget, positive};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GazeAtParams {
    pub frame: String,
    /// Cone half-angle `psi` (rad), below pi/2.
    pub half_angle: f64,
    /// Initial target point (world).
    #[serde(default)]
    pub target: Option<[f64; 3]>,
}

pub struct GazeAt {
    view: FrameTarget,
    tan_squared: f64,
}

impl FromParams for GazeAt {
    type Params = GazeAtParams;
    fn from_params(params: GazeAtParams) -> Result<Self, ParamError> {
        let half_angle = positive("half_angle", params.half_angle)?;
        if half_angle >= std::f64::consts::FRAC_PI_2 {
            return Err(ParamError::at("half_angle", format!("must be below pi/2, got {half_angle}")));
        }
        Ok(GazeAt { tan_squared: half_angle.tan().powi(2), view: FrameTarget::new(&params.frame, params.target)? })
    }
}

impl TaskMap for GazeAt {
    fn goal_param(&self) -> Option<&'static str> {
        self.view.goal_param()
    }

    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.view.frame.setup(kinematics)
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        2
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let view = self.view.view(ctx);
        let p = view.p;
        phi[0] = p.x * p.x + p.y * p.y - self.tan_squared * p.z * p.z;
        phi[1] = -p.z;
        if let Some(mut j) = jacobian {
            view.set_row(&mut j, 0, &Vector3::new(2.0 * p.x, 2.0 * p.y, -2.0 * self.tan_squared * p.z));
            view.set_row(&mut j, 1, &-Vector3::z());
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        self.view.set_goal(goal)
    }
}

inventory::submit! { TaskMapPlugin::new::<GazeAt>("GazeAt", "Cone constraint [px^2 + py^2 - tan(psi)^2 pz^2, -pz] <= 0 on the target in the frame.", "frame: lwr_spray_nozzle\nhalf_angle: 0.35\ntarget: [0.9, 0.1, 0.8]\n") }
