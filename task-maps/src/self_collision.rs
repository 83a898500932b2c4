//! SelfCollision: keep the robot's own collision bodies a margin apart.
//!
//! The pairs are every two collision shapes on different links, minus links joined by a
//! joint (adjacent links meet at the joint by construction), minus the robot's disabled pairs
//! (an SRDF's `<disable_collisions>`, see `robot.srdf` in a config) and minus this map's
//! `disable` list. For a pair `(a, b)` with signed distance `d` (parry3d: positive apart,
//! minus the penetration depth when they overlap), witness points `p_a`, `p_b` and unit normal
//! `n` out of `a` towards `b`, moving the robot by `dx` changes `d` by
//! `n . (J_v^b(p_b) - J_v^a(p_a)) dx`, so for `phi = margin - d`
//! `J = n . J_v^a(p_a) - n . J_v^b(p_b)`, each term `n . J_v + ((p - o) x n) . J_w` of its link
//! frame at `o`.
//!
//! * rows per pair (default): `phi_i = margin - d_i`, an inequality `phi <= 0`;
//! * `hinge: true`: `phi_i = max(0, margin - d_i)`, for use as a cost; pairs the broad phase's
//!   lower bound puts at least `margin` apart are culled (exactly zero, no distance query;
//!   [`oxotica_core::collision::distance_lower_bound`]);
//! * `aggregate: k`: one row, the smooth maximum `phi = (1/k) ln sum_i exp(k (margin - d_i))`
//!   (>= every `margin - d_i`, within `ln(N) / k` of the largest), with
//!   `J = sum_i w_i J_i`, `w_i = exp(k phi_i) / sum_j exp(k phi_j)`.
//!
//! Not differentiable where a pair just touches, where its closest features switch, or at the
//! hinge; states where a pair touches (or sits at the hinge) are declared.

