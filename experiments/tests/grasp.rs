//! The grasping scenario: the repulsion term, intent prediction, attach and release, and the
//! bundled trials.

use std::path::{Path, PathBuf};

use nalgebra::Point3;
use oxotica_experiments::grasp::{self, GraspScenario, grasp_rotation, nearest_grasp_yaw, yaw_error, yaw_of};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

#[test]
fn the_repulsion_term_against_a_hand_computation() {
    // Modulation with a kernel, as the assisted mode runs it: one obstacle point 5 cm to the
    // +x side of the target point, radius 0.1, gain -1, alpha_A 0.5, alpha_H 1.
    let plugin = oxotica_autonomy::InputShaperPlugin::find("Modulation").unwrap();
    let params = serde_yaml_ng::from_str("{alpha_a: 0.5, beta: {kernel: {gain: -1.0, radius: 0.1}}}").unwrap();
    let mut shaper = oxotica_problems::config::build_plugin(plugin, &params).unwrap();
    shaper.reset(3);
    shaper.set_current(&[0.55, 0.0, 0.3]); // an obstacle point of this cycle, as the hooks give it
    let (phi, h) = ([0.5, 0.0, 0.3], [0.5, 0.0, 0.3]);
    let mut u = [0.0; 3];
    shaper.shape(&h, &phi, &mut u);
    // beta = -w(0.5) = -(1 - 0.25)^2; u = alpha_A beta (e - phi): pushed towards -x.
    let expected = 0.5 * -(0.75f64.powi(2)) * 0.05;
    assert!((u[0] - expected).abs() < 1e-15 && u[0] < 0.0 && u[1] == 0.0 && u[2] == 0.0, "{u:?}");
}

#[test]
fn grasp_yaws_and_intent_prediction() {
    let q = grasp_rotation(0.7);
    assert!((yaw_of(&q) - 0.7).abs() < 1e-12);
    assert!((q * nalgebra::Vector3::z() + nalgebra::Vector3::z()).norm() < 1e-12, "approach axis points down");
    // A box looks the same every quarter turn.
    assert!(yaw_error(0.1, 0.1 + std::f64::consts::FRAC_PI_2, false) < 1e-12);
    assert!((nearest_grasp_yaw(3.0, -0.4) - (-0.4 + std::f64::consts::PI)).abs() < 1e-12);
}

#[test]
fn closest_object_is_the_predicted_intent() {
    let scenario = GraspScenario::load(&repo("configs/scenarios/grasp.yaml")).unwrap();
    let state = scenario.initial_state().unwrap();
    let green = state.objects.iter().position(|o| o.name == "green_box").unwrap();
    let blue = state.objects.iter().position(|o| o.name == "blue_cylinder").unwrap();
    assert_eq!(state.closest_object(&Point3::new(0.58, 0.1, 0.35)), Some(green));
    assert_eq!(state.closest_object(&Point3::new(0.40, -0.1, 0.4)), Some(blue));
}

#[test]
fn bundled_trials_modulation_is_faster_and_collision_free_and_runs_are_deterministic() {
    let (_, trials, summaries) = grasp::run(&repo("configs/scenarios/grasp.yaml"), 2, 7).unwrap();
    let (direct, modulation) = (&summaries[0], &summaries[1]);
    assert_eq!((direct.mode.as_str(), modulation.mode.as_str()), ("direct", "modulation"));
    assert_eq!(modulation.completed, 2, "{modulation:?}");
    assert_eq!(modulation.collision_cycles_mean, 0.0, "{modulation:?}");
    assert!(modulation.completion_time_mean < direct.completion_time_mean, "{summaries:?}");
    // Every object went through attach and release.
    assert!(trials.iter().filter(|t| t.mode == "modulation").all(|t| t.placed == 5));
    let (_, again, _) = grasp::run(&repo("configs/scenarios/grasp.yaml"), 2, 7).unwrap();
    for (a, b) in trials.iter().zip(&again) {
        assert_eq!(
            (a.completion_time, a.placed, a.collision_cycles),
            (b.completion_time, b.placed, b.collision_cycles)
        );
        assert_eq!(a.path, b.path, "a run is deterministic per seed");
    }
}

