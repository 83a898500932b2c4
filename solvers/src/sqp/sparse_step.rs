//! The SQP step of a sparse problem (a trajectory): `H = J^T J + lambda I` assembled in its
//! fixed pattern (Gauss–Newton's Hessian), the inequality rows screened to those whose
//! linearisation can reach 0 within the step's reach, the QP to our sparse interior point
//! (from a working set of the screened rows) or to Clarabel (every screened row, rebuilt when
//! the set changes). Nothing dense in the problem's size. Our interior point has no
//! infeasibility certificate: a QP it cannot solve goes to Clarabel, which tells an infeasible
//! QP from a failure (built when first needed and when the screened rows change: the one path
//! that allocates after set-up, taken only after a failure).

use super::{QpSolverChoice, SqpSettings, StepAlgebra, StepBuffers};
use crate::clarabel_qp::{ClarabelOptions, ClarabelQp};
use crate::normal_equations::SparseNormal;
use crate::problem::{Problem, SparseJacobians};
use crate::solver::SetupError;
use crate::sparse_qp::SparseIpQp;
use crate::subproblem::{QpBackend, QpMatrices, QpOutcome, Subproblem};

/// Clarabel over the screened rows it was built for (see the module's doc).
type Fallback = Option<(Vec<usize>, Box<ClarabelQp>)>;

pub(super) struct SparseStep {
    backend: QpBackend,
    normal: SparseNormal,
    /// The QP's Hessian values in `normal`'s pattern.
    hessian: Vec<f64>,
    /// The constraint Jacobians' values at `x`, for a second-order correction.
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
    /// The rows the QP takes: Clarabel's pattern, or the interior point's working set.
    selected: Vec<usize>,
    options: ClarabelOptions,
    /// Clarabel over the screened rows it was built for, for the QPs our interior point fails.
    fallback: Fallback,
}

/// Rows and entries of the equality and inequality Jacobians.
fn constraint_shape(jacobians: &SparseJacobians) -> [usize; 4] {
    let (eq, ineq) = (jacobians.equality, jacobians.inequality);
    [eq.rows, eq.row_indices.len(), ineq.rows, ineq.row_indices.len()]
}

impl SparseStep {
    pub(super) fn new(jacobians: &SparseJacobians, s: &SqpSettings) -> Result<Self, SetupError> {
        let normal = SparseNormal::new(jacobians.cost).map_err(SetupError::NormalEquations)?;
        let hessian = vec![0.0; normal.values.len()];
        let (equalities, inequalities) = (jacobians.equality.rows, jacobians.inequality.rows);
        let every_row: Vec<usize> = (0..inequalities).collect();
        let interior_point = match s.qp_solver {
            QpSolverChoice::Auto => equalities == 0,
            QpSolverChoice::InteriorPoint => true,
            QpSolverChoice::Dense | QpSolverChoice::Clarabel => false,
        };
        let options = s.clarabel_options();
        let backend = if interior_point {
            let mut qp =
                SparseIpQp::new(normal.view(&hessian), jacobians.inequality).map_err(SetupError::InteriorPoint)?;
            qp.warm_start = s.qp_warm_start;
            qp.max_iterations = s.interior_point_max_iterations;
            QpBackend::SparseInteriorPoint(Box::new(qp))
        } else {
            QpBackend::Clarabel(Box::new(
                ClarabelQp::sparse(
                    normal.view(&hessian),
                    jacobians.equality,
                    jacobians.inequality,
                    &every_row,
                    options,
                )
                .map_err(SetupError::Clarabel)?,
            ))
        };
        Ok(SparseStep {
            backend,
            constraint_shape: constraint_shape(jacobians),
            saved_equality: jacobians.equality.values.to_vec(),
            saved_inequality: jacobians.inequality.values.to_vec(),
            linearised: vec![0.0; jacobians.cost.rows],
            row_reach: vec![0.0; inequalities],
            reach: s.initial_trust_radius,
            screened: Vec::with_capacity(inequalities),
            moved_yet: false,
            selected: every_row,
            options,
            fallback: None,
            hessian,
            normal,
        })
    }
}

