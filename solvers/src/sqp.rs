//! ClarabelSqp: sequential quadratic programming, each subproblem solved by our dense
//! active-set QP solver (small problems) or by Clarabel (large ones).
//!
//! At `x`, with the weighted residual `r`, `J = dr/dx`, and the constraint rows `c_eq`, `c_in`
//! with their Jacobians, the step `d` solves the QP
//! ```text
//! min 1/2 d^T (J^T J + C + lambda I) d + (J^T r)^T d
//! s.t. J_eq d = -c_eq,  J_in d <= -c_in,
//!      max(lower - x, -D) <= d <= min(upper - x, D)   (bounds and the trust region D)
//! ```
//! `C` is the constraints' curvature when modelled (`hessian`, see [`crate::curvature`]; none
//! by default: Gauss–Newton). The damping `lambda` is adapted as in Levenberg–Marquardt, from
//! the ratio of the merit's actual to predicted decrease (a third after a good full step,
//! doubled after a poor or cut one). The step is accepted by a backtracking line search on the
//! l1 merit `1/2 |r|^2 + nu (|c_eq|_1 + |max(c_in, 0)|_1)`, with `nu` kept above the QP's
//! constraint multipliers; when the full step is rejected and made the constraints worse (their
//! curvature along `d`: the Maratos effect), a second-order correction is tried first: the QP
//! once more with `c(x + d) - J d` in place of `c(x)`. The trust region grows after full steps
//! that reach it and shrinks after cut steps. Stops on a step below `step_tolerance` with the
//! constraints satisfied to `feasibility_tolerance` (or a feasible step that lowers the merit by
//! less than `relative_decrease_tolerance`), the iteration limit or the time budget; an
//! infeasible QP at the largest trust region ends as `Infeasible`.
//!
//! The QP solver (`qp_solver`): up to [`DENSE_QP_MAX_VARIABLES`] joints our Goldfarb–Idnani
//! dual active-set method ([`crate::dense_qp`]), exact, warm-started from the previous QP's
//! active set (from one iteration to the next and from one solve, a control cycle, to the
//! next), allocation-free, its work growing with the rows that become active; beyond, Clarabel,
//! its pattern built once per size and updated in place. The last QP's multipliers are kept
//! between solves too (the curvature model of a cycle's first QP uses them).
//!
//! `max_qp_inequalities` screens inequality rows: when there are more, the QP takes only the
//! rows closest to active (largest `c_in`), and with the dense solver every violated row
//! beyond that; the merit function and the final check keep them all, so a row left out that
//! the step would violate is caught and enters the next QP.

use std::borrow::Cow;
use std::time::{Duration, Instant};

use nalgebra::{DMatrix, DVector};
use oxotica_core::params::{non_negative, positive};
use oxotica_core::{FromParams, ParamError};
use rand::SeedableRng;
use rand::rngs::StdRng;
use serde::{Deserialize, Serialize};

use crate::clarabel_qp::{ClarabelLinearSolver, ClarabelOptions, ClarabelQp};
use crate::curvature::{HessianChoice, QuasiNewton};
use crate::dense_qp::{DenseQp, cholesky_lower};
use crate::levenberg_marquardt::{LevenbergMarquardt, LevenbergMarquardtSettings};
use crate::normal_equations::SparseNormal;
use crate::problem::{Jacobians, Problem, SparseJacobians};
use crate::solver::{
    SolveResult, Solver, SolverPlugin, Status, Unsupported, check_dense_size, clamp_into, deadline_after,
    random_state_within,
};
use crate::sparse_qp::SparseIpQp;
use crate::subproblem::{QpBackend, QpMatrices, QpOutcome, Subproblem};

/// Settings, with the defaults used when a key is absent.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct ClarabelSqpSettings {
    pub max_iterations: usize,
    /// Wall-clock budget of one solve, seconds (none by default).
    pub time_budget: Option<f64>,
    /// Converged when the step's largest entry is below this ...
    pub step_tolerance: f64,
    /// ... and no constraint is violated by more than this.
    pub feasibility_tolerance: f64,
    /// Converged also when the cost is below this with the constraints satisfied ...
    pub cost_tolerance: f64,
    /// ... or when an accepted step lowers the merit by less than this fraction.
    pub relative_decrease_tolerance: f64,
    pub initial_trust_radius: f64,
    pub max_trust_radius: f64,
    /// Initial damping `lambda`, relative to the largest diagonal entry of `J^T J`.
    pub initial_damping: f64,
    /// At most this many inequality rows enter each QP (the ones closest to active, and with
    /// the dense QP solver every violated one); all rows when absent.
    pub max_qp_inequalities: Option<usize>,
    /// The QP Hessian: `gauss_newton` (`J^T J`), `constraints` (plus the task maps' analytic
    /// constraint curvature) or `damped_bfgs` (plus Powell's damped BFGS model of it); see
    /// [`crate::curvature`].
    pub hessian: HessianChoice,
    /// When a full step is rejected and made the constraints worse, solve the QP once more with
    /// the constraint values at its end (a second-order correction) before cutting the step.
    pub second_order_correction: bool,
    /// The QP solver: `auto` (the dense active-set solver up to 64 joints, Clarabel beyond),
    /// `dense` or `clarabel`.
    pub qp_solver: QpSolverChoice,
    /// The dense solver starts from the previous QP's active set, our sparse interior point
    /// from its multipliers.
    pub qp_warm_start: bool,
    /// Clarabel's interior-point iterations per QP.
    pub qp_max_iterations: u32,
    /// Clarabel's KKT factorisation: `qdldl` (its default) or `faer`.
    pub qp_linear_solver: ClarabelLinearSolver,
    /// Random restarts after a solve that does not converge feasibly to a cost below
    /// `restart_above`, within the time budget (seeded).
    pub restarts: usize,
    pub restart_above: f64,
    pub seed: u64,
    /// Solve the cost alone first (LevenbergMarquardt, same restarts, budget and seed); when its
    /// answer already satisfies every constraint it is the constrained optimum too, and no QP is
    /// solved. Otherwise the SQP starts from it. Pays off when few constraints are active at the
    /// solution (AvoidLookAtSphere rows far from the target, say).
    pub relaxed_start: bool,
    /// The relaxed solve's `relative_decrease_tolerance` (LevenbergMarquardt's default): a
    /// start for the SQP needs no precise optimum (a trajectory's tail of tiny LM steps).
    pub relaxed_tolerance: f64,
}

