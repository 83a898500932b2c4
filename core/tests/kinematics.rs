//! Forward kinematics against closed forms and other parameterisations, and every Jacobian
//! against central finite differences of the forward kinematics.

use std::sync::Arc;

use nalgebra::{Isometry3, Matrix4, Matrix6xX, Point3, Translation3, UnitQuaternion, Vector3};
use oxotica_core::{FrameId, FrameRequest, Kinematics, Robot};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

fn robot_path(name: &str) -> String {
    format!("{}/../configs/robots/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn load(name: &str) -> Arc<Robot> {
    Arc::new(Robot::from_urdf_file(robot_path(name)).expect("bundled URDF loads"))
}

fn random_states(robot: &Robot, count: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let unit: Vec<f64> = (0..robot.dof()).map(|_| rng.random::<f64>()).collect();
            robot.state_from_unit_cube(&unit)
        })
        .collect()
}

/// Central differences of the frame's pose: linear rows from the position, angular rows from
/// `log(R(x+h) R(x-h)^T) / 2h`, both in the axes the pose is expressed in.
fn finite_difference_jacobian(kin: &mut Kinematics, id: FrameId, x: &[f64], point: &Point3<f64>) -> Matrix6xX<f64> {
    let h = 1e-6;
    let mut jac = Matrix6xX::zeros(x.len());
    let mut probe = x.to_vec();
    for i in 0..x.len() {
        probe[i] = x[i] + h;
        kin.update(&probe).unwrap();
        let plus = *kin.pose(id);
        probe[i] = x[i] - h;
        kin.update(&probe).unwrap();
        let minus = *kin.pose(id);
        probe[i] = x[i];
        let dp = (plus * point - minus * point) / (2.0 * h);
        let dw = (plus.rotation * minus.rotation.inverse()).scaled_axis() / (2.0 * h);
        jac.fixed_view_mut::<3, 1>(0, i).copy_from(&dp);
        jac.fixed_view_mut::<3, 1>(3, i).copy_from(&dw);
    }
    kin.update(x).unwrap();
    jac
}

/// Checks every registered frame at `count` seeded random states; returns the worst error.
fn max_jacobian_error(kin: &mut Kinematics, count: usize, seed: u64) -> f64 {
    let states = random_states(kin.robot(), count, seed);
    let mut analytic = Matrix6xX::zeros(kin.dof());
    let mut worst: f64 = 0.0;
    for x in &states {
        for id in kin.frame_ids() {
            kin.update(x).unwrap();
            kin.jacobian(id, &mut analytic);
            let numeric = finite_difference_jacobian(kin, id, x, &Point3::origin());
            let err = (&analytic - &numeric).abs().max();
            assert!(err <= 1e-7, "frame {} at {x:?}: max |J - J_fd| = {err:e}", kin.frame_request(id).label());
            worst = worst.max(err);
        }
    }
    worst
}

#[test]
fn planar_forward_kinematics_matches_closed_form() {
    let robot = load("planar_3link.urdf");
    let mut kin = Kinematics::new(robot.clone());
    let tip = kin.add_frame(FrameRequest::link("planar_tip")).unwrap();
    let (l1, l2, l3) = (0.5, 0.4, 0.3);
    let mut jac = Matrix6xX::zeros(3);
    for q in random_states(&robot, 200, 1) {
        kin.update(&q).unwrap();
        let (a1, a12, a123) = (q[0], q[0] + q[1], q[0] + q[1] + q[2]);
        let x = l1 * a1.cos() + l2 * a12.cos() + l3 * a123.cos();
        let y = l1 * a1.sin() + l2 * a12.sin() + l3 * a123.sin();
        let pose = kin.pose(tip);
        assert!((pose.translation.vector - Vector3::new(x, y, 0.0)).norm() < 1e-12);
        let expected_rotation = UnitQuaternion::from_euler_angles(0.0, 0.0, a123);
        assert!(pose.rotation.angle_to(&expected_rotation) < 1e-12);

        // Closed-form Jacobian: dx/dq_i = -(sum of y terms from link i on), dy/dq_i = x terms.
        kin.jacobian(tip, &mut jac);
        let ys = [l1 * a1.sin() + l2 * a12.sin() + l3 * a123.sin(), l2 * a12.sin() + l3 * a123.sin(), l3 * a123.sin()];
        let xs = [x, l2 * a12.cos() + l3 * a123.cos(), l3 * a123.cos()];
        for i in 0..3 {
            assert!((jac[(0, i)] + ys[i]).abs() < 1e-12);
            assert!((jac[(1, i)] - xs[i]).abs() < 1e-12);
            assert_eq!([jac[(2, i)], jac[(3, i)], jac[(4, i)]], [0.0, 0.0, 0.0]);
            assert!((jac[(5, i)] - 1.0).abs() < 1e-15);
        }
    }
}