/// Solves `sub` into `step`: our interior point from a working set (`selected`) of the
/// `screened` rows, Clarabel over `selected`; a QP our interior point fails goes to the
/// `fallback` Clarabel over the screened rows. Returns the outcome and the QP's iterations.
fn solve_qp(
    (backend, fallback, options): (&mut QpBackend, &mut Fallback, ClarabelOptions),
    (screened, selected): (&[usize], &mut Vec<usize>),
    sub: Subproblem,
    step: &mut [f64],
    multipliers: &mut [f64],
) -> (QpOutcome, usize) {
    let outcome = match &mut *backend {
        QpBackend::SparseInteriorPoint(ip) => {
            ip.solve_from_working_set(&Subproblem { selected: screened, ..sub }, selected, step, multipliers)
        }
        clarabel => clarabel.solve(&Subproblem { selected, ..sub }, step, multipliers),
    };
    let mut iterations = backend.iterations();
    if outcome == QpOutcome::Failed && matches!(backend, QpBackend::SparseInteriorPoint(_)) {
        let QpMatrices::Sparse { hessian, equality_jacobian, inequality_jacobian } = sub.matrices else {
            return (outcome, iterations);
        };
        if fallback.as_ref().is_none_or(|(rows, _)| rows != screened) {
            match ClarabelQp::sparse(hessian, equality_jacobian, inequality_jacobian, screened, options) {
                Ok(qp) => *fallback = Some((screened.to_vec(), Box::new(qp))),
                Err(_) => return (outcome, iterations),
            }
        }
        let (_, qp) = fallback.as_mut().expect("built above");
        let outcome = qp.solve(&Subproblem { selected: screened, ..sub }, step, multipliers);
        iterations += qp.iterations();
        return (outcome, iterations);
    }
    (outcome, iterations)
}

impl StepAlgebra for SparseStep {
    /// The patterns it was built for: `J^T J`'s and the constraint Jacobians' sizes and entries
    /// (the row counts included).
    fn fits(&mut self, _b: &mut StepBuffers, problem: &dyn Problem, _rows: (usize, usize, usize)) -> bool {
        problem.sparse_jacobians().is_some_and(|jacobians| {
            self.normal.fits(jacobians.cost) && self.constraint_shape == constraint_shape(&jacobians)
        })
    }

    fn begin(&mut self, trust: f64) {
        self.reach = trust;
        self.moved_yet = false;
    }

