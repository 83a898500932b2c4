//! Task maps written in Python: a `oxotica.TaskMap` subclass registered by name composes from
//! YAML like a built-in map and runs in the same solvers; the finite-difference suite checks it.
//!
//! The protocol (see `oxotica/__init__.py`): the class takes the YAML `params` as keyword
//! arguments, lists the links it reads in `frames`, gives `dim(ctx)` (or an int `dim`), and
//! `update(ctx)` returns `(phi, J)` with `J` of shape `dim x n`; `set_goal(goal)` is optional.
//! `ctx` holds the state, the poses and Jacobians of its frames, the environment history and
//! the time step. A Python map is called with the GIL held, so it serialises parallel solves,
//! and it allocates: it is for trying ideas, not the hot path.

use std::cell::RefCell;
use std::sync::Arc;

use nalgebra::{DMatrixViewMut, Matrix6xX};
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use oxotica::model::plugin::erased_serde;
use oxotica::model::{
    EvalContext, FrameId, FrameRequest, Goal, GoalError, Kinematics, ParamError, Scene, TaskMap, TaskMapError,
    TaskMapPlugin,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::arrays::{matrix_array, pose_array};

thread_local! {
    /// The last error a Python map raised on this thread: a failed update can only write NaN
    /// (the problem then names the task), so the Python side appends this to the message.
    static LAST_ERROR: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Takes the last Python map error raised on this thread.
pub fn take_last_error() -> Option<String> {
    LAST_ERROR.with_borrow_mut(Option::take)
}

fn remember(name: &str, what: String) {
    LAST_ERROR.with_borrow_mut(|e| *e = Some(format!("task map {name}: {what}")));
}

/// What a Python map's `dim` and `update` see.
#[pyclass(module = "oxotica._oxotica", frozen)]
pub struct MapContext {
    x: Vec<f64>,
    frames: Vec<String>,
    poses: Vec<nalgebra::Isometry3<f64>>,
    jacobians: Vec<Matrix6xX<f64>>,
    history: Vec<[f64; 3]>,
    dt: f64,
}

impl MapContext {
    fn index(&self, frame: &str) -> PyResult<usize> {
        self.frames.iter().position(|f| f == frame).ok_or_else(|| {
            PyValueError::new_err(format!("frame '{frame}' is not in the map's `frames` ({})", self.frames.join(", ")))
        })
    }
}

#[pymethods]
impl MapContext {
    /// The state.
    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.x.clone().into_pyarray(py)
    }

    /// Number of controlled joints.
    #[getter]
    fn dof(&self) -> usize {
        self.x.len()
    }

    /// The 4x4 world pose of one of the map's frames.
    fn pose<'py>(&self, py: Python<'py>, frame: &str) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(pose_array(py, &self.poses[self.index(frame)?]))
    }

    /// The 6 x n Jacobian of one of the map's frames (linear; angular, world frame).
    fn jacobian<'py>(&self, py: Python<'py>, frame: &str) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(matrix_array(py, &self.jacobians[self.index(frame)?]))
    }

    /// The environment history `e_{0:t}`: k x 3 world points.
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        Array2::from_shape_fn((self.history.len(), 3), |(i, j)| self.history[i][j]).into_pyarray(py)
    }

    /// The control period, seconds.
    #[getter]
    fn dt(&self) -> f64 {
        self.dt
    }
}

/// A Python object behind the TaskMap contract.
pub struct PyTaskMap {
    name: String,
    object: Py<PyAny>,
    frames: Vec<String>,
    ids: Vec<FrameId>,
}

impl PyTaskMap {
    pub fn new(name: &str, object: Py<PyAny>) -> Self {
        PyTaskMap { name: name.to_string(), object, frames: Vec::new(), ids: Vec::new() }
    }

    fn context(&self, ctx: &EvalContext) -> MapContext {
        let kinematics = ctx.kinematics;
        MapContext {
            x: ctx.x.to_vec(),
            frames: self.frames.clone(),
            poses: self.ids.iter().map(|&id| *kinematics.world_pose(id)).collect(),
            jacobians: self
                .ids
                .iter()
                .map(|&id| {
                    let mut j = Matrix6xX::zeros(ctx.x.len());
                    kinematics.jacobian(id, &mut j);
                    j
                })
                .collect(),
            history: ctx.scene.history().points().iter().map(|p| [p.x, p.y, p.z]).collect(),
            dt: ctx.dt,
        }
    }

    fn call_update(
        &self,
        py: Python<'_>,
        ctx: &EvalContext,
        phi: &mut [f64],
        jacobian: Option<&mut DMatrixViewMut<'_, f64>>,
    ) -> PyResult<()> {
        let context = Py::new(py, self.context(ctx))?;
        let out = self.object.bind(py).call_method1("update", (context,))?;
        let (values, jac): (Bound<'_, PyAny>, Bound<'_, PyAny>) =
            out.extract().map_err(|_| PyValueError::new_err("update must return (phi, J)"))?;
        let values = crate::arrays::vector_unchecked(&values, "phi")?;
        if values.len() != phi.len() {
            return Err(PyValueError::new_err(format!("phi has {} values, dim says {}", values.len(), phi.len())));
        }
        phi.copy_from_slice(&values);
        if let Some(j) = jacobian {
            let rows = crate::arrays::rows_unchecked(&jac, "J", ctx.x.len())?;
            if rows.len() != phi.len() {
                return Err(PyValueError::new_err(format!("J has {} rows, dim says {}", rows.len(), phi.len())));
            }
            for (i, row) in rows.iter().enumerate() {
                for (k, v) in row.iter().enumerate() {
                    j[(i, k)] = *v;
                }
            }
        }
        Ok(())
    }
}

