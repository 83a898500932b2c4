//! `Robot`: a URDF model with its controlled joints, and forward kinematics (pose and 6 x n
//! geometric Jacobian of any link) at one state or a batch.

use std::collections::HashMap;
use std::sync::{Arc, Mutex};

use nalgebra::Matrix6xX;
use numpy::ndarray::{Array2, Array3};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyArrayMethods, PyUntypedArrayMethods};
use oxotica::model::{FrameId, FrameRequest, Kinematics, RobotModel};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::arrays::{NpMatrix, matrix_array, pose_array, rows, vector};
use crate::errors::{kinematics_error, urdf_error};

/// What the robot was built from: enough to build it again (pickling).
#[derive(Clone)]
struct RobotSource {
    urdf: String,
    joints: Option<Vec<String>>,
    held: Vec<(String, f64)>,
}

/// Kinematics with one frame registered per link asked for, reused across calls.
struct Frames {
    kinematics: Kinematics,
    ids: HashMap<String, FrameId>,
    jacobian: Matrix6xX<f64>,
}

impl Frames {
    fn frame(&mut self, link: &str) -> PyResult<FrameId> {
        if let Some(&id) = self.ids.get(link) {
            return Ok(id);
        }
        let id = self.kinematics.add_frame(FrameRequest::link(link)).map_err(kinematics_error)?;
        self.ids.insert(link.to_string(), id);
        Ok(id)
    }

    /// Updates at `q` and gives the frame's id.
    fn at(&mut self, link: &str, q: &[f64]) -> PyResult<FrameId> {
        let id = self.frame(link)?;
        self.kinematics.update(q).map_err(kinematics_error)?;
        Ok(id)
    }
}

/// Two n x n arrays: a derivative pair.
type MatrixPair<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);
/// Forward dynamics and its derivatives: `(ddq, dddq/dq, dddq/dv, M^-1)`.
type AbaDerivatives<'py> =
    (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>);

/// A robot model from a URDF, with the joints that make up its state.
#[pyclass(module = "oxotica._oxotica", frozen)]
pub struct Robot {
    robot: Arc<oxotica::Robot>,
    source: RobotSource,
    frames: Mutex<Frames>,
    /// Built on the first dynamics call (a URDF without inertials still does kinematics).
    dynamics: Mutex<Option<oxotica::Dynamics>>,
}

impl Robot {
    fn build(source: RobotSource, origin: Option<&str>) -> PyResult<Self> {
        let model = match origin {
            Some(path) => RobotModel::from_urdf_file(path),
            None => RobotModel::from_urdf_str(&source.urdf),
        }
        .map_err(urdf_error)?;
        let mut robot = oxotica::Robot::new(model);
        if let Some(joints) = &source.joints {
            robot = robot.with_controlled_joints(joints).map_err(urdf_error)?;
        }
        for (name, value) in &source.held {
            robot = robot.with_held_value(name, *value).map_err(urdf_error)?;
        }
        let robot = Arc::new(robot);
        let frames = Frames {
            kinematics: Kinematics::new(robot.clone()),
            ids: HashMap::new(),
            jacobian: Matrix6xX::zeros(robot.dof()),
        };
        Ok(Robot { robot, source, frames: Mutex::new(frames), dynamics: Mutex::new(None) })
    }

    /// Runs `f` on the robot's dynamics, built on first use; errors become `UrdfError` (an
    /// inertial) or `ValueError` (a state).
    fn with_dynamics<T>(
        &self,
        f: impl FnOnce(&mut oxotica::Dynamics) -> Result<T, oxotica::DynamicsError>,
    ) -> PyResult<T> {
        let mut guard = self.dynamics.lock().unwrap_or_else(|p| p.into_inner());
        if guard.is_none() {
            let built = oxotica::Dynamics::new(self.robot.clone())
                .map_err(|e| crate::errors::UrdfError::new_err(e.to_string()))?;
            *guard = Some(built);
        }
        f(guard.as_mut().expect("built above")).map_err(|e| PyValueError::new_err(e.to_string()))
    }

