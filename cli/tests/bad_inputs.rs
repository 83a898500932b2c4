//! The bad-input catalogue `tests/bad_inputs/cases.yaml`: every case's command fails cleanly
//! (exit code 1, no panic, nothing on stdout) within a time limit, with a message naming the
//! culprit; its `valid` edge cases still run; and no file of the folder is left without a case.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Case {
    args: Vec<String>,
    #[serde(default)]
    expect: Vec<String>,
    #[serde(default)]
    valid: bool,
}

/// No case may run longer: a bad input must be refused, not ground through.
const TIME_LIMIT: Duration = Duration::from_secs(120);

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

struct Outcome {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

fn run(args: &[String]) -> Outcome {
    let mut child = Command::new(env!("CARGO_BIN_EXE_oxotica"))
        .current_dir(root())
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary starts");
    let started = Instant::now();
    while child.try_wait().expect("wait").is_none() {
        if started.elapsed() > TIME_LIMIT {
            child.kill().ok();
            panic!("{args:?} ran past {TIME_LIMIT:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let out = child.wait_with_output().expect("output");
    Outcome {
        code: out.status.code(),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

#[test]
fn every_bad_input_fails_cleanly_naming_its_culprit() {
    let dir = "tests/bad_inputs";
    let text = std::fs::read_to_string(root().join(dir).join("cases.yaml")).expect("the catalogue");
    let cases: Vec<Case> = serde_yaml_ng::from_str(&text).expect("the catalogue parses");
    assert!(cases.len() >= 60, "the catalogue lost cases: {}", cases.len());
    let mut used = BTreeSet::new();
    let mut failures = Vec::new();
    for (i, case) in cases.iter().enumerate() {
        let out_dir = std::env::temp_dir().join(format!("oxotica-bad-input-{}-{i}", std::process::id()));
        let args: Vec<String> =
            case.args.iter().map(|a| a.replace("{dir}", dir).replace("{out}", out_dir.to_str().unwrap())).collect();
        for arg in case.args.iter().filter_map(|a| a.strip_prefix("{dir}/")) {
            used.insert(arg.to_string());
        }
        let out = run(&args);
        std::fs::remove_dir_all(&out_dir).ok();
        let mut problems = Vec::new();
        if out.stderr.contains("panicked") {
            problems.push("panicked".to_string());
        }
        if case.valid {
            if out.code != Some(0) {
                problems.push(format!("a valid edge case failed with {:?}", out.code));
            }
        } else {
            if out.code != Some(1) && out.code != Some(2) {
                problems.push(format!("exit code {:?}, expected 1 (or clap's 2 for a flag)", out.code));
            }
            if !out.stdout.is_empty() {
                problems.push("wrote to stdout on error".into());
            }
            for text in &case.expect {
                if !out.stderr.contains(text.as_str()) {
                    problems.push(format!("message lacks '{text}'"));
                }
            }
            if case.expect.is_empty() {
                problems.push("a bad case must say what its message names".into());
            }
        }
        if !problems.is_empty() {
            failures.push(format!("{args:?}: {}\n  stderr: {}", problems.join("; "), out.stderr.trim()));
        }
    }
    // Input files that other files name (a scenario's CSV) count as used through that file.
    let mut files: BTreeSet<String> = std::fs::read_dir(root().join(dir))
        .expect("the folder")
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|name| name != "cases.yaml" && name != "README.md")
        .collect();
    for name in used.clone() {
        if let Ok(text) = std::fs::read_to_string(root().join(dir).join(&name)) {
            files.retain(|f| !text.contains(f.as_str()));
        }
    }
    let unused: Vec<&String> = files.difference(&used).collect();
    assert!(unused.is_empty(), "files without a case: {unused:?}");
    assert!(failures.is_empty(), "{} of {} cases failed:\n{}", failures.len(), cases.len(), failures.join("\n"));
}
