//! `oxotica._oxotica`: the Python extension (PyO3, abi3). The Pythonic surface and the type
//! stubs are in `oxotica/`; this module holds the classes and functions it re-exports:
//! [`robot::Robot`], [`problem::Problem`], [`problem::SolveResult`], the plugin registry, the
//! finite-difference suite and the experiments, and the exception hierarchy.

use pyo3::prelude::*;

mod arrays;
mod errors;
mod planner;
mod problem;
mod registry;
mod robot;
mod shaper;
mod shooting;
mod task_map;
mod trajectory;

#[pymodule]
fn _oxotica(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // The built-in task maps are linked in (they register themselves through `inventory`).
    oxotica::task_maps::link();
    errors::register(m)?;
    m.add_class::<robot::Robot>()?;
    m.add_class::<problem::Problem>()?;
    m.add_class::<problem::SolveResult>()?;
    m.add_class::<trajectory::Trajectory>()?;
    m.add_class::<trajectory::TrajectoryResult>()?;
    m.add_class::<planner::Planner>()?;
    m.add_class::<planner::Plan>()?;
    m.add_class::<shooting::Shooting>()?;
    m.add_class::<shooting::ShootingResult>()?;
    m.add_class::<shaper::InputShaper>()?;
    m.add_function(wrap_pyfunction!(robot::restore_robot, m)?)?;
    m.add_function(wrap_pyfunction!(problem::restore_problem, m)?)?;
    m.add_function(wrap_pyfunction!(registry::plugins, m)?)?;
    m.add_function(wrap_pyfunction!(registry::check_jacobians, m)?)?;
    m.add_function(wrap_pyfunction!(registry::spray_json, m)?)?;
    m.add_function(wrap_pyfunction!(registry::grasp_json, m)?)?;
    m.add_function(wrap_pyfunction!(registry::spray_loop_json, m)?)?;
    m.add_function(wrap_pyfunction!(registry::view_page, m)?)?;
    m.add_function(wrap_pyfunction!(task_map::register_task_map, m)?)?;
    m.add_function(wrap_pyfunction!(task_map::check_task_map, m)?)?;
    m.add_class::<task_map::MapContext>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
