//! Collision maps on mesh geometry and the SelfCollision variants: the finite-difference suite
//! on a vendor-style arm whose links are meshes (hulls), CollisionDistance against a mesh
//! obstacle, hinge and aggregate self-collision, an SRDF's disabled pairs, and rows on a
//! folded LWR.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use nalgebra::{DMatrix, Isometry3, Vector3};
use oxotica_core::mesh::{Convexity, MeshLimits, convex_mesh};
use oxotica_core::testing::{JACOBIAN_TOLERANCE, TestEnvironment, check_jacobian, check_jacobian_in};
use oxotica_core::{Geometry, MeshOptions, Robot, TaskMap};

mod support;
use support::{build_yaml, lwr, plugin};

fn data(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/data").join(path)
}

fn toy_arm(srdf: bool) -> Arc<Robot> {
    let urdf = data("vendor/toy_arm_description/urdf/toy_arm.urdf");
    let robot = Robot::from_urdf_file_with_meshes(&urdf, &MeshOptions::default()).unwrap();
    Arc::new(if srdf { robot.with_srdf(&data("vendor/toy_arm_description/urdf/toy_arm.srdf")).unwrap() } else { robot })
}

fn self_collision(params: &str) -> Box<dyn TaskMap> {
    build_yaml(plugin("SelfCollision"), params).unwrap()
}

fn assert_passes(name: &str, report: &oxotica_core::testing::JacobianReport) {
    println!("{name}: rows {} max rel {:.2e} skipped {}", report.rows, report.max_rel_error, report.skipped);
    assert!(report.passed(), "{name} (tolerance {JACOBIAN_TOLERANCE}): {report:?}");
    assert!(report.rows > 0, "{name}");
}

#[test]
fn self_collision_of_a_mesh_arm_matches_finite_differences() {
    let mut map = self_collision("margin: 0.02");
    assert_passes("mesh arm, per pair", &check_jacobian(map.as_mut(), toy_arm(false), 200, 11).unwrap());
    let mut hinge = self_collision("margin: 0.3\nhinge: true");
    assert_passes("mesh arm, hinge", &check_jacobian(hinge.as_mut(), toy_arm(false), 200, 12).unwrap());
}

#[test]
fn the_hinge_and_the_aggregate_match_finite_differences_on_the_lwr() {
    let links =
        "links: [lwr_link_1, lwr_link_2, lwr_link_3, lwr_link_4, lwr_link_5, lwr_link_6, lwr_link_7, lwr_gripper]\n";
    for extra in ["margin: 0.05\nhinge: true\n", "margin: 0.02\naggregate: 40\n"] {
        let mut map = self_collision(&format!("{links}{extra}"));
        assert_passes(extra, &check_jacobian(map.as_mut(), lwr(), 200, 5).unwrap());
    }
}

#[test]
fn collision_distance_against_a_mesh_obstacle_matches_finite_differences() {
    let mut env = TestEnvironment::standard(lwr());
    let mesh =
        convex_mesh(&data("meshes/cylinder.stl"), Vector3::new(2.0, 2.0, 3.0), Convexity::Hull, &MeshLimits::default())
            .unwrap();
    env.scene.add("can", Isometry3::translation(0.45, -0.3, 0.6), Some(Geometry::Convex(mesh)), true).unwrap();
    let mut map = build_yaml(
        plugin("CollisionDistance"),
        "links: [lwr_link_4, lwr_link_5, lwr_link_6, lwr_gripper]\nobjects: [can]\nmargin: 0.05",
    )
    .unwrap();
    assert_passes("CollisionDistance vs mesh", &check_jacobian_in(map.as_mut(), &mut env, 200, 9).unwrap());
}

