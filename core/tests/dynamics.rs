//! Rigid-body dynamics: against Pinocchio on four vendor arms (the committed reference of
//! tests/data/dynamics/pinocchio_reference.py), every derivative against central differences on
//! six, a pendulum against its closed form, the algorithms against each other, and bad input.

use std::io::Read;
use std::sync::Arc;

use nalgebra::{DMatrix, DVector};
use oxotica_core::{Dynamics, DynamicsError, Robot};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

/// An example-robot-data URDF: the bundled ones under configs/robots, the others test data.
fn vendor(file: &str) -> String {
    let root = env!("CARGO_MANIFEST_DIR");
    let bundled = format!("{root}/../configs/robots/{file}");
    match std::path::Path::new(&bundled).exists() {
        true => bundled,
        false => format!("{root}/../tests/data/vendor/example-robot-data/{file}"),
    }
}

/// The arms and the joints oxotica controls on each (grippers held), as the reference has them.
fn arms() -> Vec<(&'static str, Vec<String>)> {
    let numbered = |prefix: &str, range: std::ops::RangeInclusive<usize>, suffix: &str| {
        range.map(|i| format!("{prefix}{i}{suffix}")).collect::<Vec<_>>()
    };
    let ur5 =
        ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"];
    vec![
        ("panda.urdf", numbered("panda_joint", 1..=7, "")),
        ("ur5.urdf", ur5.iter().map(|s| s.to_string()).collect()),
        ("talos_left_arm.urdf", numbered("arm_left_", 2..=7, "_joint")),
        ("kinova.urdf", numbered("j2s6s200_joint_", 1..=6, "")),
        ("xarm7.urdf", numbered("joint", 1..=7, "")),
        ("z1.urdf", numbered("joint", 1..=6, "")),
    ]
}