impl Default for ClarabelSqpSettings {
    fn default() -> Self {
        ClarabelSqpSettings {
            max_iterations: 50,
            time_budget: None,
            step_tolerance: 1e-8,
            feasibility_tolerance: 1e-6,
            cost_tolerance: 1e-20,
            relative_decrease_tolerance: 1e-10,
            initial_trust_radius: 0.5,
            max_trust_radius: 2.0,
            initial_damping: 1e-3,
            max_qp_inequalities: None,
            qp_solver: QpSolverChoice::Auto,
            qp_warm_start: true,
            hessian: HessianChoice::GaussNewton,
            second_order_correction: true,
            qp_max_iterations: 50,
            qp_linear_solver: ClarabelLinearSolver::Qdldl,
            restarts: 0,
            restart_above: 1e-10,
            seed: 0,
            relaxed_start: false,
            relaxed_tolerance: LevenbergMarquardtSettings::default().relative_decrease_tolerance,
        }
    }
}

pub struct ClarabelSqp {
    settings: ClarabelSqpSettings,
    qp: Option<Workspace>,
    rng: StdRng,
    /// The cost-only solver of `relaxed_start`.
    relaxed_solver: Option<LevenbergMarquardt>,
}

impl FromParams for ClarabelSqp {
    type Params = ClarabelSqpSettings;
    fn from_params(settings: ClarabelSqpSettings) -> Result<Self, ParamError> {
        positive("step_tolerance", settings.step_tolerance)?;
        positive("feasibility_tolerance", settings.feasibility_tolerance)?;
        positive("initial_trust_radius", settings.initial_trust_radius)?;
        positive("max_trust_radius", settings.max_trust_radius)?;
        positive("initial_damping", settings.initial_damping)?;
        non_negative("relaxed_tolerance", settings.relaxed_tolerance)?;
        if let Some(t) = settings.time_budget {
            positive("time_budget", t)?;
        }
        if settings.max_qp_inequalities == Some(0) {
            return Err(ParamError::at("max_qp_inequalities", "must be at least 1 (or absent for all rows)"));
        }
        Ok(ClarabelSqp::new(settings))
    }
}

impl ClarabelSqp {
    pub fn new(settings: ClarabelSqpSettings) -> Self {
        ClarabelSqp { rng: StdRng::seed_from_u64(settings.seed), settings, qp: None, relaxed_solver: None }
    }
}

/// The largest problem (joints) whose QPs `qp_solver: auto` gives the dense solver.
pub const DENSE_QP_MAX_VARIABLES: usize = 64;

/// Which QP solver takes the subproblems.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum QpSolverChoice {
    /// The dense active-set solver up to [`DENSE_QP_MAX_VARIABLES`] joints, Clarabel beyond;
    /// for a sparse problem without equality rows, our sparse interior point.
    Auto,
    Dense,
    Clarabel,
    /// Our primal-dual interior point on the banded normal equations (sparse problems without
    /// equality rows; [`crate::sparse_qp`]).
    InteriorPoint,
}

/// The SQP's buffers and QP solver, for one problem size (the dense solver's also follow a
/// changing number of inequality rows in place).
struct Workspace {
    n: usize,
    equalities: usize,
    /// Inequality rows the QP holds (all, or the screening cap) ...
    qp_inequalities: usize,
    /// ... and the last QP's count (the dense solver adds the violated rows beyond the cap).
    qp_rows: usize,
    /// Inequality rows of the problem.
    inequalities: usize,
    backend: QpBackend,
    /// `J^T J` of the cost.
    gauss_newton: DMatrix<f64>,
    quasi_newton: QuasiNewton,
    /// Cholesky scratch for the positive-definiteness check.
    factor: DMatrix<f64>,
    /// The QP's Hessian: `J^T J`, the constraints' curvature when modelled, the damping.
    hessian: DMatrix<f64>,
    gradient: DVector<f64>,
    /// Problem rows in the QP's inequality block, closest to active first.
    selected: Vec<usize>,
    /// Bounds on the step: the state bounds and the trust region.
    step_lower: Vec<f64>,
    step_upper: Vec<f64>,
    /// The last QP's multipliers (equalities, then every inequality row), kept from one solve to
    /// the next: the first QP of a control cycle gets the curvature of the last one's answer.
    multipliers: Vec<f64>,
    x: Vec<f64>,
    trial: Vec<f64>,
    step: Vec<f64>,
    /// The accepted step (after the line search and the bounds).
    step_taken: Vec<f64>,
    /// The QP solver's iterations in this solve.
    qp_iterations: usize,
    /// The second-order correction's constraint values `c(x + d) - J d`, and its step.
    corrected_equality: Vec<f64>,
    corrected_inequality: Vec<f64>,
    correction: Vec<f64>,
    saved_equality_jacobian: DMatrix<f64>,
    saved_inequality_jacobian: DMatrix<f64>,
    /// A sparse problem's pieces (then the dense matrices above stay empty).
    sparse: Option<SparseAlgebra>,
}