#[test]
fn attach_and_release_follow_the_gripper() {
    let scenario = GraspScenario::load(&repo("configs/scenarios/grasp.yaml")).unwrap();
    let (trial, cycles) = scenario.trial(&scenario.config.modes[1], 3).unwrap();
    assert!(trial.completed && trial.placed == 5, "{trial:?}");
    // Five pick-ups, in time order, each followed by a release before the next one.
    assert_eq!(trial.attach_times.len(), 5);
    assert!(trial.attach_times.windows(2).all(|w| w[0] < w[1]));
    assert!((trial.completion_time - cycles.len() as f64 * 0.02).abs() < 1e-9);
}

#[test]
fn a_recorded_run_replays_to_the_same_result() {
    let scenario = GraspScenario::load(&repo("configs/scenarios/grasp.yaml")).unwrap();
    let (live, _) = scenario.trial(&scenario.config.modes[0], 5).unwrap();
    let dir = std::env::temp_dir().join(format!("oxotica-grasp-replay-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let recording = dir.join("direct_input.csv");
    std::fs::write(&recording, grasp::commands_csv(&live.commands)).unwrap();
    let rows = grasp::read_commands(&recording).unwrap();
    assert_eq!(rows.len(), live.commands.len());
    let mut mode = scenario.config.modes[0].clone();
    mode.input = Some(recording.clone());
    let (replayed, _) = scenario.trial(&mode, 999).unwrap();
    assert_eq!((replayed.placed, replayed.completed), (live.placed, live.completed));
    // The commands were written with 6 decimals: the replay follows the live run closely.
    assert!(
        (replayed.completion_time - live.completion_time).abs() < 1.0,
        "{} vs {}",
        replayed.completion_time,
        live.completion_time
    );
    std::fs::write(dir.join("bad.csv"), "vx,vy,vz,yaw\n0.1,0.2\n").unwrap();
    assert!(grasp::read_commands(&dir.join("bad.csv")).err().unwrap().to_string().contains("bad.csv:2"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn out_of_range_scenario_values_name_their_key() {
    let dir = std::env::temp_dir().join(format!("oxotica-grasp-range-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base = std::fs::read_to_string(repo("configs/scenarios/grasp.yaml")).unwrap().replace(
        "problem: ../problems/grasp.yaml",
        &format!("problem: {}", repo("configs/problems/grasp.yaml").display()),
    );
    assert!(base.contains("yaw_rate: "), "the bundled file names the keys the cases replace");
    let yaw_rate = base.lines().find(|l| l.contains("yaw_rate:")).unwrap().trim().to_string();
    let time_limit = base.lines().find(|l| l.trim_start().starts_with("time_limit:")).unwrap().trim().to_string();
    let cases = [
        (base.replace(&yaw_rate, "yaw_rate: -0.6"), "operator.yaw_rate"),
        (base.replace(&yaw_rate, "yaw_rate: .nan"), "operator.yaw_rate"),
        (base.replace(&time_limit, "time_limit: 1.0e12"), "time_limit"),
    ];
    for (k, (text, key)) in cases.iter().enumerate() {
        let file = dir.join(format!("case{k}.yaml"));
        std::fs::write(&file, text).unwrap();
        let e = grasp::run(&file, 1, 1).err().unwrap().to_string();
        assert!(e.contains(&format!("case{k}.yaml: {key}")), "{key}: {e}");
    }
    assert!(grasp::run(&repo("configs/scenarios/grasp.yaml"), 0, 1).err().unwrap().to_string().contains("trials"));
    std::fs::remove_dir_all(&dir).ok();
}
