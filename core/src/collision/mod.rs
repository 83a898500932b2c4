//! The one place where oxotica's nalgebra types meet parry3d's (glam) types, and the signed
//! distance query every collision-aware map uses.
//!
//! Conventions: cylinders and capsules are z-aligned as in URDF (parry's cylinder is y-aligned;
//! the conversion adds the rotation); a half-space is the solid below the plane through its
//! frame's origin with the given outward normal.

use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use parry3d_f64::math::{Pose, Rotation, Vector};
use parry3d_f64::shape::{SharedShape, SupportMap};

use std::sync::Arc;

use crate::mesh::HullSupport;
use crate::robot::Geometry;

mod bound;
mod spheres;
pub use bound::{Bound, PlacedBound, bound_at_least, distance_lower_bound};
pub use spheres::{FixedShape, Sphere, sphere_cover};

pub fn to_parry_vector(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

pub fn from_parry_vector(v: Vector) -> Vector3<f64> {
    Vector3::new(v.x, v.y, v.z)
}

pub fn to_parry_pose(pose: &Isometry3<f64>) -> Pose {
    let q = pose.rotation.quaternion();
    Pose::from_parts(to_parry_vector(&pose.translation.vector), Rotation::from_xyzw(q.i, q.j, q.k, q.w))
}

/// A parry shape, inflated by `radius`, and where it sits in its owner's frame (link or
/// scene object). Capsules are kept as their segment with the capsule radius: parry's
/// distance to a segment is exact (GJK on polytopes terminates on the true closest
/// features), while its GJK on the rounded capsule stops short of the minimum (errors of
/// ~1e-5 m were measured against a box).
#[derive(Clone)]
pub struct PlacedShape {
    pub shape: SharedShape,
    /// Inflation: the solid is every point within `radius` of `shape`.
    pub radius: f64,
    /// Pose of the parry shape in the owner's frame (the geometry origin, plus parry's own
    /// axis convention where it differs from URDF's).
    pub local: Isometry3<f64>,
    /// A mesh hull's fast support function (see [`crate::mesh::HullSupport`]).
    pub support: Option<Arc<HullSupport>>,
    /// What the broad phase knows of the solid ([`distance_lower_bound`]), in the owner's frame.
    pub bound: Bound,
}

impl std::fmt::Debug for PlacedShape {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PlacedShape")
            .field("shape", &self.shape.shape_type())
            .field("radius", &self.radius)
            .field("local", &self.local)
            .finish()
    }
}

/// Builds the parry shape of a geometry placed at `origin`; `None` for mesh files not loaded.
pub fn placed_shape(geometry: &Geometry, origin: &Isometry3<f64>) -> Option<PlacedShape> {
    let z_from_y = || UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2);
    let (shape, radius, local, bound) = match geometry {
        Geometry::Box { size } => (
            SharedShape::cuboid(size.x / 2.0, size.y / 2.0, size.z / 2.0),
            0.0,
            *origin,
            Bound::cuboid(origin, size / 2.0, 0.0),
        ),
        Geometry::Sphere { radius } => (SharedShape::ball(*radius), 0.0, *origin, Bound::capsule(origin, 0.0, *radius)),
        Geometry::Cylinder { radius, length } => (
            SharedShape::cylinder(length / 2.0, *radius),
            0.0,
            origin * Isometry3::from_parts(Default::default(), z_from_y()),
            Bound::capsule(origin, length / 2.0, *radius),
        ),
        Geometry::Capsule { radius, length } => {
            let half = Vector::new(0.0, 0.0, length / 2.0);
            (SharedShape::segment(-half, half), *radius, *origin, Bound::capsule(origin, length / 2.0, *radius))
        }
        Geometry::HalfSpace { normal } => (
            SharedShape::halfspace(to_parry_vector(&normal.normalize())),
            0.0,
            *origin,
            Bound::half_space(origin, normal.normalize()),
        ),
        Geometry::Convex(mesh) => {
            let sphere = mesh.shape.compute_local_bounding_sphere();
            let centre = origin * Isometry3::translation(sphere.center.x, sphere.center.y, sphere.center.z);
            return Some(PlacedShape {
                shape: mesh.shape.clone(),
                radius: 0.0,
                local: *origin,
                support: mesh.support.clone(),
                bound: Bound::capsule(&centre, 0.0, sphere.radius),
            });
        }
        Geometry::Mesh { .. } => return None,
    };
    Some(PlacedShape { shape, radius, local, support: None, bound })
}

