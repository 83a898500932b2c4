//! Checks of what a scenario file adds to its problem config (task names it refers to, tasks
//! it injects, its modes' shapers), made when the scenario is loaded, so each error names the
//! scenario file and its key, never the problem file the pieces are later composed into.

use std::path::Path;

use anyhow::{Result, bail};
use oxotica_autonomy::InputShaperPlugin;
use oxotica_core::ParamError;
use oxotica_problems::config::{PluginConfig, TaskConfig};
use oxotica_problems::{Config, check_task};

/// The fastest control rate a scenario may run at, Hz: a 0.1 ms period (past it MotionSmooth's
/// `1 / dt^3` and the solve's own time make the loop meaningless).
pub const MAX_RATE: f64 = 10_000.0;

/// A scenario's `rate`: positive and at most [`MAX_RATE`].
/// A file a scenario names (`problem:`, `input:`, a mode's `input:`): resolved as every path a
/// config names is ([`oxotica_core::package::resolve`]: relative to the scenario's folder,
/// absolute, `file://` or `package://NAME/...` kept inside its package); a missing one is an
/// error naming the scenario, the key and every place searched.
pub fn locate(file: &Path, key: &str, name: &Path) -> Result<std::path::PathBuf> {
    let Some(text) = name.to_str() else {
        bail!("'{}': {key}: the path {} is not UTF-8", file.display(), name.display());
    };
    oxotica_core::package::resolve(text, file, &[]).map_err(|e| anyhow::anyhow!("'{}': {key}: {e}", file.display()))
}

pub fn check_rate(rate: f64) -> Result<(), ParamError> {
    oxotica_core::params::positive("rate", rate)?;
    if rate > MAX_RATE {
        return Err(ParamError::at("rate", format!("{rate} Hz: at most {MAX_RATE} Hz (a 0.1 ms control period)")));
    }
    Ok(())
}

/// `name`, read at `key` of `file`, names a task of `problem` whose map is `map` (the scenario
/// gives it goals only that map takes: a quaternion, a point).
pub fn check_task_map(
    file: &Path,
    key: &str,
    name: &str,
    map: &str,
    problem: &Config,
    problem_file: &Path,
) -> Result<()> {
    check_task_name(file, key, name, problem, problem_file)?;
    let p = &problem.problem;
    let entry = p.cost.iter().chain(&p.equality).chain(&p.inequality).find(|t| t.task_name() == name);
    match entry {
        Some(entry) if entry.map != map => bail!(
            "{}: {key}: task '{name}' of '{}' has map {}; this key takes a task of map {map}",
            file.display(),
            problem_file.display(),
            entry.map
        ),
        _ => Ok(()),
    }
}

/// A scenario file's config (spraying, grasping): parsed with YAML paths in its errors, then
/// checked value by value.
pub trait ScenarioConfig: serde::de::DeserializeOwned {
    /// Every number in range; the error names the key.
    fn check(&self) -> Result<(), ParamError>;

    /// Reads and checks a scenario file.
    fn from_file(file: &Path) -> Result<Self> {
        Self::from_str(&oxotica_problems::config::read_text(file)?, file)
    }

    /// [`ScenarioConfig::from_file`] of text already read; `file` names it in errors.
    fn from_str(text: &str, file: &Path) -> Result<Self> {
        let config: Self = oxotica_problems::config::parse_yaml(text, file)?;
        config.check().map_err(crate::files::in_file(file))?;
        Ok(config)
    }
}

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
