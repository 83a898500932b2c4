//! A cheap lower bound on the signed distance between two placed shapes: the broad phase that
//! lets a map skip the exact query (GJK/EPA) for pairs surely farther apart than it cares about.
//!
//! Every shape carries a bounding capsule, a segment `[p, q]` and a radius holding the solid (a
//! capsule or a ball exactly, a cylinder by its axis and radius, a box by its longest axis and
//! the half-diagonal of its other two, a mesh hull by its bounding sphere), and a box or a
//! half-space carries its faces' planes. A solid lies inside each of its faces' half-spaces,
//! so its distance to another solid is at least that half-space's; the capsules' distance
//! bounds it too:
//! ```text
//! lb(A, B) = max( d(seg_A, seg_B) - r_A - r_B,
//!                 max over faces f of B of  min(s_f(p_A), s_f(q_A)) - r_A,
//!                 the same with A and B swapped )   <=   d(A, B)
//! ```
//! with `s_f` the signed distance to the plane of face `f` (positive outside). It is exact for
//! two capsules or balls, and for a capsule over a box face or a half-space when the closest
//! point is on that face.

use nalgebra::{Isometry3, Point3, Vector3};

/// What [`distance_lower_bound`] knows of one shape, in its owner's frame.
#[derive(Debug, Clone)]
pub struct Bound {
    /// The bounding capsule; `None` for a half-space (unbounded).
    capsule: Option<Capsule>,
    faces: Faces,
}

#[derive(Debug, Clone, Copy)]
struct Capsule {
    p: Point3<f64>,
    q: Point3<f64>,
    radius: f64,
}

#[derive(Debug, Clone)]
enum Faces {
    None,
    /// A box at `pose` (owner frame) with these half extents, inflated by `radius`.
    Box {
        pose: Isometry3<f64>,
        half: Vector3<f64>,
        radius: f64,
    },
    /// The solid below the plane through `origin` with outward unit `normal` (owner frame).
    HalfSpace {
        origin: Point3<f64>,
        normal: Vector3<f64>,
    },
}

impl Bound {
    /// A capsule (or, with `half_length = 0`, a ball): its axis is `pose`'s z.
    pub(crate) fn capsule(pose: &Isometry3<f64>, half_length: f64, radius: f64) -> Self {
        let half = pose.rotation * Vector3::new(0.0, 0.0, half_length);
        let centre = Point3::from(pose.translation.vector);
        Bound { capsule: Some(Capsule { p: centre - half, q: centre + half, radius }), faces: Faces::None }
    }

    /// A box with half extents `half` at `pose`, inflated by `radius`.
    pub(crate) fn cuboid(pose: &Isometry3<f64>, half: Vector3<f64>, radius: f64) -> Self {
        let longest = half.imax();
        let mut axis = Vector3::zeros();
        axis[longest] = half[longest];
        let others = (half.norm_squared() - half[longest].powi(2)).max(0.0).sqrt();
        let centre = Point3::from(pose.translation.vector);
        let axis = pose.rotation * axis;
        Bound {
            capsule: Some(Capsule { p: centre - axis, q: centre + axis, radius: others + radius }),
            faces: Faces::Box { pose: *pose, half, radius },
        }
    }

    /// The half-space below the plane through `pose`'s origin with outward `normal` (unit, in
    /// `pose`'s frame).
    pub(crate) fn half_space(pose: &Isometry3<f64>, normal: Vector3<f64>) -> Self {
        Bound {
            capsule: None,
            faces: Faces::HalfSpace { origin: Point3::from(pose.translation.vector), normal: pose.rotation * normal },
        }
    }

    /// In world coordinates for an owner at `owner` (once per shape and evaluation: each pair
    /// then costs a segment distance and a few plane tests).
    pub fn placed(&self, owner: &Isometry3<f64>) -> PlacedBound {
        let capsule = self.capsule.map(|c| Capsule { p: owner * c.p, q: owner * c.q, radius: c.radius });
        let faces = match &self.faces {
            Faces::None => Faces::None,
            Faces::Box { pose, half, radius } => Faces::Box { pose: owner * pose, half: *half, radius: *radius },
            Faces::HalfSpace { origin, normal } => {
                Faces::HalfSpace { origin: owner * origin, normal: owner.rotation * normal }
            }
        };
        PlacedBound { capsule, faces }
    }
}

