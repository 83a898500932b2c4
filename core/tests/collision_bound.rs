//! The broad phase's lower bound never exceeds the exact signed distance, for every pair of
//! shape kinds at random poses (apart and overlapping), is exact for two capsules, and is
//! tight enough to be worth having (close to the distance for a capsule over a box's face).

use std::path::Path;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use oxotica_core::Geometry;
use oxotica_core::collision::{PlacedShape, bound_at_least, distance_lower_bound, placed_shape, separation};
use oxotica_core::mesh::{Convexity, MeshLimits, convex_mesh};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

fn shapes() -> Vec<(&'static str, PlacedShape)> {
    let tilted =
        Isometry3::from_parts(Translation3::new(0.02, -0.01, 0.05), UnitQuaternion::from_euler_angles(0.4, 0.2, -0.3));
    let mesh = convex_mesh(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data/meshes/cylinder.stl"),
        Vector3::new(1.0, 1.0, 1.0),
        Convexity::Hull,
        &MeshLimits::default(),
    )
    .unwrap();
    [
        ("box", Geometry::Box { size: Vector3::new(0.3, 0.1, 0.05) }),
        ("flat box", Geometry::Box { size: Vector3::new(0.6, 1.2, 0.05) }),
        ("sphere", Geometry::Sphere { radius: 0.07 }),
        ("cylinder", Geometry::Cylinder { radius: 0.04, length: 0.3 }),
        ("capsule", Geometry::Capsule { radius: 0.05, length: 0.2 }),
        ("half-space", Geometry::HalfSpace { normal: Vector3::new(0.1, 0.2, 1.0) }),
        ("mesh hull", Geometry::Convex(mesh)),
    ]
    .into_iter()
    .map(|(name, geometry)| (name, placed_shape(&geometry, &tilted).unwrap()))
    .collect()
}

fn random_pose(rng: &mut StdRng, spread: f64) -> Isometry3<f64> {
    let mut v = || spread * (2.0 * rng.random::<f64>() - 1.0);
    let translation = Translation3::new(v(), v(), v());
    let rotation = UnitQuaternion::from_euler_angles(3.0 * v() / spread, 3.0 * v() / spread, 3.0 * v() / spread);
    Isometry3::from_parts(translation, rotation)
}

#[test]
fn the_bound_never_exceeds_the_signed_distance() {
    let mut rng = StdRng::seed_from_u64(11);
    let shapes = shapes();
    let mut checked = 0;
    for (name_a, a) in &shapes {
        for (name_b, b) in &shapes {
            if name_a == name_b && *name_a == "half-space" {
                continue; // parry compares no two half-spaces
            }
            for trial in 0..300 {
                // Near (often overlapping) and far poses.
                let spread = if trial % 2 == 0 { 0.2 } else { 1.0 };
                let (pose_a, pose_b) = (random_pose(&mut rng, spread), random_pose(&mut rng, spread));
                let Some(exact) = separation(a, &pose_a, b, &pose_b) else { continue };
                let (placed_a, placed_b) = (a.bound.placed(&pose_a), b.bound.placed(&pose_b));
                let bound = distance_lower_bound(&placed_a, &placed_b);
                assert!(
                    bound <= exact.distance + 1e-9,
                    "{name_a} vs {name_b}: bound {bound} above the distance {}",
                    exact.distance
                );
                // The early-exit question agrees with the bound on either side of it.
                for threshold in [bound - 1e-3, bound, bound + 1e-3, exact.distance] {
                    assert_eq!(
                        bound_at_least(&placed_a, &placed_b, threshold),
                        bound >= threshold,
                        "{name_a} vs {name_b}: bound {bound}, threshold {threshold}"
                    );
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 10_000, "{checked}");
}

#[test]
fn two_capsules_are_bounded_exactly() {
    let mut rng = StdRng::seed_from_u64(12);
    let capsule = placed_shape(&Geometry::Capsule { radius: 0.03, length: 0.25 }, &Isometry3::identity()).unwrap();
    let ball = placed_shape(&Geometry::Sphere { radius: 0.05 }, &Isometry3::identity()).unwrap();
    for (a, b) in [(&capsule, &capsule), (&capsule, &ball), (&ball, &ball)] {
        for _ in 0..500 {
            let (pose_a, pose_b) = (random_pose(&mut rng, 0.5), random_pose(&mut rng, 0.5));
            let exact = separation(a, &pose_a, b, &pose_b).unwrap().distance;
            let bound = distance_lower_bound(&a.bound.placed(&pose_a), &b.bound.placed(&pose_b));
            assert!((bound - exact).abs() < 1e-9, "{bound} vs {exact}");
        }
    }
}

#[test]
fn a_capsule_over_a_table_is_bounded_by_the_table_top() {
    // A table 1.2 m wide, a capsule 0.1 m above its top: its bounding capsule alone would say
    // nothing (radius ~0.67 m), its top face says 0.1.
    let table = placed_shape(&Geometry::Box { size: Vector3::new(0.6, 1.2, 0.05) }, &Isometry3::identity()).unwrap();
    let capsule = placed_shape(&Geometry::Capsule { radius: 0.02, length: 0.2 }, &Isometry3::identity()).unwrap();
    let above =
        Isometry3::from_parts(Translation3::new(0.1, 0.3, 0.025 + 0.1 + 0.02 + 0.1), UnitQuaternion::identity());
    let bound = distance_lower_bound(&capsule.bound.placed(&above), &table.bound.placed(&Isometry3::identity()));
    let exact = separation(&capsule, &above, &table, &Isometry3::identity()).unwrap().distance;
    assert!((exact - 0.1).abs() < 1e-9, "{exact}");
    assert!((bound - exact).abs() < 1e-9, "{bound} vs {exact}");
}
