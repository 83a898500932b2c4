//! Every bad URDF and bad request gets an error that names what is wrong; none panics.

use std::sync::Arc;

use oxotica_core::{FrameRequest, Kinematics, KinematicsError, ModelError, Robot};

/// A two-joint URDF with `{joint2}` replaced by the caller's second joint.
fn urdf_with(second_joint: &str, extra: &str) -> String {
    format!(
        r#"<robot name="t">
  <link name="a"/><link name="b"/><link name="c"/>{extra}
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  {second_joint}
</robot>"#
    )
}

fn error_of(text: &str) -> ModelError {
    Robot::from_urdf_str(text).expect_err("this URDF must be rejected")
}

#[test]
fn unsupported_joint_types_name_the_joint() {
    for kind in ["floating", "planar", "spherical"] {
        let err = error_of(&urdf_with(
            &format!(r#"<joint name="jx" type="{kind}"><parent link="b"/><child link="c"/></joint>"#),
            "",
        ));
        assert!(matches!(&err, ModelError::UnsupportedJointType { joint, .. } if joint == "jx"), "{err}");
        let message = err.to_string();
        assert!(
            message.contains("jx") && message.contains(kind) && message.contains("unsupported joint type"),
            "{message}"
        );
    }
}

#[test]
fn structural_errors() {
    let unknown_link =
        error_of(&urdf_with(r#"<joint name="j2" type="fixed"><parent link="b"/><child link="zz"/></joint>"#, ""));
    assert!(unknown_link.to_string().contains("'zz'") && unknown_link.to_string().contains("j2"), "{unknown_link}");

    let two_parents =
        error_of(&urdf_with(r#"<joint name="j2" type="fixed"><parent link="a"/><child link="b"/></joint>"#, ""));
    assert!(matches!(two_parents, ModelError::TwoParents { .. }), "{two_parents}");

    let two_roots = error_of(&urdf_with("", ""));
    assert!(
        matches!(&two_roots, ModelError::RootCount { count: 2, names } if names.contains('a') && names.contains('c')),
        "{two_roots}"
    );

    let cycle = error_of(
        r#"<robot name="t"><link name="r"/><link name="a"/><link name="b"/>
        <joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>
        <joint name="j2" type="fixed"><parent link="b"/><child link="a"/></joint></robot>"#,
    );
    assert!(matches!(cycle, ModelError::Cycle { .. }), "{cycle}");

    let duplicate =
        error_of(&urdf_with(r#"<joint name="j1" type="fixed"><parent link="b"/><child link="c"/></joint>"#, ""));
    assert!(matches!(&duplicate, ModelError::DuplicateName { kind: "joint", name } if name == "j1"), "{duplicate}");

    assert!(matches!(error_of(r#"<robot name="t"></robot>"#), ModelError::NoLinks));
}

#[test]
fn malformed_xml_and_numbers_are_parse_errors() {
    assert!(matches!(error_of("<robot name='t'><link name='a'>"), ModelError::Parse { .. }));
    let bad_number = error_of(&urdf_with(
        r#"<joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
           <limit lower="abc" upper="1" effort="1" velocity="1"/></joint>"#,
        "",
    ));
    assert!(matches!(bad_number, ModelError::Parse { .. }), "{bad_number}");
    let message = bad_number.to_string();
    assert!(message.contains("joint 'j2'") && message.contains(r#"<limit lower="abc">"#), "{message}");
}

#[test]
fn urdf_elements_are_checked_naming_element_and_attribute() {
    let joint = |body: &str| format!(r#"<joint name="j2" type="revolute">{body}</joint>"#);
    let ends = r#"<parent link="b"/><child link="c"/>"#;
    let cases = [
        (joint(r#"<child link="c"/>"#), "no <parent"),
        (joint(r#"<parent link="b"/><child/>"#), "<child> has no link attribute"),
        (r#"<joint name="j2" type="ball"><parent link="b"/><child link="c"/></joint>"#.into(), "type 'ball'"),
        (r#"<joint name="j2"><parent link="b"/><child link="c"/></joint>"#.into(), "no type attribute"),
        (joint(&format!(r#"{ends}<origin xyz="0 0"/>"#)), "expected 3 numbers, got 2"),
        (joint(&format!(r#"{ends}<origin xyz="0 0 1e300"/>"#)), "at most 1e6 m"),
        (joint(&format!(r#"{ends}<axis xyz="x y z"/>"#)), r#"<axis xyz="x y z">"#),
    ];
    for (second, what) in cases {
        let message = error_of(&urdf_with(&second, "")).to_string();
        assert!(message.contains("joint 'j2'") && message.contains(what), "{what}: {message}");
    }
    let link =
        error_of(&urdf_with("", r#"<link name="d"><visual><geometry><box size="1 1"/></geometry></visual></link>"#));
    assert!(link.to_string().contains("link 'd': <box size=\"1 1\">"), "{link}");
    let root = error_of("<robots><link name='a'/></robots>");
    assert!(root.to_string().contains("<robots>"), "{root}");
    // A <transmission>'s <joint> is not a kinematic joint: it has no type, parent or child.
    let transmission =
        r#"<transmission name="t1"><joint name="j1"><hardwareInterface>x</hardwareInterface></joint></transmission>"#;
    let second = format!(r#"<joint name="j2" type="fixed">{ends}</joint>"#);
    assert!(Robot::from_urdf_str(&urdf_with(&second, transmission)).is_ok());
}

#[test]
fn invalid_joint_values_name_the_joint() {
    let cases = [
        (r#"<axis xyz="0 0 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>"#, "axis"),
        (r#"<axis xyz="0 0 1"/><limit lower="1" upper="-1" effort="1" velocity="1"/>"#, "limits"),
        (
            r#"<origin xyz="0 nan 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>"#,
            "origin",
        ),
        (r#"<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="-2"/>"#, "velocity"),
    ];
    for (body, what) in cases {
        let err = error_of(&urdf_with(
            &format!(r#"<joint name="j2" type="revolute"><parent link="b"/><child link="c"/>{body}</joint>"#),
            "",
        ));
        let message = err.to_string();
        assert!(message.contains("'j2'") && message.contains(what), "{what}: {message}");
    }
}

#[test]
fn bad_collision_geometry_names_the_link() {
    let err = error_of(&urdf_with(
        r#"<joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>"#,
        r#"<link name="d"><collision><geometry><sphere radius="-1"/></geometry></collision></link>
           <joint name="j3" type="fixed"><parent link="c"/><child link="d"/></joint>"#,
    ));
    assert!(err.to_string().contains("link 'd'") && err.to_string().contains("sphere"), "{err}");
}

#[test]
fn mimic_errors() {
    let unknown = error_of(&urdf_with(
        r#"<joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
           <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="nope"/></joint>"#,
        "",
    ));
    assert!(
        matches!(&unknown, ModelError::UnknownMimicMaster { joint, master } if joint == "j2" && master == "nope"),
        "{unknown}"
    );

    let cycle = error_of(
        r#"<robot name="t"><link name="a"/><link name="b"/><link name="c"/>
        <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
          <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j2"/></joint>
        <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
          <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1"/></joint></robot>"#,
    );
    assert!(matches!(cycle, ModelError::MimicCycle { .. }), "{cycle}");
}

#[test]
fn missing_file_names_the_path() {
    let err = Robot::from_urdf_file("/nonexistent/robot.urdf").unwrap_err();
    assert!(matches!(err, ModelError::Io { .. }));
    assert!(err.to_string().contains("/nonexistent/robot.urdf"), "{err}");
}

fn mixed() -> Robot {
    Robot::from_urdf_file(format!("{}/../configs/robots/mixed_joints.urdf", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

#[test]
fn controlled_joint_selection_errors() {
    let unknown = mixed().with_controlled_joints(&["mx_nope"]).unwrap_err();
    assert!(unknown.to_string().contains("mx_nope") && unknown.to_string().contains("mx_slide"), "{unknown}");
    let fixed = mixed().with_controlled_joints(&["mx_mount_joint"]).unwrap_err();
    assert!(matches!(fixed, ModelError::NotControllable { .. }), "{fixed}");
    let mimic = mixed().with_controlled_joints(&["mx_elbow"]).unwrap_err();
    assert!(mimic.to_string().contains("mx_shoulder"), "the message names the master: {mimic}");
    let twice = mixed().with_controlled_joints(&["mx_turn", "mx_turn"]).unwrap_err();
    assert!(matches!(twice, ModelError::DuplicateControlled { .. }), "{twice}");
    let nan = mixed().with_held_value("mx_slide", f64::NAN).unwrap_err();
    assert!(matches!(nan, ModelError::NonFiniteHeldValue { .. }), "{nan}");
}

#[test]
fn kinematics_request_and_state_errors() {
    let mut kin = Kinematics::new(Arc::new(mixed()));
    let unknown = kin.add_frame(FrameRequest::link("mx_nowhere")).unwrap_err();
    assert!(
        matches!(&unknown, KinematicsError::UnknownFrame { name, valid } if name == "mx_nowhere" && valid.contains("mx_tool"))
    );
    let bad_base =
        kin.add_frame(FrameRequest::link("mx_tool").relative_to("mx_nowhere", nalgebra::Isometry3::identity()));
    assert!(bad_base.is_err());
    let nan_offset =
        kin.add_frame(FrameRequest::link("mx_tool").with_offset(nalgebra::Isometry3::translation(f64::NAN, 0.0, 0.0)));
    assert!(matches!(nan_offset, Err(KinematicsError::NonFiniteOffset { .. })));

    let short = kin.update(&[0.0; 3]).unwrap_err();
    assert!(matches!(short, KinematicsError::StateLength { got: 3, expected: 5, .. }), "{short}");
    let nan = kin.update(&[0.0, 0.0, f64::INFINITY, 0.0, 0.0]).unwrap_err();
    assert!(matches!(&nan, KinematicsError::NonFiniteState { index: 2, joint, .. } if joint == "mx_shoulder"), "{nan}");
}

#[test]
fn deeply_nested_xml_is_an_error_not_a_stack_overflow() {
    let depth = 50_000;
    let text =
        format!("<robot name=\"t\"><link name=\"a\">{}{}</link></robot>", "<x>".repeat(depth), "</x>".repeat(depth));
    let e = error_of(&text).to_string();
    assert!(e.contains("nest") && e.contains("64"), "{e}");
}

#[test]
fn a_limit_without_bounds_means_no_bound_and_a_bom_is_not_xml() {
    let open = "<joint name=\"j2\" type=\"revolute\"><parent link=\"b\"/><child link=\"c\"/><axis xyz=\"0 1 0\"/><limit effort=\"1\" velocity=\"1\"/></joint>";
    let robot = Robot::from_urdf_str(&urdf_with(open, "")).unwrap();
    let (lower, upper) = robot.position_limits();
    assert_eq!((lower[0], upper[0]), (-1.0, 1.0));
    assert_eq!((lower[1], upper[1]), (f64::NEG_INFINITY, f64::INFINITY), "not [0, 0]");
    let half = open.replace("<limit effort", "<limit lower=\"-0.5\" effort");
    let (lower, upper) = Robot::from_urdf_str(&urdf_with(&half, "")).unwrap().position_limits();
    assert_eq!((lower[1], upper[1]), (-0.5, f64::INFINITY));
    // No `<limit>` at all on a revolute or prismatic joint: no bound either, not [0, 0].
    for kind in ["revolute", "prismatic"] {
        let bare = open.replace("<limit effort=\"1\" velocity=\"1\"/>", "").replace("revolute", kind);
        let (lower, upper) = Robot::from_urdf_str(&urdf_with(&bare, "")).unwrap().position_limits();
        assert_eq!((lower[1], upper[1]), (f64::NEG_INFINITY, f64::INFINITY), "{kind} without <limit>");
    }
    let bom = format!("\u{feff}{}", urdf_with(open, ""));
    assert!(Robot::from_urdf_str(&bom).is_ok());
}

#[test]
fn a_held_value_for_a_controlled_joint_is_an_error() {
    let e = mixed().with_held_value("mx_shoulder", 0.2).unwrap_err();
    assert!(matches!(&e, ModelError::HeldControlled { name } if name == "mx_shoulder"), "{e}");
}