/// A [`Bound`] in world coordinates.
#[derive(Debug, Clone)]
pub struct PlacedBound {
    capsule: Option<Capsule>,
    faces: Faces,
}

impl Default for PlacedBound {
    /// Bounds nothing (a buffer's filler until placed).
    fn default() -> Self {
        PlacedBound { capsule: None, faces: Faces::None }
    }
}

/// A lower bound on the signed distance between two placed shapes (see the module's text);
/// `-inf` when nothing bounds it (two half-spaces).
pub fn distance_lower_bound(a: &PlacedBound, b: &PlacedBound) -> f64 {
    let mut bound = f64::NEG_INFINITY;
    if let (Some(x), Some(y)) = (&a.capsule, &b.capsule) {
        bound = bound.max(segment_distance(x, y) - x.radius - y.radius);
    }
    if let Some(x) = &a.capsule {
        bound = bound.max(face_bound(&b.faces, x));
    }
    if let Some(y) = &b.capsule {
        bound = bound.max(face_bound(&a.faces, y));
    }
    bound
}

/// Whether [`distance_lower_bound`] is at least `threshold`, stopping at the first of its
/// terms that is (the capsules' first): what a broad phase asks, at a fraction of the cost
/// for the pairs it culls.
pub fn bound_at_least(a: &PlacedBound, b: &PlacedBound, threshold: f64) -> bool {
    if let (Some(x), Some(y)) = (&a.capsule, &b.capsule)
        && segment_distance(x, y) - x.radius - y.radius >= threshold
    {
        return true;
    }
    a.capsule.as_ref().is_some_and(|x| face_bound(&b.faces, x) >= threshold)
        || b.capsule.as_ref().is_some_and(|y| face_bound(&a.faces, y) >= threshold)
}

/// The largest distance from a face's half-space to the capsule (`-inf` without faces).
fn face_bound(faces: &Faces, capsule: &Capsule) -> f64 {
    match faces {
        Faces::None => f64::NEG_INFINITY,
        Faces::HalfSpace { origin, normal } => {
            (capsule.p - origin).dot(normal).min((capsule.q - origin).dot(normal)) - capsule.radius
        }
        Faces::Box { pose, half, radius } => {
            let (p, q) = (pose.inverse_transform_point(&capsule.p), pose.inverse_transform_point(&capsule.q));
            let outside = (0..3)
                .map(|k| (p[k].min(q[k]) - half[k]).max(-p[k].max(q[k]) - half[k]))
                .fold(f64::NEG_INFINITY, f64::max);
            outside - radius - capsule.radius
        }
    }
}

/// The distance between the two capsules' segments (Ericson, Real-Time Collision Detection
/// 5.1.9: the closest parameters clamped to the segments in turn).
fn segment_distance(x: &Capsule, y: &Capsule) -> f64 {
    const TINY: f64 = 1e-18;
    let (d1, d2, r) = (x.q - x.p, y.q - y.p, x.p - y.p);
    let (a, e, f) = (d1.norm_squared(), d2.norm_squared(), d2.dot(&r));
    let (s, t) = if a <= TINY && e <= TINY {
        (0.0, 0.0)
    } else if a <= TINY {
        (0.0, (f / e).clamp(0.0, 1.0))
    } else {
        let c = d1.dot(&r);
        if e <= TINY {
            ((-c / a).clamp(0.0, 1.0), 0.0)
        } else {
            let b = d1.dot(&d2);
            let denominator = a * e - b * b;
            let s = if denominator > TINY { ((b * f - c * e) / denominator).clamp(0.0, 1.0) } else { 0.0 };
            let t = (b * s + f) / e;
            if t < 0.0 {
                ((-c / a).clamp(0.0, 1.0), 0.0)
            } else if t > 1.0 {
                (((b - c) / a).clamp(0.0, 1.0), 1.0)
            } else {
                (s, t)
            }
        }
    };
    ((x.p + d1 * s) - (y.p + d2 * t)).norm()
}