#[test]
fn lwr_flange_is_1_1785_m_above_the_base_at_zero() {
    let robot = load("kuka_lwr.urdf");
    assert_eq!(robot.dof(), 7);
    let mut kin = Kinematics::new(robot);
    let flange = kin.add_frame(FrameRequest::link("lwr_flange")).unwrap();
    kin.update(&[0.0; 7]).unwrap();
    let p = kin.pose(flange).translation.vector;
    assert!((p - Vector3::new(0.0, 0.0, 1.1785)).norm() < 1e-12, "{p}");
}

/// Standard DH (Rz(theta) Tz(d) Tx(a) Rx(alpha)) of the LWR 4: an independent parameterisation.
fn lwr_dh(q: &[f64]) -> Matrix4<f64> {
    use std::f64::consts::FRAC_PI_2;
    let d = [0.3105, 0.0, 0.4, 0.0, 0.39, 0.0, 0.078];
    let alpha = [FRAC_PI_2, -FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, 0.0];
    let mut t = Matrix4::<f64>::identity();
    for i in 0..7 {
        let (st, ct) = q[i].sin_cos();
        let (sa, ca) = alpha[i].sin_cos();
        #[rustfmt::skip]
        let a_i = Matrix4::new(
            ct, -st * ca,  st * sa, 0.0,
            st,  ct * ca, -ct * sa, 0.0,
            0.0,      sa,       ca, d[i],
            0.0,     0.0,      0.0, 1.0,
        );
        t *= a_i;
    }
    t
}

#[test]
fn lwr_forward_kinematics_matches_dh_parameterisation() {
    let robot = load("kuka_lwr.urdf");
    let mut kin = Kinematics::new(robot.clone());
    let flange = kin.add_frame(FrameRequest::link("lwr_flange")).unwrap();
    for q in random_states(&robot, 200, 2) {
        kin.update(&q).unwrap();
        let err = (kin.pose(flange).to_homogeneous() - lwr_dh(&q)).abs().max();
        assert!(err < 1e-12, "q = {q:?}: |T - T_dh| = {err:e}");
    }
}

/// Franka's published modified DH (Craig: Rx(alpha) Tx(a) Rz(theta) Tz(d)), flange 0.107 m.
fn panda_craig(q: &[f64]) -> Matrix4<f64> {
    use std::f64::consts::FRAC_PI_2;
    let a = [0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088];
    let d = [0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0];
    let alpha = [0.0, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2, -FRAC_PI_2, FRAC_PI_2, FRAC_PI_2];
    let mut t = Matrix4::<f64>::identity();
    for i in 0..7 {
        let rx = Isometry3::from_parts(
            Translation3::new(a[i], 0.0, 0.0),
            UnitQuaternion::from_euler_angles(alpha[i], 0.0, 0.0),
        );
        let rz =
            Isometry3::from_parts(Translation3::new(0.0, 0.0, d[i]), UnitQuaternion::from_euler_angles(0.0, 0.0, q[i]));
        // Rx(alpha) then Tx(a): the translation is along the un-rotated x, the same either way.
        t *= (rx * rz).to_homogeneous();
    }
    t * Isometry3::translation(0.0, 0.0, 0.107).to_homogeneous()
}

#[test]
fn vendor_style_urdf_with_meshes_loads_and_matches_published_dh() {
    let path = format!("{}/../tests/data/panda_with_meshes.urdf", env!("CARGO_MANIFEST_DIR"));
    let robot = Arc::new(Robot::from_urdf_file(path).unwrap());
    assert_eq!(robot.dof(), 7);
    let mut kin = Kinematics::new(robot.clone());
    let flange = kin.add_frame(FrameRequest::link("panda_link8")).unwrap();
    for q in random_states(&robot, 100, 3) {
        kin.update(&q).unwrap();
        let err = (kin.pose(flange).to_homogeneous() - panda_craig(&q)).abs().max();
        assert!(err < 1e-9, "|T - T_dh| = {err:e}");
    }
}

