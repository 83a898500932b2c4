//! The README and the book say nothing that is not so: every link and every repository path
//! they name exists (anchors included), every `oxotica` command they show is one of the
//! binary's, every YAML block parses, and every YAML block that is a whole problem config
//! composes.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// README.md and every page of docs/, as (repository path, text).
fn pages() -> Vec<(String, String)> {
    let mut pages = vec!["README.md".to_string()];
    for entry in std::fs::read_dir(root().join("docs")).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if name.ends_with(".md") {
            pages.push(format!("docs/{name}"));
        }
    }
    pages.sort();
    pages.into_iter().map(|p| (p.clone(), std::fs::read_to_string(root().join(&p)).unwrap())).collect()
}

/// The fenced blocks of a page: (info string, body).
fn blocks(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut open: Option<(String, String)> = None;
    for line in text.lines() {
        match (&mut open, line.strip_prefix("```")) {
            (None, Some(info)) => open = Some((info.trim().to_string(), String::new())),
            (Some(_), Some(_)) => out.push(open.take().unwrap()),
            (Some((_, body)), None) => {
                body.push_str(line);
                body.push('\n');
            }
            (None, None) => {}
        }
    }
    out
}

/// The text outside fenced blocks.
fn prose(text: &str) -> String {
    let mut inside = false;
    let mut out = String::new();
    for line in text.lines() {
        if line.starts_with("```") {
            inside = !inside;
        } else if !inside {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

/// GitHub's anchor of a heading.
fn anchor(heading: &str) -> String {
    let kept: String =
        heading.to_lowercase().chars().filter(|c| c.is_alphanumeric() || *c == '-' || *c == ' ' || *c == '_').collect();
    kept.replace(' ', "-")
}

fn anchors(text: &str) -> BTreeSet<String> {
    prose(text)
        .lines()
        .filter_map(|l| l.trim_start_matches('#').strip_prefix(' ').filter(|_| l.starts_with('#')))
        .map(anchor)
        .collect()
}

#[test]
fn every_link_and_anchor_resolves() {
    let mut bad = Vec::new();
    for (page, text) in pages() {
        let folder = Path::new(&page).parent().unwrap().to_path_buf();
        let prose = prose(&text);
        for target in prose.split("](").skip(1).filter_map(|rest| rest.split(')').next()) {
            if target.starts_with("http") {
                continue;
            }
            let (file, fragment) = target.split_once('#').unwrap_or((target, ""));
            let path = if file.is_empty() { PathBuf::from(&page) } else { folder.join(file) };
            if !root().join(&path).exists() {
                bad.push(format!("{page}: link to {target}: no such file"));
            } else if !fragment.is_empty() {
                let linked = std::fs::read_to_string(root().join(&path)).unwrap();
                if !anchors(&linked).contains(fragment) {
                    bad.push(format!("{page}: link to {target}: no such heading"));
                }
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// The folders of the repository a path in the docs may start with.
const TOP: [&str; 16] = [
    "configs/",
    "docs/",
    "examples/",
    "tests/",
    "core/",
    "task-maps/",
    "solvers/",
    "problems/",
    "autonomy/",
    "experiments/",
    "viewer/",
    "cli/",
    "python/",
    "fuzz/",
    "assets/",
    ".ci/",
];

#[test]
fn every_repository_path_named_exists() {
    let mut bad = BTreeSet::new();
    for (page, text) in pages() {
        for token in text.split(|c: char| c.is_whitespace() || "`()[],;:'\"".contains(c)) {
            let path = token.split('#').next().unwrap_or_default().trim_end_matches(['.', ')']);
            // A pattern or a placeholder is not a path (`<mode>_input.csv`, `*_spherized.urdf`).
            let placeholder = path.contains(['<', '*', '{', '$']) || path.contains("NAME") || path.contains("...");
            if TOP.iter().any(|top| path.starts_with(top)) && !placeholder && !root().join(path).exists() {
                bad.insert(format!("{page}: {path}"));
            }
        }
    }
    assert!(bad.is_empty(), "paths that do not exist:\n{}", bad.into_iter().collect::<Vec<_>>().join("\n"));
}

#[test]
fn every_oxotica_command_shown_is_the_binarys() {
    let mut commands = BTreeSet::new();
    for (_, text) in pages() {
        for (_, body) in blocks(&text) {
            for line in body.lines() {
                let line = line.trim_start_matches("$ ").trim();
                let rest = line.strip_prefix("oxotica ").or_else(|| line.strip_prefix("cargo run --release -- "));
                let Some(rest) = rest else { continue };
                let words: Vec<&str> = rest.split_whitespace().take(2).collect();
                let first = words[0];
                if first.starts_with('-') || !first.chars().all(|c| c.is_ascii_lowercase() || c == '-') {
                    continue;
                }
                let sub =
                    if first == "bench" && words.len() > 1 { format!("bench {}", words[1]) } else { first.into() };
                commands.insert(sub);
            }
        }
    }
    assert!(commands.len() >= 10, "{commands:?}");
    let mut bad = Vec::new();
    for command in &commands {
        let mut args: Vec<&str> = command.split(' ').collect();
        // `spray | grasp`, `kinematics | task-maps | ...`: each alternative a command.
        args.retain(|a| *a != "|");
        let out = Command::new(env!("CARGO_BIN_EXE_oxotica")).args(&args).arg("--help").output().unwrap();
        if !out.status.success() {
            bad.push(format!("oxotica {command}: {}", String::from_utf8_lossy(&out.stderr)));
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn every_yaml_block_parses_and_every_whole_config_composes() {
    let mut composed = 0;
    let mut bad = Vec::new();
    for (page, text) in pages() {
        for (info, body) in blocks(&text).into_iter().filter(|(info, _)| info == "yaml") {
            let value: serde_yaml_ng::Value = match serde_yaml_ng::from_str(&body) {
                Ok(value) => value,
                Err(e) => {
                    bad.push(format!("{page}: a {info} block does not parse: {e}\n{body}"));
                    continue;
                }
            };
            let whole = ["robot", "problem", "solver"].iter().all(|key| value.get(key).is_some());
            if !whole {
                continue;
            }
            // Its paths are relative to configs/problems/, as the bundled configs' are.
            let file = root().join("configs/problems/from-the-docs.yaml");
            let result = oxotica::problems::Config::from_str(&body, &file)
                .and_then(|config| oxotica::problems::compose(config, &file));
            match result {
                Ok(_) => composed += 1,
                Err(e) => bad.push(format!("{page}: a config block does not compose: {e}\n{body}")),
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n\n"));
    assert!(composed >= 2, "{composed} whole configs composed");
}

#[test]
fn the_books_table_of_defaults_is_the_registrys() {
    // docs/solvers.md holds `oxotica plugins --defaults` verbatim: a default changed in code
    // and not in the book fails here.
    let out = Command::new(env!("CARGO_BIN_EXE_oxotica")).args(["plugins", "--defaults"]).output().unwrap();
    assert!(out.status.success());
    let generated = String::from_utf8(out.stdout).unwrap();
    let book = std::fs::read_to_string(root().join("docs/solvers.md")).unwrap();
    assert!(generated.contains("`Sqp` (also `ClarabelSqp`)") && generated.contains("max_iterations: 50"));
    assert!(
        book.contains(generated.trim_end()),
        "docs/solvers.md's defaults differ from the registry's: paste `oxotica plugins --defaults` there"
    );
}
