//! Spheres whose union holds a convex shape: the cheapest proof that a link is clear of an
//! obstacle or of another link (every sphere clear), tried before GJK on the exact shape.
//!
//! A polyhedron (a mesh hull, a box) is cut into slabs across its longest extent (its
//! vertices' principal axis), each slab about a third of the shape's width thick; the piece
//! of the polyhedron in a slab is the hull of its vertices inside the slab and of the points
//! where its edges cross the slab's two planes, and one sphere holds those points, so it holds
//! the piece. A cylinder or capsule is cut the same way along its axis; a ball is itself. A
//! slab a third of the width thick makes each sphere ~5 % wider than the shape's cross-section.

use nalgebra::{Isometry3, Matrix3, Point3, Vector3};

use super::{PlacedShape, from_parry_vector};

/// A sphere, its centre in its owner's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    pub centre: Point3<f64>,
    pub radius: f64,
}

impl Sphere {
    /// Whether two spheres are at least `margin` apart.
    #[inline]
    pub fn apart(&self, other: &Sphere, margin: f64) -> bool {
        let reach = self.radius + other.radius + margin;
        (self.centre - other.centre).norm_squared() >= reach * reach
    }
}

/// A shape fixed in the world (a scene object), ready to tell spheres clear of it.
pub struct FixedShape {
    pose: parry3d_f64::math::Pose,
    shape: parry3d_f64::shape::SharedShape,
    radius: f64,
}

impl FixedShape {
    /// `shape` with its owner at `owner`.
    pub fn new(shape: &PlacedShape, owner: &Isometry3<f64>) -> Self {
        FixedShape {
            pose: super::to_parry_pose(&(owner * shape.local)),
            shape: shape.shape.clone(),
            radius: shape.radius,
        }
    }

    /// The distance from sphere `s` (world) to the shape, negative when they overlap: parry's
    /// point query (exact for primitives, hulls and half-spaces alike).
    #[inline]
    pub fn gap(&self, s: &Sphere) -> f64 {
        let centre = super::to_parry_vector(&s.centre.coords);
        self.shape.distance_to_point(&self.pose, centre, true) - s.radius - self.radius
    }
}

/// At most this many spheres a shape.
const MOST_SPHERES: usize = 24;

/// Spheres whose union holds `shape` (inflation included), in its owner's frame; `None` for
/// shapes it does not cover (a half-space, a compound of convex pieces).
pub fn sphere_cover(shape: &PlacedShape) -> Option<Vec<Sphere>> {
    let s = &shape.shape;
    let local = |spheres: Vec<Sphere>| -> Vec<Sphere> {
        spheres
            .into_iter()
            .map(|c| Sphere { centre: shape.local * c.centre, radius: c.radius + shape.radius })
            .collect()
    };
    if let Some(ball) = s.as_ball() {
        return Some(local(vec![Sphere { centre: Point3::origin(), radius: ball.radius }]));
    }
    if let Some(segment) = s.as_segment() {
        // A capsule: its core segment inflated by `r`. A point within `r` of an inner point
        // of the segment lies within sqrt(r^2 + (step / 2)^2) of the nearest centre (the
        // offsets are perpendicular); one within `r` of an end, within `r` of that end.
        let (a, b) = (Point3::from(from_parry_vector(segment.a)), Point3::from(from_parry_vector(segment.b)));
        let r = shape.radius;
        let length = (b - a).norm();
        let count = if r > 0.0 { ((1.5 * length / r).ceil() as usize).clamp(1, MOST_SPHERES) } else { 1 };
        let step = length / count as f64;
        let inner = if r > 0.0 { (r * r + step * step / 4.0).sqrt() - r } else { step / 2.0 };
        let mut spheres: Vec<Sphere> = (0..count)
            .map(|k| Sphere { centre: a + (b - a) * ((k as f64 + 0.5) / count as f64), radius: inner })
            .collect();
        spheres.extend([a, b].map(|centre| Sphere { centre, radius: 0.0 }));
        return Some(local(spheres));
    }
    if let Some(cylinder) = s.as_cylinder() {
        // parry's cylinder is along y.
        let h = cylinder.half_height;
        return Some(local(along_axis(Point3::new(0.0, -h, 0.0), Point3::new(0.0, h, 0.0), cylinder.radius)));
    }
    if let Some(cuboid) = s.as_cuboid() {
        let e = from_parry_vector(cuboid.half_extents);
        let corners: Vec<Point3<f64>> =
            (0..8).map(|k| Point3::new(sign(k, 0) * e.x, sign(k, 1) * e.y, sign(k, 2) * e.z)).collect();
        // Corners joined by an edge differ in one coordinate.
        let edges: Vec<[u32; 2]> =
            (0..8u32).flat_map(|a| (0..3).map(move |bit| [a, a ^ (1 << bit)])).filter(|[a, b]| a < b).collect();
        return Some(local(slabs(&corners, &edges)));
    }
    if let Some(hull) = s.as_convex_polyhedron() {
        let points: Vec<Point3<f64>> = hull.points().iter().map(|p| Point3::from(from_parry_vector(*p))).collect();
        let edges: Vec<[u32; 2]> = hull.edges().iter().map(|e| e.vertices).collect();
        return Some(local(slabs(&points, &edges)));
    }
    None
}