/// The QP of a sparse problem (a trajectory): `J^T J` assembled in its fixed pattern, the QP's
/// Hessian values in it, the constraint Jacobians' values saved for a correction. Its QPs go to
/// Clarabel, every inequality row in each, Gauss–Newton's Hessian.
struct SparseAlgebra {
    normal: SparseNormal,
    hessian: Vec<f64>,
    saved_equality: Vec<f64>,
    saved_inequality: Vec<f64>,
    /// `J d`, for the model's curvature `|J d|^2`.
    linearised: Vec<f64>,
    /// The constraint Jacobians' sizes and entry counts the QP was built for.
    constraint_shape: [usize; 4],
    /// `|J_i|_1` of each inequality row: how far its linearisation moves per unit step.
    row_reach: Vec<f64>,
    /// The step length the screening allows for: twice the last accepted step, at most the
    /// trust region.
    reach: f64,
    /// The screened rows, from which our interior point draws its working set; whether a QP
    /// of this solve has moved the rows yet (`SparseIpQp::moved`).
    screened: Vec<usize>,
    moved_yet: bool,
    options: ClarabelOptions,
}

fn clarabel_options(s: &ClarabelSqpSettings) -> ClarabelOptions {
    ClarabelOptions { max_iter: s.qp_max_iterations, linear_solver: s.qp_linear_solver }
}

/// Rows and entries of the equality and inequality Jacobians.
fn constraint_shape(jacobians: &SparseJacobians) -> [usize; 4] {
    let (eq, ineq) = (jacobians.equality, jacobians.inequality);
    [eq.rows, eq.row_indices.len(), ineq.rows, ineq.row_indices.len()]
}

impl Workspace {
    fn new(
        n: usize,
        (equalities, inequalities, qp_inequalities): (usize, usize, usize),
        s: &ClarabelSqpSettings,
        problem: &dyn Problem,
    ) -> Result<Self, String> {
        if let Some(jacobians) = problem.sparse_jacobians() {
            return Self::sparse(n, &jacobians, s);
        }
        let dense = match s.qp_solver {
            QpSolverChoice::Auto => n <= DENSE_QP_MAX_VARIABLES,
            QpSolverChoice::Dense => true,
            // (`supports` refuses the interior point for dense problems.)
            QpSolverChoice::Clarabel | QpSolverChoice::InteriorPoint => false,
        };
        let backend = if dense {
            let mut qp = DenseQp::new(n);
            qp.resize(n, equalities, qp_inequalities);
            qp.warm_start = s.qp_warm_start;
            QpBackend::Dense(Box::new(qp))
        } else {
            QpBackend::Clarabel(Box::new(ClarabelQp::new(n, equalities, qp_inequalities, clarabel_options(s))?))
        };
        Ok(Workspace::with(
            n,
            (equalities, inequalities, qp_inequalities),
            backend,
            QuasiNewton::new(n, s.hessian),
            None,
        ))
    }

    /// The buffers of `n` variables and these rows around a QP solver; the dense matrices
    /// `n x n` unless the problem is sparse (`sparse` given: then they stay empty).
    fn with(
        n: usize,
        (equalities, inequalities, qp_inequalities): (usize, usize, usize),
        backend: QpBackend,
        quasi_newton: QuasiNewton,
        sparse: Option<SparseAlgebra>,
    ) -> Self {
        let dense = if sparse.is_some() { 0 } else { n };
        Workspace {
            n,
            equalities,
            qp_inequalities,
            qp_rows: qp_inequalities,
            inequalities,
            backend,
            gauss_newton: DMatrix::zeros(dense, dense),
            quasi_newton,
            factor: DMatrix::zeros(dense, dense),
            hessian: DMatrix::zeros(dense, dense),
            gradient: DVector::zeros(n),
            selected: (0..inequalities).collect(),
            step_lower: vec![0.0; n],
            step_upper: vec![0.0; n],
            multipliers: vec![0.0; equalities + inequalities],
            x: vec![0.0; n],
            trial: vec![0.0; n],
            step: vec![0.0; n],
            step_taken: vec![0.0; n],
            qp_iterations: 0,
            corrected_equality: vec![0.0; equalities],
            corrected_inequality: vec![0.0; inequalities],
            correction: vec![0.0; n],
            saved_equality_jacobian: DMatrix::zeros(if dense > 0 { equalities } else { 0 }, dense),
            saved_inequality_jacobian: DMatrix::zeros(if dense > 0 { inequalities } else { 0 }, dense),
            sparse,
        }
    }

    /// The workspace of a sparse problem: its QPs in the problem's patterns, no dense matrix.
    fn sparse(n: usize, jacobians: &SparseJacobians, s: &ClarabelSqpSettings) -> Result<Self, String> {
        let normal = SparseNormal::new(jacobians.cost)?;
        let hessian = vec![0.0; normal.values.len()];
        let (equalities, inequalities) = (jacobians.equality.rows, jacobians.inequality.rows);
        let every_row: Vec<usize> = (0..inequalities).collect();
        let interior_point = match s.qp_solver {
            QpSolverChoice::Auto => equalities == 0,
            QpSolverChoice::InteriorPoint => true,
            QpSolverChoice::Dense | QpSolverChoice::Clarabel => false,
        };
        let backend = if interior_point {
            let mut qp = SparseIpQp::new(normal.view(&hessian), jacobians.inequality)?;
            qp.warm_start = s.qp_warm_start;
            QpBackend::SparseInteriorPoint(Box::new(qp))
        } else {
            QpBackend::Clarabel(Box::new(ClarabelQp::sparse(
                normal.view(&hessian),
                jacobians.equality,
                jacobians.inequality,
                &every_row,
                clarabel_options(s),
            )?))
        };
        let algebra = SparseAlgebra {
            constraint_shape: constraint_shape(jacobians),
            saved_equality: jacobians.equality.values.to_vec(),
            saved_inequality: jacobians.inequality.values.to_vec(),
            linearised: vec![0.0; jacobians.cost.rows],
            row_reach: vec![0.0; inequalities],
            reach: s.initial_trust_radius,
            screened: Vec::with_capacity(inequalities),
            moved_yet: false,
            options: clarabel_options(s),
            hessian,
            normal,
        };
        let quasi_newton = QuasiNewton::new(0, HessianChoice::GaussNewton);
        Ok(Workspace::with(n, (equalities, inequalities, inequalities), backend, quasi_newton, Some(algebra)))
    }

