//! AugmentedLagrangian: equality and inequality rows by Powell–Hestenes–Rockafellar
//! multipliers around our Levenberg–Marquardt, for problems whose QPs would be large (time-
//! indexed trajectories: every LM step is one banded sparse Cholesky).
//!
//! For `min |r|^2` s.t. `c_eq = 0`, `c_in <= 0` and the bounds, each outer iteration minimises
//! the augmented Lagrangian, itself a least-squares problem,
//! ```text
//! |r|^2 + |sqrt(mu/2) (c_eq + lambda_eq / mu)|^2 + |sqrt(mu/2) max(0, c_in + lambda_in / mu)|^2
//! ```
//! with LM (warm-started, within the bounds; the constraint rows join the residual, the zero
//! ones with zero Jacobian rows, so the sparse pattern stays fixed), then updates
//! `lambda_eq += mu c_eq`, `lambda_in = max(0, lambda_in + mu c_in)` (Nocedal & Wright,
//! 17.4) and multiplies the penalty `mu` by `penalty_growth` when the violation did not fall
//! below a quarter of the last. Stops when the violation is below `feasibility_tolerance` and
//! the multipliers moved the answer less than `step_tolerance`, or at `max_outer_iterations`
//! or the time budget. Without constraint rows it is one LM solve.

use std::borrow::Cow;
use std::time::Instant;

use nalgebra::DMatrix;
use oxotica_core::params::positive;
use oxotica_core::{FromParams, ParamError};
use serde::{Deserialize, Serialize};

use crate::levenberg_marquardt::{LevenbergMarquardt, LevenbergMarquardtSettings};
use crate::problem::{CscView, DenseJacobians, EvaluationError, Jacobians, Problem, SparseJacobians};
use crate::solver::{
    SolveResult, Solver, SolverPlugin, Status, Unsupported, check_dense_size, clamp_into, deadline_after,
};

/// Settings, with the defaults used when a key is absent.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct AugmentedLagrangianSettings {
    pub max_outer_iterations: usize,
    /// LM iterations per outer iteration.
    pub inner_iterations: usize,
    /// Wall-clock budget of one solve, seconds (none by default).
    pub time_budget: Option<f64>,
    /// Feasible when no row is violated by more than this.
    pub feasibility_tolerance: f64,
    /// ... and converged when an outer iteration moved no variable by more than this.
    pub step_tolerance: f64,
    /// The penalty `mu` to start from ...
    pub initial_penalty: f64,
    /// ... its growth when the violation does not fall fast enough ...
    pub penalty_growth: f64,
    /// ... and its ceiling.
    pub max_penalty: f64,
}

impl Default for AugmentedLagrangianSettings {
    fn default() -> Self {
        AugmentedLagrangianSettings {
            max_outer_iterations: 30,
            inner_iterations: 20,
            time_budget: None,
            feasibility_tolerance: 1e-6,
            step_tolerance: 1e-6,
            initial_penalty: 100.0,
            penalty_growth: 10.0,
            max_penalty: 1e10,
        }
    }
}

pub struct AugmentedLagrangian {
    settings: AugmentedLagrangianSettings,
    inner: LevenbergMarquardt,
    augmented: Option<AugmentedRows>,
}

impl FromParams for AugmentedLagrangian {
    type Params = AugmentedLagrangianSettings;
    fn from_params(settings: AugmentedLagrangianSettings) -> Result<Self, ParamError> {
        positive("feasibility_tolerance", settings.feasibility_tolerance)?;
        positive("step_tolerance", settings.step_tolerance)?;
        positive("initial_penalty", settings.initial_penalty)?;
        positive("max_penalty", settings.max_penalty)?;
        if !(settings.penalty_growth.is_finite() && settings.penalty_growth > 1.0) {
            return Err(ParamError::at("penalty_growth", format!("must be above 1, got {}", settings.penalty_growth)));
        }
        if settings.inner_iterations == 0 {
            return Err(ParamError::at("inner_iterations", "must be at least 1"));
        }
        if let Some(t) = settings.time_budget {
            positive("time_budget", t)?;
        }
        Ok(AugmentedLagrangian::new(settings))
    }
}

impl AugmentedLagrangian {
    pub fn new(settings: AugmentedLagrangianSettings) -> Self {
        let inner = LevenbergMarquardt::new(LevenbergMarquardtSettings {
            max_iterations: settings.inner_iterations,
            gradient_tolerance: 1e-10,
            step_tolerance: 1e-10,
            relative_decrease_tolerance: 1e-10,
            initial_damping: 1e-8,
            ..Default::default()
        });
        AugmentedLagrangian { settings, inner, augmented: None }
    }
}

