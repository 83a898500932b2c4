//! Run files: what the viewer replays is what ran. The robot's joint views, composed as the
//! viewer composes them (`parent * origin * motion(q)`), give oxotica's link poses; a spraying
//! run's file reads back; grasping files carry the objects' moves and events.

use std::path::{Path, PathBuf};

use nalgebra::{Isometry3, Quaternion, Translation3, Unit, UnitQuaternion, Vector3};
use oxotica_autonomy::RecordedInput;
use oxotica_core::{FrameRequest, Kinematics};
use oxotica_experiments::run_file::{Pose, RunFile, RunView};
use oxotica_experiments::spray::Scenario;
use oxotica_problems::TaskProblem;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

fn isometry(p: &Pose) -> Isometry3<f64> {
    let q = UnitQuaternion::from_quaternion(Quaternion::new(p[6], p[3], p[4], p[5]));
    Isometry3::from_parts(Translation3::new(p[0], p[1], p[2]), q)
}

/// The viewer's forward kinematics, in Rust.
fn link_poses(run: &RunFile, x: &[f64]) -> Vec<Isometry3<f64>> {
    let robot = &run.robot;
    let mut world = vec![Isometry3::identity(); robot.links.len()];
    world[robot.root] = isometry(&robot.base);
    for joint in &robot.joints {
        let q = joint.column.map_or(joint.offset, |c| joint.multiplier * x[c] + joint.offset);
        let axis = Unit::new_normalize(Vector3::from(joint.axis));
        let motion = match joint.kind.as_str() {
            "revolute" => Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&axis, q)),
            "prismatic" => Isometry3::translation(axis.x * q, axis.y * q, axis.z * q),
            _ => Isometry3::identity(),
        };
        world[joint.child] = world[joint.parent] * isometry(&joint.origin) * motion;
    }
    world
}

#[test]
fn a_spraying_run_file_reads_back_and_its_kinematics_are_oxoticas() {
    let scenario = Scenario::load(&repo("configs/scenarios/spray.yaml")).unwrap();
    let mut input = RecordedInput { points: scenario.input[..40].to_vec() };
    let run = scenario.run_mode_with("modulation_kernel", &mut input, 1000).unwrap();
    assert_eq!(run.cycles.len(), 40);
    let file = scenario.run_file(std::slice::from_ref(&run)).unwrap();
    let back = RunFile::from_json(&serde_json::to_string(&file).unwrap()).unwrap();
    let RunView { cycles, metrics, .. } = &back.runs[0];
    assert_eq!(cycles.len(), 40);
    assert_eq!(metrics["mode"], "modulation_kernel");
    assert!(back.wall.is_some());

    let composed = oxotica_problems::compose(scenario.problem.clone(), &scenario.problem_file)
        .and_then(oxotica_problems::Composed::end_pose)
        .unwrap();
    let robot = composed.problem.kinematics().robot().clone();
    let mut kinematics = Kinematics::new(robot.clone());
    let frames: Vec<_> =
        robot.model().links().iter().map(|l| kinematics.add_frame(FrameRequest::link(l.name())).unwrap()).collect();
    let mut worst: f64 = 0.0;
    for cycle in cycles.iter().step_by(7) {
        kinematics.update(&cycle.x).unwrap();
        for (pose, &frame) in link_poses(&back, &cycle.x).iter().zip(&frames) {
            let expected = kinematics.pose(frame);
            worst = worst.max((pose.translation.vector - expected.translation.vector).norm());
            worst = worst.max(pose.rotation.angle_to(&expected.rotation));
        }
    }
    // Poses and states are rounded to 1e-6 in the file.
    assert!(worst < 1e-5, "the run file's kinematics are off by {worst}");
}

#[test]
fn a_grasping_run_file_carries_the_moves_and_events() {
    let scenario = oxotica_experiments::grasp::GraspScenario::load(&repo("configs/scenarios/grasp.yaml")).unwrap();
    let mode = &scenario.config.modes[1];
    let trial = scenario.trial(mode, 1).unwrap();
    let file = scenario.run_file(std::slice::from_ref(&trial)).unwrap();
    let cycles = &file.runs[0].cycles;
    assert_eq!(cycles.len(), trial.1.len());
    let attaches = cycles.iter().flat_map(|c| &c.events).filter(|e| e.starts_with("attach")).count();
    assert_eq!(attaches, trial.0.attach_times.len());
    let releases = cycles.iter().flat_map(|c| &c.events).filter(|e| e.starts_with("release")).count();
    assert_eq!(releases, trial.0.placed);
    // The objects' colours come from the scenario, and every move names a drawn object.
    assert!(file.scene.iter().filter(|s| s.rgba.is_some()).count() >= scenario.config.objects.len());
    assert!(cycles.iter().flat_map(|c| &c.moved).all(|(i, _)| *i < file.scene.len()));
    RunFile::from_json(&serde_json::to_string(&file).unwrap()).unwrap();
}

