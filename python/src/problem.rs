//! `Problem`: a problem composed from YAML with its solver; goals and weights changed between
//! solves, evaluation (phi and J), solving one goal or a batch in parallel with the GIL
//! released; and `SolveResult`.

use std::collections::BTreeSet;
use std::path::PathBuf;
use std::sync::Mutex;

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};
use numpy::{IntoPyArray, PyArray1};
use oxotica::model::Goal;
use oxotica::problems::{ComposedProblem, Config, EndPoseProblem, compose};
use oxotica::solvers::{Problem as _, Solver, SolverPlugin};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::arrays::{NpMatrix, NpVector, matrix_array, vector};
use crate::errors::{ConfigError, config_error, problem_error};
use oxotica::problems::TaskProblem;

/// A goal as set from Python, kept to rebuild a pickled problem.
#[derive(Clone, Debug)]
pub enum StoredGoal {
    Values(Vec<f64>),
    Pose(Isometry3<f64>),
}

/// What the problem was composed from.
#[derive(Clone)]
struct ProblemSource {
    text: String,
    file: PathBuf,
    package_paths: Vec<PathBuf>,
    solver: Option<String>,
}

impl ProblemSource {
    fn compose(&self) -> PyResult<ComposedProblem<EndPoseProblem>> {
        let mut config = Config::from_str(&self.text, &self.file).map_err(config_error)?;
        if let Some(name) = &self.solver {
            config = config.with_solver(name);
        }
        config.robot.package_paths = self.package_paths.iter().cloned().chain(config.robot.package_paths).collect();
        compose(config, &self.file).and_then(oxotica::problems::Composed::end_pose).map_err(config_error)
    }
}

struct ProblemState {
    composed: ComposedProblem<EndPoseProblem>,
    /// Goals and weights set since composition, in order (replayed when unpickled).
    goals: Vec<(String, StoredGoal)>,
    rhos: Vec<(String, f64)>,
}

fn set_goal(composed: &mut ComposedProblem<EndPoseProblem>, name: &str, goal: &StoredGoal) -> PyResult<()> {
    match goal {
        StoredGoal::Values(v) => composed.problem.set_goal(name, Goal::Values(v)),
        StoredGoal::Pose(pose) => composed.problem.set_goal(name, Goal::Pose(pose)),
    }
    .map_err(problem_error)
}