    /// Whether this workspace takes the sizes, adapting its row buffers when it can.
    fn fit(&mut self, problem: &dyn Problem, equalities: usize, inequalities: usize, qp_inequalities: usize) -> bool {
        if self.n != problem.dof() || self.equalities != equalities {
            return false;
        }
        match (&self.sparse, problem.sparse_jacobians()) {
            (None, None) => {}
            (Some(sparse), Some(jacobians)) => {
                return sparse.normal.fits(jacobians.cost) && sparse.constraint_shape == constraint_shape(&jacobians);
            }
            _ => return false,
        }
        if (self.inequalities, self.qp_inequalities) == (inequalities, qp_inequalities) {
            return true;
        }
        if !matches!(self.backend, QpBackend::Dense(_)) {
            return false; // Clarabel's pattern is fixed
        }
        // Rows are appended (a growing history): keep the multipliers of the rows that stay.
        self.multipliers.resize(equalities + inequalities, 0.0);
        self.corrected_inequality.resize(inequalities, 0.0);
        self.selected.clear();
        self.selected.extend(0..inequalities);
        self.inequalities = inequalities;
        self.qp_inequalities = qp_inequalities;
        true
    }

    /// Fills the QP at the problem's current evaluation (state `self.x`) and solves it; the step
    /// is in `self.step`, the multipliers in `self.multipliers`.
    fn solve_step(
        &mut self,
        problem: &mut dyn Problem,
        lower: &[f64],
        upper: &[f64],
        trust: f64,
        mu: f64,
    ) -> QpOutcome {
        let n = self.n;
        for i in 0..n {
            self.step_upper[i] = (upper[i] - self.x[i]).min(trust);
            self.step_lower[i] = (lower[i] - self.x[i]).max(-trust);
        }
        if self.sparse.is_some() {
            return self.solve_sparse_step(problem, mu);
        }
        let Some(jacobians) = problem.dense_jacobians() else {
            return QpOutcome::Failed; // a problem does not change its Jacobians' form
        };
        let (r, j) = (problem.cost_residual(), jacobians.cost);
        j.tr_mul_to(&nalgebra::DVectorView::from_slice(r, r.len()), &mut self.gradient);
        j.tr_mul_to(j, &mut self.gauss_newton);
        self.hessian.copy_from(&self.gauss_newton);
        let curved = match self.quasi_newton.choice {
            HessianChoice::GaussNewton => false,
            HessianChoice::Constraints => problem.add_constraint_curvature(&self.multipliers, &mut self.hessian),
            HessianChoice::DampedBfgs => {
                self.hessian += &self.quasi_newton.matrix;
                true
            }
        };
        // The dense solver needs H positive definite: a floor under the damping, raised until
        // the factorisation succeeds where the curvature made H indefinite.
        let largest = (0..n).map(|i| self.gauss_newton[(i, i)]).fold(0.0, f64::max);
        let floor = 1e-10 * largest + 1e-14;
        let mut shift = if matches!(self.backend, QpBackend::Dense(_)) { mu.max(floor) } else { mu };
        for i in 0..n {
            self.hessian[(i, i)] += shift;
        }
        if curved {
            for _ in 0..60 {
                if cholesky_lower(&self.hessian, &mut self.factor) {
                    break;
                }
                let more = shift.max(floor);
                for i in 0..n {
                    self.hessian[(i, i)] += more;
                }
                shift += more;
            }
        }
        // Screening: the QP takes the inequality rows with the largest c_in; the dense solver
        // also takes every violated row beyond the cap (its size may change from QP to QP).
        let Some(jacobians) = problem.dense_jacobians() else {
            return QpOutcome::Failed;
        };
        let c_in = problem.inequality();
        self.qp_rows = self.qp_inequalities;
        if self.qp_inequalities < self.inequalities {
            self.selected.sort_unstable_by(|&a, &b| c_in[b].total_cmp(&c_in[a]));
            if matches!(self.backend, QpBackend::Dense(_)) {
                self.qp_rows = self.qp_rows.max(c_in.iter().filter(|&&v| v > 0.0).count());
            }
        }
        let sub = Subproblem {
            matrices: QpMatrices::Dense {
                hessian: &self.hessian,
                equality_jacobian: jacobians.equality,
                inequality_jacobian: jacobians.inequality,
            },
            gradient: self.gradient.as_slice(),
            equality: problem.equality(),
            inequality: c_in,
            selected: &self.selected[..self.qp_rows],
            lower: &self.step_lower,
            upper: &self.step_upper,
        };
        let outcome = self.backend.solve(&sub, &mut self.step, &mut self.multipliers);
        self.qp_iterations += self.backend.iterations();
        outcome
    }

