//! The exception hierarchy: `OxoticaError` and one subclass per kind of failure, each carrying
//! the same message as the command line (file, YAML path or joint, what was expected).

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(_oxotica, OxoticaError, PyException, "Base class of every oxotica error.");
create_exception!(_oxotica, ConfigError, OxoticaError, "A problem or scenario file is invalid (file: key: what).");
create_exception!(_oxotica, UrdfError, OxoticaError, "A URDF cannot be read or is invalid.");
create_exception!(_oxotica, KinematicsError, OxoticaError, "An unknown frame or a bad state.");
create_exception!(
    _oxotica,
    ProblemError,
    OxoticaError,
    "An unknown task, a bad goal or weight, or an unevaluable state."
);
create_exception!(_oxotica, ExperimentError, OxoticaError, "An experiment could not run.");

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("OxoticaError", py.get_type::<OxoticaError>())?;
    m.add("ConfigError", py.get_type::<ConfigError>())?;
    m.add("UrdfError", py.get_type::<UrdfError>())?;
    m.add("KinematicsError", py.get_type::<KinematicsError>())?;
    m.add("ProblemError", py.get_type::<ProblemError>())?;
    m.add("ExperimentError", py.get_type::<ExperimentError>())?;
    Ok(())
}

pub use oxotica::model::error::chain_text;

pub fn config_error(e: oxotica::problems::ConfigError) -> PyErr {
    ConfigError::new_err(e.to_string())
}

pub fn urdf_error(e: oxotica::model::ModelError) -> PyErr {
    UrdfError::new_err(chain_text(&e))
}

pub fn kinematics_error(e: oxotica::model::KinematicsError) -> PyErr {
    KinematicsError::new_err(e.to_string())
}

pub fn problem_error(e: impl std::error::Error + 'static) -> PyErr {
    ProblemError::new_err(chain_text(&e))
}