/// A goal from Python: a sequence of numbers, a 4x4 homogeneous matrix, or a dict
/// `{"position": [x, y, z], "rpy": [r, p, y]}` / `{"position": ..., "quaternion": [x, y, z, w]}`.
pub fn goal_from(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<StoredGoal> {
    if let Ok(dict) = obj.cast::<PyDict>() {
        let field = |key: &str, len: usize| -> PyResult<Option<Vec<f64>>> {
            dict.get_item(key)?.map(|v| vector(&v, &format!("{what}['{key}']"), Some(len))).transpose()
        };
        for key in dict.keys() {
            let key: String = key.extract()?;
            if !["position", "rpy", "quaternion"].contains(&key.as_str()) {
                return Err(PyValueError::new_err(format!(
                    "{what}: unknown key '{key}'; a pose has position and rpy or quaternion"
                )));
            }
        }
        let pose = oxotica::problems::config::PoseConfig {
            position: field("position", 3)?.map_or([0.0; 3], |p| [p[0], p[1], p[2]]),
            rpy: field("rpy", 3)?.map(|r| [r[0], r[1], r[2]]),
            quaternion: field("quaternion", 4)?.map(|q| [q[0], q[1], q[2], q[3]]),
        };
        return pose.to_isometry().map(StoredGoal::Pose).map_err(|e| PyValueError::new_err(format!("{what}: {e}")));
    }
    if let Ok(rows) = crate::arrays::rows(obj, what, 4)
        && rows.len() == 4
    {
        return homogeneous(&rows).map(StoredGoal::Pose).map_err(|e| PyValueError::new_err(format!("{what}: {e}")));
    }
    vector(obj, what, None).map(StoredGoal::Values)
}

/// A 4x4 homogeneous matrix as a pose: its rotation orthonormal, its last row [0, 0, 0, 1].
fn homogeneous(m: &[Vec<f64>]) -> Result<Isometry3<f64>, String> {
    if (m[3][0], m[3][1], m[3][2], m[3][3]) != (0.0, 0.0, 0.0, 1.0) {
        return Err("the last row of a homogeneous matrix must be [0, 0, 0, 1]".into());
    }
    let r = Matrix3::from_fn(|i, j| m[i][j]);
    if (r.transpose() * r - Matrix3::identity()).amax() > 1e-6 || r.determinant() < 0.0 {
        return Err("the rotation block is not a rotation (orthonormal, determinant 1)".into());
    }
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Ok(Isometry3::from_parts(Translation3::from(Vector3::new(m[0][3], m[1][3], m[2][3])), rotation))
}

/// A goal set from Python: `{task: goal}`, in the dict's order.
fn goal_set_from(obj: &Bound<'_, PyAny>, index: usize) -> PyResult<Vec<(String, StoredGoal)>> {
    let dict = obj
        .cast::<PyDict>()
        .map_err(|_| PyTypeError::new_err(format!("goals[{index}] must be a dict {{task: goal}}")))?;
    dict.iter()
        .map(|(k, v)| {
            let name: String =
                k.extract().map_err(|_| PyTypeError::new_err(format!("goals[{index}]: task names are strings")))?;
            let goal = goal_from(&v, &format!("goals[{index}]['{name}']"))?;
            Ok((name, goal))
        })
        .collect()
}

/// An optimisation problem composed from a YAML config (robot, scene, tasks, solver).
#[pyclass(module = "oxotica._oxotica", frozen)]
pub struct Problem {
    source: ProblemSource,
    state: Mutex<ProblemState>,
}

impl Problem {
    fn from_source(source: ProblemSource) -> PyResult<Self> {
        let composed = source.compose()?;
        Ok(Problem { source, state: Mutex::new(ProblemState { composed, goals: Vec::new(), rhos: Vec::new() }) })
    }

    /// The state, waiting with the GIL released while another thread holds it: a solve holds
    /// the lock without the GIL, and a Python task map inside it needs the GIL back.
    fn lock(&self, py: Python<'_>) -> std::sync::MutexGuard<'_, ProblemState> {
        loop {
            match self.state.try_lock() {
                Ok(guard) => return guard,
                Err(std::sync::TryLockError::Poisoned(p)) => return p.into_inner(),
                Err(std::sync::TryLockError::WouldBlock) => py.detach(std::thread::yield_now),
            }
        }
    }

    /// The state, from code that runs without the GIL.
    fn lock_detached(&self) -> std::sync::MutexGuard<'_, ProblemState> {
        self.state.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
    }

    fn start_or(&self, state: &ProblemState, x0: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<f64>> {
        match x0 {
            Some(x0) => vector(x0, "x0", Some(state.composed.problem.dof())),
            None => Ok(state.composed.problem.start().to_vec()),
        }
    }
}

/// Evaluates with Jacobians; a Python map's error joins the problem's message.
fn evaluate(problem: &mut oxotica::problems::EndPoseProblem, x: &[f64]) -> PyResult<()> {
    crate::task_map::take_last_error();
    problem.evaluate(x, true).map_err(|e| match crate::task_map::take_last_error() {
        Some(map_error) => crate::errors::ProblemError::new_err(format!("{e} ({map_error})")),
        None => problem_error(e),
    })
}

fn solver_named(name: &str, composed: &ComposedProblem<EndPoseProblem>) -> PyResult<Box<dyn Solver>> {
    let (_, solver) = oxotica::problems::PluginConfig::new(name)
        .build::<SolverPlugin>()
        .map_err(|e| PyValueError::new_err(format!("solver: {}", e.message)))?;
    solver.supports(&composed.problem).map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(solver)
}

/// A config file's path made absolute and the config read from it, with `package_paths`
/// searched before its own (`Planner.from_yaml`, `Trajectory.from_yaml`).
pub(crate) fn read_config(path: &str, package_paths: Option<Vec<String>>) -> PyResult<(PathBuf, Config)> {
    let file = std::path::absolute(path).map_err(|e| ConfigError::new_err(format!("{path}: {e}")))?;
    let mut config = Config::from_file(&file).map_err(config_error)?;
    let given = package_paths.unwrap_or_default().into_iter().map(PathBuf::from);
    config.robot.package_paths = given.chain(config.robot.package_paths).collect();
    Ok((file, config))
}

#[pymethods]
impl Problem {
    /// Composes the problem of a YAML file (paths in it relative to the file). `solver`
    /// replaces the config's solver (at its defaults); `package_paths` are searched first for
    /// `package://` names.
    #[staticmethod]
    #[pyo3(signature = (path, solver=None, package_paths=None))]
    fn from_yaml(path: &str, solver: Option<String>, package_paths: Option<Vec<String>>) -> PyResult<Self> {
        let file = std::path::absolute(path).map_err(|e| ConfigError::new_err(format!("{path}: {e}")))?;
        let text = oxotica::model::files::read_text(&file)
            .map_err(|e| ConfigError::new_err(format!("{path}: cannot read: {e}")))?;
        let package_paths = package_paths.unwrap_or_default().into_iter().map(PathBuf::from).collect();
        Self::from_source(ProblemSource { text, file, package_paths, solver })
    }

    /// Composes the problem of YAML text; relative paths in it are relative to `base_dir`.
    #[staticmethod]
    #[pyo3(signature = (text, base_dir=".", solver=None, package_paths=None))]
    fn from_yaml_string(
        text: &str,
        base_dir: &str,
        solver: Option<String>,
        package_paths: Option<Vec<String>>,
    ) -> PyResult<Self> {
        let dir = std::path::absolute(base_dir).map_err(|e| ConfigError::new_err(format!("{base_dir}: {e}")))?;
        let package_paths = package_paths.unwrap_or_default().into_iter().map(PathBuf::from).collect();
        Self::from_source(ProblemSource {
            text: text.to_string(),
            file: dir.join("<string>.yaml"),
            package_paths,
            solver,
        })
    }

    /// Number of controlled joints (the length of `x`).
    #[getter]
    fn dof(&self, py: Python<'_>) -> usize {
        self.lock(py).composed.problem.dof()
    }

    /// The config's start state.
    #[getter]
    fn start<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.lock(py).composed.problem.start().to_vec().into_pyarray(py)
    }

    /// Lower and upper bounds of `x` (the joint limits; infinite for unconstrained problems).
    #[getter]
    fn bounds<'py>(&self, py: Python<'py>) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        let state = self.lock(py);
        let (lo, hi) = state.composed.problem.bounds();
        (lo.to_vec().into_pyarray(py), hi.to_vec().into_pyarray(py))
    }

    /// The tasks' names, in config order.
    #[getter]
    fn task_names(&self, py: Python<'_>) -> Vec<String> {
        self.lock(py).composed.problem.tasks().iter().map(|t| t.name().to_string()).collect()
    }

    /// The controlled joints' names, in state order.
    #[getter]
    fn joints(&self, py: Python<'_>) -> Vec<String> {
        let state = self.lock(py);
        state.composed.problem.kinematics().robot().controlled_joint_names().into_iter().map(String::from).collect()
    }

    /// The registered name of the problem's solver.
    #[getter]
    fn solver_name(&self, py: Python<'_>) -> String {
        self.lock(py).composed.solver_name.clone()
    }

    /// Sets the goal of task `name`: numbers (a point, a direction, joint values), a 4x4
    /// pose, or `{"position": [...], "rpy" | "quaternion": [...]}`.
    fn set_goal(&self, py: Python<'_>, name: &str, goal: &Bound<'_, PyAny>) -> PyResult<()> {
        let goal = goal_from(goal, "goal")?;
        let mut state = self.lock(py);
        set_goal(&mut state.composed, name, &goal)?;
        state.goals.retain(|(n, _)| n != name);
        state.goals.push((name.to_string(), goal));
        Ok(())
    }

    /// Sets the weight `rho` of cost task `name` (positive, finite).
    fn set_rho(&self, py: Python<'_>, name: &str, rho: f64) -> PyResult<()> {
        let mut state = self.lock(py);
        state.composed.problem.set_rho(name, rho).map_err(problem_error)?;
        state.rhos.retain(|(n, _)| n != name);
        state.rhos.push((name.to_string(), rho));
        Ok(())
    }

    /// The stacked, weighted cost residual `phi` (sqrt(rho_i) phi_i) and its Jacobian at `x`.
    fn evaluate<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<(NpVector<'py>, NpMatrix<'py>)> {
        let mut state = self.lock(py);
        let x = vector(x, "x", Some(state.composed.problem.dof()))?;
        let p = &mut state.composed.problem;
        evaluate(p, &x)?;
        Ok((p.cost_residual().to_vec().into_pyarray(py), matrix_array(py, p.cost_jacobian())))
    }

    /// Every block at `x`: `cost`, `cost_jacobian`, `equality`, `equality_jacobian`,
    /// `inequality` (feasible where <= 0), `inequality_jacobian`.
    fn evaluate_all<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
        let mut state = self.lock(py);
        let x = vector(x, "x", Some(state.composed.problem.dof()))?;
        let p = &mut state.composed.problem;
        evaluate(p, &x)?;
        let out = PyDict::new(py);
        out.set_item("cost", p.cost_residual().to_vec().into_pyarray(py))?;
        out.set_item("cost_jacobian", matrix_array(py, p.cost_jacobian()))?;
        out.set_item("equality", p.equality().to_vec().into_pyarray(py))?;
        out.set_item("equality_jacobian", matrix_array(py, p.equality_jacobian()))?;
        out.set_item("inequality", p.inequality().to_vec().into_pyarray(py))?;
        out.set_item("inequality_jacobian", matrix_array(py, p.inequality_jacobian()))?;
        Ok(out)
    }

    /// Solves from `x0` (default: the config's start) with the config's solver, or with the
    /// registered solver `solver` at its defaults. The GIL is released while it runs.
    #[pyo3(signature = (x0=None, solver=None))]
    fn solve(&self, py: Python<'_>, x0: Option<&Bound<'_, PyAny>>, solver: Option<&str>) -> PyResult<SolveResult> {
        let x0 = self.start_or(&self.lock(py), x0)?;
        let mut other = match solver {
            Some(name) => Some(solver_named(name, &self.lock(py).composed)?),
            None => None,
        };
        let (result, map_error) = py.detach(|| {
            crate::task_map::take_last_error();
            let mut state = self.lock_detached();
            let ComposedProblem { problem, solver, .. } = &mut state.composed;
            let result = match other.as_mut() {
                Some(s) => s.solve(problem, &x0),
                None => solver.solve(problem, &x0),
            };
            (result, crate::task_map::take_last_error())
        });
        Ok(SolveResult::from(result).with_map_error(map_error))
    }

    /// Solves one problem per goal set (`[{task: goal}, ...]`, every set naming the same
    /// tasks) from `x0`, in parallel on `threads` threads (default: every core), the GIL
    /// released. Each thread composes its own copy with this problem's goals and weights.
    #[pyo3(signature = (goals, x0=None, threads=None))]
    fn solve_many(
        &self,
        py: Python<'_>,
        goals: &Bound<'_, PyAny>,
        x0: Option<&Bound<'_, PyAny>>,
        threads: Option<usize>,
    ) -> PyResult<Vec<SolveResult>> {
        let sets: Vec<Vec<(String, StoredGoal)>> = goals
            .try_iter()
            .map_err(|_| PyTypeError::new_err("goals must be a list of dicts {task: goal}"))?
            .enumerate()
            .map(|(i, set)| goal_set_from(&set?, i))
            .collect::<PyResult<_>>()?;
        let (x0, base_goals, rhos, tasks) = {
            let state = self.lock(py);
            let tasks: BTreeSet<String> = state.composed.problem.tasks().iter().map(|t| t.name().to_string()).collect();
            (self.start_or(&state, x0)?, state.goals.clone(), state.rhos.clone(), tasks)
        };
        if let Some(first) = sets.first() {
            let names: BTreeSet<&str> = first.iter().map(|(n, _)| n.as_str()).collect();
            for (i, set) in sets.iter().enumerate() {
                let these: BTreeSet<&str> = set.iter().map(|(n, _)| n.as_str()).collect();
                if these != names {
                    return Err(PyValueError::new_err(format!(
                        "goals[{i}] names {these:?}, goals[0] {names:?}: every set must name the same tasks"
                    )));
                }
                if let Some(unknown) = these.iter().find(|n| !tasks.contains(**n)) {
                    return Err(PyValueError::new_err(format!(
                        "goals[{i}]: no task named '{unknown}'; tasks: {tasks:?}"
                    )));
                }
            }
        }
        let threads = threads
            .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
            .clamp(1, sets.len().max(1));
        let source = self.source.clone();
        let results = py.detach(|| -> PyResult<Vec<oxotica::solvers::SolveResult>> {
            // Sets are handed out one at a time (solve times differ by orders of magnitude
            // between a target reached at once and one that exhausts its restarts).
            let next = std::sync::atomic::AtomicUsize::new(0);
            let worker = || -> PyResult<Vec<(usize, oxotica::solvers::SolveResult)>> {
                let mut composed = source.compose()?;
                for (name, goal) in &base_goals {
                    set_goal(&mut composed, name, goal)?;
                }
                for (name, rho) in &rhos {
                    composed.problem.set_rho(name, *rho).map_err(problem_error)?;
                }
                let mut out = Vec::new();
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(set) = sets.get(i) else { return Ok(out) };
                    for (name, goal) in set {
                        set_goal(&mut composed, name, goal)?;
                    }
                    let ComposedProblem { problem, solver, .. } = &mut composed;
                    out.push((i, solver.solve(problem, &x0)));
                }
            };
            std::thread::scope(|scope| {
                let handles: Vec<_> = (0..threads).map(|_| scope.spawn(worker)).collect();
                let mut all = Vec::with_capacity(sets.len());
                for handle in handles {
                    all.extend(handle.join().map_err(|_| problem_error(std::fmt::Error))??);
                }
                all.sort_by_key(|(i, _)| *i);
                Ok(all.into_iter().map(|(_, r)| r).collect())
            })
        })?;
        Ok(results.into_iter().map(SolveResult::from).collect())
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let state = self.lock(py);
        let tasks: Vec<&str> = state.composed.problem.tasks().iter().map(|t| t.name()).collect();
        format!(
            "Problem(file={:?}, dof={}, tasks={tasks:?}, solver={})",
            self.source.file,
            state.composed.problem.dof(),
            state.composed.solver_name
        )
    }

    /// Pickled by its YAML text and file (for relative paths), solver and package paths, and
    /// the goals and weights set since.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let restore = py.import("oxotica._oxotica")?.getattr("restore_problem")?;
        let state = self.lock(py);
        let goals: Vec<(String, Vec<f64>, bool)> = state
            .goals
            .iter()
            .map(|(name, goal)| match goal {
                StoredGoal::Values(v) => (name.clone(), v.clone(), false),
                StoredGoal::Pose(p) => {
                    let (t, q) = (p.translation.vector, p.rotation.coords);
                    (name.clone(), vec![t.x, t.y, t.z, q.x, q.y, q.z, q.w], true)
                }
            })
            .collect();
        let s = &self.source;
        let paths: Vec<String> = s.package_paths.iter().map(|p| p.display().to_string()).collect();
        let args = (s.text.clone(), s.file.display().to_string(), s.solver.clone(), paths, goals, state.rhos.clone())
            .into_pyobject(py)?;
        Ok((restore, args))
    }
}