    /// `solve_step` for a sparse problem: `H = J^T J + mu I` in its pattern, the screened rows
    /// (Clarabel: all of them; our interior point: from a working set of them).
    fn solve_sparse_step(&mut self, problem: &dyn Problem, mu: f64) -> QpOutcome {
        let (Some(sparse), Some(jacobians)) = (&mut self.sparse, problem.sparse_jacobians()) else {
            return QpOutcome::Failed;
        };
        // Screening: a row whose linearisation cannot reach 0 within the reach stays out.
        let c_in = problem.inequality();
        sparse.row_reach.fill(0.0);
        let j_in = jacobians.inequality;
        for (&row, &v) in j_in.row_indices.iter().zip(j_in.values) {
            sparse.row_reach[row] += v.abs();
        }
        let reach = sparse.reach;
        let kept = |i: &usize| c_in[*i] + sparse.row_reach[*i] * reach >= 0.0;
        if let QpBackend::SparseInteriorPoint(ip) = &self.backend {
            // Our interior point starts from the screened rows the last step moved within reach
            // of 0 (a smooth trajectory's step moves most rows far less than the screen's bound).
            sparse.screened.clear();
            sparse.screened.extend((0..c_in.len()).filter(kept));
            self.selected.clear();
            let moved = ip.moved();
            let near = |i: &usize| c_in[*i] + if sparse.moved_yet { 2.0 * moved[*i].abs() } else { 0.0 } >= 0.0;
            self.selected.extend(sparse.screened.iter().filter(|i| near(i)));
        } else {
            // A new set of rows is a new QP pattern: Clarabel is rebuilt (its set-up allocates).
            let unchanged = {
                let mut rows = (0..c_in.len()).filter(kept);
                self.selected.iter().all(|&r| rows.next() == Some(r)) && rows.next().is_none()
            };
            if !unchanged {
                self.selected.clear();
                self.selected.extend((0..c_in.len()).filter(kept));
                let hessian = sparse.normal.view(&sparse.hessian);
                match ClarabelQp::sparse(hessian, jacobians.equality, j_in, &self.selected, sparse.options) {
                    Ok(qp) => self.backend = QpBackend::Clarabel(Box::new(qp)),
                    Err(_) => return QpOutcome::Failed,
                }
            }
        }
        self.qp_rows = self.selected.len();
        jacobians.cost.tr_mul(problem.cost_residual(), self.gradient.as_mut_slice());
        sparse.normal.assemble(jacobians.cost);
        sparse.hessian.copy_from_slice(&sparse.normal.values);
        for c in 0..self.n {
            sparse.hessian[sparse.normal.diagonal_index(c)] += mu;
        }
        let sub = Subproblem {
            matrices: QpMatrices::Sparse {
                hessian: sparse.normal.view(&sparse.hessian),
                equality_jacobian: jacobians.equality,
                inequality_jacobian: jacobians.inequality,
            },
            gradient: self.gradient.as_slice(),
            equality: problem.equality(),
            inequality: problem.inequality(),
            selected: &[],
            lower: &self.step_lower,
            upper: &self.step_upper,
        };
        let outcome = match &mut self.backend {
            QpBackend::SparseInteriorPoint(ip) => {
                sparse.moved_yet = true;
                let sub = Subproblem { selected: &sparse.screened, ..sub };
                ip.solve_from_working_set(&sub, &mut self.selected, &mut self.step, &mut self.multipliers)
            }
            backend => {
                backend.solve(&Subproblem { selected: &self.selected, ..sub }, &mut self.step, &mut self.multipliers)
            }
        };
        self.qp_iterations += self.backend.iterations();
        outcome
    }

    /// `d^T J^T J d` for the QP's step `d`: the Gauss–Newton model's curvature along it.
    fn model_curvature(&mut self, problem: &dyn Problem) -> f64 {
        let n = self.n;
        match (&mut self.sparse, problem.sparse_jacobians()) {
            (Some(sparse), Some(jacobians)) => {
                sparse.linearised.fill(0.0);
                jacobians.cost.mul_add(1.0, &self.step, &mut sparse.linearised);
                sparse.linearised.iter().map(|v| v * v).sum()
            }
            _ => (0..n)
                .map(|i| self.step[i] * (0..n).map(|k| self.gauss_newton[(i, k)] * self.step[k]).sum::<f64>())
                .sum(),
        }
    }

    /// Keeps the constraint Jacobians at `x` for a second-order correction (the line search's
    /// evaluations overwrite the problem's); reallocates only when a size changes.
    fn save_constraint_jacobians(&mut self, problem: &dyn Problem) {
        if let (Some(sparse), Some(jacobians)) = (&mut self.sparse, problem.sparse_jacobians()) {
            sparse.saved_equality.copy_from_slice(jacobians.equality.values);
            sparse.saved_inequality.copy_from_slice(jacobians.inequality.values);
            return;
        }
        let Some(jacobians) = problem.dense_jacobians() else { return };
        for (saved, current) in [
            (&mut self.saved_equality_jacobian, jacobians.equality),
            (&mut self.saved_inequality_jacobian, jacobians.inequality),
        ] {
            if saved.shape() != current.shape() {
                *saved = current.clone();
            } else {
                saved.copy_from(current);
            }
        }
    }

