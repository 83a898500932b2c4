//! The experiments are deterministic per seed: a run of the bundled scenarios gives exactly the
//! metrics committed in experiments/tests/data (what `oxotica spray` and `oxotica grasp` wrote as metrics.json), every
//! field but the timings (`*_us`). A change that moves a number must regenerate the figures.

use std::path::{Path, PathBuf};

use serde_json::Value;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

fn committed(path: &str) -> Value {
    serde_json::from_str(&std::fs::read_to_string(repo(path)).unwrap()).unwrap()
}

/// Every non-timing field of `expected` (objects, recursively) equals the same field of `got`.
fn assert_same_metrics(expected: &Value, got: &Value, at: &str, compared: &mut usize) {
    match (expected, got) {
        (Value::Object(e), Value::Object(g)) => {
            for (key, value) in e.iter().filter(|(k, _)| !k.ends_with("_us")) {
                let field = g.get(key).unwrap_or_else(|| panic!("{at}.{key} is missing"));
                assert_same_metrics(value, field, &format!("{at}.{key}"), compared);
            }
        }
        (Value::Array(e), Value::Array(g)) => {
            assert_eq!(e.len(), g.len(), "{at}: length");
            for (i, (e, g)) in e.iter().zip(g).enumerate() {
                assert_same_metrics(e, g, &format!("{at}[{i}]"), compared);
            }
        }
        _ => {
            assert_eq!(expected, got, "{at}");
            *compared += 1;
        }
    }
}

#[test]
fn spraying_gives_the_committed_metrics() {
    let (_, runs) = oxotica_experiments::spray::run(&repo("configs/scenarios/spray.yaml"), &mut |_, _, _| {}).unwrap();
    let metrics: Vec<_> = runs.iter().map(|r| &r.metrics).collect();
    let mut compared = 0;
    assert_same_metrics(
        &committed("experiments/tests/data/spray_metrics.json"),
        &serde_json::to_value(metrics).unwrap(),
        "",
        &mut compared,
    );
    assert!(compared >= 3 * 8, "{compared} values compared");
}

#[test]
fn grasping_gives_the_committed_metrics() {
    // `oxotica grasp`'s defaults: 5 trials per mode from seed 1.
    let (_, trials, summaries) = oxotica_experiments::grasp::run(&repo("configs/scenarios/grasp.yaml"), 5, 1).unwrap();
    let got = serde_json::json!({ "summary": summaries, "trials": trials });
    let mut compared = 0;
    assert_same_metrics(&committed("experiments/tests/data/grasp_metrics.json"), &got, "", &mut compared);
    assert!(compared >= 10 * 8, "{compared} values compared");
}