impl TaskMap for PyTaskMap {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        let frames: Vec<String> = Python::attach(|py| {
            let frames = self.object.bind(py).getattr("frames")?;
            frames.extract::<Vec<String>>()
        })
        .map_err(|e| TaskMapError::Invalid(format!("`frames` must be a list of link names: {e}")))?;
        self.ids = frames.iter().map(|f| kinematics.add_frame(FrameRequest::link(f))).collect::<Result<_, _>>()?;
        self.frames = frames;
        Ok(())
    }

    fn dim(&self, ctx: &EvalContext) -> usize {
        Python::attach(|py| -> PyResult<usize> {
            let dim = self.object.bind(py).getattr("dim")?;
            if let Ok(n) = dim.extract::<usize>() {
                return Ok(n);
            }
            dim.call1((Py::new(py, self.context(ctx))?,))?.extract::<usize>()
        })
        .unwrap_or_else(|e| {
            remember(&self.name, format!("dim: {e}"));
            0
        })
    }

    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], mut jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let result = Python::attach(|py| self.call_update(py, ctx, phi, jacobian.as_mut()));
        if let Err(e) = result {
            remember(&self.name, e.to_string());
            // The problem refuses a non-finite value and names the task.
            phi.fill(f64::NAN);
        }
    }

    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        Python::attach(|py| {
            let object = self.object.bind(py);
            if !object.hasattr("set_goal").unwrap_or(false) {
                return Err(GoalError::NoGoal);
            }
            let value = match goal {
                Goal::Values(v) => v.to_vec().into_pyarray(py).into_any(),
                Goal::Pose(p) => pose_array(py, p).into_any(),
            };
            object.call_method1("set_goal", (value,)).map(drop).map_err(|e| GoalError::Shape(e.to_string()))
        })
    }
}

/// Registers a `TaskMap` subclass under `name` (default: the class name) in the task-map
/// registry, for YAML `map:` keys, `plugins()` and `check_jacobians()` (built from `example`,
/// its keyword arguments).
#[pyfunction]
#[pyo3(signature = (cls, name=None, example=None))]
pub fn register_task_map(
    py: Python<'_>,
    cls: Py<PyAny>,
    name: Option<String>,
    example: Option<Bound<'_, PyDict>>,
) -> PyResult<String> {
    let class = cls.bind(py);
    let name = match name {
        Some(n) => n,
        None => class.getattr("__name__")?.extract()?,
    };
    let doc: Option<String> = class.getattr("__doc__")?.extract()?;
    let doc =
        doc.as_deref().and_then(|d| d.trim().lines().next()).unwrap_or("A task map written in Python.").to_string();
    let json = py.import("json")?;
    let example: String = match example {
        Some(kwargs) => json.call_method1("dumps", (kwargs,))?.extract()?,
        None => "{}".into(),
    };
    let map_name = name.clone();
    let build = move |params: &mut dyn erased_serde::Deserializer<'_>| -> Result<Box<dyn TaskMap>, ParamError> {
        // The block in any format, as JSON text for `json.loads`: the keyword arguments.
        let params: serde_json::Value =
            erased_serde::deserialize(params).map_err(|e| ParamError::at("", e.to_string()))?;
        let params = if params.is_null() { serde_json::Value::Object(Default::default()) } else { params };
        Python::attach(|py| {
            let kwargs = py
                .import("json")
                .and_then(|json_module| json_module.call_method1("loads", (params.to_string(),)))
                .and_then(|v| v.cast_into::<PyDict>().map_err(PyErr::from))
                .map_err(|_| ParamError::at("", "params must be a mapping of keyword arguments"))?;
            let object = cls.bind(py).call((), Some(&kwargs)).map_err(|e| ParamError::at("", e.to_string()))?;
            Ok(Box::new(PyTaskMap::new(&map_name, object.unbind())) as Box<dyn TaskMap>)
        })
    };
    TaskMapPlugin::register_at_run_time(&name, &doc, &example, Box::leak(Box::new(build)))
        .map_err(PyValueError::new_err)?;
    Ok(name)
}

/// The finite-difference suite on one Python map instance, on the bundled LWR (or `urdf`).
#[pyfunction]
#[pyo3(signature = (map, samples=200, seed=2024, urdf=None))]
pub fn check_task_map<'py>(
    py: Python<'py>,
    map: Py<PyAny>,
    samples: usize,
    seed: u64,
    urdf: Option<&str>,
) -> PyResult<Bound<'py, PyDict>> {
    if samples == 0 {
        return Err(PyValueError::new_err("samples must be at least 1"));
    }
    let name: String = map.bind(py).get_type().name()?.extract()?;
    let robot = match urdf {
        Some(path) => oxotica::Robot::from_urdf_file(path),
        None => oxotica::Robot::from_urdf_str(oxotica::KUKA_LWR_URDF),
    }
    .map_err(crate::errors::urdf_error)?;
    let mut wrapped = PyTaskMap::new(&name, map);
    take_last_error();
    let check = oxotica::problems::jacobian_suite::check_map(&name, &mut wrapped, Arc::new(robot), samples, seed);
    let d = crate::registry::map_check_dict(py, check)?;
    d.set_item("error", take_last_error())?;
    Ok(d)
}
