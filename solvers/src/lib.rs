//! oxotica-solvers: the solver interface ([`Problem`], [`Solver`]), the solver plugin kind,
//! and the two solvers: our bounded Levenberg–Marquardt and an SQP on Clarabel.
//!
//! It depends on oxotica-core alone (parameters, errors) and knows nothing of robots, task
//! maps or file formats: a [`Problem`] is residual and constraint rows with their Jacobians,
//! so `solvers/tests/` tests both solvers on analytic problems.

pub mod augmented_lagrangian;
pub mod clarabel_qp;
pub mod curvature;
pub mod ddp;
pub mod dense_qp;
pub mod levenberg_marquardt;
pub mod normal_equations;
pub mod planning;
pub mod problem;
pub mod solver;
pub mod sparse_cholesky;
pub mod sparse_qp;
pub mod sqp;
pub mod subproblem;

pub use ddp::{ShootingProblem, ShootingSolver, ShootingSolverPlugin};
pub use planning::{Plan, PlanStatus, Planner, PlannerPlugin, StateSpace};
pub use problem::{
    CscView, DenseJacobians, EvaluationError, Jacobians, MAX_DENSE_ENTRIES, MAX_DENSE_VARIABLES, MAX_SPARSE_ENTRIES,
    Problem, SparseJacobians,
};
pub use solver::{SetupError, SolveResult, Solver, SolverPlugin, Status, Unsupported};
