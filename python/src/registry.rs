//! The plugin registry, the finite-difference Jacobian suite and the experiments, for Python.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use numpy::IntoPyArray;
use oxotica::Plugin;
use oxotica::problems::config::example_text;
use oxotica::problems::jacobian_suite::{MapCheck, check_plugins};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{ExperimentError, chain_text, urdf_error};

fn info<'py, P: Plugin>(py: Python<'py>, kind: &str, plugin: &P) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("kind", kind)?;
    d.set_item("name", plugin.name())?;
    d.set_item("doc", plugin.doc())?;
    d.set_item("run_time", plugin.is_run_time())?;
    d.set_item("example_params", example_text(plugin))?;
    Ok(d)
}

/// Every registered plugin (`kind`: `task_map`, `solver`, `planner`, `input_shaper`, or all).
#[pyfunction]
#[pyo3(signature = (kind=None))]
pub fn plugins<'py>(py: Python<'py>, kind: Option<&str>) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let mut out = Vec::new();
    let wanted = |k: &str| kind.is_none_or(|w| w == k);
    if let Some(k) = kind
        && !["task_map", "solver", "planner", "input_shaper"].contains(&k)
    {
        return Err(pyo3::exceptions::PyValueError::new_err(format!(
            "kind '{k}' is not one of task_map, solver, planner, input_shaper"
        )));
    }
    if wanted("task_map") {
        for p in oxotica::task_map_plugins() {
            out.push(info(py, "task_map", p)?);
        }
    }
    if wanted("solver") {
        for p in oxotica::solver_plugins() {
            out.push(info(py, "solver", p)?);
        }
    }
    if wanted("planner") {
        for p in oxotica::planner_plugins() {
            out.push(info(py, "planner", p)?);
        }
    }
    if wanted("input_shaper") {
        for p in oxotica::input_shaper_plugins() {
            out.push(info(py, "input_shaper", p)?);
        }
    }
    Ok(out)
}

/// The finite-difference Jacobian suite over the registered task maps (or one of them) on the
/// bundled KUKA LWR: one dict per map (`map`, `rows`, `samples`, `skipped`, `max_abs_error`,
/// `max_rel_error`, `passed`, `failure`).
#[pyfunction]
#[pyo3(signature = (map=None, samples=200, seed=2024))]
pub fn check_jacobians<'py>(
    py: Python<'py>,
    map: Option<&str>,
    samples: usize,
    seed: u64,
) -> PyResult<Vec<Bound<'py, PyDict>>> {
    if samples == 0 {
        return Err(pyo3::exceptions::PyValueError::new_err("samples must be at least 1"));
    }
    let plugins = match map {
        Some(name) => {
            vec![oxotica::task_map_plugin(name).map_err(|e| pyo3::exceptions::PyValueError::new_err(e.message))?]
        }
        None => oxotica::task_map_plugins(),
    };
    let robot = Arc::new(oxotica::Robot::from_urdf_str(oxotica::KUKA_LWR_URDF).map_err(urdf_error)?);
    let checks = py.detach(|| check_plugins(&plugins, robot, samples, seed));
    checks.into_iter().map(|c| map_check_dict(py, c)).collect()
}

/// One line of the finite-difference suite as a dict.
pub fn map_check_dict(py: Python<'_>, c: MapCheck) -> PyResult<Bound<'_, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("map", c.map)?;
    d.set_item("rows", c.rows)?;
    d.set_item("samples", c.samples)?;
    d.set_item("skipped", c.skipped)?;
    d.set_item("max_abs_error", c.max_abs_error)?;
    d.set_item("max_rel_error", c.max_rel_error)?;
    d.set_item("passed", c.passed)?;
    d.set_item("worst", c.worst)?;
    d.set_item("failure", c.failure)?;
    Ok(d)
}

fn experiment_error(e: anyhow::Error) -> PyErr {
    ExperimentError::new_err(chain_text(e.as_ref()))
}