/// Closest points of two shapes, with the signed distance (negative when they overlap).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Separation {
    /// Signed distance: positive apart, negative the penetration depth.
    pub distance: f64,
    /// Witness point on the first shape, world coordinates.
    pub point_a: Point3<f64>,
    /// Witness point on the second shape, world coordinates.
    pub point_b: Point3<f64>,
    /// Unit normal at `point_a`, pointing out of the first shape (towards the second when apart).
    pub normal_a: Vector3<f64>,
}

/// Signed distance between two placed shapes whose owners are at `owner_a` and `owner_b`.
/// `None` when parry cannot compare the two shape types.
pub fn separation(
    a: &PlacedShape,
    owner_a: &Isometry3<f64>,
    b: &PlacedShape,
    owner_b: &Isometry3<f64>,
) -> Option<Separation> {
    let pose_a = to_parry_pose(&(owner_a * a.local));
    let pose_b = to_parry_pose(&(owner_b * b.local));
    let is_half_space = |s: &PlacedShape| s.shape.as_halfspace().is_some();
    // parry 0.31 gets (shape, half-space) wrong (distance measured from the far side) but
    // (half-space, shape) right: query in that order and swap the answer back.
    let core = if is_half_space(b) && !is_half_space(a) {
        contact(&pose_b, b, &pose_a, a).map(|s| Separation {
            distance: s.distance,
            point_a: s.point_b,
            point_b: s.point_a,
            normal_a: -s.normal_a,
        })
    } else {
        contact(&pose_a, a, &pose_b, b)
    }?;
    // Inflate both cores along the normal (it points from a to b, also when they overlap).
    Some(Separation {
        distance: core.distance - a.radius - b.radius,
        point_a: core.point_a + core.normal_a * a.radius,
        point_b: core.point_b - core.normal_a * b.radius,
        normal_a: core.normal_a,
    })
}

/// A lower bound on the signed distance between two placed shapes, capped at `limit`: `limit`
/// when they are at least that far apart, otherwise their distance (GJK run to convergence,
/// less its relative tolerance), and negative when they overlap or touch (within
/// [`DEGENERATE`]: a degenerate GJK stop on overlapping polytopes reads as touching, so
/// touching counts as overlap). What a free-step bound needs: how far each pair is, up to
/// what matters.
///
/// `direction` (world frame) warm-starts the search and gets the last separating direction
/// back: a pair's last one makes the next, nearby state's search short. It changes how fast
/// the answer comes, and the answer only within GJK's tolerance.
pub fn gap_up_to(
    a: &PlacedShape,
    owner_a: &Isometry3<f64>,
    b: &PlacedShape,
    owner_b: &Isometry3<f64>,
    limit: f64,
    direction: &mut Vector3<f64>,
) -> f64 {
    use parry3d_f64::query::gjk::{self, CsoPoint, GJKResult, VoronoiSimplex};
    let (Some(g1), Some(g2)) = (support_map(a), support_map(b)) else {
        // A half-space: parry's exact query.
        return separation(a, owner_a, b, owner_b).map_or(f64::NEG_INFINITY, |s| s.distance.min(limit));
    };
    let pose_a = owner_a * a.local;
    let pos12 = to_parry_pose(&pose_a).inv_mul(&to_parry_pose(&(owner_b * b.local)));
    let local = pose_a.rotation.inverse() * *direction;
    let start = match to_parry_vector(&local).try_normalize() {
        Some(d) => d,
        None => pos12.translation.try_normalize().unwrap_or(Vector::X),
    };
    let radii = a.radius + b.radius;
    let mut simplex = VoronoiSimplex::new();
    simplex.reset(CsoPoint::from_shapes(&pos12, g1, g2, start));
    match gjk::closest_points(&pos12, g1, g2, limit + radii, true, &mut simplex) {
        GJKResult::NoIntersection(found) => {
            *direction = pose_a.rotation * from_parry_vector(found);
            limit
        }
        GJKResult::ClosestPoints(p1, p2, normal) => {
            *direction = pose_a.rotation * from_parry_vector(normal);
            let core = (p2 - p1).length();
            if core <= DEGENERATE {
                return -f64::MIN_POSITIVE;
            }
            // GJK stops within a relative 1.5e-7 of the distance (from above).
            (core * (1.0 - 1e-6) - radii).min(limit)
        }
        _ => -f64::MIN_POSITIVE,
    }
}

/// A prediction beyond any distance in a workspace makes parry report separated pairs too.
const PREDICTION: f64 = 1e6;

