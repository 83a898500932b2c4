//! The spraying scenario end to end: the bundled run's metrics, the timing comparison, the
//! deposition model and bad scenario files.

use std::path::{Path, PathBuf};

use oxotica_experiments::spray::{self, Deposition, DepositionConfig};

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

#[test]
fn bundled_run_direct_tracks_and_both_modulations_spray_more_evenly() {
    let (_, runs) = spray::run(&repo("configs/scenarios/spray.yaml"), &mut |_, _, _| {}).unwrap();
    let by_name = |name: &str| &runs.iter().find(|r| r.metrics.mode == name).unwrap().metrics;
    let direct = by_name("direct");
    assert_eq!(direct.cycles, 469);
    // Direct control follows the human path to within a couple of millimetres ...
    assert!(direct.mean_tracking_distance < 2e-3, "{direct:?}");
    // ... so where its strokes come too close and cross it over-sprays and leaves the top bare;
    // modulation moves away from what is sprayed: less overlap, more even, at least as covered.
    for mode in ["modulation_constant", "modulation_kernel"] {
        let m = by_name(mode);
        assert_eq!(m.failed_solves + direct.failed_solves, 0);
        assert!(m.overlap < direct.overlap, "{m:?} vs {direct:?}");
        assert!(m.thickness_cv < direct.thickness_cv, "{m:?} vs {direct:?}");
        assert!(m.coverage >= direct.coverage, "{m:?} vs {direct:?}");
    }
}

#[test]
fn the_timing_run_has_one_row_per_cycle_with_both_phases() {
    let series = spray::timing(&repo("tests/data/spray_short.yaml"), 1, &mut |_, _, _| {}).unwrap();
    assert_eq!(series.len(), 2);
    for s in &series {
        assert_eq!(s.points.len(), 80, "{}", s.formulation);
        assert!(s.setup_us.iter().all(|&t| t > 0.0) && s.solve_us.iter().all(|&t| t > 0.0), "{}", s.formulation);
        // The history fills as the run goes, after the 15-cycle delay.
        assert_eq!((s.points[0], s.points[79]), (0, 80 - 16));
    }
    let csv = spray::timing_csv(&series);
    assert_eq!(csv.lines().count(), 81);
    assert!(csv.starts_with("cycle,inequality_points,inequality_setup_us,inequality_solve_us"), "{csv}");
}

#[test]
fn deposition_conserves_material_and_a_straight_stroke_lays_one_layer() {
    let config = DepositionConfig { cell: 0.005, standoff: 0.3, cone_half_angle: 0.2 };
    let mut deposition = Deposition::new([1.0, 0.6], &config);
    let step = 0.01;
    for k in 0..61 {
        deposition.deposit(&[0.2 + step * k as f64, 0.3]);
    }
    let mass: f64 = deposition.thickness.iter().sum::<f64>() * config.cell * config.cell;
    assert!((mass - 61.0).abs() < 0.05, "{mass}");
    // Mid-stroke on the centreline the thickness is one nominal layer.
    let layer = spray::nominal_layer(deposition.sigma, step);
    let (c, r) = ((0.5 / config.cell) as usize, (0.3 / config.cell) as usize);
    let centre = deposition.thickness[r * deposition.columns + c];
    assert!((centre / layer - 1.0).abs() < 0.02, "{centre} vs {layer}");
}

#[test]
fn the_generated_path_is_deterministic_and_spans_the_target_area() {
    let (a, b) = (spray::generate_path(469), spray::generate_path(469));
    assert_eq!(a, b);
    assert_eq!(a.len(), 469);
    let (min_a, max_a) = a.iter().fold((f64::MAX, f64::MIN), |(lo, hi), p| (lo.min(p[0]), hi.max(p[0])));
    assert!(min_a < 0.13 && max_a > 0.87);
    let bundled = spray::read_input(&repo("configs/inputs/spray_path.csv")).unwrap();
    assert!(
        bundled.iter().zip(&a).all(|(p, q)| (p[0] - q[0]).abs() < 1e-6 && (p[1] - q[1]).abs() < 1e-6),
        "the CSV is the generator's"
    );
}