/// The spraying experiment of a scenario file: every mode's metrics, as JSON text.
#[pyfunction]
#[pyo3(signature = (config, view=None))]
pub fn spray_json(py: Python<'_>, config: &str, view: Option<PathBuf>) -> PyResult<String> {
    let metrics = py.detach(|| -> anyhow::Result<String> {
        let (scenario, runs) = oxotica_experiments::spray::run(Path::new(config), &mut |_, _, _| {})?;
        if let Some(path) = &view {
            oxotica_viewer::page::write_run_file(&scenario.run_file(&runs)?, path)?;
        }
        let metrics: Vec<_> = runs.iter().map(|r| &r.metrics).collect();
        Ok(serde_json::to_string(&metrics)?)
    });
    metrics.map_err(experiment_error)
}

/// A run file's replay page, written to `out`.
#[pyfunction]
pub fn view_page(py: Python<'_>, run_file: PathBuf, out: PathBuf) -> PyResult<()> {
    py.detach(|| oxotica_viewer::page::write_page(&run_file, &out)).map_err(experiment_error)
}

/// The grasping experiment of a scenario file over `trials` trials: every mode's summary, as
/// JSON text.
#[pyfunction]
#[pyo3(signature = (config, trials=5, seed=1))]
pub fn grasp_json(py: Python<'_>, config: &str, trials: usize, seed: u64) -> PyResult<String> {
    let summaries = py.detach(|| -> anyhow::Result<String> {
        let (_, _, summaries) = oxotica_experiments::grasp::run(Path::new(config), trials, seed)?;
        Ok(serde_json::to_string(&summaries)?)
    });
    summaries.map_err(experiment_error)
}

/// A Python callable as the human: `input(t, phi) -> [a, b]` (wall coordinates, m), or `None`
/// to stop. An exception stops the loop and is raised again to the caller.
struct PythonInput {
    callable: Py<PyAny>,
    error: Option<PyErr>,
}

impl oxotica::autonomy::InputSource<()> for PythonInput {
    fn next(&mut self, t: usize, phi: &[f64], _context: &mut (), h: &mut [f64]) -> bool {
        Python::attach(|py| {
            let phi = phi.to_vec().into_pyarray(py);
            let answer = self.callable.bind(py).call1((t, phi)).and_then(|value| {
                if value.is_none() {
                    return Ok(None);
                }
                crate::arrays::vector_unchecked(&value, "the input's point").map(Some)
            });
            match answer {
                Ok(Some(point)) if point.len() == h.len() => {
                    // Non-finite values are the loop's to reject (it keeps the last good goal).
                    h.copy_from_slice(&point);
                    true
                }
                Ok(Some(point)) => {
                    self.error = Some(pyo3::exceptions::PyValueError::new_err(format!(
                        "the input gave {} values at cycle {t}; the wall takes [a, b]",
                        point.len()
                    )));
                    false
                }
                Ok(None) => false,
                Err(e) => {
                    self.error = Some(e);
                    false
                }
            }
        })
    }
}

/// One mode of a spraying scenario with a Python callable as the human, for at most `cycles`
/// cycles: `{"metrics": {...}, "cycles": [...]}` as JSON text.
#[pyfunction]
#[pyo3(signature = (config, mode, input, cycles, view=None))]
pub fn spray_loop_json(
    py: Python<'_>,
    config: &str,
    mode: &str,
    input: Py<PyAny>,
    cycles: usize,
    view: Option<PathBuf>,
) -> PyResult<String> {
    let scenario =
        py.detach(|| oxotica_experiments::spray::Scenario::load(Path::new(config))).map_err(experiment_error)?;
    let mut source = PythonInput { callable: input, error: None };
    let run = py.detach(|| scenario.run_mode_with(mode, &mut source, cycles));
    if let Some(error) = source.error {
        return Err(error);
    }
    let run = run.map_err(experiment_error)?;
    if let Some(path) = &view {
        py.detach(|| oxotica_viewer::page::write_run_file(&scenario.run_file(std::slice::from_ref(&run))?, path))
            .map_err(experiment_error)?;
    }
    let out = serde_json::json!({"metrics": run.metrics, "cycles": run.cycles});
    Ok(out.to_string())
}
