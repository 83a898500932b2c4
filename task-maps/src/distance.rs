//! Distance: Euclidean distance between a frame and another frame or a fixed point.
//!
//! `phi = |p_a(x) - p_b(x)| - d*` (1 row, m), with `p_a` the frame origin (plus `offset`),
//! `p_b` the origin of `to_frame` or the fixed world point `to_point`, and `d*` the goal
//! distance (default 0). With `u = (p_a - p_b) / |p_a - p_b|`: `J = u^T (J_v^a - J_v^b)`.
//! Not differentiable where the two points coincide; such states are declared.
//! Goal: the distance `d*` (1 value).

use nalgebra::{DMatrixViewMut, Point3};
use oxotica_core::{
    EvalContext, FromParams, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{FrameRef, point};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DistanceParams {
    pub frame: String,
    #[serde(default)]
    pub offset: Option<[f64; 3]>,
    /// The other end: a link ...
    #[serde(default)]
    pub to_frame: Option<String>,
    /// ... or a fixed world point.
    #[serde(default)]
    pub to_point: Option<[f64; 3]>,
}

enum OtherEnd {
    Frame(FrameRef),
    Point(Point3<f64>),
}

pub struct Distance {
    frame: FrameRef,
    other: OtherEnd,
    goal: f64,
}

/// Separation below which the direction `u` is undefined.
const COINCIDENT: f64 = 1e-6;

impl FromParams for Distance {
    type Params = DistanceParams;
    fn from_params(params: DistanceParams) -> Result<Self, ParamError> {
        let other = match (params.to_frame, params.to_point) {
            (Some(f), None) => OtherEnd::Frame(FrameRef::link(&f)),
            (None, Some(p)) => OtherEnd::Point(point("to_point", p)?),
            _ => return Err(ParamError::at("", "give exactly one of to_frame and to_point")),
        };
        Ok(Distance { frame: FrameRef::new(&params.frame, params.offset, None)?, other, goal: 0.0 })
    }
}

impl Distance {
    fn ends(&self, ctx: &EvalContext) -> (Point3<f64>, Point3<f64>) {
        let a = ctx.kinematics.pose(self.frame.id()).translation.vector.into();
        let b = match &self.other {
            OtherEnd::Frame(other) => ctx.kinematics.pose(other.id()).translation.vector.into(),
            OtherEnd::Point(p) => *p,
        };
        (a, b)
    }
}

impl TaskMap for Distance {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.frame.setup(kinematics)?;
        if let OtherEnd::Frame(other) = &mut self.other {
            other.setup(kinematics)?;
        }
        Ok(())
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        1
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let (a, b) = self.ends(ctx);
        let separation = a - b;
        let length = separation.norm();
        phi[0] = length - self.goal;
        if let Some(mut j) = jacobian {
            let u = if length > 0.0 { separation / length } else { separation };
            let jac_a = ctx.kinematics.frame_jacobian(self.frame.id());
            for k in 0..ctx.x.len() {
                let mut column = jac_a.fixed_view::<3, 1>(0, k).into_owned();
                if let OtherEnd::Frame(other) = &self.other {
                    column -= ctx.kinematics.frame_jacobian(other.id()).fixed_view::<3, 1>(0, k);
                }
                j[(0, k)] = u.dot(&column);
            }
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        self.goal = goal.values(1)?[0];
        Ok(())
    }

    fn differentiable_at(&self, ctx: &EvalContext) -> bool {
        let (a, b) = self.ends(ctx);
        (a - b).norm() > COINCIDENT
    }
}

inventory::submit! { TaskMapPlugin::new::<Distance>("Distance", "Distance between a frame and another frame or a point, minus the goal (1 row, m).", "frame: lwr_grasp_frame\nto_frame: lwr_link_2\n") }
