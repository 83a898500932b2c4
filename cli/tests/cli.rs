//! The `oxotica` binary end to end: its JSON and text, and its errors on bad input.

use std::path::PathBuf;
use std::process::{Command, Output};

use serde_json::Value;

fn repo(path: &str) -> String {
    format!("{}/../{path}", env!("CARGO_MANIFEST_DIR"))
}

fn oxotica(args: &[&str]) -> Output {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/..");
    Command::new(env!("CARGO_BIN_EXE_oxotica")).current_dir(root).args(args).output().expect("the binary runs")
}

/// A path of this test process's own under the temporary folder (`name` made unique).
fn scratch(name: &str) -> PathBuf {
    let (stem, extension) = name.split_once('.').map_or((name, String::new()), |(s, e)| (s, format!(".{e}")));
    std::env::temp_dir().join(format!("oxotica-{stem}-{}{extension}", std::process::id()))
}

fn lwr_args<'a>(lwr: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["kinematics", "--urdf", lwr, "--frame", "lwr_flange"];
    args.extend_from_slice(extra);
    args
}

fn json_of(out: &Output) -> Value {
    assert!(out.status.success(), "stderr: {}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
}

/// Runs a command that must fail cleanly: non-zero exit, a message on stderr, no panic.
fn error_of(args: &[&str]) -> String {
    let out = oxotica(args);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(!out.status.success(), "expected failure for {args:?}");
    assert!(!stderr.contains("panicked"), "panicked: {stderr}");
    assert!(out.stdout.is_empty(), "nothing on stdout on error");
    stderr
}

#[test]
fn flange_at_zero_is_1_1785_m_up() {
    let lwr = repo("configs/robots/kuka_lwr.urdf");
    let v = json_of(&oxotica(&lwr_args(&lwr, &["--q", "0,0,0,0,0,0,0"])));
    let p: Vec<f64> = serde_json::from_value(v["position"].clone()).unwrap();
    assert!((p[0]).abs() < 1e-12 && p[1].abs() < 1e-12 && (p[2] - 1.1785).abs() < 1e-12, "{p:?}");
    let jac: Vec<Vec<f64>> = serde_json::from_value(v["jacobian"].clone()).unwrap();
    assert_eq!((jac.len(), jac[0].len()), (6, 7));
    // Joint 2 (axis -y) at 0.3105 m swings the flange (0.868 m above it) towards -x.
    assert!((jac[0][1] + 0.868).abs() < 1e-12, "{:?}", jac[0]);
    let rot: Vec<Vec<f64>> = serde_json::from_value(v["rotation"].clone()).unwrap();
    assert_eq!(rot, vec![vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0], vec![0.0, 0.0, 1.0]]);
}

#[test]
fn negative_values_and_q_file_arrays() {
    let lwr = repo("configs/robots/kuka_lwr.urdf");
    let single = json_of(&oxotica(&lwr_args(&lwr, &["--q", "-0.5,0.3,0,-1.2,0,0.4,0"])));
    assert_eq!(single["q"][0], -0.5);

    let file: PathBuf = scratch("q.json");
    std::fs::write(&file, "[[0,0,0,0,0,0,0], [-0.5,0.3,0,-1.2,0,0.4,0]]").unwrap();
    let many = json_of(&oxotica(&lwr_args(&lwr, &["--q-file", file.to_str().unwrap()])));
    std::fs::remove_file(&file).ok();
    let many = many.as_array().expect("an array for --q-file");
    assert_eq!(many.len(), 2);
    assert_eq!(many[1], single, "the same state gives the same report either way");
}

#[test]
fn joints_option_selects_and_orders_the_state() {
    let lwr = repo("configs/robots/kuka_lwr.urdf");
    let v = json_of(&oxotica(&lwr_args(&lwr, &["--joints", "lwr_a4,lwr_a2", "--q", "0,0.5"])));
    let jac: Vec<Vec<f64>> = serde_json::from_value(v["jacobian"].clone()).unwrap();
    assert_eq!(jac[0].len(), 2);
    let full = json_of(&oxotica(&lwr_args(&lwr, &["--q", "0,0.5,0,0,0,0,0"])));
    assert_eq!(v["position"], full["position"]);
    let full_jac: Vec<Vec<f64>> = serde_json::from_value(full["jacobian"].clone()).unwrap();
    for row in 0..6 {
        assert_eq!(jac[row], vec![full_jac[row][3], full_jac[row][1]]);
    }
}