fn dynamics(file: &str, joints: &[String]) -> Dynamics {
    let robot = Robot::from_urdf_file(vendor(file)).unwrap().with_controlled_joints(joints).unwrap();
    Dynamics::new(Arc::new(robot)).unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// `(q, v, a, tau)` at random: q within the limits, v in [-2, 2], a in [-5, 5], tau = RNEA of
/// another random acceleration.
fn random_states(dynamics: &mut Dynamics, count: usize, seed: u64) -> Vec<[Vec<f64>; 4]> {
    let mut rng = StdRng::seed_from_u64(seed);
    let n = dynamics.dof();
    let robot = dynamics.robot().clone();
    (0..count)
        .map(|_| {
            let unit: Vec<f64> = (0..n).map(|_| rng.random::<f64>()).collect();
            let q = robot.state_from_unit_cube(&unit);
            let mut uniform =
                |scale: f64| (0..n).map(|_| scale * (2.0 * rng.random::<f64>() - 1.0)).collect::<Vec<_>>();
            let (v, a, other) = (uniform(2.0), uniform(5.0), uniform(5.0));
            let tau = dynamics.rnea(&q, &v, &other).unwrap().as_slice().to_vec();
            [q, v, a, tau]
        })
        .collect()
}

/// The largest `|x - y| / max(1, |y|)` over two equally long sequences.
fn worst(x: &[f64], y: &[f64]) -> f64 {
    assert_eq!(x.len(), y.len());
    x.iter().zip(y).map(|(a, b)| (a - b).abs() / b.abs().max(1.0)).fold(0.0, f64::max)
}

/// `matrix` in row-major order (the reference's layout).
fn row_major(matrix: &DMatrix<f64>) -> Vec<f64> {
    matrix.transpose().as_slice().to_vec()
}

#[test]
fn rnea_crba_aba_and_their_derivatives_equal_pinocchio_on_four_vendor_arms() {
    let path = format!("{}/../tests/data/dynamics/pinocchio_reference.json.bz2", env!("CARGO_MANIFEST_DIR"));
    let mut text = String::new();
    bzip2::read::BzDecoder::new(std::fs::File::open(&path).unwrap()).read_to_string(&mut text).unwrap();
    let reference: serde_json::Value = serde_json::from_str(&text).unwrap();
    let numbers = |value: &serde_json::Value| -> Vec<f64> {
        value.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
    };
    let arms = reference["arms"].as_object().unwrap();
    assert_eq!(arms.len(), 4);
    for (file, arm) in arms {
        let joints: Vec<String> =
            arm["joints"].as_array().unwrap().iter().map(|j| j.as_str().unwrap().into()).collect();
        let mut dynamics = dynamics(file, &joints);
        let states = arm["states"].as_array().unwrap();
        assert_eq!(states.len(), 200);
        let mut errors = [0.0f64; 9];
        for state in states {
            let [q, v, a, tau] = ["q", "v", "a", "tau"].map(|k| numbers(&state[k]));
            let expect = |k: &str| numbers(&state[k]);
            errors[0] = errors[0].max(worst(dynamics.rnea(&q, &v, &a).unwrap().as_slice(), &expect("rnea")));
            errors[1] = errors[1].max(worst(&row_major(dynamics.mass_matrix(&q).unwrap()), &expect("mass")));
            errors[2] = errors[2].max(worst(dynamics.aba(&q, &v, &tau).unwrap().as_slice(), &expect("aba")));
            let d = dynamics.rnea_derivatives(&q, &v, &a).unwrap();
            errors[3] = errors[3].max(worst(&row_major(d.dtau_dq), &expect("dtau_dq")));
            errors[4] = errors[4].max(worst(&row_major(d.dtau_dv), &expect("dtau_dv")));
            let d = dynamics.aba_derivatives(&q, &v, &tau).unwrap();
            errors[5] = errors[5].max(worst(d.ddq.as_slice(), &expect("aba")));
            errors[6] = errors[6].max(worst(&row_major(d.ddq_dq), &expect("ddq_dq")));
            errors[7] = errors[7].max(worst(&row_major(d.ddq_dv), &expect("ddq_dv")));
            errors[8] = errors[8].max(worst(&row_major(d.minv), &expect("minv")));
        }
        let names = ["rnea", "crba", "aba", "dtau_dq", "dtau_dv", "aba (derivatives)", "ddq_dq", "ddq_dv", "minv"];
        eprintln!("{file}: worst relative differences from Pinocchio {:?}", errors.map(|e| format!("{e:.1e}")));
        for (name, error) in names.iter().zip(errors) {
            assert!(error < 1e-9, "{file}: {name} differs from Pinocchio by {error:e} (relative to max(1, |x|))");
        }
    }
}

/// Central differences of `f` (n outputs) in each of `x`'s entries, as an `n x len(x)` matrix.
fn central_differences(x: &[f64], n: usize, mut f: impl FnMut(&[f64]) -> DVector<f64>) -> DMatrix<f64> {
    let h = 1e-6;
    let mut out = DMatrix::zeros(n, x.len());
    let mut probe = x.to_vec();
    for i in 0..x.len() {
        probe[i] = x[i] + h;
        let plus = f(&probe);
        probe[i] = x[i] - h;
        let minus = f(&probe);
        probe[i] = x[i];
        out.set_column(i, &((plus - minus) / (2.0 * h)));
    }
    out
}

/// The worst entry of `analytic - numeric`, relative to max(1, |numeric|).
fn worst_matrix(analytic: &DMatrix<f64>, numeric: &DMatrix<f64>) -> f64 {
    worst(analytic.as_slice(), numeric.as_slice())
}

#[test]
fn every_derivative_matches_central_differences_on_six_vendor_arms() {
    for (file, joints) in arms() {
        let mut dynamics = dynamics(file, &joints);
        let n = dynamics.dof();
        let mut probe = dynamics.clone();
        let mut errors = [0.0f64; 5];
        for [q, v, a, tau] in random_states(&mut dynamics, 50, 7) {
            let d = dynamics.rnea_derivatives(&q, &v, &a).unwrap();
            let (dtau_dq, dtau_dv) = (d.dtau_dq.clone(), d.dtau_dv.clone());
            let mut rnea = |q: &[f64], v: &[f64]| probe.rnea(q, v, &a).unwrap().clone();
            errors[0] = errors[0].max(worst_matrix(&dtau_dq, &central_differences(&q, n, |x| rnea(x, &v))));
            errors[1] = errors[1].max(worst_matrix(&dtau_dv, &central_differences(&v, n, |x| rnea(&q, x))));
            let d = dynamics.aba_derivatives(&q, &v, &tau).unwrap();
            let (ddq_dq, ddq_dv, minv) = (d.ddq_dq.clone(), d.ddq_dv.clone(), d.minv.clone());
            let mut aba = |q: &[f64], v: &[f64], t: &[f64]| probe.aba(q, v, t).unwrap().clone();
            errors[2] = errors[2].max(worst_matrix(&ddq_dq, &central_differences(&q, n, |x| aba(x, &v, &tau))));
            errors[3] = errors[3].max(worst_matrix(&ddq_dv, &central_differences(&v, n, |x| aba(&q, x, &tau))));
            errors[4] = errors[4].max(worst_matrix(&minv, &central_differences(&tau, n, |x| aba(&q, &v, x))));
        }
        eprintln!(
            "{file}: worst relative differences from central differences {:?}",
            errors.map(|e| format!("{e:.1e}"))
        );
        for (name, error) in ["dtau_dq", "dtau_dv", "ddq_dq", "ddq_dv", "minv"].iter().zip(errors) {
            assert!(error < 1e-6, "{file}: {name} differs from central differences by {error:e}");
        }
    }
}

#[test]
fn the_algorithms_agree_with_each_other() {
    for (file, joints) in arms() {
        let mut dynamics = dynamics(file, &joints);
        let n = dynamics.dof();
        for [q, v, a, _] in random_states(&mut dynamics, 20, 11) {
            // RNEA is affine in a with slope M; ABA inverts RNEA; gravity is RNEA at rest.
            let tau = dynamics.rnea(&q, &v, &a).unwrap().clone();
            let bias = dynamics.rnea(&q, &v, &vec![0.0; n]).unwrap().clone();
            let mass = dynamics.mass_matrix(&q).unwrap().clone();
            assert!(
                worst((&mass * DVector::from_column_slice(&a) + &bias).as_slice(), tau.as_slice()) < 1e-10,
                "{file}"
            );
            assert!(worst(dynamics.aba(&q, &v, tau.as_slice()).unwrap().as_slice(), &a) < 1e-9, "{file}");
            let at_rest = dynamics.rnea(&q, &vec![0.0; n], &vec![0.0; n]).unwrap().clone();
            assert!(worst(dynamics.gravity_torques(&q).unwrap().as_slice(), at_rest.as_slice()) < 1e-12, "{file}");
            assert!((&mass - mass.transpose()).abs().max() == 0.0, "{file}: M is symmetric by construction");
            // Kinetic energy is positive: M is positive definite.
            assert!(mass.clone().cholesky().is_some(), "{file}: M is positive definite");
        }
    }
}

/// A pendulum: one revolute joint about y, a point-like bob of mass `m` with inertia `i_c` at
/// distance `l` below the axis.
fn pendulum(extra: &str) -> String {
    format!(
        r#"<robot name="pendulum">
  <link name="base"/>
  <link name="bob">
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" iyy="0.03" izz="0.02" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="swing" type="continuous">
    <parent link="base"/><child link="bob"/><axis xyz="0 1 0"/>
  </joint>{extra}
</robot>"#
    )
}

#[test]
fn a_pendulum_has_its_closed_form() {
    // M = I_yy + m l^2, tau = M a + m g l sin(q) (y up the page: positive q swings +x, raising the bob).
    let robot = Arc::new(Robot::from_urdf_str(&pendulum("")).unwrap());
    let mut dynamics = Dynamics::new(robot).unwrap();
    let (m, l, inertia, g) = (2.0, 0.5, 0.03, 9.81);
    for &(q, v, a) in &[(0.3, 1.0, 2.0), (-1.2, -0.4, 0.5), (2.5, 3.0, -1.0)] {
        let expected_mass = inertia + m * l * l;
        let expected = expected_mass * a + m * g * l * f64::sin(q);
        assert!((dynamics.rnea(&[q], &[v], &[a]).unwrap()[0] - expected).abs() < 1e-12);
        assert!((dynamics.mass_matrix(&[q]).unwrap()[(0, 0)] - expected_mass).abs() < 1e-12);
        assert!((dynamics.aba(&[q], &[v], &[0.0]).unwrap()[0] + m * g * l * f64::sin(q) / expected_mass).abs() < 1e-12);
        let d = dynamics.rnea_derivatives(&[q], &[v], &[a]).unwrap();
        assert!((d.dtau_dq[(0, 0)] - m * g * l * f64::cos(q)).abs() < 1e-12);
        assert!(d.dtau_dv[(0, 0)].abs() < 1e-12, "one joint: no Coriolis term");
    }
    // Gravity follows the base: turned upside down, the pendulum hangs the other way.
    let flipped = Robot::from_urdf_str(&pendulum(""))
        .unwrap()
        .with_base_pose(nalgebra::Isometry3::rotation(nalgebra::Vector3::new(std::f64::consts::PI, 0.0, 0.0)));
    let mut dynamics = Dynamics::new(Arc::new(flipped)).unwrap();
    assert!((dynamics.gravity_torques(&[0.3]).unwrap()[0] + m * g * l * f64::sin(0.3)).abs() < 1e-12);
    let mut weightless = dynamics.clone().with_gravity(nalgebra::Vector3::zeros());
    assert_eq!(weightless.gravity_torques(&[0.3]).unwrap()[0], 0.0);
}

fn build_error(urdf: &str, controlled: Option<&[&str]>) -> String {
    let mut robot = Robot::from_urdf_str(urdf).expect("kinematics accept it");
    if let Some(joints) = controlled {
        robot = robot.with_controlled_joints(joints).unwrap();
    }
    Dynamics::new(Arc::new(robot)).expect_err("dynamics refuse it").to_string()
}

#[test]
fn bad_inertials_are_refused_naming_the_link() {
    let with = |inertial: &str| {
        pendulum("").replace(
            r#"<mass value="2.0"/>
      <inertia ixx="0.01" iyy="0.03" izz="0.02" ixy="0" ixz="0" iyz="0"/>"#,
            inertial,
        )
    };
    let no_inertial = pendulum("").replace(
        &pendulum("")[pendulum("").find("<inertial>").unwrap()..pendulum("").find("</inertial>").unwrap() + 11],
        "",
    );
    let cases = [
        (no_inertial, "link 'bob' has no <inertial>"),
        (with(r#"<mass value="-1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>"#), "mass -1 is not"),
        (
            with(r#"<mass value="1"/><inertia ixx="1" iyy="-1" izz="1" ixy="0" ixz="0" iyz="0"/>"#),
            "not positive semi-definite",
        ),
        (
            with(r#"<mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="1" ixy="0" ixz="0" iyz="0"/>"#),
            "is not a mass distribution's",
        ),
        (with(r#"<mass value="1"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/>"#), "<inertia> is zero"),
        (
            with(r#"<mass value="0"/><inertia ixx="0" iyy="0" izz="0" ixy="0" ixz="0" iyz="0"/>"#),
            "joint 'swing' moves have no mass",
        ),
        (with(r#"<mass value="nan"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/>"#), "mass NaN"),
    ];
    for (urdf, expected) in cases {
        let message = build_error(&urdf, None);
        assert!(message.contains(expected), "expected '{expected}' in: {message}");
        assert!(message.contains("bob") || message.contains("swing"), "names the link or joint: {message}");
    }
    // A link fixed below the bob without an <inertial> is a frame: accepted, it weighs nothing.
    let tip =
        r#"<link name="tip"/><joint name="tip_joint" type="fixed"><parent link="bob"/><child link="tip"/></joint>"#;
    assert!(Dynamics::new(Arc::new(Robot::from_urdf_str(&pendulum(tip)).unwrap())).is_ok());
}

#[test]
fn a_joint_mimicking_a_controlled_one_is_refused() {
    let panda = Robot::from_urdf_file(vendor("panda.urdf")).unwrap();
    let error = Dynamics::new(Arc::new(panda)).unwrap_err();
    assert!(matches!(error, DynamicsError::MimicDriven { .. }), "{error}");
    assert!(error.to_string().contains("panda_finger_joint2") && error.to_string().contains("panda_finger_joint1"));
}

#[test]
fn bad_states_are_refused_naming_the_joint() {
    let (file, joints) = arms().remove(0);
    let mut dynamics = dynamics(file, &joints);
    let zeros = vec![0.0; 7];
    let message = dynamics.rnea(&[0.0; 6], &zeros, &zeros).unwrap_err().to_string();
    assert!(message.contains("q has 6 values") && message.contains("panda_joint7"), "{message}");
    let mut tau = zeros.clone();
    tau[3] = f64::NAN;
    let message = dynamics.aba(&zeros, &zeros, &tau).unwrap_err().to_string();
    assert!(message.contains("tau[3] (joint 'panda_joint4') is not finite"), "{message}");
    let message = dynamics.rnea_derivatives(&zeros, &[f64::INFINITY; 7], &zeros).map(|_| ()).unwrap_err().to_string();
    assert!(message.contains("v[0]"), "{message}");
}

#[test]
fn joint_damping_adds_d_v_and_its_derivative() {
    let damped = pendulum("")
        .replace(r#"<axis xyz="0 1 0"/>"#, r#"<axis xyz="0 1 0"/><dynamics damping="0.7" friction="0.1"/>"#);
    let robot = Arc::new(Robot::from_urdf_str(&damped).unwrap());
    let mut plain = Dynamics::new(robot.clone()).unwrap();
    let mut dynamics = Dynamics::new(robot).unwrap().with_joint_damping().unwrap();
    let (q, v, a) = ([0.4], [1.5], [-0.3]);
    let tau = dynamics.rnea(&q, &v, &a).unwrap()[0];
    assert!((tau - plain.rnea(&q, &v, &a).unwrap()[0] - 0.7 * 1.5).abs() < 1e-12);
    assert!((dynamics.aba(&q, &v, &[tau]).unwrap()[0] - a[0]).abs() < 1e-12, "ABA inverts the damped RNEA");
    let h = 1e-6;
    let numeric =
        (dynamics.rnea(&q, &[v[0] + h], &a).unwrap()[0] - dynamics.rnea(&q, &[v[0] - h], &a).unwrap()[0]) / (2.0 * h);
    let analytic = dynamics.rnea_derivatives(&q, &v, &a).unwrap().dtau_dv[(0, 0)];
    assert!((analytic - numeric).abs() < 1e-8 && (analytic - 0.7).abs() < 1e-12, "{analytic} vs {numeric}");
    let ddq_dv = dynamics.aba_derivatives(&q, &v, &[tau]).unwrap().ddq_dv[(0, 0)];
    let numeric = (dynamics.aba(&q, &[v[0] + h], &[tau]).unwrap()[0]
        - dynamics.aba(&q, &[v[0] - h], &[tau]).unwrap()[0])
        / (2.0 * h);
    assert!((ddq_dv - numeric).abs() < 1e-7, "{ddq_dv} vs {numeric}");
    // A negative damping is refused naming the joint.
    let bad = damped.replace(r#"damping="0.7""#, r#"damping="-1""#);
    let error = Dynamics::new(Arc::new(Robot::from_urdf_str(&bad).unwrap())).unwrap().with_joint_damping().unwrap_err();
    assert!(error.to_string().contains("joint 'swing'"), "{error}");
}

#[test]
fn smoothed_coulomb_friction_adds_f_tanh_and_its_derivative() {
    let rough = pendulum("")
        .replace(r#"<axis xyz="0 1 0"/>"#, r#"<axis xyz="0 1 0"/><dynamics damping="0.7" friction="0.3"/>"#);
    let robot = Arc::new(Robot::from_urdf_str(&rough).unwrap());
    let mut plain = Dynamics::new(robot.clone()).unwrap().with_joint_damping().unwrap();
    let speed = 0.05;
    let mut dynamics = Dynamics::new(robot).unwrap().with_joint_damping().unwrap().with_joint_friction(speed).unwrap();
    let h = 1e-7;
    // Fast (friction ~ f sign v), slow (within the smoothing) and backwards.
    for v in [1.5, 0.02, -0.01, -0.8] {
        let (q, a) = ([0.4], [-0.3]);
        let tau = dynamics.rnea(&q, &[v], &a).unwrap()[0];
        let friction = tau - plain.rnea(&q, &[v], &a).unwrap()[0];
        assert!((friction - 0.3 * (v / speed).tanh()).abs() < 1e-12, "v = {v}: friction {friction}");
        assert!((dynamics.aba(&q, &[v], &[tau]).unwrap()[0] - a[0]).abs() < 1e-12, "ABA inverts RNEA at {v}");
        let numeric =
            (dynamics.rnea(&q, &[v + h], &a).unwrap()[0] - dynamics.rnea(&q, &[v - h], &a).unwrap()[0]) / (2.0 * h);
        let analytic = dynamics.rnea_derivatives(&q, &[v], &a).unwrap().dtau_dv[(0, 0)];
        assert!((analytic - numeric).abs() < 1e-6 * analytic.abs().max(1.0), "v = {v}: {analytic} vs {numeric}");
        let ddq_dv = dynamics.aba_derivatives(&q, &[v], &[tau]).unwrap().ddq_dv[(0, 0)];
        let numeric = (dynamics.aba(&q, &[v + h], &[tau]).unwrap()[0] - dynamics.aba(&q, &[v - h], &[tau]).unwrap()[0])
            / (2.0 * h);
        assert!((ddq_dv - numeric).abs() < 1e-6 * ddq_dv.abs().max(1.0), "v = {v}: {ddq_dv} vs {numeric}");
    }
    let robot = Arc::new(Robot::from_urdf_str(&rough.replace(r#"friction="0.3""#, r#"friction="nan""#)).unwrap());
    let error = Dynamics::new(robot.clone()).unwrap().with_joint_friction(speed).unwrap_err();
    assert!(error.to_string().contains("joint 'swing'") && error.to_string().contains("friction"), "{error}");
    assert!(Dynamics::new(robot).unwrap().with_joint_friction(0.0).unwrap_err().to_string().contains("positive"));
}

/// A tree, not a chain: a base turning about z carrying two two-link arms, so that subtrees
/// end before the last body and derivatives cross branches.
fn two_armed() -> String {
    let link = |name: &str, z: f64| {
        format!(
            r#"<link name="{name}"><inertial><origin xyz="0.05 0.02 {z}"/><mass value="1.3"/>
               <inertia ixx="0.02" iyy="0.03" izz="0.015" ixy="0.001" ixz="0" iyz="0.002"/></inertial></link>"#
        )
    };
    let joint = |name: &str, parent: &str, child: &str, xyz: &str, axis: &str| {
        format!(
            r#"<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>
               <origin xyz="{xyz}" rpy="0.1 0.2 0.3"/><axis xyz="{axis}"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>"#
        )
    };
    let mut urdf = String::from(r#"<robot name="two_armed"><link name="world"/>"#);
    for (name, z) in
        [("base", 0.1), ("left_upper", -0.2), ("left_lower", -0.15), ("right_upper", -0.2), ("right_lower", -0.1)]
    {
        urdf += &link(name, z);
    }
    urdf += &joint("turn", "world", "base", "0 0 0.5", "0 0 1");
    urdf += &joint("left_shoulder", "base", "left_upper", "0 0.3 0", "0 1 0");
    urdf += &joint("left_elbow", "left_upper", "left_lower", "0 0 -0.4", "1 0 0");
    urdf += &joint("right_shoulder", "base", "right_upper", "0 -0.3 0", "0 1 0");
    urdf += &joint("right_elbow", "right_upper", "right_lower", "0 0 -0.4", "0.6 0.8 0");
    urdf + "</robot>"
}

#[test]
fn a_branching_tree_has_the_derivatives_of_central_differences() {
    let mut dynamics = Dynamics::new(Arc::new(Robot::from_urdf_str(&two_armed()).unwrap())).unwrap();
    let n = dynamics.dof();
    assert_eq!(n, 5);
    let mut probe = dynamics.clone();
    for [q, v, a, tau] in random_states(&mut dynamics, 20, 13) {
        let d = dynamics.rnea_derivatives(&q, &v, &a).unwrap();
        let (dtau_dq, dtau_dv) = (d.dtau_dq.clone(), d.dtau_dv.clone());
        let mass = dynamics.mass_matrix(&q).unwrap().clone();
        let mut rnea = |q: &[f64], v: &[f64], a: &[f64]| probe.rnea(q, v, a).unwrap().clone();
        assert!(worst_matrix(&dtau_dq, &central_differences(&q, n, |x| rnea(x, &v, &a))) < 1e-6);
        assert!(worst_matrix(&dtau_dv, &central_differences(&v, n, |x| rnea(&q, x, &a))) < 1e-6);
        assert!(worst_matrix(&mass, &central_differences(&a, n, |x| rnea(&q, &v, x))) < 1e-6, "M = dtau/da");
        // The two arms' joints are coupled only through the base.
        let d = dynamics.aba_derivatives(&q, &v, &tau).unwrap();
        let ddq_dq = d.ddq_dq.clone();
        let mut aba = |q: &[f64]| probe.aba(q, &v, &tau).unwrap().clone();
        assert!(worst_matrix(&ddq_dq, &central_differences(&q, n, |x| aba(x))) < 1e-6);
    }
}
