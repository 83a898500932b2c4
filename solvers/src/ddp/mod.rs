//! Optimal control by differential dynamic programming: the [`ShootingProblem`] interface
//! (Crocoddyl's action models: a state transition and a cost per node, with their
//! derivatives) and the feasibility-driven DDP solver [`Fddp`], with control limits by a
//! projected-Newton box QP in the backward pass (Box-FDDP).
//!
//! A shooting problem has `T` running nodes `x_{t+1} = f_t(x_t, u_t)`, cost `l_t(x_t, u_t)`,
//! and a terminal cost `l_T(x_T)`; states are vectors (`x (+) dx = x + dx`).

mod box_qp;
mod fddp;

use nalgebra::{DMatrix, DVector};

pub use fddp::{Fddp, FddpSettings, ShootingResult, ShootingSummary};

use oxotica_core::{FromParams, ParamError, inventory};

/// What a node's evaluation could not do (a state with no finite dynamics, say).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("node {node}: {message}")]
pub struct NodeError {
    pub node: usize,
    /// Borrowed where the solver itself refuses a trial (a rollout that diverged): a line
    /// search meets those in its iterations, which allocate nothing.
    pub message: std::borrow::Cow<'static, str>,
}

/// A node's transition and cost with their derivatives (`Fx = df/dx`, `Lxu = d2l/dxdu`, ...).
/// The terminal node leaves the control blocks empty.
#[derive(Debug, Clone)]
pub struct NodeDerivatives {
    pub next: DVector<f64>,
    pub cost: f64,
    pub fx: DMatrix<f64>,
    pub fu: DMatrix<f64>,
    pub lx: DVector<f64>,
    pub lu: DVector<f64>,
    pub lxx: DMatrix<f64>,
    pub lxu: DMatrix<f64>,
    pub luu: DMatrix<f64>,
}

impl NodeDerivatives {
    /// Zeroed blocks for a node with `nx` states and `nu` controls.
    pub fn new(nx: usize, nu: usize) -> Self {
        NodeDerivatives {
            next: DVector::zeros(nx),
            cost: 0.0,
            fx: DMatrix::zeros(nx, nx),
            fu: DMatrix::zeros(nx, nu),
            lx: DVector::zeros(nx),
            lu: DVector::zeros(nu),
            lxx: DMatrix::zeros(nx, nx),
            lxu: DMatrix::zeros(nx, nu),
            luu: DMatrix::zeros(nu, nu),
        }
    }
}

