//! CollisionDistance: keep robot link shapes a margin away from scene objects.
//!
//! One row per pair (robot collision shape `i`, scene object `k`):
//! `phi = margin - d(x)` (m), an inequality `phi <= 0` (or a cost), where `d` is the signed
//! distance between the two shapes from parry3d: positive apart, minus the penetration depth
//! when they overlap. With `p` the witness point on the robot shape and `n` the unit normal
//! out of it (towards the object), moving the robot by `dx` changes `d` by `-n . J_v(p) dx`
//! (the object is fixed), so `J = n^T J_v(p) = n . J_v + ((p - o) x n) . J_w` for the link
//! frame at `o`. Not differentiable where the closest features switch or the shapes just
//! touch; states where a pair touches are declared. Meshes take part as their convex hulls (or
//! decompositions); mesh files a config did not load (`robot.meshes: ignore`) are left out.
//!
//! As a cost, `margin - d` would pull every link towards `margin` from every object; set
//! `hinge: true` for `phi = max(0, margin - d)` (zero, with a zero Jacobian row, for pairs
//! clearer than the margin; not differentiable where `d = margin`, declared).
//!
//! `cutoff: c` (m, above the margin) saturates the distance: `phi = margin - min(d, c)`, with a
//! zero Jacobian row beyond `c`. The inequality `phi <= 0` keeps exactly its feasible set
//! (`min(d, c) >= margin` iff `d >= margin`), but a pair the broad phase's lower bound already
//! puts beyond `c` ([`oxotica_core::collision::distance_lower_bound`]) costs no exact query: on a trajectory, where most
//! pairs are far at most steps, that is most of the evaluation. A solver sees a saturated row
//! only when a step brings the pair within `c`, so `c` should exceed the distance a link moves
//! in one iteration. Not differentiable where `d = c`, declared.

use nalgebra::DMatrixViewMut;
use oxotica_core::collision::{PlacedBound, PlacedShape, bound_at_least, placed_shape, separation};
use oxotica_core::task_map::set_row;
use oxotica_core::{
    EvalContext, FrameId, FrameRequest, FromParams, Kinematics, ObjectId, ParamError, Scene, TaskMap, TaskMapError,
    TaskMapPlugin,
};
use serde::Deserialize;

use crate::common::{TOUCHING, collision_row_differentiable, non_negative};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CollisionDistanceParams {
    /// Robot links to check (default: every link with collision geometry).
    #[serde(default)]
    pub links: Option<Vec<String>>,
    /// Scene objects to check against (default: every colliding object).
    #[serde(default)]
    pub objects: Option<Vec<String>>,
    /// Clearance to keep (m).
    #[serde(default)]
    pub margin: f64,
    /// `max(0, margin - d)`: for use as a cost (default false: an inequality's `margin - d`).
    #[serde(default)]
    pub hinge: bool,
    /// Distance (m, above `margin`) beyond which a pair's row saturates at `margin - cutoff`
    /// and is not queried exactly (default: none, every pair exact).
    #[serde(default)]
    pub cutoff: Option<f64>,
}

struct LinkShape {
    frame: FrameId,
    shape: PlacedShape,
}

pub struct CollisionDistance {
    params: CollisionDistanceParams,
    margin: f64,
    link_shapes: Vec<LinkShape>,
    objects: Vec<ObjectId>,
    /// The broad phase's bounds of the link shapes and the objects, placed once an update.
    placed_links: Vec<PlacedBound>,
    placed_objects: Vec<PlacedBound>,
}

impl FromParams for CollisionDistance {
    type Params = CollisionDistanceParams;
    fn from_params(params: CollisionDistanceParams) -> Result<Self, ParamError> {
        let margin = non_negative("margin", params.margin)?;
        if let Some(cutoff) = params.cutoff
            && !(cutoff.is_finite() && cutoff > margin)
        {
            return Err(ParamError::at("cutoff", format!("must be finite and above margin ({margin}), got {cutoff}")));
        }
        Ok(CollisionDistance {
            params,
            margin,
            link_shapes: Vec::new(),
            objects: Vec::new(),
            placed_links: Vec::new(),
            placed_objects: Vec::new(),
        })
    }
}

impl CollisionDistance {
    /// `(row, link shape, object)` for every pair, in row order.
    fn pairs(&self) -> impl Iterator<Item = (usize, &LinkShape, ObjectId)> {
        self.pair_indices().map(|(row, i, k)| (row, &self.link_shapes[i], self.objects[k]))
    }

    /// `(row, link shape index, object index)` for every pair, in row order.
    fn pair_indices(&self) -> impl Iterator<Item = (usize, usize, usize)> + use<> {
        let (shapes, per_shape) = (self.link_shapes.len(), self.objects.len());
        (0..shapes).flat_map(move |i| (0..per_shape).map(move |k| (i * per_shape + k, i, k)))
    }
}