/// Rebuilds a pickled [`Problem`].
#[pyfunction]
pub fn restore_problem(
    text: String,
    file: String,
    solver: Option<String>,
    package_paths: Vec<String>,
    goals: Vec<(String, Vec<f64>, bool)>,
    rhos: Vec<(String, f64)>,
) -> PyResult<Problem> {
    let source = ProblemSource {
        text,
        file: PathBuf::from(file),
        package_paths: package_paths.into_iter().map(PathBuf::from).collect(),
        solver,
    };
    let problem = Problem::from_source(source)?;
    {
        let mut state = problem.lock_detached();
        for (name, v, pose) in goals {
            let goal = if pose && v.len() == 7 {
                let rotation = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(v[6], v[3], v[4], v[5]));
                StoredGoal::Pose(Isometry3::from_parts(Translation3::new(v[0], v[1], v[2]), rotation))
            } else {
                StoredGoal::Values(v)
            };
            set_goal(&mut state.composed, &name, &goal)?;
            state.goals.push((name, goal));
        }
        for (name, rho) in rhos {
            state.composed.problem.set_rho(&name, rho).map_err(problem_error)?;
            state.rhos.push((name, rho));
        }
    }
    Ok(problem)
}

/// The outcome of a solve.
#[pyclass(module = "oxotica._oxotica", frozen, get_all)]
pub struct SolveResult {
    /// `Converged`, `IterationLimit`, `TimeLimit`, `Infeasible` or `NumericalFailure`.
    status: String,
    iterations: usize,
    /// The QP solver's own iterations (Sqp: active-set changes of its dense QP solver,
    /// or Clarabel's interior-point iterations); 0 for LevenbergMarquardt.
    qp_iterations: usize,
    /// `sum_i rho_i ||phi_i||^2` at `x`.
    cost: f64,
    /// `max(|c_eq|, max(c_in, 0))` at `x`.
    max_violation: f64,
    /// Seconds.
    setup_time: f64,
    /// Seconds.
    solve_time: f64,
    /// Why it stopped.
    reason: String,
    x_values: Vec<f64>,
}