#[test]
fn vendor_urdf_with_mesh_files_that_do_not_exist() {
    let panda = repo("tests/data/panda_with_meshes.urdf");
    let v = json_of(&oxotica(&["kinematics", "--urdf", &panda, "--frame", "panda_link8", "--q", "0,0,0,0,0,0,0"]));
    let p: Vec<f64> = serde_json::from_value(v["position"].clone()).unwrap();
    // Franka's published flange position at q = 0: x = 0.088, z = 0.333 + 0.316 + 0.384 - 0.107.
    assert!((p[0] - 0.088).abs() < 1e-12 && p[1].abs() < 1e-12 && (p[2] - 0.926).abs() < 1e-12, "{p:?}");
}

#[test]
fn relative_to_expresses_the_frame_in_another_link() {
    let lwr = repo("configs/robots/kuka_lwr.urdf");
    let v = json_of(&oxotica(&lwr_args(&lwr, &["--relative-to", "lwr_link_4", "--q", "0,0,0,0,0,0,0"])));
    let p: Vec<f64> = serde_json::from_value(v["position"].clone()).unwrap();
    // Link 4 sits at A4, 0.7105 m up; the flange is 0.468 m above it.
    assert!((p[2] - 0.468).abs() < 1e-12, "{p:?}");
}

#[test]
fn bad_input_gives_clear_errors() {
    let lwr = repo("configs/robots/kuka_lwr.urdf");
    let missing = error_of(&["kinematics", "--urdf", "/no/such.urdf", "--frame", "x", "--q", "0"]);
    assert!(missing.contains("/no/such.urdf"), "{missing}");

    let frame = error_of(&["kinematics", "--urdf", &lwr, "--frame", "lwr_hand", "--q", "0,0,0,0,0,0,0"]);
    assert!(frame.contains("unknown frame 'lwr_hand'") && frame.contains("lwr_flange"), "{frame}");

    let joint = error_of(&lwr_args(&lwr, &["--joints", "lwr_a9", "--q", "0"]));
    assert!(joint.contains("lwr_a9") && joint.contains("lwr_a1"), "{joint}");

    let count = error_of(&lwr_args(&lwr, &["--q", "0,0,0"]));
    assert!(count.contains("3 values") && count.contains("7 joints"), "{count}");

    let nan = error_of(&lwr_args(&lwr, &["--q", "0,0,nan,0,0,0,0"]));
    assert!(nan.contains("value 2") && nan.contains("not finite"), "{nan}");

    let word = error_of(&lwr_args(&lwr, &["--q", "0,zero,0,0,0,0,0"]));
    assert!(word.contains("'zero'"), "{word}");

    let neither = error_of(&["kinematics", "--urdf", &lwr, "--frame", "lwr_flange"]);
    assert!(neither.contains("--q"), "{neither}");

    let file = scratch("bad-q.json");
    std::fs::write(&file, "[[0,0,0,0,0,0,0], [1,2]]").unwrap();
    let short_row = error_of(&lwr_args(&lwr, &["--q-file", file.to_str().unwrap()]));
    assert!(short_row.contains("configuration 1") && short_row.contains("2 values"), "{short_row}");
    std::fs::write(&file, "{\"q\": 1}").unwrap();
    let not_array = error_of(&lwr_args(&lwr, &["--q-file", file.to_str().unwrap()]));
    assert!(not_array.contains("JSON array"), "{not_array}");
    std::fs::remove_file(&file).ok();

    let unsupported = scratch("floating.urdf");
    std::fs::write(
        &unsupported,
        r#"<robot name="f"><link name="a"/><link name="b"/>
           <joint name="free_base" type="floating"><parent link="a"/><child link="b"/></joint></robot>"#,
    )
    .unwrap();
    let floating = error_of(&["kinematics", "--urdf", unsupported.to_str().unwrap(), "--frame", "b", "--q", "0"]);
    assert!(floating.contains("free_base") && floating.contains("unsupported joint type"), "{floating}");
    std::fs::remove_file(&unsupported).ok();
}

#[test]
fn kinematics_benchmark_reports_json() {
    let v = json_of(&oxotica(&["bench", "kinematics", "--samples", "5", "--batch", "10", "--json"]));
    assert_eq!(v["dof"], 7);
    let median = v["fk_all_frames_and_tip_jacobian"]["median_ns"].as_f64().unwrap();
    assert!(median > 0.0 && median.is_finite());
}

