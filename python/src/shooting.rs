//! `Shooting`: a `DynamicTimeIndexedShooting` config with its FDDP / BoxFDDP solver; `solve`
//! returns the states, torques and how the solve ended.

use std::sync::Mutex;

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2};
use oxotica::problems::compose;
use oxotica::problems::compose::ComposedShooting;
use oxotica::solvers::ShootingProblem;
use pyo3::prelude::*;

use crate::arrays::rows;
use crate::errors::{config_error, problem_error};

/// A dynamics problem from YAML and its solver.
#[pyclass(module = "oxotica._oxotica", frozen)]
pub struct Shooting {
    composed: Mutex<ComposedShooting>,
}

/// What a shooting solve gave: `xs` (`T + 1` x `2n`: q then v), `us` (`T` x `n` torques).
#[pyclass(module = "oxotica._oxotica", frozen, get_all)]
pub struct ShootingResult {
    pub xs: Py<PyArray2<f64>>,
    pub us: Py<PyArray2<f64>>,
    pub status: String,
    pub iterations: usize,
    pub cost: f64,
    pub max_gap: f64,
    pub solve_time: f64,
}

fn array<'py>(py: Python<'py>, rows_of: &[Vec<f64>], cols: usize) -> Bound<'py, PyArray2<f64>> {
    let flat: Vec<f64> = rows_of.iter().flatten().copied().collect();
    Array2::from_shape_vec((rows_of.len(), cols), flat).expect("rows of one length").into_pyarray(py)
}

#[pymethods]
impl Shooting {
    /// Loads a `DynamicTimeIndexedShooting` config; `solver` replaces its solver (`FDDP`, `BoxFDDP`).
    #[staticmethod]
    #[pyo3(signature = (path, solver=None, package_paths=None))]
    fn from_yaml(path: &str, solver: Option<String>, package_paths: Option<Vec<String>>) -> PyResult<Self> {
        let (file, mut config) = crate::problem::read_config(path, package_paths)?;
        if let Some(name) = &solver {
            config = config.with_solver(name);
        }
        let composed = compose(config, &file).and_then(oxotica::problems::Composed::shooting).map_err(config_error)?;
        Ok(Shooting { composed: Mutex::new(composed) })
    }

    /// `T`, the nodes (controls).
    #[getter]
    fn steps(&self) -> usize {
        self.composed.lock().unwrap_or_else(|p| p.into_inner()).problem.horizon()
    }

    /// Solves from the start held under `us` (`T` x the actuated joints; default: gravity
    /// compensation).
    #[pyo3(signature = (us=None))]
    fn solve(&self, py: Python<'_>, us: Option<&Bound<'_, PyAny>>) -> PyResult<ShootingResult> {
        let mut composed = self.composed.lock().unwrap_or_else(|p| p.into_inner());
        let (t, n, nu) = (composed.problem.horizon(), composed.problem.dof(), composed.problem.control_dim());
        let us = match us {
            Some(given) => {
                let us = rows(given, "us", nu)?;
                if us.len() != t {
                    return Err(pyo3::exceptions::PyValueError::new_err(format!(
                        "us has {} rows; give T = {t}",
                        us.len()
                    )));
                }
                us
            }
            None => vec![composed.problem.gravity_controls().map_err(problem_error)?; t],
        };
        let composed = &mut *composed;
        let result = py.detach(|| composed.solver.solve(&mut composed.problem, &[], &us, false));
        Ok(ShootingResult {
            xs: array(py, &result.xs, 2 * n).unbind(),
            us: array(py, &result.us, nu).unbind(),
            status: format!("{:?}", result.status),
            iterations: result.iterations,
            cost: result.cost,
            max_gap: result.max_gap,
            solve_time: result.solve_time.as_secs_f64(),
        })
    }
}
