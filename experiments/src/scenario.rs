//! Checks of what a scenario file adds to its problem config (task names it refers to, tasks
//! it injects, its modes' shapers), made when the scenario is loaded, so each error names the
//! scenario file and its key, never the problem file the pieces are later composed into.

use std::path::Path;

use anyhow::{Result, bail};
use oxotica_autonomy::InputShaperPlugin;
use oxotica_problems::config::{PluginConfig, TaskConfig};
use oxotica_problems::{Config, check_task};

/// `name`, read at `key` of `file`, is a task of `problem` (read from `problem_file`).
pub fn check_task_name(file: &Path, key: &str, name: &str, problem: &Config, problem_file: &Path) -> Result<()> {
    if !problem.task_names().any(|n| n == name) {
        let known: Vec<&str> = problem.task_names().collect();
        bail!(
            "{}: {key}: no task named '{name}' in '{}'; its tasks: {}",
            file.display(),
            problem_file.display(),
            known.join(", ")
        );
    }
    Ok(())
}

/// A task the scenario adds to the problem, at `key` of `file`, builds.
pub fn check_injected_task(file: &Path, key: &str, entry: &TaskConfig) -> Result<()> {
    Ok(check_task(entry, file, key)?)
}

/// A mode's shaper, at `key` of `file`, builds.
pub fn check_shaper(file: &Path, key: &str, shaper: &PluginConfig) -> Result<()> {
    shaper
        .build::<InputShaperPlugin>()
        .map_err(|e| anyhow::anyhow!("{}: {key}.{}: {}", file.display(), e.path, e.message))?;
    Ok(())
}