#[test]
fn srdf_pairs_are_left_out_and_the_aggregate_bounds_every_pair() {
    let rows = |robot: Arc<Robot>, params: &str| {
        let mut env = TestEnvironment::new(robot);
        let mut map = self_collision(params);
        env.setup(map.as_mut()).unwrap();
        let folded = [0.0, 1.5, 1.6, 1.6]; // folded back towards the base, within the limits
        env.update(&folded);
        let (mut phi, mut jacobian) = (Vec::new(), DMatrix::zeros(0, 4));
        env.evaluate(map.as_mut(), &folded, &mut phi, Some(&mut jacobian));
        phi
    };
    // Base, link_1..link_4: 5 bodies; adjacent pairs out: 6 pairs, the SRDF disables 2.
    let all = rows(toy_arm(false), "margin: 0.0");
    let with_srdf = rows(toy_arm(true), "margin: 0.0");
    assert_eq!((all.len(), with_srdf.len()), (6, 4), "{all:?} {with_srdf:?}");
    let listed = rows(toy_arm(false), "margin: 0.0\ndisable: [[link_1, link_3]]");
    assert_eq!(listed.len(), 5);
    // Folded, link_4 comes back over the base: that pair (the third) is the closest, within 10 cm.
    let worst = all.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!(worst > -0.1 && all[2] == worst, "{all:?}");
    let aggregate = rows(toy_arm(false), "margin: 0.0\naggregate: 50");
    assert_eq!(aggregate.len(), 1);
    assert!(aggregate[0] >= worst && aggregate[0] <= worst + (6f64).ln() / 50.0, "{aggregate:?} vs {worst}");
}

#[test]
fn a_folded_lwr_has_self_collision_rows_in_penetration() {
    let mut env = TestEnvironment::new(lwr());
    let mut map = self_collision("margin: 0.0\nhinge: true");
    env.setup(map.as_mut()).unwrap();
    let (mut phi, mut jacobian) = (Vec::new(), DMatrix::zeros(0, 7));
    // Stretched up, only the shapes that overlap by construction (wrist capsules, gripper)
    // penetrate; folded at the elbow and the wrist, the forearm and the gripper reach further.
    let straight = [0.0; 7];
    env.update(&straight);
    env.evaluate(map.as_mut(), &straight, &mut phi, Some(&mut jacobian));
    let at_rest = phi.clone();
    let folded = [0.0, 0.3, 0.0, 2.09, 0.0, 2.09, 0.0];
    env.update(&folded);
    env.evaluate(map.as_mut(), &folded, &mut phi, Some(&mut jacobian));
    let new_contacts = phi.iter().zip(&at_rest).filter(|&(&p, &r)| p > 0.0 && r == 0.0).count();
    assert!(new_contacts > 0, "{at_rest:?} -> {phi:?}");
    assert!(jacobian.row_iter().zip(&phi).all(|(row, &p)| p > 0.0 || row.iter().all(|&v| v == 0.0)));
}

#[test]
fn bad_self_collision_params_name_the_key() {
    let e = build_yaml(plugin("SelfCollision"), "margin: -1").err().unwrap();
    assert_eq!(e.path, "margin");
    let e = build_yaml(plugin("SelfCollision"), "aggregate: 10\nhinge: true").err().unwrap();
    assert_eq!(e.path, "hinge");
    let mut map = self_collision("disable: [[lwr_link_1, lwr_elbow]]");
    let e = TestEnvironment::new(lwr()).setup(map.as_mut()).err().unwrap().to_string();
    assert!(e.contains("lwr_elbow") && e.contains("lwr_link_4"), "{e}");
}

#[test]
fn a_listed_link_without_collision_geometry_is_an_error() {
    for map in ["CollisionDistance", "SelfCollision"] {
        let mut env = TestEnvironment::standard(lwr());
        let mut built = build_yaml(plugin(map), "links: [lwr_link_4, lwr_flange]\nmargin: 0.01").unwrap();
        let e = env.setup(built.as_mut()).err().unwrap().to_string();
        assert!(e.contains("lwr_flange") && e.contains("no collision geometry"), "{map}: {e}");
    }
}
