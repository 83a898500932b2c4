//! `InputShaper`: a registered input shaper (paper eq. 3-5) from Python: the human input `h`,
//! the task value `phi` and the environment points seen so far give the control `u`.

use std::sync::Mutex;

use numpy::{IntoPyArray, PyArray1};
use oxotica::autonomy::InputShaperPlugin;
use oxotica::problems::PluginConfig;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::arrays::{rows, vector};

/// A registered input shaper (`Direct`, `Modulation`, ...) in a task space of dimension `dim`.
#[pyclass(module = "oxotica._oxotica", frozen)]
pub struct InputShaper {
    dim: usize,
    shaper: Mutex<Box<dyn oxotica::autonomy::InputShaper>>,
}

#[pymethods]
impl InputShaper {
    /// `kind`: a registered shaper's name; `params`: its parameters (as in YAML), as a dict.
    #[new]
    #[pyo3(signature = (kind, dim, params=None))]
    fn new(py: Python<'_>, kind: &str, dim: usize, params: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        if dim == 0 {
            return Err(PyValueError::new_err("dim must be at least 1"));
        }
        let mut config = PluginConfig::new(kind);
        if let Some(params) = params {
            let json: String = py.import("json")?.call_method1("dumps", (params,))?.extract()?;
            config.params = serde_json::from_str(&json).map_err(|e| PyValueError::new_err(format!("params: {e}")))?;
        }
        let (_, mut shaper) = config
            .build::<InputShaperPlugin>()
            .map_err(|e| crate::errors::ConfigError::new_err(format!("{}: {}", e.path, e.message)))?;
        shaper.reset(dim);
        Ok(InputShaper { dim, shaper: Mutex::new(shaper) })
    }

    /// Starts over: no environment points.
    fn reset(&self) {
        self.shaper.lock().unwrap_or_else(|p| p.into_inner()).reset(self.dim);
    }

    /// A history point became visible (`dim` values).
    fn observe(&self, point: &Bound<'_, PyAny>) -> PyResult<()> {
        let point = vector(point, "point", Some(self.dim))?;
        self.shaper.lock().unwrap_or_else(|p| p.into_inner()).observe(&point);
        Ok(())
    }

    /// This cycle's environment points (k x dim), replacing the last cycle's.
    fn set_current(&self, points: &Bound<'_, PyAny>) -> PyResult<()> {
        let flat: Vec<f64> = rows(points, "points", self.dim)?.into_iter().flatten().collect();
        self.shaper.lock().unwrap_or_else(|p| p.into_inner()).set_current(&flat);
        Ok(())
    }

    /// The control `u` for the human input `h` at task value `phi` (the goal is `phi + u`).
    fn shape<'py>(
        &self,
        py: Python<'py>,
        h: &Bound<'py, PyAny>,
        phi: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let h = vector(h, "h", Some(self.dim))?;
        let phi = vector(phi, "phi", Some(self.dim))?;
        let mut u = vec![0.0; self.dim];
        self.shaper.lock().unwrap_or_else(|p| p.into_inner()).shape(&h, &phi, &mut u);
        Ok(u.into_pyarray(py))
    }
}