    fn state(&self, q: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
        vector(q, "q", Some(self.robot.dof()))
    }
}

fn held_pairs(held: Option<HashMap<String, f64>>) -> Vec<(String, f64)> {
    let mut held: Vec<(String, f64)> = held.unwrap_or_default().into_iter().collect();
    held.sort_by(|a, b| a.0.cmp(&b.0));
    held
}

#[pymethods]
impl Robot {
    /// Loads a URDF file. `joints`: the controlled joints in state order (default: every
    /// movable joint in file order); `held`: values for joints left out of the state.
    #[staticmethod]
    #[pyo3(signature = (path, joints=None, held=None))]
    fn from_urdf(path: &str, joints: Option<Vec<String>>, held: Option<HashMap<String, f64>>) -> PyResult<Self> {
        let urdf = oxotica::model::files::read_text(std::path::Path::new(path))
            .map_err(|e| crate::errors::UrdfError::new_err(format!("cannot read URDF '{path}': {e}")))?;
        Self::build(RobotSource { urdf, joints, held: held_pairs(held) }, Some(path))
    }

    /// Builds the robot from URDF text.
    #[staticmethod]
    #[pyo3(signature = (text, joints=None, held=None))]
    fn from_urdf_string(text: &str, joints: Option<Vec<String>>, held: Option<HashMap<String, f64>>) -> PyResult<Self> {
        Self::build(RobotSource { urdf: text.to_string(), joints, held: held_pairs(held) }, None)
    }

    /// Number of controlled joints: the length of a state.
    #[getter]
    fn dof(&self) -> usize {
        self.robot.dof()
    }

    /// Names of the controlled joints, in state order.
    #[getter]
    fn joints(&self) -> Vec<String> {
        self.robot.controlled_joint_names().into_iter().map(String::from).collect()
    }

    /// Names of every link (each is a frame).
    #[getter]
    fn links(&self) -> Vec<String> {
        self.robot.model().links().iter().map(|l| l.name().to_string()).collect()
    }