/// The augmented residual's rows and Jacobian, in the problem's form: the cost rows, then the
/// equality rows, then the inequality rows.
struct AugmentedRows {
    lambda_eq: Vec<f64>,
    lambda_in: Vec<f64>,
    penalty: f64,
    residual: Vec<f64>,
    /// Whether each inequality row is in the residual (`c_in + lambda / mu > 0`).
    active: Vec<bool>,
    jacobian: AugmentedJacobian,
    /// The state the wrapped problem was last evaluated at, and whether with Jacobians: a new
    /// multiplier or penalty only rescales the rows, with no new evaluation.
    evaluated_at: Vec<f64>,
    evaluated_with_jacobians: bool,
    /// The empty constraint blocks LM is shown: dense `0 x n`, sparse column starts of none.
    no_rows: DMatrix<f64>,
    no_entries: Vec<usize>,
}

enum AugmentedJacobian {
    Dense(DMatrix<f64>),
    Sparse { column_starts: Vec<usize>, row_indices: Vec<usize>, values: Vec<f64> },
}

impl AugmentedRows {
    /// Sized for the problem as evaluated.
    fn new(problem: &dyn Problem, penalty: f64) -> Self {
        let (r, eq, ineq) = (problem.cost_residual().len(), problem.equality().len(), problem.inequality().len());
        let rows = r + eq + ineq;
        let jacobian = match problem.jacobians() {
            Jacobians::Dense(_) => AugmentedJacobian::Dense(DMatrix::zeros(rows, problem.dof())),
            Jacobians::Sparse(sparse) => {
                // Each column: its cost rows, then its equality rows, then its inequality rows.
                let (mut column_starts, mut row_indices) = (vec![0], Vec::new());
                for c in 0..problem.dof() {
                    for (offset, block) in [(0, sparse.cost), (r, sparse.equality), (r + eq, sparse.inequality)] {
                        let range = block.column_starts[c]..block.column_starts[c + 1];
                        row_indices.extend(block.row_indices[range].iter().map(|i| offset + i));
                    }
                    column_starts.push(row_indices.len());
                }
                let values = vec![0.0; row_indices.len()];
                AugmentedJacobian::Sparse { column_starts, row_indices, values }
            }
        };
        AugmentedRows {
            lambda_eq: vec![0.0; eq],
            lambda_in: vec![0.0; ineq],
            penalty,
            residual: vec![0.0; rows],
            active: vec![false; ineq],
            jacobian,
            evaluated_at: Vec::new(),
            evaluated_with_jacobians: false,
            no_rows: DMatrix::zeros(0, problem.dof()),
            no_entries: vec![0; problem.dof() + 1],
        }
    }

    /// Whether these rows were sized for the problem as it is evaluated now.
    fn fits(&self, problem: &dyn Problem) -> bool {
        let rows = problem.cost_residual().len() + problem.equality().len() + problem.inequality().len();
        let same_form = match (&self.jacobian, problem.jacobians()) {
            (AugmentedJacobian::Dense(m), Jacobians::Dense(_)) => m.ncols() == problem.dof(),
            (AugmentedJacobian::Sparse { column_starts, .. }, Jacobians::Sparse(s)) => {
                let nnz = s.cost.row_indices.len() + s.equality.row_indices.len() + s.inequality.row_indices.len();
                column_starts.len() == problem.dof() + 1 && column_starts[problem.dof()] == nnz
            }
            _ => false,
        };
        same_form && self.residual.len() == rows
    }