#[test]
fn every_lwr_link_jacobian_matches_finite_differences() {
    let mut kin = Kinematics::with_all_links(load("kuka_lwr.urdf"));
    let worst = max_jacobian_error(&mut kin, 100, 10);
    assert!(worst > 0.0, "the comparison ran");
}

#[test]
fn every_mixed_joint_link_jacobian_matches_finite_differences() {
    let robot = load("mixed_joints.urdf");
    assert_eq!(robot.controlled_joint_names(), ["mx_slide", "mx_turn", "mx_shoulder", "mx_wrist", "mx_camera_pan"]);
    let mut kin = Kinematics::with_all_links(robot);
    max_jacobian_error(&mut kin, 100, 11);
}

#[test]
fn full_turns_are_revolute_joints_whose_limits_span_two_pi() {
    // Within [-3.14159265, 3.14159265] (pi as URDFs round it) a full turn; +-3 is not; nor are
    // a continuous joint (unbounded) or a prismatic one however long.
    let urdf = |shoulder: &str, slide: f64| {
        format!(
            r#"<robot name="turns"><link name="base"/><link name="a"/><link name="b"/><link name="c"/>
            <joint name="spin" type="continuous"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/></joint>
            <joint name="shoulder" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/>
              <limit lower="-{shoulder}" upper="{shoulder}" effort="1" velocity="1"/></joint>
            <joint name="slide" type="prismatic"><parent link="b"/><child link="c"/><axis xyz="1 0 0"/>
              <limit lower="-{slide}" upper="{slide}" effort="1" velocity="1"/></joint></robot>"#
        )
    };
    let turns = |shoulder: &str, slide: f64| Robot::from_urdf_str(&urdf(shoulder, slide)).unwrap().full_turns();
    assert_eq!(turns("3.14159265", 5.0), [false, true, false]);
    assert_eq!(turns("3.0", 5.0), [false, false, false]);
    assert_eq!(turns("6.3", 5.0), [false, true, false]);
    assert!(load("kuka_lwr.urdf").full_turns().iter().all(|t| !t));
}

#[test]
fn mimic_joints_follow_their_master() {
    let robot = load("mixed_joints.urdf");
    let model = robot.model();
    let elbow = model.joint_index("mx_elbow").unwrap();
    let finger = model.joint_index("mx_finger_joint").unwrap();
    let x = [0.1, 0.2, 0.7, 0.05, -0.3];
    assert!((robot.drives()[elbow].value(&x) - (-0.5 * 0.7 + 0.2)).abs() < 1e-15);
    assert!((robot.drives()[finger].value(&x) - (2.0 * 0.05 + 0.1)).abs() < 1e-15);
}

#[test]
fn controlled_subset_holds_the_other_joints() {
    let full = load("mixed_joints.urdf");
    let subset = Arc::new(
        Robot::from_urdf_file(robot_path("mixed_joints.urdf"))
            .unwrap()
            .with_controlled_joints(&["mx_shoulder", "mx_turn"])
            .unwrap()
            .with_held_value("mx_slide", 0.3)
            .unwrap()
            .with_held_value("mx_wrist", 0.1)
            .unwrap(),
    );
    assert_eq!(subset.dof(), 2);
    let mut kin_full = Kinematics::with_all_links(full);
    let mut kin_sub = Kinematics::with_all_links(subset.clone());
    let tool = kin_full.frame_id("mx_tool").unwrap();
    for x in random_states(&subset, 20, 12) {
        // State order follows the subset: shoulder, turn.
        kin_full.update(&[0.3, x[1], x[0], 0.1, 0.0]).unwrap();
        kin_sub.update(&x).unwrap();
        let err = (kin_full.pose(tool).to_homogeneous() - kin_sub.pose(tool).to_homogeneous()).abs().max();
        assert!(err < 1e-14);
    }
    max_jacobian_error(&mut kin_sub, 100, 13);
}