impl TaskMap for CollisionDistance {
    fn setup(&mut self, kinematics: &mut Kinematics, scene: &Scene) -> Result<(), TaskMapError> {
        let robot = kinematics.robot().clone();
        let model = robot.model();
        let links: Vec<usize> = match &self.params.links {
            Some(names) => names
                .iter()
                .map(|n| kinematics.add_frame(FrameRequest::link(n)).map(|_| model.link_index(n).expect("known link")))
                .collect::<Result<_, _>>()?,
            None => (0..model.links().len()).filter(|&l| !model.links()[l].collisions().is_empty()).collect(),
        };
        self.link_shapes.clear();
        for link in links {
            let frame = kinematics.add_frame(FrameRequest::link(model.links()[link].name()))?;
            let before = self.link_shapes.len();
            for c in model.links()[link].collisions() {
                if let Some(shape) = placed_shape(&c.geometry, &c.origin) {
                    self.link_shapes.push(LinkShape { frame, shape });
                }
            }
            if self.params.links.is_some() && self.link_shapes.len() == before {
                return Err(TaskMapError::Invalid(format!(
                    "link '{}' has no collision geometry to check (none in the URDF, or its meshes were not loaded)",
                    model.links()[link].name()
                )));
            }
        }
        self.objects = match &self.params.objects {
            Some(names) => names.iter().map(|n| scene.lookup(n)).collect::<Result<_, _>>()?,
            None => scene.objects().filter(|(_, o)| o.collides()).map(|(id, _)| id).collect(),
        };
        if let Some(&id) = self.objects.iter().find(|&&id| scene.object(id).shape().is_none()) {
            return Err(TaskMapError::Invalid(format!(
                "scene object '{}' has no collision shape",
                scene.object(id).name()
            )));
        }
        self.placed_links = vec![PlacedBound::default(); self.link_shapes.len()];
        self.placed_objects = vec![PlacedBound::default(); self.objects.len()];
        Ok(())
    }

    fn dim(&self, _ctx: &EvalContext) -> usize {
        self.link_shapes.len() * self.objects.len()
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], mut jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let cutoff = self.params.cutoff.unwrap_or(f64::INFINITY);
        if cutoff.is_finite() {
            for (placed, link) in self.placed_links.iter_mut().zip(&self.link_shapes) {
                *placed = link.shape.bound.placed(ctx.kinematics.pose(link.frame));
            }
            for (placed, &object) in self.placed_objects.iter_mut().zip(&self.objects) {
                let object = ctx.scene.object(object);
                *placed = object.shape().expect("checked in setup").bound.placed(object.pose());
            }
        }
        for (row, i, k) in self.pair_indices() {
            let link = &self.link_shapes[i];
            let object = ctx.scene.object(self.objects[k]);
            let object_shape = object.shape().expect("checked in setup");
            let link_pose = ctx.kinematics.pose(link.frame);
            let far = cutoff.is_finite() && bound_at_least(&self.placed_links[i], &self.placed_objects[k], cutoff);
            let separation = if far { None } else { separation(&link.shape, link_pose, object_shape, object.pose()) };
            let s = match separation {
                Some(s) if s.distance < cutoff || s.distance.is_nan() => s, // (NaN surfaces as an error)
                _ if far || separation.is_some() => {
                    // Saturated: beyond the cutoff, flat.
                    phi[row] = if self.params.hinge { 0.0 } else { self.margin - cutoff };
                    if let Some(j) = jacobian.as_mut() {
                        j.row_mut(row).fill(0.0);
                    }
                    continue;
                }
                _ => {
                    phi[row] = f64::NAN; // parry cannot compare these shapes: surfaces as an error, not a wrong value
                    continue;
                }
            };
            phi[row] = self.margin - s.distance;
            if self.params.hinge && phi[row] <= 0.0 {
                phi[row] = 0.0;
                if let Some(j) = jacobian.as_mut() {
                    j.row_mut(row).fill(0.0);
                }
                continue;
            }
            if let Some(j) = jacobian.as_mut() {
                let lever = s.point_a.coords - link_pose.translation.vector;
                set_row(j, row, ctx.kinematics.frame_jacobian(link.frame), &s.normal_a, &lever.cross(&s.normal_a));
            }
        }
    }

    fn differentiable_at(&self, ctx: &EvalContext) -> bool {
        self.pairs().all(|(_, link, object)| {
            let object = ctx.scene.object(object);
            let shape = object.shape().expect("checked in setup");
            separation(&link.shape, ctx.kinematics.pose(link.frame), shape, object.pose()).is_some_and(|s| {
                let at_cutoff = self.params.cutoff.is_some_and(|c| (s.distance - c).abs() <= TOUCHING);
                collision_row_differentiable(&s, self.margin, self.params.hinge) && !at_cutoff
            })
        })
    }
}

inventory::submit! { TaskMapPlugin::new::<CollisionDistance>("CollisionDistance", "margin - signed distance between robot link shapes and scene objects (one row per pair, m).", "links: [lwr_link_3, lwr_link_4, lwr_link_5, lwr_link_6, lwr_gripper]\nmargin: 0.05\n") }
