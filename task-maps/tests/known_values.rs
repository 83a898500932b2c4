//! Each map against values worked out by hand on the LWR (flange 1.1785 m up at q = 0,
//! nozzle 0.1 m beyond it, all facing +z at q = 0).

use std::sync::Arc;

use nalgebra::{DMatrix, Isometry3, Point3, Vector3};
use oxotica_core::testing::TestEnvironment;
use oxotica_core::{Geometry, Goal, Robot, TaskMap};

mod support;
use support::{build_yaml, plugin};

const ZERO: [f64; 7] = [0.0; 7];
const NOZZLE_Z: f64 = 1.1785 + 0.1;

fn env() -> TestEnvironment {
    let urdf = format!("{}/../configs/robots/kuka_lwr.urdf", env!("CARGO_MANIFEST_DIR"));
    TestEnvironment::new(Arc::new(Robot::from_urdf_file(urdf).unwrap()))
}

fn build(name: &str, params: &str) -> Box<dyn TaskMap> {
    build_yaml(plugin(name), params).unwrap()
}

/// phi of `map` at `x` in `env`.
fn phi(env: &mut TestEnvironment, map: &mut dyn TaskMap, x: &[f64]) -> Vec<f64> {
    env.setup(map).unwrap();
    let mut phi = Vec::new();
    let mut jacobian = DMatrix::zeros(0, 7);
    env.evaluate(map, x, &mut phi, Some(&mut jacobian));
    phi
}