fn contact(pose_a: &Pose, a: &PlacedShape, pose_b: &Pose, b: &PlacedShape) -> Option<Separation> {
    // A mesh hull goes through GJK with its own support function; every other pair through
    // parry's dispatcher (which has exact special cases for primitives).
    let found = if a.support.is_some() || b.support.is_some() {
        gjk_contact(pose_a, a, pose_b, b, None)
    } else {
        // `query::contact` answers in world coordinates.
        let contact = parry3d_f64::query::contact(pose_a, &*a.shape, pose_b, &*b.shape, PREDICTION).ok()?;
        contact.map(|c| Separation {
            distance: c.dist,
            point_a: from_parry_vector(c.point1).into(),
            point_b: from_parry_vector(c.point2).into(),
            normal_a: from_parry_vector(c.normal1),
        })
    };
    match found {
        Some(s) if s.distance.abs() > DEGENERATE => Some(s),
        _ => deepest_overlap(pose_a, a, pose_b, b).or(found),
    }
}

/// Below this, a distance between polytopes is re-examined (see [`deepest_overlap`]).
const DEGENERATE: f64 = 1e-9;

/// The shape's support function: a mesh hull's own, or parry's for convex primitives.
fn support_map(shape: &PlacedShape) -> Option<&dyn SupportMap> {
    match &shape.support {
        Some(hull) => Some(hull.as_ref()),
        None => shape.shape.as_support_map(),
    }
}

/// GJK (and EPA when they overlap) between two convex shapes, from `direction` (parry's
/// choice, the line between them, when `None`).
fn gjk_contact(
    pose_a: &Pose,
    a: &PlacedShape,
    pose_b: &Pose,
    b: &PlacedShape,
    direction: Option<Vector>,
) -> Option<Separation> {
    use parry3d_f64::query::contact::contact_support_map_support_map_with_params;
    use parry3d_f64::query::gjk::{GJKResult, VoronoiSimplex};
    let (g1, g2) = (support_map(a)?, support_map(b)?);
    let pos12 = pose_a.inv_mul(pose_b);
    let mut simplex = VoronoiSimplex::new();
    match contact_support_map_support_map_with_params(&pos12, g1, g2, PREDICTION, &mut simplex, direction) {
        // This one answers in the first shape's frame.
        GJKResult::ClosestPoints(p1, p2_1, normal1) => Some(Separation {
            distance: (p2_1 - p1).dot(normal1),
            point_a: from_parry_vector(pose_a.transform_point(p1)).into(),
            point_b: from_parry_vector(pose_a.transform_point(p2_1)).into(),
            normal_a: from_parry_vector(pose_a.rotation * normal1),
        }),
        _ => None,
    }
}