/// A discrete-time optimal control problem over `T` running nodes and a terminal one.
pub trait ShootingProblem {
    /// `T`: the running nodes (controls).
    fn horizon(&self) -> usize;
    fn state_dim(&self) -> usize;
    fn control_dim(&self) -> usize;
    /// `x_0`, the state the first node starts from.
    fn initial_state(&self) -> &[f64];
    /// Control limits `(lower, upper)`, if the problem has them.
    fn control_bounds(&self) -> Option<(&[f64], &[f64])>;
    /// Node `t`'s transition into `next` and its cost.
    fn running(&mut self, t: usize, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<f64, NodeError>;
    /// Node `t`'s transition, cost and their derivatives.
    fn running_derivatives(&mut self, t: usize, x: &[f64], u: &[f64], d: &mut NodeDerivatives)
    -> Result<(), NodeError>;
    /// The terminal cost.
    fn terminal(&mut self, x: &[f64]) -> Result<f64, NodeError>;
    /// The terminal cost and its derivatives (`lx`, `lxx`, `cost`).
    fn terminal_derivatives(&mut self, x: &[f64], d: &mut NodeDerivatives) -> Result<(), NodeError>;
}

/// A solver of shooting problems.
pub trait ShootingSolver: Send {
    fn name(&self) -> &'static str;
    /// Solves from the initial guess (`xs`: up to `T + 1` states, `us`: up to `T` controls;
    /// the rest `x_0` held and zero controls); `feasible` says `xs` is `us`'s rollout.
    fn solve(
        &mut self,
        problem: &mut dyn ShootingProblem,
        xs: &[Vec<f64>],
        us: &[Vec<f64>],
        feasible: bool,
    ) -> ShootingResult;
    /// A receding horizon's next cycle: the kept trajectory shifted one node earlier, then at
    /// most `iterations` iterations from it and the problem's (new) `x_0`; nothing allocated.
    fn solve_shifted(&mut self, problem: &mut dyn ShootingProblem, iterations: usize) -> ShootingSummary;
    /// The kept trajectory: states (`T + 1`) and controls (`T`) of the last solve.
    fn kept(&self) -> (&[DVector<f64>], &[DVector<f64>]);
}

oxotica_core::plugin_kind! {
    /// A registered solver of shooting problems (its example parameters are its settings' defaults).
    pub struct ShootingSolverPlugin for dyn ShootingSolver, kind "shooting solver"
}

impl FromParams for Fddp {
    type Params = FddpSettings;
    fn from_params(params: FddpSettings) -> Result<Self, ParamError> {
        check_settings(&params)?;
        Ok(Fddp::new(params))
    }
}

/// Box-FDDP: [`Fddp`] keeping the problem's control limits.
pub struct BoxFddp(pub Fddp);

impl FromParams for BoxFddp {
    type Params = FddpSettings;
    fn from_params(params: FddpSettings) -> Result<Self, ParamError> {
        check_settings(&params)?;
        Ok(BoxFddp(Fddp::with_box_limits(params)))
    }
}

fn check_settings(s: &FddpSettings) -> Result<(), ParamError> {
    let positive = |key: &str, v: f64| {
        if v.is_finite() && v > 0.0 { Ok(()) } else { Err(ParamError::at(key, format!("must be positive, got {v}"))) }
    };
    positive("stop_tolerance", s.stop_tolerance)?;
    positive("regularization_initial", s.regularization_initial)?;
    positive("regularization_min", s.regularization_min)?;
    positive("regularization_max", s.regularization_max)?;
    if !(s.regularization_factor.is_finite() && s.regularization_factor > 1.0) {
        return Err(ParamError::at("regularization_factor", format!("must be > 1, got {}", s.regularization_factor)));
    }
    if s.regularization_min > s.regularization_max {
        return Err(ParamError::at("regularization_min", "must not exceed regularization_max"));
    }
    if let Some(t) = s.time_limit {
        positive("time_limit", t)?;
    }
    Ok(())
}

impl ShootingSolver for Fddp {
    fn name(&self) -> &'static str {
        "FDDP"
    }
    fn solve(
        &mut self,
        problem: &mut dyn ShootingProblem,
        xs: &[Vec<f64>],
        us: &[Vec<f64>],
        feasible: bool,
    ) -> ShootingResult {
        Fddp::solve(self, problem, xs, us, feasible)
    }
    fn solve_shifted(&mut self, problem: &mut dyn ShootingProblem, iterations: usize) -> ShootingSummary {
        Fddp::solve_shifted(self, problem, iterations)
    }
    fn kept(&self) -> (&[DVector<f64>], &[DVector<f64>]) {
        (self.xs(), self.us())
    }
}

impl ShootingSolver for BoxFddp {
    fn name(&self) -> &'static str {
        "BoxFDDP"
    }
    fn solve(
        &mut self,
        problem: &mut dyn ShootingProblem,
        xs: &[Vec<f64>],
        us: &[Vec<f64>],
        feasible: bool,
    ) -> ShootingResult {
        self.0.solve(problem, xs, us, feasible)
    }
    fn solve_shifted(&mut self, problem: &mut dyn ShootingProblem, iterations: usize) -> ShootingSummary {
        self.0.solve_shifted(problem, iterations)
    }
    fn kept(&self) -> (&[DVector<f64>], &[DVector<f64>]) {
        (self.0.xs(), self.0.us())
    }
}

inventory::submit! { ShootingSolverPlugin::with_defaults::<Fddp>("FDDP", "Feasibility-driven DDP (Mastalli et al. 2020): multiple shooting whose gaps close as it goes; control limits not enforced.") }
inventory::submit! { ShootingSolverPlugin::with_defaults::<BoxFddp>("BoxFDDP", "FDDP with the control limits kept by a projected-Newton box QP in the backward pass (Box-FDDP).") }