    fn solve_step(&mut self, b: &mut StepBuffers, problem: &mut dyn Problem, mu: f64) -> QpOutcome {
        let Some(jacobians) = problem.sparse_jacobians() else {
            return QpOutcome::Failed;
        };
        // Screening: a row whose linearisation cannot reach 0 within the reach stays out.
        let c_in = problem.inequality();
        self.row_reach.fill(0.0);
        let j_in = jacobians.inequality;
        for (&row, &v) in j_in.row_indices.iter().zip(j_in.values) {
            self.row_reach[row] += v.abs();
        }
        let (reach, row_reach) = (self.reach, &self.row_reach);
        let kept = |i: &usize| c_in[*i] + row_reach[*i] * reach >= 0.0;
        if let QpBackend::SparseInteriorPoint(ip) = &self.backend {
            // Our interior point starts from the screened rows the last step moved within reach
            // of 0 (a smooth trajectory's step moves most rows far less than the screen's bound).
            self.screened.clear();
            self.screened.extend((0..c_in.len()).filter(kept));
            self.selected.clear();
            let moved = ip.moved();
            let moved_yet = self.moved_yet;
            let near = |i: &usize| c_in[*i] + if moved_yet { 2.0 * moved[*i].abs() } else { 0.0 } >= 0.0;
            self.selected.extend(self.screened.iter().filter(|i| near(i)));
        } else {
            // A new set of rows is a new QP pattern: Clarabel is rebuilt (its set-up allocates).
            let unchanged = {
                let mut rows = (0..c_in.len()).filter(kept);
                self.selected.iter().all(|&r| rows.next() == Some(r)) && rows.next().is_none()
            };
            if !unchanged {
                self.selected.clear();
                self.selected.extend((0..c_in.len()).filter(kept));
                let hessian = self.normal.view(&self.hessian);
                match ClarabelQp::sparse(hessian, jacobians.equality, j_in, &self.selected, self.options) {
                    Ok(qp) => self.backend = QpBackend::Clarabel(Box::new(qp)),
                    Err(_) => return QpOutcome::Failed,
                }
            }
        }
        jacobians.cost.tr_mul(problem.cost_residual(), b.gradient.as_mut_slice());
        self.normal.assemble(jacobians.cost);
        self.hessian.copy_from_slice(&self.normal.values);
        for c in 0..b.n {
            self.hessian[self.normal.diagonal_index(c)] += mu;
        }
        if matches!(self.backend, QpBackend::SparseInteriorPoint(_)) {
            self.moved_yet = true;
        }
        let sub = Subproblem {
            matrices: QpMatrices::Sparse {
                hessian: self.normal.view(&self.hessian),
                equality_jacobian: jacobians.equality,
                inequality_jacobian: jacobians.inequality,
            },
            gradient: b.gradient.as_slice(),
            equality: problem.equality(),
            inequality: problem.inequality(),
            selected: &[],
            lower: &b.step_lower,
            upper: &b.step_upper,
        };
        let rows = (&self.screened[..], &mut self.selected);
        let qp = (&mut self.backend, &mut self.fallback, self.options);
        let (outcome, iterations) = solve_qp(qp, rows, sub, &mut b.step, &mut b.multipliers);
        b.qp_iterations += iterations;
        outcome
    }

    fn model_curvature(&mut self, b: &StepBuffers, problem: &dyn Problem) -> f64 {
        let Some(jacobians) = problem.sparse_jacobians() else { return 0.0 };
        self.linearised.fill(0.0);
        jacobians.cost.mul_add(1.0, &b.step, &mut self.linearised);
        self.linearised.iter().map(|v| v * v).sum()
    }

    fn after_qp(&mut self, _problem: &dyn Problem, _multipliers: &[f64]) {}

    fn save_constraint_jacobians(&mut self, problem: &dyn Problem) {
        if let Some(jacobians) = problem.sparse_jacobians() {
            self.saved_equality.copy_from_slice(jacobians.equality.values);
            self.saved_inequality.copy_from_slice(jacobians.inequality.values);
        }
    }

    fn second_order_correction(&mut self, b: &mut StepBuffers, problem: &dyn Problem) -> bool {
        let Some(jacobians) = problem.sparse_jacobians() else { return false };
        let equality = jacobians.equality.with_values(&self.saved_equality);
        let inequality = jacobians.inequality.with_values(&self.saved_inequality);
        equality.mul_add(-1.0, &b.step, &mut b.corrected_equality);
        inequality.mul_add(-1.0, &b.step, &mut b.corrected_inequality);
        let sub = Subproblem {
            matrices: QpMatrices::Sparse {
                hessian: self.normal.view(&self.hessian),
                equality_jacobian: equality,
                inequality_jacobian: inequality,
            },
            gradient: b.gradient.as_slice(),
            equality: &b.corrected_equality,
            inequality: &b.corrected_inequality,
            selected: &[],
            lower: &b.step_lower,
            upper: &b.step_upper,
        };
        let rows = (&self.screened[..], &mut self.selected);
        let qp = (&mut self.backend, &mut self.fallback, self.options);
        let (outcome, iterations) = solve_qp(qp, rows, sub, &mut b.correction, &mut b.multipliers);
        b.qp_iterations += iterations;
        outcome == QpOutcome::Solved
    }

    fn accepted(&mut self, b: &StepBuffers, _problem: &dyn Problem, trust: f64) {
        let taken = b.step_taken.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        self.reach = (2.0 * taken).min(trust);
    }
}