impl From<oxotica::solvers::SolveResult> for SolveResult {
    fn from(r: oxotica::solvers::SolveResult) -> Self {
        SolveResult {
            status: format!("{:?}", r.status),
            iterations: r.iterations,
            qp_iterations: r.qp_iterations,
            cost: r.cost,
            max_violation: r.max_violation,
            setup_time: r.setup_time.as_secs_f64(),
            solve_time: r.solve_time.as_secs_f64(),
            reason: r.reason.into_owned(),
            x_values: r.x,
        }
    }
}

impl SolveResult {
    /// A Python task map's error, when one made the solve fail, joins the reason.
    fn with_map_error(mut self, error: Option<String>) -> Self {
        if let Some(error) = error
            && self.status != "Converged"
        {
            self.reason = format!("{} ({error})", self.reason);
        }
        self
    }
}

#[pymethods]
impl SolveResult {
    /// The state the solver ended in (always one it evaluated).
    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.x_values.clone().into_pyarray(py)
    }

    /// Converged with every constraint met (violation <= 1e-6).
    #[getter]
    fn success(&self) -> bool {
        self.status == "Converged" && self.max_violation <= 1e-6
    }

    fn __repr__(&self) -> String {
        format!(
            "SolveResult(status={}, iterations={}, cost={:.3e}, max_violation={:.1e}, solve_time={:.1} us, reason={:?})",
            self.status,
            self.iterations,
            self.cost,
            self.max_violation,
            self.solve_time * 1e6,
            self.reason
        )
    }
}