    /// The rows from the wrapped problem's last evaluation.
    fn fill(&mut self, problem: &dyn Problem, jacobians: bool) {
        let (r, c_eq, c_in) = (problem.cost_residual(), problem.equality(), problem.inequality());
        let (nr, neq) = (r.len(), c_eq.len());
        let mu = self.penalty;
        let scale = (0.5 * mu).sqrt();
        self.residual[..nr].copy_from_slice(r);
        for (i, (&c, &lambda)) in c_eq.iter().zip(&self.lambda_eq).enumerate() {
            self.residual[nr + i] = scale * (c + lambda / mu);
        }
        for (i, (&c, &lambda)) in c_in.iter().zip(&self.lambda_in).enumerate() {
            let shifted = c + lambda / mu;
            self.active[i] = shifted > 0.0;
            self.residual[nr + neq + i] = if self.active[i] { scale * shifted } else { 0.0 };
        }
        if !jacobians {
            return;
        }
        let row_scale = |row: usize| -> f64 {
            if row < nr {
                1.0
            } else if row < nr + neq || self.active[row - nr - neq] {
                scale
            } else {
                0.0
            }
        };
        match (&mut self.jacobian, problem.jacobians()) {
            (AugmentedJacobian::Dense(m), Jacobians::Dense(DenseJacobians { cost, equality, inequality })) => {
                m.rows_mut(0, nr).copy_from(cost);
                for c in 0..m.ncols() {
                    for i in 0..neq {
                        m[(nr + i, c)] = scale * equality[(i, c)];
                    }
                    for i in 0..c_in.len() {
                        m[(nr + neq + i, c)] = if self.active[i] { scale * inequality[(i, c)] } else { 0.0 };
                    }
                }
            }
            (AugmentedJacobian::Sparse { column_starts, row_indices, values }, Jacobians::Sparse(sparse)) => {
                let SparseJacobians { cost, equality, inequality } = sparse;
                for (c, &first) in column_starts[..column_starts.len() - 1].iter().enumerate() {
                    let mut k = first;
                    for block in [cost, equality, inequality] {
                        for &v in column_values(block, c) {
                            values[k] = row_scale(row_indices[k]) * v;
                            k += 1;
                        }
                    }
                }
            }
            _ => unreachable!("sized for the problem's Jacobian form"),
        }
    }
}

/// The values of column `c` of a compressed-column matrix.
fn column_values<'a>(m: CscView<'a>, c: usize) -> &'a [f64] {
    &m.values[m.column_starts[c]..m.column_starts[c + 1]]
}

/// The problem LM sees: the wrapped problem's cost rows and its constraint rows as the
/// augmented Lagrangian's, no constraint block.
struct Augmented<'a> {
    problem: &'a mut dyn Problem,
    rows: &'a mut AugmentedRows,
}

impl Problem for Augmented<'_> {
    fn dof(&self) -> usize {
        self.problem.dof()
    }
    fn bounds(&self) -> (&[f64], &[f64]) {
        self.problem.bounds()
    }
    fn evaluate(&mut self, x: &[f64], jacobians: bool) -> Result<(), EvaluationError> {
        let rows = &mut *self.rows;
        let cached = rows.evaluated_at == x && (rows.evaluated_with_jacobians || !jacobians);
        if !cached {
            rows.evaluated_at.clear();
            self.problem.evaluate(x, jacobians)?;
            rows.evaluated_at.extend_from_slice(x);
            rows.evaluated_with_jacobians = jacobians;
        }
        rows.fill(&*self.problem, jacobians);
        Ok(())
    }
    fn cost_residual(&self) -> &[f64] {
        &self.rows.residual
    }
    fn equality(&self) -> &[f64] {
        &[]
    }
    fn inequality(&self) -> &[f64] {
        &[]
    }
    fn jacobians(&self) -> Jacobians<'_> {
        let rows = &*self.rows;
        match &rows.jacobian {
            AugmentedJacobian::Dense(m) => {
                Jacobians::Dense(DenseJacobians { cost: m, equality: &rows.no_rows, inequality: &rows.no_rows })
            }
            AugmentedJacobian::Sparse { column_starts, row_indices, values } => {
                let n = column_starts.len() - 1;
                let cost = CscView { rows: rows.residual.len(), columns: n, column_starts, row_indices, values };
                let empty =
                    CscView { rows: 0, columns: n, column_starts: &rows.no_entries, row_indices: &[], values: &[] };
                Jacobians::Sparse(SparseJacobians { cost, equality: empty, inequality: empty })
            }
        }
    }
    fn constraint_blocks(&self) -> (bool, bool) {
        (false, false)
    }
}

