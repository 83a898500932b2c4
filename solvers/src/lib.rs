//! oxotica-solvers: the solver interface ([`Problem`], [`Solver`]), its plugin registry, and
//! the two solvers: our bounded Levenberg–Marquardt and an SQP on Clarabel.

pub mod levenberg_marquardt;
pub mod problem;
pub mod solver;
pub mod sqp;

pub use problem::{EvaluationError, Problem};
pub use solver::{SolveResult, Solver, SolverPlugin, Status, Unsupported, solver_plugin, solver_plugins};

/// Call (or reference) from a binary or test to keep this crate's registrations linked.
#[inline(never)]
pub fn link() {}