/// parry's GJK can stop on a degenerate simplex when two polytopes overlap deeply (links
/// passing through each other) and report them touching, distance ~0, without handing over to
/// EPA (or EPA fails and no contact is reported). The query is repeated from each axis
/// direction and the deepest penetration found is kept: a wrong "touching" only ever
/// overestimates the signed distance. Only convex (support-map) shapes; `None` otherwise.
fn deepest_overlap(pose_a: &Pose, a: &PlacedShape, pose_b: &Pose, b: &PlacedShape) -> Option<Separation> {
    [Vector::X, Vector::Y, Vector::Z, -Vector::X, -Vector::Y, -Vector::Z]
        .into_iter()
        .filter_map(|direction| gjk_contact(pose_a, a, pose_b, b, Some(direction)))
        .min_by(|x, y| x.distance.total_cmp(&y.distance))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn separated_and_penetrating_balls() {
        let ball = placed_shape(&Geometry::Sphere { radius: 0.5 }, &Isometry3::identity()).unwrap();
        let apart = separation(&ball, &Isometry3::identity(), &ball, &Isometry3::translation(2.0, 0.0, 0.0)).unwrap();
        assert!((apart.distance - 1.0).abs() < 1e-12);
        assert!((apart.point_a - Point3::new(0.5, 0.0, 0.0)).norm() < 1e-12);
        assert!((apart.normal_a - Vector3::x()).norm() < 1e-12);
        let overlap = separation(&ball, &Isometry3::identity(), &ball, &Isometry3::translation(0.8, 0.0, 0.0)).unwrap();
        assert!((overlap.distance + 0.2).abs() < 1e-12, "{}", overlap.distance);
    }

    #[test]
    fn cylinders_are_z_aligned() {
        let cylinder = placed_shape(&Geometry::Cylinder { radius: 0.1, length: 2.0 }, &Isometry3::identity()).unwrap();
        let ball = placed_shape(&Geometry::Sphere { radius: 0.1 }, &Isometry3::identity()).unwrap();
        // Along z the cylinder reaches 1.0; along x only 0.1.
        let above =
            separation(&cylinder, &Isometry3::identity(), &ball, &Isometry3::translation(0.0, 0.0, 1.5)).unwrap();
        assert!((above.distance - 0.4).abs() < 1e-9, "{}", above.distance);
        let beside =
            separation(&cylinder, &Isometry3::identity(), &ball, &Isometry3::translation(0.5, 0.0, 0.0)).unwrap();
        assert!((beside.distance - 0.3).abs() < 1e-9, "{}", beside.distance);
    }

    #[test]
    fn capsule_distance_is_exact_against_a_box() {
        // A capsule along z (segment |z| <= 0.2, radius 0.05) tilted over a box top face.
        let capsule = placed_shape(&Geometry::Capsule { radius: 0.05, length: 0.4 }, &Isometry3::identity()).unwrap();
        let cuboid =
            placed_shape(&Geometry::Box { size: Vector3::new(1.0, 1.0, 0.2) }, &Isometry3::identity()).unwrap();
        let tilt = Isometry3::from_parts(
            nalgebra::Translation3::new(0.1, 0.0, 0.5),
            UnitQuaternion::from_euler_angles(0.3, 0.0, 0.0),
        );
        let s = separation(&capsule, &tilt, &cuboid, &Isometry3::identity()).unwrap();
        // Lowest segment end: z = 0.5 - 0.2 cos(0.3); box top at z = 0.1.
        let expected = 0.5 - 0.2 * 0.3f64.cos() - 0.1 - 0.05;
        assert!((s.distance - expected).abs() < 1e-12, "{} vs {expected}", s.distance);
        assert!((s.normal_a + Vector3::z()).norm() < 1e-9);
        assert!((s.point_b.z - 0.1).abs() < 1e-12);
    }

    #[test]
    fn gap_up_to_is_the_distance_below_its_limit_and_the_limit_above() {
        // Random poses of a box and a capsule: below the limit the gap is the exact distance
        // (never more), above it the limit, and an overlap is negative.
        let cuboid =
            placed_shape(&Geometry::Box { size: Vector3::new(0.4, 0.2, 0.1) }, &Isometry3::identity()).unwrap();
        let capsule = placed_shape(&Geometry::Capsule { radius: 0.05, length: 0.3 }, &Isometry3::identity()).unwrap();
        let mut seed = 11u64;
        let mut random = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let (mut below, mut above, mut overlapping) = (0, 0, 0);
        for _ in 0..2000 {
            let pose = Isometry3::new(
                Vector3::new(random(), random(), random()),
                Vector3::new(3.0 * random(), 3.0 * random(), 3.0 * random()),
            );
            let limit = 0.2 * (random() + 0.5);
            let exact = separation(&cuboid, &Isometry3::identity(), &capsule, &pose).unwrap().distance;
            let mut direction = Vector3::new(random(), random(), random());
            let gap = gap_up_to(&cuboid, &Isometry3::identity(), &capsule, &pose, limit, &mut direction);
            if exact < 0.0 {
                overlapping += 1;
                assert!(gap < 0.0, "overlapping by {exact}, gap {gap}");
            } else if exact < limit {
                below += 1;
                // Short of it by at most the 1e-6 of the cores' distance it gives up to GJK's tolerance.
                let cores = exact + capsule.radius;
                assert!(gap <= exact && gap >= exact - 1e-6 * cores - 1e-12, "gap {gap}, distance {exact}");
            } else {
                above += 1;
                assert!(gap == limit || (exact - limit < 1e-9 && gap <= exact), "gap {gap}, limit {limit}, {exact}");
            }
        }
        assert!(below > 200 && above > 200 && overlapping > 100, "{below} below, {above} above, {overlapping} overlap");
    }

    #[test]
    fn half_space_distance() {
        let floor = placed_shape(&Geometry::HalfSpace { normal: Vector3::z() }, &Isometry3::identity()).unwrap();
        let ball = placed_shape(&Geometry::Sphere { radius: 0.1 }, &Isometry3::identity()).unwrap();
        let at = Isometry3::translation(0.3, 0.2, 0.5);
        let s = separation(&ball, &at, &floor, &Isometry3::identity()).unwrap();
        assert!((s.distance - 0.4).abs() < 1e-12, "{s:?}");
        assert!((s.normal_a + Vector3::z()).norm() < 1e-12);
        assert!((s.point_a - Point3::new(0.3, 0.2, 0.4)).norm() < 1e-12);
        assert!((s.point_b - Point3::new(0.3, 0.2, 0.0)).norm() < 1e-12);
        let flipped = separation(&floor, &Isometry3::identity(), &ball, &at).unwrap();
        assert_eq!((flipped.point_a, flipped.point_b), (s.point_b, s.point_a));
    }
}