impl Solver for AugmentedLagrangian {
    fn name(&self) -> &'static str {
        "AugmentedLagrangian"
    }

    fn supports(&self, problem: &dyn Problem) -> Result<(), Unsupported> {
        check_dense_size("AugmentedLagrangian", problem)
    }

    fn solve(&mut self, problem: &mut dyn Problem, x0: &[f64]) -> SolveResult {
        let setup_start = Instant::now();
        let s = self.settings.clone();
        let (lower, upper) = {
            let (lo, hi) = problem.bounds();
            (lo.to_vec(), hi.to_vec())
        };
        let mut x = x0.to_vec();
        clamp_into(&mut x, &lower, &upper);
        if let Err(e) = problem.evaluate(&x, true) {
            let why = Cow::Owned(format!("the start state cannot be evaluated: {e}"));
            return finish(problem, x, (Status::NumericalFailure, why), 0, setup_start.elapsed(), setup_start);
        }
        if !self.augmented.as_ref().is_some_and(|rows| rows.fits(problem)) {
            self.augmented = Some(AugmentedRows::new(problem, s.initial_penalty));
        }
        let rows = self.augmented.as_mut().expect("sized above");
        rows.lambda_eq.fill(0.0);
        rows.lambda_in.fill(0.0);
        rows.penalty = s.initial_penalty;
        rows.evaluated_at.clear();
        {
            let mut augmented = Augmented { problem: &mut *problem, rows: &mut *rows };
            let sized = match augmented.evaluate(&x, true) {
                Err(e) => Err(format!("the start state cannot be evaluated: {e}")),
                Ok(()) => self.inner.buffers.size(&augmented).map_err(|e| e.to_string()),
            };
            if let Err(why) = sized {
                return finish(
                    problem,
                    x,
                    (Status::NumericalFailure, Cow::Owned(why)),
                    0,
                    setup_start.elapsed(),
                    setup_start,
                );
            }
        }
        let setup_time = setup_start.elapsed();
        let start = Instant::now();
        let deadline = deadline_after(start, s.time_budget);
        let (has_eq, has_in) = problem.constraint_blocks();
        let mut iterations = 0;
        let mut last_violation = f64::INFINITY;
        let mut status = (Status::IterationLimit, "outer iteration limit");
        for _ in 0..s.max_outer_iterations.max(1) {
            let mut augmented = Augmented { problem: &mut *problem, rows: &mut *rows };
            let (inner_status, _, inner_iterations, _) = self.inner.run(&mut augmented, &x, &lower, &upper, deadline);
            iterations += inner_iterations;
            if inner_status == Status::NumericalFailure {
                status = (Status::NumericalFailure, "an inner Levenberg-Marquardt run failed");
                break;
            }
            let moved = x.iter().zip(&self.inner.buffers.x).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            x.copy_from_slice(&self.inner.buffers.x);
            // The wrapped problem holds its rows at x (LM's last accepted evaluation or later
            // trials): evaluate once more where the multipliers are read.
            if problem.evaluate(&x, true).is_err() {
                status = (Status::NumericalFailure, "the inner answer cannot be re-evaluated");
                break;
            }
            rows.evaluated_at.clear();
            rows.evaluated_at.extend_from_slice(&x);
            rows.evaluated_with_jacobians = true;
            let violation = problem.max_violation();
            if !(has_eq || has_in) {
                status = (inner_status, "no constraint rows: one Levenberg-Marquardt solve");
                break;
            }
            let mu = rows.penalty;
            let mut change = 0.0f64;
            let mut largest = 0.0f64;
            for (lambda, &c) in rows.lambda_eq.iter_mut().zip(problem.equality()) {
                change = change.max((mu * c).abs());
                *lambda += mu * c;
                largest = largest.max(lambda.abs());
            }
            for (lambda, &c) in rows.lambda_in.iter_mut().zip(problem.inequality()) {
                let updated = (*lambda + mu * c).max(0.0);
                change = change.max((updated - *lambda).abs());
                *lambda = updated;
                largest = largest.max(updated);
            }
            // A KKT point: feasible, the inner problem solved, and either the answer or the
            // multipliers (then the inner problem itself) no longer moving.
            let settled = moved <= s.step_tolerance || change <= s.step_tolerance * (1.0 + largest);
            if violation <= s.feasibility_tolerance && inner_status == Status::Converged && settled {
                status = (Status::Converged, "constraints met, the multipliers settled");
                break;
            }
            if deadline.is_some_and(|d| Instant::now() >= d) {
                status = (Status::TimeLimit, "time budget spent");
                break;
            }
            if violation > 0.25 * last_violation && violation > s.feasibility_tolerance {
                rows.penalty = (mu * s.penalty_growth).min(s.max_penalty);
            }
            last_violation = violation;
        }
        finish(problem, x, (status.0, Cow::Borrowed(status.1)), iterations, setup_time, start)
    }
}

fn finish(
    problem: &mut dyn Problem,
    x: Vec<f64>,
    (status, reason): (Status, Cow<'static, str>),
    iterations: usize,
    setup_time: std::time::Duration,
    start: Instant,
) -> SolveResult {
    let evaluated = problem.evaluate(&x, false).is_ok();
    SolveResult {
        cost: if evaluated { problem.cost() } else { f64::NAN },
        max_violation: if evaluated { problem.max_violation() } else { f64::NAN },
        x,
        status,
        iterations,
        qp_iterations: 0,
        setup_time,
        solve_time: start.elapsed(),
        reason,
    }
}

inventory::submit! { SolverPlugin::with_defaults::<AugmentedLagrangian>("AugmentedLagrangian", "Augmented Lagrangian (PHR multipliers) around Levenberg-Marquardt: constrained problems with large sparse structure (trajectories).") }
