//! JointLimit: soft joint limits with a safety margin.
//!
//! For each controlled joint with limits `[l, u]` and margin `m`:
//! `phi_i = x_i - (u - m)` above `u - m`, `x_i - (l + m)` below `l + m`, and 0 in between
//! (n rows, rad or m): a dead-zone that is zero inside the shrunken range, so as a cost it only
//! acts near the limits. `J` is diagonal, 1 outside the dead-zone and 0 inside. Continuous,
//! piecewise linear; not differentiable on the two boundaries, where states are declared
//! non-differentiable. Unbounded joints always give 0.

use nalgebra::DMatrixViewMut;
use oxotica_core::{EvalContext, FromParams, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin};
use serde::Deserialize;

use crate::common::non_negative;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct JointLimitParams {
    /// Margin inside each limit where the map starts acting (rad or m).
    #[serde(default)]
    pub margin: f64,
}

pub struct JointLimit {
    margin: f64,
    /// Dead-zone bounds per controlled joint.
    lower: Vec<f64>,
    upper: Vec<f64>,
}

/// Distance to a dead-zone boundary below which the map counts as non-differentiable.
const KINK_WIDTH: f64 = 1e-5;

impl FromParams for JointLimit {
    type Params = JointLimitParams;
    fn from_params(params: JointLimitParams) -> Result<Self, ParamError> {
        Ok(JointLimit { margin: non_negative("margin", params.margin)?, lower: Vec::new(), upper: Vec::new() })
    }
}

impl TaskMap for JointLimit {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        let (lower, upper) = kinematics.robot().position_limits();
        let names = kinematics.robot().controlled_joint_names();
        self.lower.clear();
        self.upper.clear();
        for ((lo, hi), name) in lower.iter().zip(&upper).zip(names) {
            let (lo, hi) = (lo + self.margin, hi - self.margin);
            if lo > hi {
                return Err(TaskMapError::Invalid(format!(
                    "margin {} leaves no range for joint '{name}'",
                    self.margin
                )));
            }
            self.lower.push(lo);
            self.upper.push(hi);
        }
        Ok(())
    }

    fn dim(&self, ctx: &EvalContext) -> usize {
        ctx.x.len()
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], mut jacobian: Option<DMatrixViewMut<'_, f64>>) {
        if let Some(j) = jacobian.as_mut() {
            j.fill(0.0);
        }
        for (i, &x) in ctx.x.iter().enumerate() {
            let (value, slope) = if x > self.upper[i] {
                (x - self.upper[i], 1.0)
            } else if x < self.lower[i] {
                (x - self.lower[i], 1.0)
            } else {
                (0.0, 0.0)
            };
            phi[i] = value;
            if let Some(j) = jacobian.as_mut() {
                j[(i, i)] = slope;
            }
        }
    }

    fn differentiable_at(&self, ctx: &EvalContext) -> bool {
        ctx.x
            .iter()
            .enumerate()
            .all(|(i, &x)| (x - self.upper[i]).abs() > KINK_WIDTH && (x - self.lower[i]).abs() > KINK_WIDTH)
    }
}

inventory::submit! { TaskMapPlugin::new::<JointLimit>("JointLimit", "Soft joint limits: distance past (limit - margin), 0 inside (n rows).", "margin: 0.2\n") }