fn sign(k: usize, bit: usize) -> f64 {
    if k >> bit & 1 == 1 { 1.0 } else { -1.0 }
}

/// A cylinder of `radius` about the segment `a`-`b` (flat ends): one sphere a slab.
fn along_axis(a: Point3<f64>, b: Point3<f64>, radius: f64) -> Vec<Sphere> {
    let length = (b - a).norm();
    let count = ((1.5 * length / radius).ceil() as usize).clamp(1, MOST_SPHERES);
    let step = length / count as f64;
    (0..count)
        .map(|k| {
            let centre = a + (b - a) * ((k as f64 + 0.5) / count as f64);
            Sphere { centre, radius: (radius * radius + step * step / 4.0).sqrt() }
        })
        .collect()
}

/// A polyhedron given by its vertices and edges, cut into slabs along its principal axis.
fn slabs(points: &[Point3<f64>], edges: &[[u32; 2]]) -> Vec<Sphere> {
    let n = points.len() as f64;
    let centroid = points.iter().fold(Vector3::zeros(), |s, p| s + p.coords) / n;
    let covariance = points.iter().fold(Matrix3::zeros(), |s, p| {
        let d = p.coords - centroid;
        s + d * d.transpose()
    });
    let eigen = covariance.symmetric_eigen();
    let order = {
        let mut o = [0, 1, 2];
        o.sort_by(|&i, &j| eigen.eigenvalues[j].total_cmp(&eigen.eigenvalues[i]));
        o
    };
    let axis: Vector3<f64> = eigen.eigenvectors.column(order[0]).into();
    let extent = |dir: &Vector3<f64>| {
        let (lo, hi) = points.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            let t = p.coords.dot(dir);
            (lo.min(t), hi.max(t))
        });
        (lo, hi)
    };
    let (t0, t1) = extent(&axis);
    let width = order[1..]
        .iter()
        .map(|&i| {
            let (lo, hi) = extent(&eigen.eigenvectors.column(i).into());
            hi - lo
        })
        .fold(0.0, f64::max);
    let count = if width > 0.0 { ((3.0 * (t1 - t0) / width).ceil() as usize).clamp(1, MOST_SPHERES) } else { 1 };
    let t = |p: &Point3<f64>| p.coords.dot(&axis);
    let mut spheres = Vec::with_capacity(count);
    let mut piece = Vec::new();
    for k in 0..count {
        // The last slab ends exactly at the far extent, whatever the rounding.
        let (a, b) = (
            t0 + (t1 - t0) * k as f64 / count as f64,
            if k + 1 == count { t1 } else { t0 + (t1 - t0) * (k + 1) as f64 / count as f64 },
        );
        piece.clear();
        piece.extend(points.iter().filter(|p| (a..=b).contains(&t(p))).copied());
        for &[i, j] in edges {
            let (p, q) = (points[i as usize], points[j as usize]);
            let (tp, tq) = (t(&p), t(&q));
            for plane in [a, b] {
                if (tp - plane) * (tq - plane) < 0.0 {
                    piece.push(p + (q - p) * ((plane - tp) / (tq - tp)));
                }
            }
        }
        if piece.is_empty() {
            continue;
        }
        spheres.push(enclosing(&piece));
    }
    spheres
}