#[test]
fn solve_every_bundled_config_and_check_prints_the_composition() {
    let mut configs: Vec<String> = std::fs::read_dir(repo("configs/problems"))
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "yaml"))
        .map(|p| p.display().to_string())
        .collect();
    configs.sort();
    for config in configs {
        let name = &config;
        if config.ends_with("_plan.yaml") {
            // A Sampling problem: planned (plan_finds_a_clear_path_...), checked here.
            let check = oxotica(&["check", &config]);
            let text = String::from_utf8_lossy(&check.stdout);
            assert!(
                check.status.success() && text.contains("start: valid") && text.contains("goal 0: valid"),
                "{text}"
            );
            continue;
        }
        let report = json_of(&oxotica(&["solve", &config, "--json"]));
        assert_eq!(report["summary"]["success_rate"], 1.0, "{name}: {report}");
        if let Some(shooting) = report.get("shooting") {
            // A dynamics problem: FDDP converged, gaps closed, torques within their limits.
            assert_eq!(shooting["result"]["status"], "Converged", "{name}");
            assert!(shooting["result"]["max_gap"].as_f64().is_some_and(|g| g < 1e-9), "{name}: {shooting}");
            assert!(shooting["peak_torque_ratio"].as_f64().is_none_or(|r| r <= 1.0), "{name}");
            let check = oxotica(&["check", &config]);
            let text = String::from_utf8_lossy(&check.stdout);
            assert!(check.status.success() && text.contains("DynamicTimeIndexedShooting"), "{text}");
            continue;
        }
        assert_eq!(report["solves"][0]["status"], "Converged", "{name}");
        assert!(report["solves"][0]["reason"].as_str().is_some_and(|r| r.contains("tolerance")), "{name}: {report}");
        let check = oxotica(&["check", &config]);
        let text = String::from_utf8_lossy(&check.stdout);
        assert!(check.status.success() && text.contains("solver: ") && text.contains("rows"), "{text}");
    }
    let check = oxotica(&["check", &repo("configs/problems/spray_avoid_sprayed.yaml")]);
    let text = String::from_utf8_lossy(&check.stdout);
    assert!(text.contains("inequality  sprayed") && text.contains("AvoidLookAtSphere     17"), "{text}");
}

#[test]
fn solve_goal_sets_and_solver_swap() {
    let config = repo("configs/problems/lwr_reach.yaml");
    let goals = scratch("goals.json");
    std::fs::write(
        &goals,
        r#"[{"reach": {"position": [-0.73776, -0.165355, 0.345612], "quaternion": [-0.178646, -0.943193, 0.088332, 0.265839]}},
           {"reach": {"position": [0.3, 0.3, 0.8], "rpy": [3.14159, 0.0, 0.0]}}]"#,
    )
    .unwrap();
    let report =
        json_of(&oxotica(&["solve", &config, "--goals", goals.to_str().unwrap(), "--solver", "Sqp", "--json"]));
    assert_eq!(report["solver"], "Sqp");
    assert_eq!(report["solves"].as_array().unwrap().len(), 2);
    assert_eq!(report["summary"]["solves"], 2);
    std::fs::write(&goals, r#"[{"nope": [1, 2, 3]}]"#).unwrap();
    let unknown_task = error_of(&["solve", &config, "--goals", goals.to_str().unwrap()]);
    assert!(unknown_task.contains("nope") && unknown_task.contains("reach"), "{unknown_task}");
    std::fs::remove_file(&goals).ok();
    let bad_solver = error_of(&["solve", &config, "--solver", "Snopt"]);
    assert!(bad_solver.contains("solver.type") && bad_solver.contains("Sqp"), "{bad_solver}");
}

#[test]
fn plugins_lists_task_maps_and_solvers() {
    let list = json_of(&oxotica(&["plugins", "--json"]));
    let names: Vec<(&str, &str)> =
        list.as_array().unwrap().iter().map(|p| (p["kind"].as_str().unwrap(), p["name"].as_str().unwrap())).collect();
    assert!(
        names.contains(&("task_map", "GazeAt"))
            && names.contains(&("solver", "Sqp"))
            && names.contains(&("solver", "LevenbergMarquardt"))
    );
    assert!(list.as_array().unwrap().iter().all(|p| !p["example_params"].as_str().unwrap().is_empty()));
}

#[test]
fn jacobians_command_passes_and_reports_one_map() {
    let all = json_of(&oxotica(&["jacobians", "--samples", "20", "--json"]));
    assert!(all.as_array().unwrap().len() >= 14 && all.as_array().unwrap().iter().all(|c| c["passed"] == true));
    let one = json_of(&oxotica(&["jacobians", "--map", "GazeAt", "--samples", "20", "--json"]));
    assert_eq!(one.as_array().unwrap().len(), 1);
    assert!(error_of(&["jacobians", "--map", "Gaze"]).contains("GazeAt"));
}

