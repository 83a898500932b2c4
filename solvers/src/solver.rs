//! The solver interface, its result, and the solver plugin registry.

use std::borrow::Cow;
use std::time::Duration;

use serde::Serialize;

use crate::problem::{MAX_DENSE_VARIABLES, Problem};

/// How a solve ended. A solver that did not converge still returns its best state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Status {
    Converged,
    IterationLimit,
    TimeLimit,
    /// The constraints could not be satisfied (the QP subproblem was infeasible).
    Infeasible,
    /// A linear solve or an evaluation failed; the state is the last good one.
    NumericalFailure,
}

/// The outcome of one solve.
#[derive(Debug, Clone, Serialize)]
pub struct SolveResult {
    pub x: Vec<f64>,
    pub status: Status,
    pub iterations: usize,
    /// The QP solver's own iterations summed over the solve (the dense solver's active-set
    /// changes, Clarabel's interior-point iterations); 0 for a solver without QPs.
    pub qp_iterations: usize,
    /// `sum_i rho_i ||phi_i||^2` at `x`.
    pub cost: f64,
    /// `max(|c_eq|, max(c_in, 0))` at `x`.
    pub max_violation: f64,
    /// Solver set-up: sizing buffers, building the QP structure.
    #[serde(serialize_with = "seconds")]
    pub setup_time: Duration,
    /// The iterations.
    #[serde(serialize_with = "seconds")]
    pub solve_time: Duration,
    /// Why it stopped: the criterion met ("step below step_tolerance") or what failed (the
    /// evaluation error, Clarabel's set-up error). Static text on the normal paths: no allocation.
    pub reason: Cow<'static, str>,
}

fn seconds<S: serde::Serializer>(d: &Duration, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_f64(d.as_secs_f64())
}

/// A problem a solver cannot take, with the solver that can.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("solver {solver} cannot solve this problem: {why}")]
pub struct Unsupported {
    pub solver: &'static str,
    pub why: String,
}

/// Refuses a dense problem with more joints than the dense systems take
/// ([`MAX_DENSE_VARIABLES`]); sparse problems have no dense system.
pub fn check_dense_size(solver: &'static str, problem: &dyn Problem) -> Result<(), Unsupported> {
    let n = problem.dof();
    if n > MAX_DENSE_VARIABLES && problem.sparse_jacobians().is_none() {
        return Err(Unsupported {
            solver,
            why: format!("it controls {n} joints; the dense solvers take at most {MAX_DENSE_VARIABLES}"),
        });
    }
    Ok(())
}

pub trait Solver: Send {
    /// The registered name.
    fn name(&self) -> &'static str;
    /// Refuses problems outside what the solver handles (before any iteration).
    fn supports(&self, problem: &dyn Problem) -> Result<(), Unsupported>;
    /// Solves from `x0` (clamped into the bounds first).
    fn solve(&mut self, problem: &mut dyn Problem, x0: &[f64]) -> SolveResult;
}

oxotica_core::plugin_kind! {
    /// A registered solver plugin (its example parameters are its settings' defaults).
    pub struct SolverPlugin for dyn Solver, kind "solver"
}

/// The instant `budget` seconds after `start`; `None` (no deadline) when there is no budget
/// or it lies beyond what the clock can represent.
pub fn deadline_after(start: std::time::Instant, budget: Option<f64>) -> Option<std::time::Instant> {
    start.checked_add(Duration::try_from_secs_f64(budget?).ok()?)
}

/// Projects `x` onto `[lower, upper]`.
pub fn clamp_into(x: &mut [f64], lower: &[f64], upper: &[f64]) {
    for ((v, &lo), &hi) in x.iter_mut().zip(lower).zip(upper) {
        *v = v.clamp(lo, hi);
    }
}

/// A uniformly random state within the bounds, for restarts; unbounded variables are drawn
/// within `center +- pi`.
pub fn random_state_within(
    rng: &mut rand::rngs::StdRng,
    lower: &[f64],
    upper: &[f64],
    center: &[f64],
    out: &mut [f64],
) {
    use rand::RngExt;
    for i in 0..out.len() {
        let lo = if lower[i].is_finite() { lower[i] } else { center[i] - std::f64::consts::PI };
        let hi = if upper[i].is_finite() { upper[i] } else { center[i] + std::f64::consts::PI };
        out[i] = lo + rng.random::<f64>() * (hi - lo);
    }
}

/// A restart for a run that ended at `x`: every full-turn variable (`Problem::full_turns`) at a
/// bound that `stuck` says it was pushed against, carried round to the same angle at the other
/// bound, the rest as `x` (into `out`). False, `out` untouched, when there is none to carry.
pub(crate) fn carry_full_turns(
    turns: &[bool],
    x: &[f64],
    (lower, upper): (&[f64], &[f64]),
    stuck: impl Fn(usize) -> bool,
    out: &mut [f64],
) -> bool {
    use std::f64::consts::TAU;
    let at_bound = |i: usize| turns[i] && (x[i] >= upper[i] || x[i] <= lower[i]) && stuck(i);
    if !(0..turns.len().min(x.len())).any(at_bound) {
        return false;
    }
    for i in 0..out.len() {
        out[i] = match (i < turns.len() && at_bound(i), x[i] >= upper[i]) {
            (true, true) => (x[i] - TAU).max(lower[i]),
            (true, false) => (x[i] + TAU).min(upper[i]),
            (false, _) => x[i],
        };
    }
    true
}

/// The most random restarts a solver takes: each may run to its iteration limit, so a count
/// beyond this (without a time budget) would not end in any useful time.
pub const MAX_RESTARTS: usize = 10_000;

/// A solver's `restarts`: at most [`MAX_RESTARTS`].
pub(crate) fn check_restarts(restarts: usize) -> Result<(), oxotica_core::ParamError> {
    if restarts > MAX_RESTARTS {
        let why = format!("{restarts}: at most {MAX_RESTARTS} (bound the search with time_budget instead)");
        return Err(oxotica_core::ParamError::at("restarts", why));
    }
    Ok(())
}

/// Why a solver could not set itself up for a problem (reported as a `NumericalFailure` with
/// this as its reason: the problem was fine, its factorisations or QP could not be built).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SetupError {
    /// The Clarabel QP of a problem's size and pattern.
    #[error("Clarabel's QP set-up failed: {0}")]
    Clarabel(String),
    /// The symbolic factorisation of `J^T J` (LM's normal equations, the SQP's sparse Hessian).
    #[error("the normal equations' set-up failed: {0}")]
    NormalEquations(String),
    /// Our sparse interior point's pattern and factorisation.
    #[error("the interior point's set-up failed: {0}")]
    InteriorPoint(String),
}
