//! `Trajectory`: a time-indexed problem composed from YAML with its solver; goals, weights and
//! activity per step changed between solves; `solve` gives the whole trajectory as a
//! `(T + 1) x n` array (the start first) in a `TrajectoryResult`.

use std::sync::Mutex;

use numpy::{PyArray2, PyArrayMethods};
use oxotica::model::Goal;
use oxotica::problems::{Composed, ComposedProblem, TimeIndexedProblem, compose};
use pyo3::prelude::*;

use crate::arrays::{rows, vector};
use crate::errors::{ConfigError, config_error, problem_error};
use crate::problem::{StoredGoal, goal_from};
use oxotica::problems::TaskProblem;

/// A trajectory optimisation problem (TimeIndexed, BoundedTimeIndexed or
/// ConstrainedTimeIndexed) composed from a YAML config.
#[pyclass(module = "oxotica._oxotica", frozen)]
pub struct Trajectory {
    composed: Mutex<ComposedProblem<TimeIndexedProblem>>,
}

impl Trajectory {
    fn lock(&self) -> std::sync::MutexGuard<'_, ComposedProblem<TimeIndexedProblem>> {
        self.composed.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

/// A trajectory given from Python: `(T + 1) x n` (the start first) or `T x n`.
fn trajectory_values(obj: &Bound<'_, PyAny>, what: &str, steps: usize, joints: usize) -> PyResult<Vec<f64>> {
    let rows = rows(obj, what, joints)?;
    let rows = match rows.len() {
        r if r == steps + 1 => &rows[1..],
        r if r == steps => &rows[..],
        r => {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "{what}: {r} states given; the trajectory has {steps} steps (give {steps} or {} with the start)",
                steps + 1
            )));
        }
    };
    Ok(rows.concat())
}

#[pymethods]
impl Trajectory {
    /// Composes the time-indexed problem of a YAML file (paths in it relative to the file).
    /// `solver` replaces the config's (at its defaults); `package_paths` are searched first.
    #[staticmethod]
    #[pyo3(signature = (path, solver=None, package_paths=None))]
    fn from_yaml(path: &str, solver: Option<String>, package_paths: Option<Vec<String>>) -> PyResult<Self> {
        let (file, mut config) = crate::problem::read_config(path, package_paths)?;
        if let Some(name) = &solver {
            config = config.with_solver(name);
        }
        match compose(config, &file).map_err(config_error)? {
            Composed::TimeIndexed(composed) => Ok(Trajectory { composed: Mutex::new(*composed) }),
            Composed::EndPose(_) => Err(ConfigError::new_err(format!(
                "{path}: problem.type: an end-pose problem; Trajectory takes the time-indexed types (use Problem)"
            ))),
            Composed::Sampling(_) => Err(ConfigError::new_err(format!(
                "{path}: problem.type: a Sampling problem; Trajectory takes the time-indexed types (plan it with `oxotica plan`)"
            ))),
            Composed::Shooting(_) => Err(ConfigError::new_err(format!(
                "{path}: problem.type: a DynamicTimeIndexedShooting problem; Trajectory takes the time-indexed types (use Shooting)"
            ))),
        }
    }

    /// `T`, the states solved for after the fixed start.
    #[getter]
    fn steps(&self) -> usize {
        self.lock().problem.steps()
    }

    /// Seconds between steps.
    #[getter]
    fn tau(&self) -> f64 {
        self.lock().problem.tau()
    }

    /// The controlled joints, in state order (each step's `n` values).
    #[getter]
    fn joints(&self) -> Vec<String> {
        self.lock().problem.kinematics().robot().controlled_joint_names().iter().map(|n| n.to_string()).collect()
    }

