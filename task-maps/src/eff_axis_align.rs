//! EffAxisAlign (paper eq. 10): align a frame axis with a direction.
//!
//! `phi = cos(theta) - 1 = (R u) . d - 1` (1 row, dimensionless), where `u` is the frame axis
//! (`axis`, default the approach axis +z, frame coordinates) and `d` the desired world
//! direction, both unit. For spraying, `d = -n`, the wall normal reversed, so the nozzle faces
//! the wall. Jacobian: `d/dt (R u) = w x (R u)`, so `J = ((R u) x d)^T J_w`. The gradient
//! vanishes at `theta = 0` (the minimum) and at `theta = pi` (the maximum), where the cost is
//! stationary but still differentiable. Goal: the direction `d` (3 values, normalised).

use nalgebra::{DMatrixViewMut, Vector3};
use oxotica_core::task_map::set_row;
use oxotica_core::{
    EvalContext, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{FrameRef, unit_vector};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EffAxisAlignParams {
    pub frame: String,
    /// Frame axis to align (frame coordinates); default the approach axis `[0, 0, 1]`.
    #[serde(default)]
    pub axis: Option<[f64; 3]>,
    /// World direction the axis should point along.
    pub direction: [f64; 3],
}

pub struct EffAxisAlign {
    frame: FrameRef,
    axis: Vector3<f64>,
    direction: Vector3<f64>,
}

impl FromParams for EffAxisAlign {
    type Params = EffAxisAlignParams;
    fn from_params(params: EffAxisAlignParams) -> Result<Self, ParamError> {
        Ok(EffAxisAlign {
            axis: unit_vector("axis", params.axis.unwrap_or([0.0, 0.0, 1.0]))?,
            direction: unit_vector("direction", params.direction)?,
            frame: FrameRef::link(&params.frame),
        })
    }
}

impl TaskMap for EffAxisAlign {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.frame.setup(kinematics)
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        1
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let frame = self.frame.id();
        let axis_world = ctx.kinematics.pose(frame).rotation * self.axis;
        phi[0] = axis_world.dot(&self.direction) - 1.0;
        if let Some(mut j) = jacobian {
            set_row(
                &mut j,
                0,
                ctx.kinematics.frame_jacobian(frame),
                &Vector3::zeros(),
                &axis_world.cross(&self.direction),
            );
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        let v = Vector3::from_column_slice(goal.values(3)?);
        if v.norm() < 1e-9 {
            return Err(GoalError::Shape("the direction must be non-zero".into()));
        }
        self.direction = v.normalize();
        Ok(())
    }
}

inventory::submit! { TaskMapPlugin::new::<EffAxisAlign>("EffAxisAlign", "cos(angle between a frame axis and a direction) - 1 (1 row).", "frame: lwr_spray_nozzle\naxis: [0, 0, 1]\ndirection: [1, 0, 0]\n") }