fn close_enough(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

#[test]
fn look_at_is_zero_on_the_approach_axis_and_the_offset_off_it() {
    let mut e = env();
    let mut map = build("LookAt", "frame: lwr_spray_nozzle");
    map.set_goal(Goal::Values(&[0.0, 0.0, NOZZLE_Z + 0.5])).unwrap();
    assert!(close(&phi(&mut e, map.as_mut(), &ZERO), &[0.0, 0.0], 1e-12));
    map.set_goal(Goal::Values(&[0.2, -0.1, NOZZLE_Z + 0.5])).unwrap();
    assert!(close(&phi(&mut e, map.as_mut(), &ZERO), &[0.2, -0.1], 1e-12));
}

#[test]
fn gaze_at_is_negative_inside_the_cone_and_positive_outside() {
    let mut e = env();
    let mut map = build("GazeAt", "frame: lwr_spray_nozzle\nhalf_angle: 0.3");
    // 0.5 m ahead, 0.1 m off axis: atan(0.2) < 0.3, inside.
    map.set_goal(Goal::Values(&[0.1, 0.0, NOZZLE_Z + 0.5])).unwrap();
    let inside = phi(&mut e, map.as_mut(), &ZERO);
    assert!(inside[0] < 0.0 && inside[1] < 0.0, "{inside:?}");
    assert!((inside[0] - (0.01 - 0.3f64.tan().powi(2) * 0.25)).abs() < 1e-12);
    // 0.3 m off axis: atan(0.6) > 0.3, outside.
    map.set_goal(Goal::Values(&[0.3, 0.0, NOZZLE_Z + 0.5])).unwrap();
    assert!(phi(&mut e, map.as_mut(), &ZERO)[0] > 0.0);
    // Behind the nozzle: the in-front row is positive.
    map.set_goal(Goal::Values(&[0.0, 0.0, NOZZLE_Z - 0.5])).unwrap();
    assert!(phi(&mut e, map.as_mut(), &ZERO)[1] > 0.0);
}

#[test]
fn avoid_look_at_sphere_has_one_row_per_history_point() {
    let mut e = env();
    let mut map = build("AvoidLookAtSphere", "frame: lwr_spray_nozzle\nradius: 0.1");
    assert!(phi(&mut e, map.as_mut(), &ZERO).is_empty());
    e.scene.history_mut().log(Point3::new(0.0, 0.0, 2.0)); // on the axis: r^2 - 0
    e.scene.history_mut().log(Point3::new(0.3, 0.4, 2.0)); // 0.5 m off the axis
    e.scene.history_mut().log(Point3::new(0.0, 0.05, 1.5));
    let values = phi(&mut e, map.as_mut(), &ZERO);
    assert!(close(&values, &[0.01, 0.01 - 0.25, 0.01 - 0.0025], 1e-12), "{values:?}");
}

#[test]
fn standoff_is_zero_at_the_standoff_distance() {
    let mut e = env();
    let mut map = build("StandoffDist", "frame: lwr_spray_nozzle\ndistance: 0.3");
    map.set_goal(Goal::Values(&[0.0, 0.0, NOZZLE_Z + 0.3])).unwrap();
    assert!(close(&phi(&mut e, map.as_mut(), &ZERO), &[0.0, 0.0, 0.0], 1e-12));
    map.set_goal(Goal::Values(&[0.1, 0.0, NOZZLE_Z + 0.5])).unwrap();
    assert!(close(&phi(&mut e, map.as_mut(), &ZERO), &[-0.1, 0.0, -0.2], 1e-12));
}

#[test]
fn axis_align_measures_cos_minus_one() {
    let mut e = env();
    let cases = [
        ([0.0, 0.0, 1.0], 0.0),
        ([1.0, 0.0, 0.0], -1.0),
        ([0.0, 0.0, -1.0], -2.0),
        ([1.0, 0.0, 1.0], 0.5f64.sqrt() - 1.0),
    ];
    for (direction, expected) in cases {
        let mut map = build("EffAxisAlign", "frame: lwr_spray_nozzle\ndirection: [0, 0, 1]");
        map.set_goal(Goal::Values(&direction)).unwrap();
        assert!((phi(&mut e, map.as_mut(), &ZERO)[0] - expected).abs() < 1e-12, "{direction:?}");
    }
}

#[test]
fn eff_pos_and_eff_ori_against_known_poses() {
    let mut e = env();
    let mut pos = build("EffPos", "frame: lwr_flange\ntarget: [0.1, 0.0, 1.0]");
    assert!(close(&phi(&mut e, pos.as_mut(), &ZERO), &[-0.1, 0.0, 0.1785], 1e-12));
    // Joint 7 turns the flange about z: the orientation error is (0, 0, q7).
    let mut ori = build("EffOri", "frame: lwr_flange");
    let x = [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.7];
    assert!(close(&phi(&mut e, ori.as_mut(), &x), &[0.0, 0.0, 0.7], 1e-12));
    let goal = Isometry3::rotation(Vector3::new(0.0, 0.0, 0.7));
    ori.set_goal(Goal::Pose(&goal)).unwrap();
    assert!(close(&phi(&mut e, ori.as_mut(), &x), &[0.0, 0.0, 0.0], 1e-12));
    let mut frame = build("EffFrame", "frame: lwr_flange\ntarget: [0, 0, 1.1785]");
    assert!(close(&phi(&mut e, frame.as_mut(), &x), &[0.0, 0.0, 0.0, 0.0, 0.0, 0.7], 1e-12));
}

#[test]
fn joint_pose_motion_smooth_and_joint_limit() {
    let mut e = env();
    let x = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7];
    let mut pose = build("JointPose", "joints: [lwr_a2, lwr_a4]\nnominal: [0.5, -1.0]");
    assert!(close(&phi(&mut e, pose.as_mut(), &x), &[0.2 - 0.5, 0.4 + 1.0], 1e-12));

    // Recent solutions per joint, oldest first: 0, 0.01, 0.03; the candidate is 0.06; dt = 0.02.
    e.recent.push(&[0.01; 7]);
    e.recent.push(&[0.03; 7]);
    let mut smooth = build("MotionSmooth", "weights: [4.0, 1.0, 1.0]");
    let values = phi(&mut e, smooth.as_mut(), &[0.06; 7]);
    let velocity = 2.0 * (0.06 - 0.03) / 0.02;
    let acceleration = (0.06 - 2.0 * 0.03 + 0.01) / 0.02f64.powi(2);
    let jerk = (0.06 - 3.0 * 0.03 + 3.0 * 0.01 - 0.0) / 0.02f64.powi(3);
    assert!((values[0] - velocity).abs() < 1e-9, "{values:?}");
    assert!((values[7] - acceleration).abs() < 1e-9, "{values:?}");
    assert!((values[14] - jerk).abs() < 1e-6, "{values:?}");

    let mut limit = build("JointLimit", "margin: 0.1");
    let upper = 120f64.to_radians();
    let near_limit = [0.0, upper - 0.05, 0.0, 0.0, 0.0, 0.0, 0.0];
    let values = phi(&mut e, limit.as_mut(), &near_limit);
    assert!((values[1] - 0.05).abs() < 1e-6, "{values:?}");
    assert!(values.iter().enumerate().all(|(i, v)| i == 1 || *v == 0.0), "{values:?}");
}