    /// `TimeIndexed`, `BoundedTimeIndexed` or `ConstrainedTimeIndexed`.
    #[getter]
    fn kind(&self) -> &'static str {
        self.lock().problem.kind().name()
    }

    #[getter]
    fn solver_name(&self) -> String {
        self.lock().solver_name.clone()
    }

    /// Every task name (cost, equality, inequality), in file order.
    #[getter]
    fn task_names(&self) -> Vec<String> {
        self.lock().problem.tasks().iter().map(|t| t.name().to_string()).collect()
    }

    /// Sets a task's goal at every step, or at one (`step`: 1 to T).
    #[pyo3(signature = (name, goal, step=None))]
    fn set_goal(&self, name: &str, goal: &Bound<'_, PyAny>, step: Option<usize>) -> PyResult<()> {
        let goal = goal_from(goal, "goal")?;
        let goal = match &goal {
            StoredGoal::Values(v) => Goal::Values(v),
            StoredGoal::Pose(pose) => Goal::Pose(pose),
        };
        let problem = &mut self.lock().problem;
        match step {
            None => problem.set_goal(name, goal),
            Some(t) => problem.set_goal_at(name, t, goal),
        }
        .map_err(problem_error)
    }

    /// Sets a cost task's weight at every step, or at one (0 leaves the step out).
    #[pyo3(signature = (name, rho, step=None))]
    fn set_rho(&self, name: &str, rho: f64, step: Option<usize>) -> PyResult<()> {
        let problem = &mut self.lock().problem;
        match step {
            None => problem.set_rho(name, rho),
            Some(t) => problem.set_rho_at(name, t, rho),
        }
        .map_err(problem_error)
    }

    /// Whether a task holds at a step.
    fn set_active(&self, name: &str, step: usize, active: bool) -> PyResult<()> {
        self.lock().problem.set_active_at(name, step, active).map_err(problem_error)
    }

    /// A new fixed start state `x_0`.
    fn set_start(&self, start: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut composed = self.lock();
        let start = vector(start, "start", Some(composed.problem.joints()))?;
        composed.problem.set_start(&start).map_err(problem_error)
    }

    /// Solves from `x0` (a `T x n` or `(T + 1) x n` array; default: the start held at every
    /// step), with the GIL released.
    #[pyo3(signature = (x0=None))]
    fn solve(&self, py: Python<'_>, x0: Option<&Bound<'_, PyAny>>) -> PyResult<TrajectoryResult> {
        let start = {
            let composed = self.lock();
            let p = &composed.problem;
            match x0 {
                Some(x0) => trajectory_values(x0, "x0", p.steps(), p.joints())?,
                None => p.initial_trajectory(),
            }
        };
        py.detach(|| {
            let mut composed = self.lock();
            let composed = &mut *composed;
            let result = composed.solver.solve(&mut composed.problem, &start);
            let p = &composed.problem;
            let mut states = p.start().to_vec();
            states.extend_from_slice(&result.x);
            Ok(TrajectoryResult {
                status: format!("{:?}", result.status),
                iterations: result.iterations,
                qp_iterations: result.qp_iterations,
                cost: result.cost,
                max_violation: result.max_violation,
                setup_time: result.setup_time.as_secs_f64(),
                solve_time: result.solve_time.as_secs_f64(),
                reason: result.reason.into_owned(),
                peak_speed: p.peak_speed(&result.x),
                steps: p.steps(),
                joints: p.joints(),
                states,
            })
        })
    }

    /// The largest task inequality value of a trajectory sampled `per_step` times per step
    /// between its states (each sample with its step's goals): <= 0 keeps every constraint.
    #[pyo3(signature = (trajectory, per_step=10))]
    fn worst_between_steps(&self, trajectory: &Bound<'_, PyAny>, per_step: usize) -> PyResult<f64> {
        let mut composed = self.lock();
        let p = &mut composed.problem;
        let values = trajectory_values(trajectory, "trajectory", p.steps(), p.joints())?;
        if per_step == 0 {
            return Err(pyo3::exceptions::PyValueError::new_err("per_step must be at least 1"));
        }
        p.worst_between_steps(&values, per_step).map_err(problem_error)
    }

    fn __repr__(&self) -> String {
        let composed = self.lock();
        let p = &composed.problem;
        format!(
            "Trajectory({}, steps={}, tau={}, joints={}, solver={})",
            p.kind().name(),
            p.steps(),
            p.tau(),
            p.joints(),
            composed.solver_name
        )
    }
}

/// The outcome of a trajectory solve.
#[pyclass(module = "oxotica._oxotica", frozen)]
pub struct TrajectoryResult {
    /// `Converged`, `IterationLimit`, `TimeLimit`, `Infeasible` or `NumericalFailure`.
    #[pyo3(get)]
    status: String,
    #[pyo3(get)]
    iterations: usize,
    #[pyo3(get)]
    qp_iterations: usize,
    #[pyo3(get)]
    cost: f64,
    #[pyo3(get)]
    max_violation: f64,
    /// Seconds.
    #[pyo3(get)]
    setup_time: f64,
    /// Seconds.
    #[pyo3(get)]
    solve_time: f64,
    #[pyo3(get)]
    reason: String,
    /// The largest joint speed between consecutive states, rad/s.
    #[pyo3(get)]
    peak_speed: f64,
    #[pyo3(get)]
    steps: usize,
    joints: usize,
    states: Vec<f64>,
}

#[pymethods]
impl TrajectoryResult {
    /// The trajectory, `(T + 1) x n`: the start, then every step.
    #[getter]
    fn trajectory<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let array = numpy::PyArray1::from_slice(py, &self.states);
        array.reshape([self.steps + 1, self.joints])
    }

    /// Converged with every constraint met (violation <= 1e-6).
    #[getter]
    fn success(&self) -> bool {
        self.status == "Converged" && self.max_violation <= 1e-6
    }

    fn __repr__(&self) -> String {
        format!(
            "TrajectoryResult(status={}, iterations={}, cost={:.3e}, max_violation={:.1e}, solve_time={:.2} ms, steps={})",
            self.status,
            self.iterations,
            self.cost,
            self.max_violation,
            self.solve_time * 1e3,
            self.steps
        )
    }
}