    /// Lower and upper position limits of the state's joints (`-inf`/`inf` when unbounded).
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>) {
        let (lower, upper) = self.robot.position_limits();
        (lower.into_pyarray(py), upper.into_pyarray(py))
    }

    /// Inverse dynamics (RNEA): the torques `M(q) a + C(q, v) v + g(q)`.
    fn rnea<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        a: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (q, v, a) =
            (self.state(q)?, vector(v, "v", Some(self.robot.dof()))?, vector(a, "a", Some(self.robot.dof()))?);
        let tau = self.with_dynamics(|d| Ok(d.rnea(&q, &v, &a)?.as_slice().to_vec()))?;
        Ok(tau.into_pyarray(py))
    }

    /// The gravity torques `g(q)`.
    fn gravity<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let q = self.state(q)?;
        Ok(self.with_dynamics(|d| Ok(d.gravity_torques(&q)?.as_slice().to_vec()))?.into_pyarray(py))
    }

    /// The joint-space mass matrix `M(q)` (CRBA), n x n.
    fn crba<'py>(&self, py: Python<'py>, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.state(q)?;
        let mass = self.with_dynamics(|d| Ok(d.mass_matrix(&q)?.clone()))?;
        Ok(matrix_array(py, &mass))
    }

    /// Forward dynamics (ABA): the accelerations `M^-1 (tau - C v - g)`.
    fn aba<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let n = self.robot.dof();
        let (q, v, tau) = (self.state(q)?, vector(v, "v", Some(n))?, vector(tau, "tau", Some(n))?);
        Ok(self.with_dynamics(|d| Ok(d.aba(&q, &v, &tau)?.as_slice().to_vec()))?.into_pyarray(py))
    }

    /// `(dtau/dq, dtau/dv)` of RNEA at `(q, v, a)`, analytic.
    fn rnea_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        a: &Bound<'py, PyAny>,
    ) -> PyResult<MatrixPair<'py>> {
        let n = self.robot.dof();
        let (q, v, a) = (self.state(q)?, vector(v, "v", Some(n))?, vector(a, "a", Some(n))?);
        let (dq, dv) = self.with_dynamics(|d| {
            let r = d.rnea_derivatives(&q, &v, &a)?;
            Ok((r.dtau_dq.clone(), r.dtau_dv.clone()))
        })?;
        Ok((matrix_array(py, &dq), matrix_array(py, &dv)))
    }

    /// `(ddq, dddq/dq, dddq/dv, M^-1)` of ABA at `(q, v, tau)`, analytic.
    fn aba_derivatives<'py>(
        &self,
        py: Python<'py>,
        q: &Bound<'py, PyAny>,
        v: &Bound<'py, PyAny>,
        tau: &Bound<'py, PyAny>,
    ) -> PyResult<AbaDerivatives<'py>> {
        let n = self.robot.dof();
        let (q, v, tau) = (self.state(q)?, vector(v, "v", Some(n))?, vector(tau, "tau", Some(n))?);
        let (ddq, dq, dv, minv) = self.with_dynamics(|d| {
            let r = d.aba_derivatives(&q, &v, &tau)?;
            Ok((r.ddq.as_slice().to_vec(), r.ddq_dq.clone(), r.ddq_dv.clone(), r.minv.clone()))
        })?;
        Ok((ddq.into_pyarray(py), matrix_array(py, &dq), matrix_array(py, &dv), matrix_array(py, &minv)))
    }

    /// The 4x4 pose of link `frame` in the world at state `q`.
    fn pose<'py>(&self, py: Python<'py>, frame: &str, q: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.state(q)?;
        let mut frames = self.frames.lock().unwrap_or_else(|p| p.into_inner());
        let id = frames.at(frame, &q)?;
        Ok(pose_array(py, frames.kinematics.pose(id)))
    }

    /// The 6 x n geometric Jacobian of link `frame` at `q`: rows 0-2 linear velocity of the
    /// frame's origin, rows 3-5 angular velocity, both in world coordinates.
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        frame: &str,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Ok(self.pose_and_jacobian(py, frame, q)?.1)
    }

    /// The pose and the Jacobian of `frame` at `q`, from one kinematics update.
    fn pose_and_jacobian<'py>(
        &self,
        py: Python<'py>,
        frame: &str,
        q: &Bound<'py, PyAny>,
    ) -> PyResult<(NpMatrix<'py>, NpMatrix<'py>)> {
        let q = self.state(q)?;
        let mut guard = self.frames.lock().unwrap_or_else(|p| p.into_inner());
        let frames = &mut *guard;
        let id = frames.at(frame, &q)?;
        frames.kinematics.jacobian(id, &mut frames.jacobian);
        Ok((pose_array(py, frames.kinematics.pose(id)), matrix_array(py, &frames.jacobian)))
    }

    /// [`Robot::pose_and_jacobian`] written into the caller's float64 C-contiguous arrays
    /// `pose` (4 x 4) and `jacobian` (6 x n): no array is created (for tight loops).
    fn pose_and_jacobian_into<'py>(
        &self,
        frame: &str,
        q: &Bound<'py, PyAny>,
        pose: &Bound<'py, PyArray2<f64>>,
        jacobian: &Bound<'py, PyArray2<f64>>,
    ) -> PyResult<()> {
        let n = self.robot.dof();
        if pose.shape() != [4, 4] || jacobian.shape() != [6, n] {
            return Err(PyValueError::new_err(format!(
                "pose must be 4 x 4 and jacobian 6 x {n}, got {:?} and {:?}",
                pose.shape(),
                jacobian.shape()
            )));
        }
        let q = self.state(q)?;
        let mut guard = self.frames.lock().unwrap_or_else(|p| p.into_inner());
        let frames = &mut *guard;
        let id = frames.at(frame, &q)?;
        frames.kinematics.jacobian(id, &mut frames.jacobian);
        let m = frames.kinematics.pose(id).to_homogeneous();
        let bad = || PyValueError::new_err("pose and jacobian must be C-contiguous, writeable float64 arrays");
        let (mut pose, mut jacobian) =
            (pose.try_readwrite().map_err(|_| bad())?, jacobian.try_readwrite().map_err(|_| bad())?);
        let (p, j) = (pose.as_slice_mut().map_err(|_| bad())?, jacobian.as_slice_mut().map_err(|_| bad())?);
        for r in 0..4 {
            for c in 0..4 {
                p[r * 4 + c] = m[(r, c)];
            }
        }
        for r in 0..6 {
            for c in 0..n {
                j[r * n + c] = frames.jacobian[(r, c)];
            }
        }
        Ok(())
    }

    /// Poses of `frame` at every row of `qs` (k x n): a k x 4 x 4 array.
    fn poses<'py>(&self, py: Python<'py>, frame: &str, qs: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let states = rows(qs, "qs", self.robot.dof())?;
        let mut frames = self.frames.lock().unwrap_or_else(|p| p.into_inner());
        let mut out = Array3::zeros((states.len(), 4, 4));
        for (k, q) in states.iter().enumerate() {
            let id = frames.at(frame, q)?;
            let m = frames.kinematics.pose(id).to_homogeneous();
            for ((i, j), v) in out.slice_mut(numpy::ndarray::s![k, .., ..]).indexed_iter_mut() {
                *v = m[(i, j)];
            }
        }
        Ok(out.into_pyarray(py))
    }

    /// Jacobians of `frame` at every row of `qs` (k x n): a k x 6 x n array.
    fn jacobians<'py>(
        &self,
        py: Python<'py>,
        frame: &str,
        qs: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let n = self.robot.dof();
        let states = rows(qs, "qs", n)?;
        let mut guard = self.frames.lock().unwrap_or_else(|p| p.into_inner());
        let frames = &mut *guard;
        let mut out = Array3::zeros((states.len(), 6, n));
        for (k, q) in states.iter().enumerate() {
            let id = frames.at(frame, q)?;
            frames.kinematics.jacobian(id, &mut frames.jacobian);
            for ((i, j), v) in out.slice_mut(numpy::ndarray::s![k, .., ..]).indexed_iter_mut() {
                *v = frames.jacobian[(i, j)];
            }
        }
        Ok(out.into_pyarray(py))
    }

    /// Random states within the limits (unbounded joints in [-pi, pi]), `count` x n.
    #[pyo3(signature = (count, seed=0))]
    fn random_states<'py>(&self, py: Python<'py>, count: usize, seed: u64) -> Bound<'py, PyArray2<f64>> {
        // A small, fixed generator (SplitMix64): reproducible across platforms and versions.
        let mut state = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut next = || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        };
        let n = self.robot.dof();
        let mut out = Array2::zeros((count, n));
        for k in 0..count {
            let unit: Vec<f64> = (0..n).map(|_| next()).collect();
            for (j, v) in self.robot.state_from_unit_cube(&unit).into_iter().enumerate() {
                out[(k, j)] = v;
            }
        }
        out.into_pyarray(py)
    }

    fn __repr__(&self) -> String {
        format!("Robot(dof={}, joints={:?})", self.robot.dof(), self.robot.controlled_joint_names())
    }

    /// Pickled by its URDF text, controlled joints and held values.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let restore = py.import("oxotica._oxotica")?.getattr("restore_robot")?;
        let s = &self.source;
        let held: HashMap<String, f64> = s.held.iter().cloned().collect();
        let args = (s.urdf.clone(), s.joints.clone(), held).into_pyobject(py)?;
        Ok((restore, args))
    }
}

/// Rebuilds a pickled [`Robot`].
#[pyfunction]
#[pyo3(signature = (urdf, joints, held))]
pub fn restore_robot(urdf: &str, joints: Option<Vec<String>>, held: HashMap<String, f64>) -> PyResult<Robot> {
    Robot::from_urdf_string(urdf, joints, Some(held))
}