#[test]
fn plane_and_distance() {
    let mut e = env();
    let mut plane = build("PointToPlane", "frame: lwr_flange\npoint: [0, 0, 1.0]\nnormal: [0, 0, 2]");
    assert!((phi(&mut e, plane.as_mut(), &ZERO)[0] - 0.1785).abs() < 1e-12);
    let mut distance = build("Distance", "frame: lwr_flange\nto_frame: lwr_link_2");
    assert!((phi(&mut e, distance.as_mut(), &ZERO)[0] - 0.868).abs() < 1e-12);
    distance.set_goal(Goal::Values(&[0.8])).unwrap();
    assert!((phi(&mut e, distance.as_mut(), &ZERO)[0] - 0.068).abs() < 1e-12);
}

#[test]
fn collision_distance_against_a_hand_computed_pair() {
    let mut e = env();
    // At q = 0 link 4's capsule is the segment x = y = 0, z in [0.7105, 0.9105], radius 0.07.
    e.scene.add("ball", Isometry3::translation(0.5, 0.0, 1.0), Some(Geometry::Sphere { radius: 0.1 }), true).unwrap();
    let mut map = build("CollisionDistance", "links: [lwr_link_4]\nmargin: 0.05");
    let expected = (0.25f64 + 0.0895f64.powi(2)).sqrt() - 0.07 - 0.1;
    let values = phi(&mut e, map.as_mut(), &ZERO);
    assert!(close(&values, &[0.05 - expected], 1e-12), "{values:?} vs {}", 0.05 - expected);
    // As a hinge (for costs) the clear pair contributes nothing, value and Jacobian.
    let mut hinge = build("CollisionDistance", "links: [lwr_link_4]\nmargin: 0.05\nhinge: true");
    assert_eq!(phi(&mut e, hinge.as_mut(), &ZERO), vec![0.0]);
    let mut near = build("CollisionDistance", "links: [lwr_link_4]\nmargin: 0.4\nhinge: true");
    assert!(close_enough(phi(&mut e, near.as_mut(), &ZERO)[0], 0.4 - expected));
    // Move the ball into the capsule: the distance turns negative (penetration depth).
    e.scene.set_pose(e.scene.find("ball").unwrap(), Isometry3::translation(0.1, 0.0, 0.8));
    let values = phi(&mut e, map.as_mut(), &ZERO);
    assert!(close(&values, &[0.05 - (0.1 - 0.07 - 0.1)], 1e-9), "{values:?}");
}

#[test]
fn bad_params_name_the_key() {
    let typo = build_yaml(plugin("LookAt"), "frme: lwr_flange").err().unwrap();
    assert!(typo.to_string().contains("frme") && typo.to_string().contains("frame"), "{typo}");
    let wide = build_yaml(plugin("GazeAt"), "frame: f\nhalf_angle: 2.0").err().unwrap();
    assert_eq!(wide.path, "half_angle");
    let smooth = plugin("MotionSmooth");
    let negative = build_yaml(smooth, "weights: [1, -1, 0]").err().unwrap();
    assert_eq!(negative.path, "weights[1]");
    let short = build_yaml(smooth, "weights: [1, 1]").err().unwrap();
    assert_eq!(short.path, "weights", "{short}");
    let unknown = oxotica_core::TaskMapPlugin::find("LookAtt").err().unwrap().to_string();
    assert!(unknown.contains("LookAtt") && unknown.contains("EffPos"), "{unknown}");
}

#[test]
fn goals_of_the_wrong_shape_are_refused() {
    let mut look = build("LookAt", "frame: lwr_spray_nozzle");
    assert!(look.set_goal(Goal::Values(&[1.0, 2.0])).is_err());
    let mut smooth = build("MotionSmooth", "weights: [1, 1, 1]");
    assert!(smooth.set_goal(Goal::Values(&[1.0])).is_err());
}
