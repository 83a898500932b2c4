//! `Planner`: a Sampling problem composed from YAML with its planner; `plan` gives the
//! simplified path as a `k x n` array (the start first) in a `Plan`, `is_valid` /
//! `why_invalid` check single states, `timed` puts a path in time.

use std::sync::Mutex;

use numpy::PyArray2;
use oxotica::problems::{ComposedSampling, compose};
use oxotica::solvers::StateSpace;
use oxotica::solvers::planning::PlanStatus;
use pyo3::prelude::*;

use crate::arrays::{rows, rows_unchecked, vector, vector_unchecked};
use crate::errors::config_error;

/// A sampling-based planning problem (`problem.type: Sampling`) composed from a YAML config,
/// with the planner its `solver` names (RRTConnect).
#[pyclass(module = "oxotica._oxotica", frozen)]
pub struct Planner {
    composed: Mutex<ComposedSampling>,
}

impl Planner {
    fn lock(&self) -> std::sync::MutexGuard<'_, ComposedSampling> {
        self.composed.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

/// What `Planner.plan` found.
#[pyclass(module = "oxotica._oxotica", frozen, get_all)]
pub struct Plan {
    /// `Solved`, `Timeout`, `InvalidStart` or `InvalidGoal`.
    pub status: String,
    /// Why the start or goal is invalid (empty otherwise).
    pub reason: String,
    pub iterations: usize,
    pub nodes: usize,
    pub checks: usize,
    /// Seconds.
    pub planning_time: f64,
    pub simplification_time: f64,
    /// Joint-space lengths of the simplified path and of the path as found.
    pub length: f64,
    pub raw_length: f64,
    path: Vec<Vec<f64>>,
}

#[pymethods]
impl Plan {
    /// The simplified path, `k x n` (the start first, the goal reached last); empty unless
    /// solved.
    #[getter]
    fn path<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let n = self.path.first().map_or(0, Vec::len);
        if self.path.is_empty() {
            return Ok(PyArray2::zeros(py, [0, n], false));
        }
        PyArray2::from_vec2(py, &self.path).map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))
    }
    #[getter]
    fn success(&self) -> bool {
        self.status == "Solved"
    }
    fn __repr__(&self) -> String {
        format!(
            "Plan(status={}, waypoints={}, length={:.3}, planning_time={:.2e})",
            self.status,
            self.path.len(),
            self.length,
            self.planning_time
        )
    }
}

#[pymethods]
impl Planner {
    /// Composes the Sampling problem of a YAML file (paths in it relative to the file);
    /// `seed` replaces the planner's; `package_paths` are searched first.
    #[staticmethod]
    #[pyo3(signature = (path, seed=None, package_paths=None))]
    fn from_yaml(path: &str, seed: Option<u64>, package_paths: Option<Vec<String>>) -> PyResult<Self> {
        let (file, mut config) = crate::problem::read_config(path, package_paths)?;
        if let Some(seed) = seed {
            config.solver.set_param("seed", seed);
        }
        let composed = compose(config, &file).and_then(oxotica::problems::Composed::sampling).map_err(config_error)?;
        Ok(Planner { composed: Mutex::new(composed) })
    }

    /// The robot's controlled joints, in state order.
    #[getter]
    fn joints(&self) -> Vec<String> {
        let composed = self.lock();
        composed.problem.kinematics().robot().controlled_joint_names().iter().map(|s| s.to_string()).collect()
    }

    #[getter]
    fn planner_name(&self) -> String {
        self.lock().planner_name.clone()
    }

