//! MotionSmooth (paper eq. 13): joint velocity, acceleration and jerk by backward differences
//! over the last three solutions, weighted.
//!
//! With `x_t, x_{t-1}, x_{t-2}` the last solutions and `dt` the control period:
//! `phi = [ sqrt(w1) (x - x_t) / dt;
//!          sqrt(w2) (x - 2 x_t + x_{t-1}) / dt^2;
//!          sqrt(w3) (x - 3 x_t + 3 x_{t-1} - x_{t-2}) / dt^3 ]` (3n rows),
//! so that `||phi||^2 = w1 |xdot|^2 + w2 |xddot|^2 + w3 |xdddot|^2`.
//! `J = [sqrt(w1)/dt I; sqrt(w2)/dt^2 I; sqrt(w3)/dt^3 I]`. Linear, never singular.

use nalgebra::DMatrixViewMut;
use oxotica_core::{EvalContext, FromParams, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin};
use serde::Deserialize;

use crate::common::non_negative;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotionSmoothParams {
    /// `[w1, w2, w3]`: weights of velocity, acceleration and jerk.
    pub weights: [f64; 3],
}

pub struct MotionSmooth {
    /// `sqrt(w_i)`.
    scales: [f64; 3],
}

impl FromParams for MotionSmooth {
    type Params = MotionSmoothParams;
    fn from_params(params: MotionSmoothParams) -> Result<Self, ParamError> {
        let mut scales = [0.0; 3];
        for (i, w) in params.weights.iter().enumerate() {
            scales[i] = non_negative(&format!("weights[{i}]"), *w)?.sqrt();
        }
        Ok(MotionSmooth { scales })
    }
}

/// Backward-difference stencils: coefficients of `x, x_t, x_{t-1}, x_{t-2}`.
const STENCILS: [[f64; 4]; 3] = [[1.0, -1.0, 0.0, 0.0], [1.0, -2.0, 1.0, 0.0], [1.0, -3.0, 3.0, -1.0]];

impl TaskMap for MotionSmooth {
    fn setup(&mut self, _kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        Ok(())
    }

    fn reads_recent_states(&self) -> bool {
        true
    }

    fn dim(&self, ctx: &EvalContext) -> usize {
        3 * ctx.x.len()
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], mut jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let n = ctx.x.len();
        let (x0, x1, x2) = (ctx.recent.get(0), ctx.recent.get(1), ctx.recent.get(2));
        if let Some(j) = jacobian.as_mut() {
            j.fill(0.0);
        }
        for (order, stencil) in STENCILS.iter().enumerate() {
            let scale = self.scales[order] / ctx.dt.powi(order as i32 + 1);
            for i in 0..n {
                let difference = stencil[0] * ctx.x[i] + stencil[1] * x0[i] + stencil[2] * x1[i] + stencil[3] * x2[i];
                phi[order * n + i] = scale * difference;
                if let Some(j) = jacobian.as_mut() {
                    j[(order * n + i, i)] = scale;
                }
            }
        }
    }
}

inventory::submit! { TaskMapPlugin::new::<MotionSmooth>("MotionSmooth", "Weighted joint velocity, acceleration and jerk by backward differences (3n rows).", "weights: [1.0, 0.1, 0.01]\n") }