    /// The second-order correction of the step `self.step` rejected at `x + d` (where the
    /// problem was just evaluated): the same QP from `x` with the constraint values `c(x + d) -
    /// J d` in place of `c(x)` (`J` the Jacobians saved at `x`), whose step also meets the
    /// constraints' curvature along `d` (Fletcher; Nocedal & Wright, 18.3). The step goes to
    /// `self.correction`; false when the QP fails.
    fn second_order_correction(&mut self, problem: &dyn Problem) -> bool {
        self.corrected_equality.copy_from_slice(problem.equality());
        self.corrected_inequality.copy_from_slice(problem.inequality());
        if let (Some(sparse), Some(jacobians)) = (&mut self.sparse, problem.sparse_jacobians()) {
            let equality = jacobians.equality.with_values(&sparse.saved_equality);
            let inequality = jacobians.inequality.with_values(&sparse.saved_inequality);
            equality.mul_add(-1.0, &self.step, &mut self.corrected_equality);
            inequality.mul_add(-1.0, &self.step, &mut self.corrected_inequality);
            let sub = Subproblem {
                matrices: QpMatrices::Sparse {
                    hessian: sparse.normal.view(&sparse.hessian),
                    equality_jacobian: equality,
                    inequality_jacobian: inequality,
                },
                gradient: self.gradient.as_slice(),
                equality: &self.corrected_equality,
                inequality: &self.corrected_inequality,
                selected: &[],
                lower: &self.step_lower,
                upper: &self.step_upper,
            };
            let outcome = match &mut self.backend {
                QpBackend::SparseInteriorPoint(ip) => {
                    let sub = Subproblem { selected: &sparse.screened, ..sub };
                    ip.solve_from_working_set(&sub, &mut self.selected, &mut self.correction, &mut self.multipliers)
                }
                backend => {
                    let sub = Subproblem { selected: &self.selected, ..sub };
                    backend.solve(&sub, &mut self.correction, &mut self.multipliers)
                }
            };
            self.qp_iterations += self.backend.iterations();
            return outcome == QpOutcome::Solved;
        }
        let d = nalgebra::DVectorView::from_slice(&self.step, self.n);
        for (values, jacobian) in [
            (&mut self.corrected_equality, &self.saved_equality_jacobian),
            (&mut self.corrected_inequality, &self.saved_inequality_jacobian),
        ] {
            let rows = values.len();
            nalgebra::DVectorViewMut::from_slice(values, rows).gemv(-1.0, jacobian, &d, 1.0);
        }
        let sub = Subproblem {
            matrices: QpMatrices::Dense {
                hessian: &self.hessian,
                equality_jacobian: &self.saved_equality_jacobian,
                inequality_jacobian: &self.saved_inequality_jacobian,
            },
            gradient: self.gradient.as_slice(),
            equality: &self.corrected_equality,
            inequality: &self.corrected_inequality,
            selected: &self.selected[..self.qp_rows],
            lower: &self.step_lower,
            upper: &self.step_upper,
        };
        let outcome = self.backend.solve(&sub, &mut self.correction, &mut self.multipliers);
        self.qp_iterations += self.backend.iterations();
        outcome == QpOutcome::Solved
    }
}

/// `sum |c_eq| + sum max(c_in, 0)` over every row.
fn l1_violation(problem: &dyn Problem) -> f64 {
    problem.equality().iter().map(|v| v.abs()).sum::<f64>()
        + problem.inequality().iter().map(|v| v.max(0.0)).sum::<f64>()
}