#[test]
fn bad_scenario_files_name_what_is_wrong() {
    let dir = std::env::temp_dir().join(format!("oxotica-spray-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base = std::fs::read_to_string(repo("tests/data/spray_short.yaml")).unwrap().replace(
        "../../configs/problems/spray_tracking.yaml",
        repo("configs/problems/spray_tracking.yaml").to_str().unwrap(),
    );
    let base =
        base.replace("input: spray_short.csv", &format!("input: {}", repo("tests/data/spray_short.csv").display()));
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path
    };
    let typo = write("typo.yaml", &base.replace("history_delay:", "history_dealy:"));
    let e = spray::run(&typo, &mut |_, _, _| {}).err().unwrap().to_string();
    assert!(e.contains("history_dealy") && e.contains("typo.yaml"), "{e}");
    let shaper = write("shaper.yaml", &base.replace("type: Direct", "type: Telepathy"));
    let e = spray::run(&shaper, &mut |_, _, _| {}).err().unwrap().to_string();
    assert!(e.contains("Telepathy") && e.contains("Modulation"), "{e}");
    let input = write("bad.csv", "a,b\n0.1,0.2\n0.3\n");
    let e = spray::read_input(&input).err().unwrap().to_string();
    assert!(e.contains("bad.csv:3"), "{e}");
    let json = write("input.json", "[[0.1, 0.2], [0.3, 0.4]]");
    assert_eq!(spray::read_input(&json).unwrap(), vec![vec![0.1, 0.2], vec![0.3, 0.4]]);
    let bad_json = write("bad.json", "[[0.1, 0.2], [0.3]]");
    assert!(spray::read_input(&bad_json).err().unwrap().to_string().contains("JSON array"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn out_of_range_scenario_values_name_their_key() {
    let dir = std::env::temp_dir().join(format!("oxotica-spray-range-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base = std::fs::read_to_string(repo("tests/data/spray_short.yaml"))
        .unwrap()
        .replace(
            "../../configs/problems/spray_tracking.yaml",
            repo("configs/problems/spray_tracking.yaml").to_str().unwrap(),
        )
        .replace("input: spray_short.csv", &format!("input: {}", repo("tests/data/spray_short.csv").display()));
    let modes_start = base.find("modes:").unwrap();
    let modes_end = base.find("# `oxotica spray --timing`").unwrap();
    let cases = [
        (base.replace("cell: 0.01", "cell: 0"), "deposition.cell"),
        (base.replace("cell: 0.01", "cell: 1.0e-6"), "deposition.cell"),
        (base.replace("cone_half_angle: 0.2", "cone_half_angle: 1.6"), "deposition.cone_half_angle"),
        (base.replace("rate: 50", "rate: .nan"), "rate"),
        (base.replace("max: [0.88, 0.66]", "max: [0.1, 0.66]"), "target_area"),
        (base.replace("history_delay: 15", "history_delay: 100000000"), "history_delay"),
        (base.replace("name: direct", "name: ../../escape"), "modes[0].name"),
        (base.replace("name: modulation_constant", "name: direct"), "modes[1].name"),
        (format!("{}modes: []\n{}", &base[..modes_start], &base[modes_end..]), "modes"),
    ];
    for (k, (text, key)) in cases.iter().enumerate() {
        let file = dir.join(format!("case{k}.yaml"));
        std::fs::write(&file, text).unwrap();
        let e = spray::run(&file, &mut |_, _, _| {}).err().unwrap().to_string();
        assert!(e.contains(&format!("case{k}.yaml: {key}")), "{key}: {e}");
    }
    std::fs::remove_dir_all(&dir).ok();
}
