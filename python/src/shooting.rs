//! `Shooting`: a `DynamicTimeIndexedShooting` config with its FDDP / BoxFDDP solver; `solve`
//! returns the states, torques and how the solve ended.

use std::sync::Mutex;

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2};
use oxotica::problems::compose;
use oxotica::problems::compose::ComposedShooting;
use oxotica::solvers::ShootingProblem;
use pyo3::prelude::*;

use crate::arrays::{rows, vector};
use crate::errors::{config_error, problem_error};
use crate::problem::{StoredGoal, goal_from};
use oxotica::model::Goal;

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

    /// The state the first node starts from (`2n` values, q then v): a model-predictive
    /// loop's measured state.
    fn set_initial_state(&self, x: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut composed = self.composed.lock().unwrap_or_else(|p| p.into_inner());
        let x = vector(x, "x", Some(composed.problem.state_dim()))?;
        composed.problem.set_initial_state(&x).map_err(problem_error)
    }

    /// A cost task's goal at every node, or at one (`node` 0 to T, T the terminal node; then
    /// the goal is numbers: a point, a posture).
    #[pyo3(signature = (name, goal, node=None))]
    fn set_goal(&self, name: &str, goal: &Bound<'_, PyAny>, node: Option<usize>) -> PyResult<()> {
        let mut composed = self.composed.lock().unwrap_or_else(|p| p.into_inner());
        let problem = &mut composed.problem;
        let id = problem.task_id(name).map_err(problem_error)?;
        match node {
            Some(t) => problem.set_goal_at(id, t, &vector(goal, "goal", None)?),
            None => match goal_from(goal, "goal")? {
                StoredGoal::Values(v) => problem.set_goal_of(id, Goal::Values(&v)),
                StoredGoal::Pose(pose) => problem.set_goal_of(id, Goal::Pose(&pose)),
            },
        }
        .map_err(problem_error)
    }

    /// A receding horizon's next cycle: the last solution shifted one node earlier, then at most
    /// `iterations` iterations from it and the current initial state (Rust's
    /// `ShootingSolver::solve_shifted`, allocation-free there).
    #[pyo3(signature = (iterations=1))]
    fn solve_shifted(&self, py: Python<'_>, iterations: usize) -> PyResult<ShootingResult> {
        if iterations == 0 {
            return Err(pyo3::exceptions::PyValueError::new_err("iterations must be at least 1"));
        }
        let mut composed = self.composed.lock().unwrap_or_else(|p| p.into_inner());
        let composed = &mut *composed;
        let summary = py.detach(|| composed.solver.solve_shifted(&mut composed.problem, iterations));
        let (xs, us) = composed.solver.kept();
        let rows_of = |v: &[nalgebra::DVector<f64>]| v.iter().map(|r| r.as_slice().to_vec()).collect::<Vec<_>>();
        let (nx, nu) = (composed.problem.state_dim(), composed.problem.control_dim());
        Ok(ShootingResult {
            xs: array(py, &rows_of(xs), nx).unbind(),
            us: array(py, &rows_of(us), nu).unbind(),
            status: format!("{:?}", summary.status),
            iterations: summary.iterations,
            cost: summary.cost,
            max_gap: summary.max_gap,
            solve_time: summary.solve_time.as_secs_f64(),
        })
    }
}