/// A sphere holding every point (the centre of their box, the farthest point's distance).
fn enclosing(points: &[Point3<f64>]) -> Sphere {
    let (lo, hi) =
        points.iter().fold((points[0].coords, points[0].coords), |(lo, hi), p| (lo.inf(&p.coords), hi.sup(&p.coords)));
    let centre = Point3::from((lo + hi) / 2.0);
    let radius = points.iter().map(|p| (p - centre).norm()).fold(0.0, f64::max);
    // Rounding in the slab cuts is far below this.
    Sphere { centre, radius: radius * (1.0 + 1e-12) + 1e-12 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::placed_shape;
    use crate::robot::Geometry;

    fn covered(spheres: &[Sphere], p: &Point3<f64>) -> bool {
        spheres.iter().any(|s| (p - s.centre).norm() <= s.radius)
    }

    /// Random points inside each shape (rejection-sampled in its box) lie in its spheres.
    #[test]
    fn every_point_of_the_shape_is_in_a_sphere() {
        let mut seed = 3u64;
        let mut random = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let hull_points: Vec<parry3d_f64::math::Vector> =
            (0..300).map(|_| parry3d_f64::math::Vector::new(0.6 * random(), 0.1 * random(), 0.15 * random())).collect();
        let hull = parry3d_f64::shape::SharedShape::convex_hull(&hull_points).unwrap();
        let origin = Isometry3::new(Vector3::new(0.1, -0.2, 0.3), Vector3::new(0.4, 0.2, -0.7));
        let mut shapes = vec![
            placed_shape(&Geometry::Box { size: Vector3::new(0.5, 0.1, 0.2) }, &origin).unwrap(),
            placed_shape(&Geometry::Cylinder { radius: 0.04, length: 0.5 }, &origin).unwrap(),
            placed_shape(&Geometry::Capsule { radius: 0.05, length: 0.3 }, &origin).unwrap(),
            placed_shape(&Geometry::Sphere { radius: 0.1 }, &origin).unwrap(),
        ];
        let mut mesh = shapes[0].clone();
        mesh.shape = hull;
        shapes.push(mesh);
        for shape in &shapes {
            let spheres = sphere_cover(shape).unwrap();
            let pose = crate::collision::to_parry_pose(&shape.local);
            let (mut inside, mut tried) = (0, 0);
            while inside < 2000 && tried < 2_000_000 {
                tried += 1;
                let p = shape.local * Point3::new(0.7 * random(), 0.7 * random(), 0.7 * random());
                let parry_point = crate::collision::to_parry_vector(&p.coords);
                if shape.shape.distance_to_point(&pose, parry_point, true) <= shape.radius {
                    inside += 1;
                    assert!(covered(&spheres, &p), "{:?}: {p} outside every sphere", shape.shape.shape_type());
                }
            }
            assert!(inside == 2000, "{:?}: only {inside} points inside", shape.shape.shape_type());
            // And tight: no sphere much wider than the shape.
            let widest = spheres.iter().map(|s| s.radius).fold(0.0, f64::max);
            assert!(widest < 0.6 * 0.7, "{:?}: a sphere of {widest}", shape.shape.shape_type());
        }
    }
}
