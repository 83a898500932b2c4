//! Property tests: URDFs generated with a random tree (or a broken one: unknown or repeated
//! links, cycles), random joint types (URDF's and others), and attributes that are numbers, bad
//! numbers (NaN, infinities, 1e308, tiny) or not numbers, load to a `ModelError` or to a model
//! whose kinematics at random states is an error or finite. Never a panic.

use std::sync::Arc;

use oxotica_core::{FrameRequest, Kinematics, Robot};
use proptest::prelude::*;

fn bad_number() -> impl Strategy<Value = String> {
    prop::sample::select(vec!["nan", "inf", "-inf", "1e308", "-1e308", "1e-320", "0", "x", "", "1 2"])
        .prop_map(String::from)
}

fn number() -> impl Strategy<Value = String> {
    prop_oneof![40 => (-3.0f64..3.0).prop_map(|v| format!("{v}")), 1 => bad_number()]
}

/// A shape's size: positive, or now and then bad.
fn size() -> impl Strategy<Value = String> {
    prop_oneof![40 => (0.01f64..2.0).prop_map(|v| format!("{v}")), 1 => bad_number()]
}

fn triple() -> impl Strategy<Value = String> {
    prop_oneof![
        40 => (number(), number(), number()).prop_map(|(a, b, c)| format!("{a} {b} {c}")),
        1 => prop::sample::select(vec!["0 0", "0 0 0", "0 0 1 0", "1e300 0 0", "a b c"]).prop_map(String::from),
    ]
}

fn geometry() -> impl Strategy<Value = String> {
    prop_oneof![
        (size(), size(), size()).prop_map(|(a, b, c)| format!(r#"<box size="{a} {b} {c}"/>"#)),
        (size(), size()).prop_map(|(r, l)| format!(r#"<cylinder radius="{r}" length="{l}"/>"#)),
        size().prop_map(|r| format!(r#"<sphere radius="{r}"/>"#)),
        (size(), size()).prop_map(|(r, l)| format!(r#"<capsule radius="{r}" length="{l}"/>"#)),
    ]
}

#[derive(Debug, Clone)]
struct JointSpec {
    kind: &'static str,
    parent: usize,
    child: usize,
    origin: String,
    rpy: String,
    axis: String,
    limits: Option<(String, String)>,
    mimic: Option<(usize, String)>,
}

fn joint(links: usize) -> impl Strategy<Value = JointSpec> {
    let kinds = prop_oneof![
        20 => prop::sample::select(vec!["revolute", "continuous", "prismatic", "fixed"]),
        1 => prop::sample::select(vec!["floating", "planar", "ball", ""]),
    ];
    (
        kinds,
        0..links + 1,
        0..links + 1,
        triple(),
        triple(),
        triple(),
        prop::option::weighted(0.8, (number(), number())),
        prop::option::weighted(0.1, (0usize..8, number())),
    )
        .prop_map(|(kind, parent, child, origin, rpy, axis, limits, mimic)| JointSpec {
            kind,
            parent,
            child,
            origin,
            rpy,
            axis,
            limits,
            mimic,
        })
}

/// Link `i` is `l{i}`; index `links` names a link that does not exist.
fn urdf(links: usize, shapes: &[String], joints: &[JointSpec]) -> String {
    let mut text = String::from("<robot name=\"generated\">\n");
    for i in 0..links {
        let shape = &shapes[i % shapes.len()];
        text += &format!("  <link name=\"l{i}\"><collision><geometry>{shape}</geometry></collision></link>\n");
    }
    for (j, spec) in joints.iter().enumerate() {
        let limit = spec
            .limits
            .as_ref()
            .map_or(String::new(), |(lo, hi)| format!(r#"<limit lower="{lo}" upper="{hi}" effort="1" velocity="1"/>"#));
        let mimic =
            spec.mimic.as_ref().map_or(String::new(), |(m, k)| format!(r#"<mimic joint="j{m}" multiplier="{k}"/>"#));
        text += &format!(
            "  <joint name=\"j{j}\" type=\"{}\"><parent link=\"l{}\"/><child link=\"l{}\"/><origin xyz=\"{}\" rpy=\"{}\"/><axis xyz=\"{}\"/>{limit}{mimic}</joint>\n",
            spec.kind, spec.parent, spec.child, spec.origin, spec.rpy, spec.axis
        );
    }
    text + "</robot>\n"
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn generated_urdfs_are_errors_or_finite_kinematics(
        (links, joints) in (1usize..7).prop_flat_map(|n| (Just(n), prop::collection::vec(joint(n), n - 1..n + 2))),
        shapes in prop::collection::vec(geometry(), 1..3),
        unit in prop::collection::vec(0.0f64..1.0, 8),
        tree in any::<bool>(),
    ) {
        // Half of the cases get a valid tree (joint i joins l{i} to l{i+1}), so that loading
        // gets past the structure and the numbers are what is tested.
        let count = if tree { links - 1 } else { joints.len() };
        let joints: Vec<JointSpec> = joints
            .into_iter()
            .take(count)
            .enumerate()
            .map(|(i, mut j)| {
                if tree && i + 1 < links {
                    (j.parent, j.child) = (i, i + 1);
                }
                j
            })
            .collect();
        let text = urdf(links, &shapes, &joints);
        let Ok(robot) = Robot::from_urdf_str(&text) else { return Ok(()) };
        let robot = Arc::new(robot);
        let mut kinematics = Kinematics::new(robot.clone());
        let frames: Vec<_> = robot
            .model()
            .links()
            .iter()
            .map(|l| kinematics.add_frame(FrameRequest::link(l.name())).expect("links are frames"))
            .collect();
        let state = robot.state_from_unit_cube(&unit[..robot.dof()]);
        prop_assert!(state.iter().all(|v| v.is_finite()), "{state:?}");
        if kinematics.update(&state).is_ok() {
            kinematics.update_jacobians();
            for frame in frames {
                let pose = kinematics.pose(frame);
                prop_assert!(pose.translation.vector.iter().all(|v| v.is_finite()), "{text}");
            }
        }
    }
}
