//! AvoidLookAtSphere (paper eq. 14): keep the approach axis away from every point of the
//! environment history.
//!
//! One row per visible history point `e_k` (the dimension grows as points are logged):
//! `phi_k = r^2 - d_k^2` (m^2), an inequality `phi <= 0`, where `d_k` is the distance from
//! `e_k` to the frame's approach-axis line: with `p_k = R^T (e_k - o)`, `d_k^2 = p_x^2 + p_y^2`.
//! Jacobian row: `-(2 p_x, 2 p_y, 0) . R^T ([e_k - o] J_w - J_v)`. Smooth everywhere (the
//! gradient vanishes for a point on the axis).
//!
//! Curvature for the SQP (`add_curvature`): `phi` is quadratic in `p`, `d^2 phi / dp^2 =
//! diag(-2, -2, 0)`: moving the axis past the point along the circle of radius `d_k` bends
//! `phi` down. Only the part along that circle is given, `G_k = -2 J_t^T J_t` with
//! `t = (-p_y, p_x, 0) / d_k` and `J_t = t . dp/dx`: the part along the row's own gradient
//! (radial) does not change the QP's step while the row is active, and leaving it out keeps
//! the QP convex where the multiplier is large. For a point on the axis (`d_k = 0`, no circle)
//! both directions are given: `-2 (J_x^T J_x + J_y^T J_y)`.

use nalgebra::{DMatrix, DMatrixViewMut, Vector3};
use oxotica_core::task_map::{add_outer, row_into};
use oxotica_core::{EvalContext, FromParams, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin};
use serde::Deserialize;

use crate::common::{FrameRef, positive, target_in_frame};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AvoidLookAtSphereParams {
    pub frame: String,
    /// Radius `r` of the sphere around each point (m).
    pub radius: f64,
}

pub struct AvoidLookAtSphere {
    frame: FrameRef,
    radius_squared: f64,
    /// One row of `dp/dx` along a direction, for the curvature (sized in `setup`).
    scratch: Vec<f64>,
    /// Per point, `d_k = R (-2 p_x, -2 p_y, 0)` and `m_k = d_k x e_k` of its Jacobian row.
    directions: Vec<[f64; 6]>,
}

impl FromParams for AvoidLookAtSphere {
    type Params = AvoidLookAtSphereParams;
    fn from_params(params: AvoidLookAtSphereParams) -> Result<Self, ParamError> {
        Ok(AvoidLookAtSphere {
            radius_squared: positive("radius", params.radius)?.powi(2),
            frame: FrameRef::link(&params.frame),
            scratch: Vec::new(),
            directions: Vec::new(),
        })
    }
}

impl TaskMap for AvoidLookAtSphere {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.scratch = vec![0.0; kinematics.dof()];
        self.frame.setup(kinematics)
    }

    fn dim(&self, ctx: &EvalContext) -> usize {
        ctx.scene.history().points().len()
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let frame = self.frame.id();
        let pose = ctx.kinematics.pose(frame);
        let points = ctx.scene.history().points();
        if jacobian.is_some() && self.directions.len() != points.len() {
            self.directions.resize(points.len(), [0.0; 6]); // only as the history grows
        }
        for (k, point) in points.iter().enumerate() {
            let (p, _) = target_in_frame(pose, point);
            phi[k] = self.radius_squared - p.x * p.x - p.y * p.y;
            if jacobian.is_some() {
                let d = pose.rotation * Vector3::new(-2.0 * p.x, -2.0 * p.y, 0.0);
                let m = d.cross(&point.coords);
                self.directions[k] = [d.x, d.y, d.z, m.x, m.y, m.z];
            }
        }
        let Some(mut j) = jacobian else { return };
        // Row k, column c: -d_k . v_c + (d_k x (e_k - o)) . w_c = m_k . w_c - d_k . u_c with
        // m_k = d_k x e_k and u_c = v_c + o x w_c; filled down the columns.
        let o = pose.translation.vector;
        for (c, column) in ctx.kinematics.frame_jacobian(frame).column_iter().enumerate() {
            let v = Vector3::new(column[0], column[1], column[2]);
            let w = Vector3::new(column[3], column[4], column[5]);
            let u = v + o.cross(&w);
            for (out, dm) in j.column_mut(c).iter_mut().zip(&self.directions) {
                *out = dm[3] * w.x + dm[4] * w.y + dm[5] * w.z - (dm[0] * u.x + dm[1] * u.y + dm[2] * u.z);
            }
        }
    }

    fn add_curvature(&mut self, ctx: &EvalContext, weights: &[f64], hessian: &mut DMatrix<f64>) -> bool {
        self.curvature(ctx, weights, hessian);
        true
    }
}

impl AvoidLookAtSphere {
    /// `J_w = w . dp/dx` into the scratch row, for a direction `w` in frame coordinates.
    fn direction_row(&mut self, ctx: &EvalContext, r: &Vector3<f64>, w: &Vector3<f64>) {
        let frame = self.frame.id();
        let d = ctx.kinematics.pose(frame).rotation * w;
        row_into(&mut self.scratch, ctx.kinematics.frame_jacobian(frame), &-d, &d.cross(r));
    }

    fn curvature(&mut self, ctx: &EvalContext, weights: &[f64], hessian: &mut DMatrix<f64>) {
        let pose = *ctx.kinematics.pose(self.frame.id());
        for (point, &weight) in ctx.scene.history().points().iter().zip(weights) {
            if weight == 0.0 {
                continue;
            }
            let (p, r) = target_in_frame(&pose, point);
            let distance = p.x.hypot(p.y);
            if distance > 1e-12 {
                self.direction_row(ctx, &r, &Vector3::new(-p.y / distance, p.x / distance, 0.0));
                add_outer(hessian, -2.0 * weight, &self.scratch);
            } else {
                for w in [Vector3::x(), Vector3::y()] {
                    self.direction_row(ctx, &r, &w);
                    add_outer(hessian, -2.0 * weight, &self.scratch);
                }
            }
        }
    }
}

inventory::submit! { TaskMapPlugin::new::<AvoidLookAtSphere>("AvoidLookAtSphere", "r^2 - (distance from the approach axis to e_k)^2, one row per history point.", "frame: lwr_spray_nozzle\nradius: 0.05\n") }