impl Solver for ClarabelSqp {
    fn name(&self) -> &'static str {
        "ClarabelSqp"
    }

    fn supports(&self, problem: &dyn Problem) -> Result<(), Unsupported> {
        check_dense_size("ClarabelSqp", problem)?;
        if problem.sparse_jacobians().is_none() && self.settings.qp_solver == QpSolverChoice::InteriorPoint {
            return Err(Unsupported {
                solver: "ClarabelSqp",
                why: "qp_solver: interior_point takes sparse (time-indexed) problems; use auto, dense or clarabel"
                    .into(),
            });
        }
        if problem.sparse_jacobians().is_some() {
            let s = &self.settings;
            let refuse = |why: &str| {
                Err(Unsupported { solver: "ClarabelSqp", why: format!("it is sparse (time-indexed): {why}") })
            };
            if s.qp_solver == QpSolverChoice::Dense {
                return refuse("its QPs go to the sparse solvers; use qp_solver: auto, interior_point or clarabel");
            }
            if s.qp_solver == QpSolverChoice::InteriorPoint && problem.constraint_blocks().0 {
                return refuse("the interior point takes no equality rows; use qp_solver: auto or clarabel");
            }
            if s.hessian != HessianChoice::GaussNewton {
                return refuse("its QPs take the Gauss-Newton Hessian only; use hessian: gauss_newton");
            }
            if s.max_qp_inequalities.is_some() {
                return refuse("every inequality row enters its QPs; leave max_qp_inequalities out");
            }
        }
        Ok(())
    }

    fn solve(&mut self, problem: &mut dyn Problem, x0: &[f64]) -> SolveResult {
        let setup_start = Instant::now();
        let s = self.settings.clone();
        let n = problem.dof();
        let (lower, upper) = {
            let (lo, hi) = problem.bounds();
            (lo.to_vec(), hi.to_vec())
        };
        let mut x = x0.to_vec();
        clamp_into(&mut x, &lower, &upper);
        let mut relaxed_iterations = 0;
        let mut relaxed_time = Duration::ZERO;
        // The damping the relaxed LM ended at: its Gauss–Newton model of the same costs near
        // the same state, where the SQP starts (8 -> 6 SQP iterations on the posts trajectory).
        let mut relaxed_damping = None;
        // Whether the problem is evaluated at x, Jacobians included (the relaxed LM leaves it so).
        let mut evaluated = false;
        if s.relaxed_start {
            let relaxed = self.relaxed_solver.get_or_insert_with(|| {
                let mut lm = LevenbergMarquardt::new(LevenbergMarquardtSettings {
                    restarts: s.restarts,
                    restart_above: s.restart_above,
                    time_budget: s.time_budget,
                    seed: s.seed,
                    relative_decrease_tolerance: s.relaxed_tolerance,
                    ..Default::default()
                });
                lm.final_jacobians = true;
                lm
            });
            let result = relaxed.solve(problem, &x);
            if result.status == Status::Converged && result.max_violation <= s.feasibility_tolerance {
                return result;
            }
            relaxed_iterations = result.iterations;
            relaxed_time = result.solve_time;
            if result.max_violation.is_finite() {
                x = result.x;
                relaxed_damping = Some(relaxed.buffers.damping);
                evaluated = relaxed.buffers.evaluated_at_answer;
            }
        }
        if let Err(e) = if evaluated { Ok(()) } else { problem.evaluate(&x, true) } {
            let why = Cow::Owned(format!("the start state cannot be evaluated: {e}"));
            let failed = (Status::NumericalFailure, why);
            return finish((problem, false), x, failed, (0, 0), setup_start.elapsed(), Duration::ZERO);
        }
        let (equalities, inequalities) = (problem.equality().len(), problem.inequality().len());
        let qp_inequalities = s.max_qp_inequalities.map_or(inequalities, |cap| cap.min(inequalities));
        if !self.qp.as_mut().is_some_and(|qp| qp.fit(problem, equalities, inequalities, qp_inequalities)) {
            match Workspace::new(n, (equalities, inequalities, qp_inequalities), &s, problem) {
                Ok(qp) => self.qp = Some(qp),
                Err(e) => {
                    let why = Cow::Owned(format!("Clarabel set-up failed: {e}"));
                    return finish(
                        (problem, false),
                        x,
                        (Status::NumericalFailure, why),
                        (0, 0),
                        setup_start.elapsed(),
                        Duration::ZERO,
                    );
                }
            }
        }
        // The relaxed solve's iterations count as solve time, not set-up.
        let setup_time = setup_start.elapsed().saturating_sub(relaxed_time);

        let start = Instant::now();
        let deadline = deadline_after(start, s.time_budget);
        let qp = self.qp.as_mut().expect("built above");
        qp.qp_iterations = 0;
        let mut best: Option<(f64, (Status, &'static str), Vec<f64>)> = None;
        let mut total_iterations = 0;
        let mut restart = x.clone();
        // Whether the problem is evaluated at the best attempt's answer (finish needs no other).
        let mut holds_best = false;
        for attempt in 0..=s.restarts {
            if attempt > 0 {
                holds_best = false;
                random_state_within(&mut self.rng, &lower, &upper, x0, &mut restart);
                if problem.evaluate(&restart, true).is_err() {
                    continue;
                }
            }
            qp.x.copy_from_slice(if attempt == 0 { &x } else { &restart });
            let damping = if attempt == 0 { relaxed_damping } else { None };
            let (status, iterations, at_x) = iterate(qp, problem, &s, (&lower, &upper), deadline, damping);
            total_iterations += iterations;
            // Rank attempts: feasible ones by cost, then infeasible ones by violation.
            if !at_x {
                let _ = problem.evaluate(&qp.x, false);
            }
            let score = if problem.max_violation() <= s.feasibility_tolerance {
                problem.cost()
            } else {
                1e300 + problem.max_violation()
            };
            holds_best = best.as_ref().is_none_or(|(b, _, _)| score < *b);
            if holds_best {
                best = Some((score, status, qp.x.clone()));
            }
            let (score, status, _) = best.as_ref().expect("set above");
            let good = status.0 == Status::Converged && *score <= s.restart_above;
            if good || deadline.is_some_and(|d| Instant::now() >= d) {
                break;
            }
        }
        let (_, (status, reason), x) = best.expect("at least one attempt");
        finish(
            (problem, holds_best),
            x,
            (status, Cow::Borrowed(reason)),
            (relaxed_iterations + total_iterations, qp.qp_iterations),
            setup_time,
            relaxed_time + start.elapsed(),
        )
    }
}

/// SQP iterations from `qp.x` (where the problem is evaluated, Jacobians included), with the
/// damping `initial_damping` sets unless one is handed in; leaves the last accepted state in
/// `qp.x`. Returns the status with why it stopped, the iterations, and whether the problem is
/// still evaluated at `qp.x` (false only after an evaluation failed).
fn iterate(
    qp: &mut Workspace,
    problem: &mut dyn Problem,
    s: &ClarabelSqpSettings,
    (lower, upper): (&[f64], &[f64]),
    deadline: Option<Instant>,
    damping: Option<f64>,
) -> ((Status, &'static str), usize, bool) {
    let n = qp.n;
    let mut at_x = true;
    qp.quasi_newton.reset();
    let mut trust = s.initial_trust_radius;
    if let Some(sparse) = &mut qp.sparse {
        sparse.reach = trust;
        sparse.moved_yet = false;
    }
    let mut penalty: f64 = 1.0;
    let largest_curvature = match problem.jacobians() {
        Jacobians::Dense(dense) => dense.cost.column_iter().map(|c| c.norm_squared()).fold(0.0, f64::max),
        Jacobians::Sparse(sparse) => sparse.cost.largest_column_norm_squared(),
    };
    let mut damping = damping.unwrap_or(s.initial_damping * largest_curvature.max(1e-12)).max(1e-15);
    let mut status = (Status::IterationLimit, "iteration limit");
    let mut iterations = 0;
    while iterations < s.max_iterations {
        if deadline.is_some_and(|d| Instant::now() >= d) {
            status = (Status::TimeLimit, "time budget spent");
            break;
        }
        iterations += 1;
        let violation = l1_violation(problem);
        let max_violation = problem.max_violation();
        if problem.cost() <= s.cost_tolerance && max_violation <= s.feasibility_tolerance {
            status = (Status::Converged, "cost below cost_tolerance, constraints met");
            break;
        }
        match qp.solve_step(problem, lower, upper, trust, damping) {
            QpOutcome::Solved => {}
            QpOutcome::Infeasible if trust < s.max_trust_radius => {
                trust = s.max_trust_radius; // the linearised constraints may need a longer step
                continue;
            }
            QpOutcome::Infeasible => {
                status = (Status::Infeasible, "the QP is infeasible at the largest trust region");
                break;
            }
            QpOutcome::Failed => {
                status = (Status::NumericalFailure, "the QP solve failed");
                break;
            }
        }
        let multiplier = qp.multipliers.iter().fold(0.0f64, |m, z| m.max(z.abs()));
        qp.quasi_newton.before_step(problem, &qp.multipliers);
        let step_size = qp.step.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if step_size <= s.step_tolerance && max_violation <= s.feasibility_tolerance {
            status = (Status::Converged, "step below step_tolerance, constraints met");
            break;
        }
        penalty = penalty.max(1.1 * multiplier);
        let merit = 0.5 * problem.cost() + penalty * violation;
        // Directional derivative of the merit along a step that meets the linearisation.
        let linear = qp.gradient.iter().zip(&qp.step).map(|(g, d)| g * d).sum::<f64>();
        let slope = linear - penalty * violation;
        // The merit's decrease the Gauss–Newton model predicts for the full step.
        let curvature = qp.model_curvature(problem);
        let predicted = -(linear + 0.5 * curvature) + penalty * violation;
        let mut alpha = 1.0;
        let mut accepted = false;
        if s.second_order_correction {
            qp.save_constraint_jacobians(problem);
        }
        at_x = false;
        for _ in 0..12 {
            for i in 0..n {
                qp.trial[i] = (qp.x[i] + alpha * qp.step[i]).clamp(lower[i], upper[i]);
            }
            if problem.evaluate(&qp.trial, true).is_err() {
                break;
            }
            let trial_merit = 0.5 * problem.cost() + penalty * l1_violation(problem);
            if trial_merit <= merit + 1e-4 * alpha * slope.min(0.0) {
                accepted = true;
                break;
            }
            // The full step made the constraints worse (their curvature, the Maratos effect):
            // correct it once before cutting it.
            if alpha == 1.0
                && s.second_order_correction
                && l1_violation(problem) > violation
                && qp.second_order_correction(problem)
            {
                for i in 0..n {
                    qp.trial[i] = (qp.x[i] + qp.correction[i]).clamp(lower[i], upper[i]);
                }
                if problem.evaluate(&qp.trial, true).is_ok() {
                    let corrected_merit = 0.5 * problem.cost() + penalty * l1_violation(problem);
                    if corrected_merit <= merit + 1e-4 * slope.min(0.0) {
                        accepted = true;
                        break;
                    }
                }
            }
            alpha *= 0.5;
        }
        if accepted {
            for i in 0..n {
                qp.step_taken[i] = qp.trial[i] - qp.x[i];
            }
            if let Some(sparse) = &mut qp.sparse {
                let taken = qp.step_taken.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                sparse.reach = (2.0 * taken).min(trust);
            }
            qp.quasi_newton.after_step(problem, &qp.multipliers, &qp.step_taken);
            qp.x.copy_from_slice(&qp.trial);
            at_x = true;
            let new_merit = 0.5 * problem.cost() + penalty * l1_violation(problem);
            if merit - new_merit <= s.relative_decrease_tolerance * merit.max(1e-300)
                && problem.max_violation() <= s.feasibility_tolerance
            {
                status = (Status::Converged, "merit decrease below relative_decrease_tolerance, constraints met");
                break;
            }
            let ratio = if predicted > 0.0 { (merit - new_merit) / predicted } else { 0.0 };
            if alpha == 1.0 && ratio > 0.75 {
                damping = (damping / 3.0).max(1e-15);
            } else if alpha < 1.0 || ratio < 0.25 {
                damping *= 2.0;
            }
            if alpha == 1.0 && step_size >= 0.9 * trust {
                trust = (2.0 * trust).min(s.max_trust_radius);
            } else if alpha < 0.5 {
                trust = (0.5 * trust).max(1e-6);
            }
        } else {
            // No decrease along the step: restore x, shrink the region and try again.
            if problem.evaluate(&qp.x, true).is_err() {
                status = (Status::NumericalFailure, "the accepted state cannot be re-evaluated");
                break;
            }
            at_x = true;
            trust *= 0.25;
            damping *= 4.0;
            if trust < 1e-10 {
                status = if problem.max_violation() <= s.feasibility_tolerance {
                    (Status::Converged, "no merit decrease within the smallest trust region, constraints met")
                } else {
                    (Status::NumericalFailure, "no merit decrease within the smallest trust region")
                };
                break;
            }
        }
    }
    (status, iterations, at_x)
}

/// The result at `x`, evaluating the problem there unless it already is (`evaluated_at_x`).
fn finish(
    (problem, evaluated_at_x): (&mut dyn Problem, bool),
    x: Vec<f64>,
    (status, reason): (Status, Cow<'static, str>),
    (iterations, qp_iterations): (usize, usize),
    setup_time: Duration,
    solve_time: Duration,
) -> SolveResult {
    let evaluated = evaluated_at_x || problem.evaluate(&x, false).is_ok();
    SolveResult {
        cost: if evaluated { problem.cost() } else { f64::NAN },
        max_violation: if evaluated { problem.max_violation() } else { f64::NAN },
        x,
        status,
        iterations,
        qp_iterations,
        setup_time,
        solve_time,
        reason,
    }
}

inventory::submit! { SolverPlugin::with_defaults::<ClarabelSqp>("ClarabelSqp", "SQP: Gauss-Newton Hessian, trust region, l1 merit line search with a second-order correction; QPs by our dense active-set solver (small) or Clarabel (large).") }
