//! The run-file reader holds files to `docs/run-file.md`: generated files that break one
//! promise each (an index out of range, joints out of order or in a cycle, a zero quaternion
//! or axis, an unknown kind, a spraying run without its wall, no runs, a mesh index past its
//! vertices, a size past the limit, a colour outside 0..1) are refused naming the key at
//! fault, and the same files left whole (with random states and poses) are read back equal.

use oxotica_core::{Robot, Scene};
use oxotica_experiments::run_file::{CycleView, GeometryView, RunFile, RunView, ShapeView};
use proptest::prelude::*;

/// A valid run of the LWR (11 links, 7 columns) with a scene object and `cycles` cycles.
fn valid(cycles: &[Vec<f64>], pose: [f64; 7]) -> RunFile {
    let robot = Robot::from_urdf_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/robots/kuka_lwr.urdf"))
        .expect("the LWR");
    let mut run = RunFile::new("solve", "generated", 20.0, &robot, &Scene::new());
    run.scene.push(ShapeView {
        name: "ball".into(),
        pose,
        geometry: GeometryView::Sphere { radius: 0.1 },
        rgba: Some([0.5, 0.5, 0.5, 1.0]),
    });
    let cycles = cycles
        .iter()
        .enumerate()
        .map(|(t, x)| CycleView {
            t,
            x: x.clone(),
            human: None,
            target: None,
            reached: Some([1.0, 0.0, 0.5]),
            moved: vec![(0, pose)],
            events: Vec::new(),
            cycle_us: 10.0,
        })
        .collect();
    run.runs.push(RunView { name: "run".into(), cycles, metrics: serde_json::Value::Null });
    run
}

fn read(run: &RunFile) -> Result<RunFile, String> {
    RunFile::from_json(&serde_json::to_string(run).expect("serialises"))
}

/// One broken promise: what it does to a valid file, and the key the error must name.
type Breaker = fn(&mut RunFile, usize, f64) -> &'static str;

const BREAKERS: &[Breaker] = &[
    |run, k, _| {
        let (links, n) = (run.robot.links.len(), run.robot.joints.len());
        run.robot.joints[k % n].child = links + k;
        "robot.joints["
    },
    |run, k, _| {
        run.robot.root = run.robot.links.len() + k;
        "robot.root"
    },
    // A joint moved before the one that places its parent.
    |run, k, _| {
        let j = 1 + k % (run.robot.joints.len() - 1);
        run.robot.joints.swap(0, j);
        "robot.joints[0].parent"
    },
    // A second parent for a link: a cycle, or two joints to one child.
    |run, k, _| {
        let n = run.robot.joints.len();
        let (a, b) = (k % n, (k + 1 + k % (n - 1)) % n);
        let child = run.robot.joints[a.min(b)].child;
        run.robot.joints[a.max(b)].child = child;
        "robot.joints["
    },
    |run, k, _| {
        let n = run.robot.joints.len();
        run.robot.joints[k % n].origin[3..].fill(0.0);
        "robot.joints["
    },
    |run, _, _| {
        run.robot.base[3..].fill(0.0);
        "robot.base"
    },
    |run, k, _| {
        let revolute: Vec<usize> =
            (0..run.robot.joints.len()).filter(|&j| run.robot.joints[j].kind == "revolute").collect();
        run.robot.joints[revolute[k % revolute.len()]].axis = [0.0; 3];
        "robot.joints["
    },
    |run, k, _| {
        let n = run.robot.joints.len();
        run.robot.joints[k % n].kind = ["helical", "planar", "", "Revolute"][k % 4].into();
        "robot.joints["
    },
    |run, k, _| {
        let n = run.robot.joints.len();
        run.robot.joints[k % n].column = Some(run.robot.state.len() + k);
        "robot.joints["
    },
    |run, k, _| {
        run.kind = ["paint", "", "SPRAY", "replay"][k % 4].into();
        "kind"
    },
    |run, _, _| {
        run.kind = "spray".into();
        "wall"
    },
    |run, _, _| {
        run.runs.clear();
        "runs"
    },
    |run, k, _| {
        let cycles = run.runs[0].cycles.len();
        run.runs[0].cycles[k % cycles].x.push(0.0);
        "runs[0].cycles["
    },
    |run, k, _| {
        let cycles = run.runs[0].cycles.len();
        run.runs[0].cycles[k % cycles].moved[0].0 = 1 + k;
        "runs[0].cycles["
    },
    |run, k, _| {
        let cycles = run.runs[0].cycles.len();
        run.runs[0].cycles[k % cycles].moved[0].1[3..].fill(0.0);
        "runs[0].cycles["
    },
    |run, k, _| {
        let vertices = vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0];
        let triangles = vec![0, 1, 3 + k as u32];
        run.scene[0].geometry = GeometryView::Mesh { vertices, triangles };
        "scene[0].geometry"
    },
    |run, _, size| {
        run.scene[0].geometry = GeometryView::Box { size: [1.0, 1e3 + size * 1e6, 1.0] };
        "scene[0].geometry"
    },
    |run, _, size| {
        run.scene[0].geometry = GeometryView::Sphere { radius: -size };
        "scene[0].geometry"
    },
    |run, _, excess| {
        run.scene[0].rgba = Some([0.5, 1.0 + excess + 1e-3, 0.5, 1.0]);
        "scene[0].rgba"
    },
    |run, _, excess| {
        run.rate = -excess;
        "rate"
    },
];

fn state() -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(-3.0..3.0f64, 7)
}

fn pose() -> impl Strategy<Value = [f64; 7]> {
    (proptest::array::uniform3(-2.0..2.0f64), proptest::array::uniform4(-1.0..1.0f64))
        .prop_filter("a non-zero quaternion", |(_, q)| q.iter().map(|v| v * v).sum::<f64>() > 1e-3)
        .prop_map(|(p, q)| [p[0], p[1], p[2], q[0], q[1], q[2], q[3]])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn a_whole_file_reads_back_as_written(cycles in proptest::collection::vec(state(), 1..6), pose in pose()) {
        let run = valid(&cycles, pose);
        let back = read(&run).map_err(TestCaseError::fail)?;
        prop_assert_eq!(back.runs[0].cycles.len(), cycles.len());
        prop_assert_eq!(&back.runs[0].cycles[0].x, &cycles[0]);
        prop_assert_eq!(back.robot.joints.len(), run.robot.joints.len());
    }

    #[test]
    fn a_file_breaking_one_promise_is_refused_naming_its_key(
        breaker in 0..BREAKERS.len(),
        k in 0usize..1000,
        amount in 0.0..10.0f64,
        cycles in proptest::collection::vec(state(), 1..4),
        pose in pose(),
    ) {
        let mut run = valid(&cycles, pose);
        let key = BREAKERS[breaker](&mut run, k, amount);
        match read(&run) {
            Ok(_) => prop_assert!(false, "breaker {} was read as valid", breaker),
            Err(e) => prop_assert!(e.starts_with(key), "breaker {}: '{}' does not start with '{}'", breaker, e, key),
        }
    }
}