    /// The states sampled from: lower and upper bounds per joint (the joint limits; start
    /// +- pi for unbounded joints).
    #[getter]
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        let composed = self.lock();
        let (lower, upper) = composed.problem.bounds();
        (lower.to_vec(), upper.to_vec())
    }

    /// The largest joint step between the states checked along a motion.
    #[getter]
    fn resolution(&self) -> f64 {
        self.lock().problem.resolution()
    }

    /// The config's start state.
    #[getter]
    fn start(&self) -> Vec<f64> {
        self.lock().problem.start().to_vec()
    }

    /// The config's goal states.
    #[getter]
    fn goals(&self) -> Vec<Vec<f64>> {
        self.lock().problem.goals().to_vec()
    }

    /// A path from `start` (default: the config's) to `goal` (default: the config's goals;
    /// one state, or several rows: any is reached). The GIL is released while it plans.
    #[pyo3(signature = (start=None, goal=None))]
    fn plan(
        &self,
        py: Python<'_>,
        start: Option<&Bound<'_, PyAny>>,
        goal: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Plan> {
        let (start, goals) = {
            let composed = self.lock();
            let n = composed.problem.dof();
            let start = match start {
                Some(s) => vector_unchecked(s, "start").and_then(|v| {
                    if v.len() == n {
                        Ok(v)
                    } else {
                        Err(pyo3::exceptions::PyValueError::new_err(format!(
                            "start: {} values for {n} joints",
                            v.len()
                        )))
                    }
                })?,
                None => composed.problem.start().to_vec(),
            };
            let goals = match goal {
                None => composed.problem.goals().to_vec(),
                // One state (1-D), or rows of states; finiteness is checked below for both.
                Some(g) => match vector_unchecked(g, "goal") {
                    Ok(one) if one.len() == n => vec![one],
                    Ok(one) => {
                        return Err(pyo3::exceptions::PyValueError::new_err(format!(
                            "goal: {} values for {n} joints",
                            one.len()
                        )));
                    }
                    Err(_) => rows_unchecked(g, "goal", n)?,
                },
            };
            if let Some(v) = start.iter().chain(goals.iter().flatten()).find(|v| !v.is_finite()) {
                return Err(pyo3::exceptions::PyValueError::new_err(format!("start and goal must be finite, got {v}")));
            }
            (start, goals)
        };
        let plan = py.detach(|| {
            let mut composed = self.lock();
            let ComposedSampling { problem, planner, .. } = &mut *composed;
            planner.plan(problem, &start, &goals)
        });
        let (status, reason) = match &plan.status {
            PlanStatus::Solved => ("Solved", String::new()),
            PlanStatus::Timeout => ("Timeout", String::new()),
            PlanStatus::InvalidStart(why) => ("InvalidStart", why.clone()),
            PlanStatus::InvalidGoal(why) => ("InvalidGoal", why.clone()),
        };
        Ok(Plan {
            status: status.into(),
            reason,
            iterations: plan.iterations,
            nodes: plan.nodes,
            checks: plan.checks,
            planning_time: plan.planning_time.as_secs_f64(),
            simplification_time: plan.simplification_time.as_secs_f64(),
            length: plan.length(),
            raw_length: oxotica::solvers::planning::path_length(&plan.raw_path),
            path: plan.path,
        })
    }

    /// Whether a state is valid: within the limits and clear of the scene by the margin and of
    /// the robot itself.
    fn is_valid(&self, state: &Bound<'_, PyAny>) -> PyResult<bool> {
        let mut composed = self.lock();
        let x = vector(state, "state", Some(composed.problem.dof()))?;
        Ok(composed.problem.is_valid(&x))
    }

    /// Whether a path (`k x n`) is valid state by state at a joint step of `resolution`
    /// (default: a tenth of the problem's): the re-check of any planner's answer.
    #[pyo3(signature = (path, resolution=None))]
    fn path_valid(&self, path: &Bound<'_, PyAny>, resolution: Option<f64>) -> PyResult<bool> {
        let mut composed = self.lock();
        let n = composed.problem.dof();
        let rows = rows(path, "path", n)?;
        let resolution = resolution.unwrap_or(composed.problem.resolution() / 10.0);
        if !(resolution.is_finite() && resolution >= 1e-7) {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "resolution must be at least 1e-7, got {resolution}"
            )));
        }
        Ok(composed.problem.path_valid_at(&rows, resolution))
    }

    /// Why a state is invalid (the joint out of its limits, the pair in contact), or None.
    fn why_invalid(&self, state: &Bound<'_, PyAny>) -> PyResult<Option<String>> {
        let mut composed = self.lock();
        let x = vector(state, "state", Some(composed.problem.dof()))?;
        Ok(composed.problem.why_invalid(&x))
    }

    /// A path (`k x n`) in time, rest to rest at each waypoint within the URDF's velocity
    /// limits and the config's acceleration limits: `(times, states)` every `dt` seconds.
    #[pyo3(signature = (path, dt=0.02))]
    fn timed<'py>(
        &self,
        py: Python<'py>,
        path: &Bound<'_, PyAny>,
        dt: f64,
    ) -> PyResult<(Vec<f64>, Bound<'py, PyArray2<f64>>)> {
        let composed = self.lock();
        let path = rows(path, "path", composed.problem.dof())?;
        let timed = composed.problem.timed(&path, dt).map_err(pyo3::exceptions::PyValueError::new_err)?;
        let states = PyArray2::from_vec2(py, &timed.states)
            .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
        Ok((timed.times, states))
    }
}