#[test]
fn relative_frame_pose_and_jacobian() {
    for (urdf, target, base) in [
        ("kuka_lwr.urdf", "lwr_grasp_frame", "lwr_link_3"),
        ("kuka_lwr.urdf", "lwr_link_2", "lwr_link_6"),
        ("mixed_joints.urdf", "mx_tool", "mx_camera"),
    ] {
        let robot = load(urdf);
        let mut kin = Kinematics::new(robot.clone());
        let base_offset = Isometry3::from_parts(
            Translation3::new(0.1, -0.2, 0.05),
            UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0),
        );
        let rel = kin.add_frame(FrameRequest::link(target).relative_to(base, base_offset)).unwrap();
        let t_world = kin.add_frame(FrameRequest::link(target)).unwrap();
        let b_world = kin.add_frame(FrameRequest::link(base).with_offset(base_offset)).unwrap();
        let mut analytic = Matrix6xX::zeros(robot.dof());
        for x in random_states(&robot, 100, 14) {
            kin.update(&x).unwrap();
            let expected = kin.pose(b_world).inverse() * kin.pose(t_world);
            assert!((expected.to_homogeneous() - kin.pose(rel).to_homogeneous()).abs().max() < 1e-12);
            kin.jacobian(rel, &mut analytic);
            let numeric = finite_difference_jacobian(&mut kin, rel, &x, &Point3::origin());
            let err = (&analytic - &numeric).abs().max();
            assert!(err <= 1e-7, "{target} in {base}: {err:e}");
        }
    }
}

#[test]
fn jacobian_at_an_attached_point() {
    let robot = load("kuka_lwr.urdf");
    let mut kin = Kinematics::new(robot.clone());
    let link = kin.add_frame(FrameRequest::link("lwr_link_5")).unwrap();
    let point = Point3::new(0.05, -0.03, 0.12);
    let mut at_point = Matrix6xX::zeros(7);
    let mut at_world = Matrix6xX::zeros(7);
    for x in random_states(&robot, 100, 15) {
        kin.update(&x).unwrap();
        kin.jacobian_at(link, &point, &mut at_point);
        let world_point = kin.pose(link) * point;
        kin.jacobian_at_world_point(link, &world_point, &mut at_world);
        assert!((&at_point - &at_world).abs().max() < 1e-15);
        let numeric = finite_difference_jacobian(&mut kin, link, &x, &point);
        assert!((&at_point - &numeric).abs().max() <= 1e-7);
    }
}

#[test]
fn base_pose_moves_every_frame() {
    let base =
        Isometry3::from_parts(Translation3::new(1.0, 2.0, 0.5), UnitQuaternion::from_euler_angles(0.0, 0.0, 0.7));
    let moved = Arc::new(Robot::from_urdf_file(robot_path("kuka_lwr.urdf")).unwrap().with_base_pose(base));
    let mut kin = Kinematics::with_all_links(moved.clone());
    let mut kin_origin = Kinematics::with_all_links(load("kuka_lwr.urdf"));
    let flange = kin.frame_id("lwr_flange").unwrap();
    for x in random_states(&moved, 10, 16) {
        kin.update(&x).unwrap();
        kin_origin.update(&x).unwrap();
        let expected = base * kin_origin.pose(flange);
        assert!((expected.to_homogeneous() - kin.pose(flange).to_homogeneous()).abs().max() < 1e-12);
    }
    max_jacobian_error(&mut kin, 20, 17);
}

#[test]
fn same_request_twice_gives_the_same_frame() {
    let mut kin = Kinematics::new(load("kuka_lwr.urdf"));
    let a = kin.add_frame(FrameRequest::link("lwr_flange")).unwrap();
    let b = kin.add_frame(FrameRequest::link("lwr_flange")).unwrap();
    let c = kin.add_frame(FrameRequest::link("lwr_flange").with_offset(Isometry3::translation(0.0, 0.0, 0.1))).unwrap();
    assert_eq!(a, b);
    assert_ne!(a, c);
    assert_eq!(kin.frame_count(), 2);
}

#[test]
fn links_move_relative_to_each_other_only_across_a_joint_the_state_drives() {
    // planar_j2 held: link 1 and link 2 keep one relative pose, link 3 moves against both.
    let robot = Robot::from_urdf_file(robot_path("planar_3link.urdf"))
        .unwrap()
        .with_controlled_joints(&["planar_j1", "planar_j3"])
        .unwrap();
    let link = |name: &str| robot.model().link_index(name).unwrap();
    assert!(!robot.moves_relative(link("planar_link_1"), link("planar_link_2")));
    assert!(robot.moves_relative(link("planar_link_2"), link("planar_link_3")));
    assert!(robot.moves_relative(link("planar_base"), link("planar_link_1")));
    assert!(!robot.moves_relative(link("planar_link_3"), link("planar_tip")));
}