#[test]
fn spray_writes_metrics_heatmaps_and_timing_files() {
    let out = scratch("spray-cli");
    let scenario = repo("tests/data/spray_short.yaml");
    let run = oxotica(&["spray", &scenario, "--out", out.to_str().unwrap()]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let table = String::from_utf8_lossy(&run.stdout);
    assert!(table.contains("modulation_kernel") && table.contains("coverage"), "{table}");
    let metrics: Value = serde_json::from_str(&std::fs::read_to_string(out.join("metrics.json")).unwrap()).unwrap();
    assert_eq!(metrics.as_array().unwrap().len(), 3);
    assert_eq!(metrics[0]["cycles"], 80);
    let png = std::fs::read(out.join("heatmaps.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    let timing = oxotica(&["spray", &scenario, "--timing", "--reps", "1", "--out", out.to_str().unwrap()]);
    assert!(timing.status.success(), "{}", String::from_utf8_lossy(&timing.stderr));
    assert_eq!(std::fs::read_to_string(out.join("timing.csv")).unwrap().lines().count(), 81);
    assert!(out.join("timing_setup.png").exists() && out.join("timing_solve.png").exists());
    std::fs::remove_dir_all(&out).ok();
    let missing = error_of(&["spray", "/no/such/scenario.yaml"]);
    assert!(missing.contains("/no/such/scenario.yaml"), "{missing}");
}

#[test]
fn package_path_finds_a_vendor_robot_and_its_meshes() {
    let dir = scratch("cli-package");
    std::fs::create_dir_all(&dir).unwrap();
    let config = dir.join("toy.yaml");
    std::fs::write(
        &config,
        "robot:\n  urdf: package://toy_arm_description/urdf/toy_arm.urdf\n  srdf: package://toy_arm_description/urdf/toy_arm.srdf\nproblem:\n  type: EndPose\n  cost:\n    - {map: EffPos, name: reach, goal: [0.3, 0.0, 0.5], params: {frame: tool}}\n  inequality:\n    - {map: SelfCollision, params: {margin: 0.02}}\nsolver: {type: Sqp}\n",
    )
    .unwrap();
    let config = config.to_str().unwrap();
    let missing = error_of(&["check", config]);
    assert!(missing.contains("robot.urdf") && missing.contains("searched"), "{missing}");
    let found = oxotica(&["check", config, "--package-path", &repo("tests/data/vendor")]);
    let text = String::from_utf8_lossy(&found.stdout);
    assert!(found.status.success() && text.contains("SelfCollision          4"), "{text}");
    let solved = json_of(&oxotica(&["solve", config, "--package-path", &repo("tests/data/vendor"), "--json"]));
    assert_eq!(solved["solves"][0]["status"], "Converged", "{solved}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn an_overflowing_pose_is_an_error_and_huge_limits_benchmark() {
    let dir = scratch("cli-huge");
    std::fs::create_dir_all(&dir).unwrap();
    let urdf = dir.join("huge.urdf");
    let slide = |name: &str, parent: &str, child: &str| {
        format!(
            "<joint name=\"{name}\" type=\"prismatic\"><parent link=\"{parent}\"/><child link=\"{child}\"/><axis xyz=\"1 0 0\"/><limit lower=\"-1e308\" upper=\"1e308\" effort=\"1\" velocity=\"1\"/></joint>"
        )
    };
    std::fs::write(
        &urdf,
        format!(
            "<robot name=\"huge\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>{}{}</robot>",
            slide("s1", "a", "b"),
            slide("s2", "b", "c")
        ),
    )
    .unwrap();
    let urdf = urdf.to_str().unwrap();
    let e = error_of(&["kinematics", "--urdf", urdf, "--frame", "c", "--q", "1e308,1e308"]);
    assert!(e.contains("overflows") && e.contains("'c'"), "{e}");
    let bench = oxotica(&["bench", "kinematics", "--urdf", urdf, "--frame", "c", "--samples", "2", "--batch", "10"]);
    assert!(bench.status.success(), "{}", String::from_utf8_lossy(&bench.stderr));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_experiment_and_bench_commands_write_what_they_say() {
    let out = scratch("cli-commands");
    let dir = |name: &str| out.join(name).to_str().unwrap().to_string();
    let grasp = oxotica(&["grasp", "--trials", "1", "--record", "--out", &dir("grasp")]);
    assert!(grasp.status.success(), "{}", String::from_utf8_lossy(&grasp.stderr));
    for file in ["metrics.json", "completion_times.png", "paths.png", "direct_input.csv", "modulation_input.csv"] {
        assert!(out.join("grasp").join(file).is_file(), "grasp wrote {file}");
    }
    let spray = oxotica(&["spray", &repo("tests/data/spray_short.yaml"), "--cycles", "--out", &dir("spray")]);
    assert!(spray.status.success(), "{}", String::from_utf8_lossy(&spray.stderr));
    assert!(out.join("spray/direct_cycles.json").is_file() && out.join("spray/heatmaps.png").is_file());
    let path = out.join("path.csv");
    assert!(oxotica(&["spray-input", "--points", "12", "--out", path.to_str().unwrap()]).status.success());
    assert_eq!(std::fs::read_to_string(&path).unwrap().lines().count(), 13, "a header and 12 points");
    let collision = json_of(&oxotica(&["bench", "collision", "--samples", "1", "--batch", "1", "--json"]));
    assert_eq!(collision["cases"].as_array().unwrap().len(), 7);
    assert!(collision["mesh_load_cold_ms"].as_f64().unwrap() > 0.0);
    let maps = json_of(&oxotica(&["bench", "task-maps", "--samples", "1", "--batch", "1", "--json"]));
    assert_eq!(maps["rows"], 505, "{maps}");
    let ik = json_of(&oxotica(&["bench", "ik", "--targets", "2", "--rows", "0", "--json"]));
    assert_eq!(ik.as_array().unwrap().len(), 2, "LM and the plain SQP");
    let figure = out.join("trajectory.png");
    let trajectory = json_of(&oxotica(&[
        "bench",
        "trajectory",
        "--steps",
        "10,20",
        "--reps",
        "1",
        "--variants",
        "sqp-interior-point,unconstrained",
        "--figure",
        figure.to_str().unwrap(),
        "--json",
    ]));
    let rows = trajectory["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 4, "two variants at two lengths: {trajectory}");
    assert!(rows.iter().all(|r| r["status"] == "Converged"), "{trajectory}");
    assert_eq!(rows[1]["variables"], 140, "20 steps of 7 joints");
    assert!(figure.is_file(), "the figure");
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn solve_writes_a_trajectory_csv_and_its_run_file() {
    let dir = scratch("cli-trajectory");
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, run) = (dir.join("motion.csv"), dir.join("motion.json"));
    let config = repo("configs/problems/lwr_smooth_motion.yaml");
    let out = oxotica(&["solve", &config, "--trajectory", csv.to_str().unwrap(), "--run-file", run.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}{}", String::from_utf8_lossy(&out.stderr));
    assert!(text.contains("BoundedTimeIndexed: 50 steps of 7 joints") && text.contains("peak joint speed"), "{text}");
    let table = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(lines[0], "goal_set,step,time_s,lwr_a1,lwr_a2,lwr_a3,lwr_a4,lwr_a5,lwr_a6,lwr_a7");
    assert_eq!(lines.len(), 52, "a header, the start and 50 steps");
    let values = |line: &str| -> Vec<f64> { line.split(',').map(|v| v.parse().unwrap()).collect() };
    assert_eq!(values(lines[1])[3..], [0.0, -0.3, 0.0, 1.2, 0.0, -1.6, 0.0], "the start first");
    let last = values(lines[51]);
    assert!((last[2] - 2.0).abs() < 1e-9, "50 steps of 40 ms: {}", last[2]);
    assert!((last[3] - 1.2).abs() < 1e-3, "the goal posture reached: {last:?}");
    let recording: Value = serde_json::from_str(&std::fs::read_to_string(&run).unwrap()).unwrap();
    assert_eq!(recording["runs"][0]["cycles"].as_array().unwrap().len(), 51, "a cycle per step, the start included");

    // Two goal sets: two trajectories in the CSV and two runs, none lost.
    let goals = dir.join("goals.json");
    std::fs::write(
        &goals,
        r#"[{"goal_posture": [1.0, 0, 0, 0, 0, 0, 0]}, {"goal_posture": [-1.0, 0, 0, 0, 0, 0, 0]}]"#,
    )
    .unwrap();
    let out = oxotica(&[
        "solve",
        &config,
        "--goals",
        goals.to_str().unwrap(),
        "--trajectory",
        csv.to_str().unwrap(),
        "--run-file",
        run.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let table = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<f64>> = table.lines().skip(1).map(values).collect();
    assert_eq!(rows.len(), 2 * 51);
    let (first, second) = (&rows[50], &rows[101]);
    assert_eq!((first[0], first[1], second[0], second[1]), (0.0, 50.0, 1.0, 50.0));
    assert!(first[3] > 0.5 && second[3] < -0.5, "each goal set's own motion: {first:?} {second:?}");
    let recording: Value = serde_json::from_str(&std::fs::read_to_string(&run).unwrap()).unwrap();
    let runs = recording["runs"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    assert!(runs[1]["name"].as_str().unwrap().starts_with("goal set 1"), "{}", runs[1]["name"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_bundled_configs_are_found_from_any_folder() {
    // Outside the repository the default and `configs/...` names are the embedded files; a
    // user's relative path stays relative to their folder.
    let elsewhere = scratch("elsewhere");
    std::fs::create_dir_all(&elsewhere).unwrap();
    let run = |args: &[&str]| {
        let mut command = Command::new(env!("CARGO_BIN_EXE_oxotica"));
        command.current_dir(&elsewhere).env("XDG_CACHE_HOME", elsewhere.join("cache")).args(args);
        command.output().expect("the binary runs")
    };
    let out = run(&["check", "configs/problems/lwr_posts_trajectory.yaml"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains(": ok"));
    // The main job with no argument: the bundled spraying scenario, its input and robot.
    let out = run(&["spray", "--out", "sprayed"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(elsewhere.join("sprayed/metrics.json").is_file() && elsewhere.join("sprayed/heatmaps.png").is_file());
    std::fs::write(elsewhere.join("mine.yaml"), "robot: {urdf: nowhere.urdf}\n").unwrap();
    let out = run(&["check", "mine.yaml"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && stderr.contains("mine.yaml"), "{stderr}");
    std::fs::remove_dir_all(&elsewhere).unwrap();
}

#[test]
fn no_output_overwrites_an_input_or_another_output() {
    let dir = scratch("clobber");
    std::fs::create_dir_all(&dir).unwrap();
    let config = dir.join("posts.yaml");
    let text = std::fs::read_to_string(repo("configs/problems/lwr_posts_trajectory.yaml")).unwrap();
    let robots = repo("configs/robots");
    std::fs::write(&config, text.replace("../robots/", &format!("{}/", robots))).unwrap();
    let path = |p: &std::path::Path| p.to_str().unwrap().to_string();
    let before = std::fs::read(&config).unwrap();
    // The trajectory written over its own config, or two outputs in one file.
    let e = error_of(&["solve", &path(&config), "--trajectory", &path(&config)]);
    assert!(e.contains("--trajectory") && e.contains("is the config"), "{e}");
    let both = path(&dir.join("out.json"));
    let e = error_of(&["solve", &path(&config), "--trajectory", &both, "--run-file", &both]);
    assert!(e.contains("--run-file") && e.contains("is also --trajectory"), "{e}");
    // A link to the config is the config (the old check compared names).
    let hard = dir.join("hard.csv");
    std::fs::hard_link(&config, &hard).unwrap();
    let e = error_of(&["solve", &path(&config), "--trajectory", &path(&hard)]);
    assert!(e.contains("is the config"), "{e}");
    #[cfg(unix)]
    {
        let soft = dir.join("soft.csv");
        std::os::unix::fs::symlink(&config, &soft).unwrap();
        let e = error_of(&["solve", &path(&config), "--trajectory", &path(&soft)]);
        assert!(e.contains("is the config"), "{e}");
    }
    assert_eq!(std::fs::read(&config).unwrap(), before, "the config is untouched");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn plan_finds_a_clear_path_writes_it_and_replays_it() {
    let dir = scratch("cli-plan");
    std::fs::create_dir_all(&dir).unwrap();
    let (csv, run, timed) = (dir.join("path.csv"), dir.join("plan.json"), dir.join("timed.csv"));
    let config = repo("configs/problems/lwr_posts_plan.yaml");
    let (csv_arg, run_arg, timed_arg) = (csv.to_str().unwrap(), run.to_str().unwrap(), timed.to_str().unwrap());
    let out =
        oxotica(&["plan", &config, "--json", "--path", csv_arg, "--run-file", run_arg, "--trajectory", timed_arg]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let report = json_of(&out);
    assert_eq!(report["status"], "Solved");
    assert_eq!(report["rechecked"], true);
    let path = report["path"].as_array().unwrap();
    let (length, raw) = (report["length"].as_f64().unwrap(), report["raw_length"].as_f64().unwrap());
    assert!(path.len() >= 2 && length <= raw + 1e-9, "{report}");
    // The ends are the config's start and goal.
    let state = |v: &Value| -> Vec<f64> { v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect() };
    assert_eq!(state(&path[0]), vec![-1.46981, 0.96160, 1.16906, 1.87818, 0.82207, -1.63398, 2.69890]);
    assert_eq!(state(path.last().unwrap()), vec![1.2, 0.9, -1.1, 1.8, 0.8, -1.6, 0.0]);
    // The waypoints as CSV, and a run file the viewer reads.
    let table = std::fs::read_to_string(&csv).unwrap();
    assert!(table.starts_with("waypoint,lwr_a1,"), "{table}");
    assert_eq!(table.lines().count(), path.len() + 1);
    // In time: every 20 ms from rest to rest, within the LWR's velocity limits (URDF).
    let limits = [1.919862, 1.919862, 2.234021, 2.234021, 3.560472, 3.211406, 3.211406];
    let rows: Vec<Vec<f64>> = std::fs::read_to_string(&timed)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert!((rows.last().unwrap()[0] - report["duration_s"].as_f64().unwrap()).abs() < 1e-6);
    assert_eq!(rows.last().unwrap()[1..], state(path.last().unwrap())[..]);
    for w in rows.windows(2).filter(|w| w[1][0] - w[0][0] > 0.019) {
        for j in 0..7 {
            let speed = (w[1][j + 1] - w[0][j + 1]).abs() / (w[1][0] - w[0][0]);
            assert!(speed <= limits[j] * (1.0 + 1e-6), "joint {j} at {} s: {speed} rad/s", w[1][0]);
        }
    }
    let recording: Value = serde_json::from_str(&std::fs::read_to_string(&run).unwrap()).unwrap();
    assert_eq!(recording["runs"][0]["cycles"].as_array().unwrap().len(), rows.len());
    let page = dir.join("again.html");
    let view = oxotica(&["view", run.to_str().unwrap(), "--out", page.to_str().unwrap()]);
    assert!(view.status.success(), "{}", String::from_utf8_lossy(&view.stderr));
    // Seeded: the same seed the same path, another seed its own.
    let again = json_of(&oxotica(&["plan", &config, "--json"]));
    assert_eq!(again["path"], report["path"]);
    let other = json_of(&oxotica(&["plan", &config, "--json", "--seed", "7"]));
    assert_eq!(other["status"], "Solved");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bench_planning_solves_a_family_of_goals_and_rechecks_every_path() {
    let report = json_of(&oxotica(&["bench", "planning", "--problems", "8", "--seed", "3", "--json"]));
    assert_eq!(report["problems"], 8);
    assert_eq!(report["solved"], 8, "{report}");
    assert_eq!(report["recheck_failures"], 0, "{report}");
    assert!(report["median_length"].as_f64().unwrap() <= report["median_raw_length"].as_f64().unwrap() + 1e-9);
}

#[test]
fn bench_motionbenchmaker_plans_the_bundled_problems_and_exports_them_as_configs() {
    let dir = std::env::temp_dir().join(format!("oxotica-mbm-{}", std::process::id()));
    let export = dir.to_str().unwrap();
    let args = ["bench", "motionbenchmaker", "--families", "box_ur5,table_pick_ur5", "--per-family", "2", "--quiet"];
    let report = json_of(&oxotica(&[&args[..], &["--json", "--export", export]].concat()));
    let families = report["families"].as_array().unwrap();
    assert_eq!(families.len(), 2, "{report}");
    assert_eq!(report["all"]["problems"], 4);
    assert_eq!(report["all"]["solved"], report["all"]["valid"], "{report}");
    assert_eq!(report["all"]["recheck_failures"], 0, "{report}");
    // Every problem is a config of its own that plans as the benchmark did.
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("index.json")).unwrap()).unwrap();
    assert_eq!(index.as_array().unwrap().len(), 4);
    let config = index[0]["config"].as_str().unwrap();
    let plan = json_of(&oxotica(&["plan", config, "--json"]));
    assert_eq!(plan["status"], "Solved", "{plan}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bench_motionbenchmaker_optimises_the_plans_and_re_checks_the_trajectories() {
    let template = repo("benchmarks/motionbenchmaker/ur5/optimise.yaml");
    let args = ["bench", "motionbenchmaker", "--families", "box_ur5", "--per-family", "2", "--quiet", "--json"];
    let report = json_of(&oxotica(&[&args[..], &["--optimise", &template]].concat()));
    let optimised = &report["all_optimised"];
    // Every solved, re-checked plan seeds one trajectory; each failure is listed with its reason.
    assert_eq!(optimised["seeded"], report["all"]["solved"], "{report}");
    let (seeded, succeeded) = (optimised["seeded"].as_u64().unwrap(), optimised["succeeded"].as_u64().unwrap());
    assert!(succeeded >= 1 && succeeded <= seeded, "{report}");
    let failures = report["unsolved"].as_array().unwrap();
    let optimiser_failures = failures.iter().filter(|u| u["why"].as_str().unwrap().starts_with("optimised:")).count();
    assert_eq!(optimiser_failures as u64, seeded - succeeded, "{report}");
    for key in ["median_optimise_ms", "median_total_ms", "median_peak_jerk", "median_plan_peak_jerk"] {
        assert!(optimised[key].as_f64().unwrap() > 0.0, "{key}: {report}");
    }
    // Planning + optimising takes longer than planning alone.
    assert!(optimised["median_total_ms"].as_f64().unwrap() > optimised["median_optimise_ms"].as_f64().unwrap());
    assert_eq!(report["families"][0]["optimised"]["seeded"], optimised["seeded"]);
}

#[test]
fn bench_motionbenchmaker_refuses_an_optimise_config_it_cannot_use() {
    let planning = repo("benchmarks/motionbenchmaker/ur5/plan.yaml");
    let args = ["bench", "motionbenchmaker", "--per-family", "1", "--quiet", "--optimise"];
    assert!(error_of(&[&args[..], &[&planning]].concat()).contains("takes a time-indexed problem"));
    // A trajectory without a task named `goal`: nothing to give the problem's goal to.
    let ur5 = repo("benchmarks/motionbenchmaker/ur5");
    let text = std::fs::read_to_string(format!("{ur5}/optimise.yaml")).unwrap();
    let text = text
        .replace("name: goal", "name: target")
        .replace("urdf: ur5.urdf", &format!("urdf: {ur5}/ur5.urdf"))
        .replace("srdf: ur5.srdf", &format!("srdf: {ur5}/ur5.srdf"));
    let file = scratch("no_goal.yaml");
    std::fs::write(&file, text).unwrap();
    assert!(error_of(&[&args[..], &[file.to_str().unwrap()]].concat()).contains("a task named 'goal'"));
    std::fs::remove_file(&file).ok();
}

#[test]
fn plan_optimise_writes_the_optimised_trajectory_at_its_own_time_step() {
    let ur5 = repo("benchmarks/motionbenchmaker/ur5");
    let (config, template) = (format!("{ur5}/plan.yaml"), format!("{ur5}/optimise.yaml"));
    let csv = scratch("optimised.csv");
    let args = ["plan", &config, "--optimise", &template, "--json", "--trajectory", csv.to_str().unwrap()];
    let report = json_of(&oxotica(&args));
    let optimised = &report["optimised"];
    assert_eq!(optimised["steps"], 60, "{report}");
    let tau = optimised["tau"].as_f64().unwrap();
    // The CSV holds x_0 .. x_60, tau apart, from the start to the goal.
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<f64>> =
        text.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 61);
    assert!((rows[60][0] - 60.0 * tau).abs() < 1e-5, "{:?}", rows[60]);
    let path = report["path"].as_array().unwrap();
    let goal: Vec<f64> = path.last().unwrap().as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    for (j, g) in goal.iter().enumerate() {
        assert!((rows[60][j + 1] - g).abs() < 1e-6, "joint {j}: {} vs {g}", rows[60][j + 1]);
        assert!((rows[0][j + 1] - report["path"][0][j].as_f64().unwrap()).abs() < 1e-9);
    }
    std::fs::remove_file(&csv).ok();
    // A template that is not a trajectory is refused before anything is planned.
    assert!(error_of(&["plan", &config, "--optimise", &config]).contains("takes a time-indexed problem"));
}

#[test]
fn every_instruction_count_workload_runs_natively() {
    // What callgrind counts in CI (`oxotica bench instructions`): each workload on its own.
    for name in ["kinematics", "pose_ik", "collision_ik", "dynamics", "fddp", "planning"] {
        let out = oxotica(&["bench", "instructions", "--run", name]);
        assert!(out.status.success(), "{name}: {}", String::from_utf8_lossy(&out.stderr));
    }
    let out = oxotica(&["bench", "instructions", "--run", "nothing"]);
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("no workload 'nothing'"));
}