/// The vendor-style toy arm (mesh visuals on some links, none on others) as a run file.
fn toy_arm_view(visual_meshes: bool) -> oxotica_experiments::run_file::RobotView {
    let file = repo("tests/data/inline.yaml");
    let text = format!(
        "robot:\n  urdf: package://toy_arm_description/urdf/toy_arm.urdf\n  package_paths: [vendor]\n  visual_meshes: {visual_meshes}\nproblem:\n  type: EndPose\n  cost:\n    - {{map: EffPos, goal: [0.3, 0.0, 0.5], params: {{frame: tool}}}}\nsolver: {{type: LevenbergMarquardt}}\n"
    );
    let composed = oxotica_problems::compose(oxotica_problems::config::Config::from_str(&text, &file).unwrap(), &file)
        .and_then(oxotica_problems::Composed::end_pose)
        .unwrap();
    oxotica_experiments::run_file::robot_view(composed.problem.kinematics().robot())
}

fn mesh_triangles(view: &oxotica_experiments::run_file::ShapeView) -> Option<usize> {
    match &view.geometry {
        oxotica_experiments::run_file::GeometryView::Mesh { vertices, triangles } => {
            assert!(triangles.iter().all(|&i| (i as usize) < vertices.len() / 3), "indices within the vertices");
            Some(triangles.len() / 3)
        }
        _ => None,
    }
}

#[test]
fn links_show_their_visual_meshes_or_else_their_collision_hulls() {
    let link = |view: &oxotica_experiments::run_file::RobotView, name: &str| {
        view.links.iter().find(|l| l.name == name).unwrap().visuals.clone()
    };
    let loaded = toy_arm_view(true);
    // base: its OBJ visual, in the URDF's steel; link_2: its COLLADA visual, orange.
    let base = link(&loaded, "base");
    assert_eq!(base.len(), 1);
    assert!(mesh_triangles(&base[0]).unwrap() >= 12);
    assert_eq!(base[0].rgba, Some([0.6, 0.6, 0.65, 1.0]));
    assert_eq!(link(&loaded, "link_2")[0].rgba, Some([1.0, 0.5, 0.0, 1.0]));
    // link_1 has no <visual>: its collision hull, grey.
    let link_1 = link(&loaded, "link_1");
    assert!(mesh_triangles(&link_1[0]).unwrap() >= 4);
    assert_eq!(link_1[0].rgba, Some([0.62, 0.64, 0.67, 1.0]));
    // Without the visual meshes loaded, base falls back to its collision hull as well.
    let unloaded = toy_arm_view(false);
    assert_eq!(link(&unloaded, "base")[0].rgba, Some([0.62, 0.64, 0.67, 1.0]));
    assert!(unloaded.links.iter().all(|l| !l.visuals.is_empty() || l.name == "tool"), "no link left undrawn");
}

#[test]
fn a_grasping_trial_streamed_cycle_by_cycle_is_its_run_file() {
    let scenario = oxotica_experiments::grasp::GraspScenario::load(&repo("configs/scenarios/grasp.yaml")).unwrap();
    let (_, shape_of) = scenario.run_file_header("live").unwrap();
    let mode = &scenario.config.modes[1];
    let mut streamed = Vec::new();
    let (trial, cycles) = scenario
        .trial_with(mode, 1, None, &mut |cycle, state| streamed.push(scenario.live_cycle_view(cycle, state, &shape_of)))
        .unwrap();
    let recorded = scenario.run_view(&trial, &cycles, &shape_of).unwrap();
    assert_eq!(streamed.len(), recorded.cycles.len());
    for (live, file) in streamed.iter().zip(&recorded.cycles) {
        assert_eq!(live.moved, file.moved, "cycle {}", live.t);
        assert_eq!(live.events, file.events, "cycle {}", live.t);
        assert_eq!(live.x, file.x);
    }
    assert!(streamed.iter().any(|c| c.moved.len() == 2), "a release moves the object twice in its cycle");
}