use nalgebra::{DMatrix, DMatrixViewMut, Matrix6xX, Point3, Vector3};
use oxotica_core::collision::{PlacedBound, PlacedShape, Separation, bound_at_least, placed_shape, separation};
use oxotica_core::task_map::set_row;
use oxotica_core::{
    EvalContext, FrameId, FrameRequest, FromParams, Kinematics, ParamError, Scene, TaskMap, TaskMapError, TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{collision_row_differentiable, non_negative, positive};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SelfCollisionParams {
    /// Links to check (default: every link with collision geometry).
    #[serde(default)]
    pub links: Option<Vec<String>>,
    /// More link pairs not to check, beyond adjacent links and the robot's disabled pairs.
    #[serde(default)]
    pub disable: Vec<[String; 2]>,
    /// Clearance to keep (m).
    #[serde(default)]
    pub margin: f64,
    /// `max(0, margin - d)` per pair, for use as a cost.
    #[serde(default)]
    pub hinge: bool,
    /// One row: the smooth maximum with this sharpness (1/m) instead of a row per pair.
    #[serde(default)]
    pub aggregate: Option<f64>,
}

struct Body {
    link: usize,
    frame: FrameId,
    shape: PlacedShape,
}

pub struct SelfCollision {
    params: SelfCollisionParams,
    margin: f64,
    bodies: Vec<Body>,
    /// Body index pairs checked, in row order.
    pairs: Vec<(usize, usize)>,
    /// Hinge mode: each body's broad-phase bound, placed once an update.
    placed: Vec<PlacedBound>,
    /// Aggregate mode: each pair's `margin - d` and Jacobian row, sized in setup.
    pair_phi: Vec<f64>,
    pair_jacobian: DMatrix<f64>,
}

impl FromParams for SelfCollision {
    type Params = SelfCollisionParams;
    fn from_params(params: SelfCollisionParams) -> Result<Self, ParamError> {
        let margin = non_negative("margin", params.margin)?;
        if let Some(k) = params.aggregate {
            positive("aggregate", k)?;
            if params.hinge {
                return Err(ParamError::at(
                    "hinge",
                    "the aggregate is smooth already; give hinge or aggregate, not both",
                ));
            }
        }
        Ok(SelfCollision {
            params,
            margin,
            bodies: Vec::new(),
            pairs: Vec::new(),
            placed: Vec::new(),
            pair_phi: Vec::new(),
            pair_jacobian: DMatrix::zeros(0, 0),
        })
    }
}

/// Writes row `row` as `J_a(p_a) - J_b(p_b)` seen along `n`.
fn set_pair_row(
    out: &mut DMatrixViewMut<'_, f64>,
    row: usize,
    a: (&Matrix6xX<f64>, Vector3<f64>),
    b: (&Matrix6xX<f64>, Vector3<f64>),
    n: &Vector3<f64>,
) {
    set_row(out, row, a.0, n, &a.1.cross(n));
    let moment_b = b.1.cross(n);
    for (k, column) in b.0.column_iter().enumerate() {
        out[(row, k)] -= n.dot(&column.fixed_rows::<3>(0)) + moment_b.dot(&column.fixed_rows::<3>(3));
    }
}

impl SelfCollision {
    fn separation(&self, ctx: &EvalContext, (a, b): (usize, usize)) -> Option<Separation> {
        let (a, b) = (&self.bodies[a], &self.bodies[b]);
        separation(&a.shape, ctx.kinematics.pose(a.frame), &b.shape, ctx.kinematics.pose(b.frame))
    }

    /// Whether the broad phase puts the pair at least the margin apart (`placed` current): its
    /// hinge is then 0, as the exact row's would be (`phi <= 0` is zeroed).
    fn culled(&self, (a, b): (usize, usize)) -> bool {
        bound_at_least(&self.placed[a], &self.placed[b], self.margin)
    }

    /// `margin - d` of a pair and, when asked, its Jacobian row.
    fn pair(&self, ctx: &EvalContext, pair: (usize, usize), out: Option<(&mut DMatrixViewMut<'_, f64>, usize)>) -> f64 {
        let Some(s) = self.separation(ctx, pair) else {
            return f64::NAN; // parry cannot compare these shapes: surfaces as an error, not a wrong value
        };
        if let Some((jacobian, row)) = out {
            let (a, b) = (&self.bodies[pair.0], &self.bodies[pair.1]);
            let lever = |body: &Body, p: &Point3<f64>| p.coords - ctx.kinematics.pose(body.frame).translation.vector;
            set_pair_row(
                jacobian,
                row,
                (ctx.kinematics.frame_jacobian(a.frame), lever(a, &s.point_a)),
                (ctx.kinematics.frame_jacobian(b.frame), lever(b, &s.point_b)),
                &s.normal_a,
            );
        }
        self.margin - s.distance
    }
}

impl TaskMap for SelfCollision {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        let robot = kinematics.robot().clone();
        let model = robot.model();
        let index = |name: &str| {
            model.link_index(name).ok_or_else(|| {
                let names: Vec<&str> = model.links().iter().map(|l| l.name()).collect();
                TaskMapError::Invalid(format!("unknown link '{name}'; links are: {}", names.join(", ")))
            })
        };
        let links: Vec<usize> = match &self.params.links {
            Some(names) => names.iter().map(|n| index(n)).collect::<Result<_, _>>()?,
            None => (0..model.links().len()).collect(),
        };
        let disabled: Vec<(usize, usize)> =
            self.params.disable.iter().map(|[a, b]| Ok((index(a)?, index(b)?))).collect::<Result<_, TaskMapError>>()?;
        self.bodies.clear();
        for link in links {
            let frame = kinematics.add_frame(FrameRequest::link(model.links()[link].name()))?;
            let before = self.bodies.len();
            for c in model.links()[link].collisions() {
                if let Some(shape) = placed_shape(&c.geometry, &c.origin) {
                    self.bodies.push(Body { link, frame, shape });
                }
            }
            if self.params.links.is_some() && self.bodies.len() == before {
                return Err(TaskMapError::Invalid(format!(
                    "link '{}' has no collision geometry to check (none in the URDF, or its meshes were not loaded)",
                    model.links()[link].name()
                )));
            }
        }
        self.pairs.clear();
        for a in 0..self.bodies.len() {
            for b in a + 1..self.bodies.len() {
                let (la, lb) = (self.bodies[a].link, self.bodies[b].link);
                let listed = disabled.iter().any(|&(x, y)| (x, y) == (la, lb) || (y, x) == (la, lb));
                if model.collisions_checked(la, lb) && !listed {
                    self.pairs.push((a, b));
                }
            }
        }
        if self.pairs.is_empty() {
            return Err(TaskMapError::Invalid(
                "no pair of collision shapes to check: links without collision geometry, or every pair adjacent or disabled".into(),
            ));
        }
        self.placed = vec![PlacedBound::default(); self.bodies.len()];
        self.pair_phi = vec![0.0; self.pairs.len()];
        self.pair_jacobian = DMatrix::zeros(self.pairs.len(), kinematics.dof());
        Ok(())
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        if self.params.aggregate.is_some() { 1 } else { self.pairs.len() }
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], mut jacobian: Option<DMatrixViewMut<'_, f64>>) {
        if let Some(sharpness) = self.params.aggregate {
            // Taken out for the loop (no allocation: an empty matrix holds no buffer).
            let mut pair_jacobian = std::mem::replace(&mut self.pair_jacobian, DMatrix::zeros(0, 0));
            let mut pair_phi = std::mem::take(&mut self.pair_phi);
            let mut rows = pair_jacobian.rows_mut(0, self.pairs.len());
            for (row, &pair) in self.pairs.iter().enumerate() {
                let out = jacobian.is_some().then_some((&mut rows, row));
                pair_phi[row] = self.pair(ctx, pair, out);
            }
            (self.pair_jacobian, self.pair_phi) = (pair_jacobian, pair_phi);
            // Shifted by the largest term so that no exponential overflows.
            let top = self.pair_phi.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let sum: f64 = self.pair_phi.iter().map(|p| (sharpness * (p - top)).exp()).sum();
            phi[0] = top + sum.ln() / sharpness;
            if let Some(j) = jacobian.as_mut() {
                j.fill(0.0);
                for (row, p) in self.pair_phi.iter().enumerate() {
                    let weight = (sharpness * (p - top)).exp() / sum;
                    for k in 0..j.ncols() {
                        j[(0, k)] += weight * self.pair_jacobian[(row, k)];
                    }
                }
            }
            return;
        }
        if self.params.hinge {
            for (placed, body) in self.placed.iter_mut().zip(&self.bodies) {
                *placed = body.shape.bound.placed(ctx.kinematics.pose(body.frame));
            }
        }
        for (row, &pair) in self.pairs.iter().enumerate() {
            if self.params.hinge && self.culled(pair) {
                phi[row] = 0.0;
                if let Some(j) = jacobian.as_mut() {
                    j.row_mut(row).fill(0.0);
                }
                continue;
            }
            phi[row] = self.pair(ctx, pair, jacobian.as_mut().map(|j| (j, row)));
            if self.params.hinge && phi[row] <= 0.0 {
                phi[row] = 0.0;
                if let Some(j) = jacobian.as_mut() {
                    j.row_mut(row).fill(0.0);
                }
            }
        }
    }

    fn differentiable_at(&self, ctx: &EvalContext) -> bool {
        self.pairs.iter().all(|&pair| {
            self.separation(ctx, pair).is_some_and(|s| collision_row_differentiable(&s, self.margin, self.params.hinge))
        })
    }
}

inventory::submit! { TaskMapPlugin::new::<SelfCollision>("SelfCollision", "margin - signed distance between the robot's own collision bodies (one row per non-adjacent pair, or a smooth maximum).", "links: [lwr_link_1, lwr_link_2, lwr_link_3, lwr_link_4, lwr_link_5, lwr_link_6, lwr_link_7, lwr_gripper]\nmargin: 0.01\n") }
