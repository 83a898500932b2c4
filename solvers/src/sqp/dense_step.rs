//! The SQP step of a dense problem (an end pose): `H = J^T J + C + lambda I` as an `n x n`
//! matrix (`C` the constraints' curvature when modelled), the inequality rows screened to the
//! ones closest to active, the QP to our dense active-set solver or to Clarabel.

use nalgebra::DMatrix;

use super::{QpSolverChoice, SqpSettings, StepAlgebra, StepBuffers};
use crate::clarabel_qp::ClarabelQp;
use crate::curvature::{HessianChoice, QuasiNewton};
use crate::dense_qp::{DenseQp, cholesky_lower};
use crate::problem::Problem;
use crate::solver::SetupError;
use crate::subproblem::{QpBackend, QpMatrices, QpOutcome, Subproblem};

/// The largest problem (joints) whose QPs `qp_solver: auto` gives the dense solver.
pub const DENSE_QP_MAX_VARIABLES: usize = 64;

pub(super) struct DenseStep {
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
    /// Problem rows in the QP's inequality block, closest to active first.
    selected: Vec<usize>,
    saved_equality_jacobian: DMatrix<f64>,
    saved_inequality_jacobian: DMatrix<f64>,
}

impl DenseStep {
    pub(super) fn new(
        n: usize,
        (equalities, inequalities, qp_inequalities): (usize, usize, usize),
        s: &SqpSettings,
    ) -> Result<Self, SetupError> {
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
            let qp =
                ClarabelQp::new(n, equalities, qp_inequalities, s.clarabel_options()).map_err(SetupError::Clarabel)?;
            QpBackend::Clarabel(Box::new(qp))
        };
        Ok(DenseStep {
            equalities,
            qp_inequalities,
            qp_rows: qp_inequalities,
            inequalities,
            backend,
            gauss_newton: DMatrix::zeros(n, n),
            quasi_newton: QuasiNewton::new(n, s.hessian),
            factor: DMatrix::zeros(n, n),
            hessian: DMatrix::zeros(n, n),
            selected: (0..inequalities).collect(),
            saved_equality_jacobian: DMatrix::zeros(equalities, n),
            saved_inequality_jacobian: DMatrix::zeros(inequalities, n),
        })
    }
}

impl StepAlgebra for DenseStep {
    fn fits(
        &mut self,
        b: &mut StepBuffers,
        problem: &dyn Problem,
        (equalities, inequalities, qp_inequalities): (usize, usize, usize),
    ) -> bool {
        if problem.sparse_jacobians().is_some() || self.equalities != equalities {
            return false;
        }
        if (self.inequalities, self.qp_inequalities) == (inequalities, qp_inequalities) {
            return true;
        }
        if !matches!(self.backend, QpBackend::Dense(_)) {
            return false; // Clarabel's pattern is fixed
        }
        // Rows are appended (a growing history): keep the multipliers of the rows that stay.
        b.multipliers.resize(equalities + inequalities, 0.0);
        b.corrected_inequality.resize(inequalities, 0.0);
        self.selected.clear();
        self.selected.extend(0..inequalities);
        self.inequalities = inequalities;
        self.qp_inequalities = qp_inequalities;
        true
    }

    fn begin(&mut self, _trust: f64) {
        self.quasi_newton.reset();
    }

    fn solve_step(&mut self, b: &mut StepBuffers, problem: &mut dyn Problem, mu: f64) -> QpOutcome {
        let n = b.n;
        let Some(jacobians) = problem.dense_jacobians() else {
            return QpOutcome::Failed; // a problem does not change its Jacobians' form
        };
        let (r, j) = (problem.cost_residual(), jacobians.cost);
        j.tr_mul_to(&nalgebra::DVectorView::from_slice(r, r.len()), &mut b.gradient);
        j.tr_mul_to(j, &mut self.gauss_newton);
        self.hessian.copy_from(&self.gauss_newton);
        let curved = match self.quasi_newton.choice {
            HessianChoice::GaussNewton => false,
            HessianChoice::Constraints => problem.add_constraint_curvature(&b.multipliers, &mut self.hessian),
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
            gradient: b.gradient.as_slice(),
            equality: problem.equality(),
            inequality: c_in,
            selected: &self.selected[..self.qp_rows],
            lower: &b.step_lower,
            upper: &b.step_upper,
        };
        let outcome = self.backend.solve(&sub, &mut b.step, &mut b.multipliers);
        b.qp_iterations += self.backend.iterations();
        outcome
    }

    fn model_curvature(&mut self, b: &StepBuffers, _problem: &dyn Problem) -> f64 {
        let (n, d) = (b.n, &b.step);
        (0..n).map(|i| d[i] * (0..n).map(|k| self.gauss_newton[(i, k)] * d[k]).sum::<f64>()).sum()
    }

    fn after_qp(&mut self, problem: &dyn Problem, multipliers: &[f64]) {
        self.quasi_newton.before_step(problem, multipliers);
    }

    fn save_constraint_jacobians(&mut self, problem: &dyn Problem) {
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

    fn second_order_correction(&mut self, b: &mut StepBuffers, _problem: &dyn Problem) -> bool {
        let d = nalgebra::DVectorView::from_slice(&b.step, b.n);
        for (values, jacobian) in [
            (&mut b.corrected_equality, &self.saved_equality_jacobian),
            (&mut b.corrected_inequality, &self.saved_inequality_jacobian),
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
            gradient: b.gradient.as_slice(),
            equality: &b.corrected_equality,
            inequality: &b.corrected_inequality,
            selected: &self.selected[..self.qp_rows],
            lower: &b.step_lower,
            upper: &b.step_upper,
        };
        let outcome = self.backend.solve(&sub, &mut b.correction, &mut b.multipliers);
        b.qp_iterations += self.backend.iterations();
        outcome == QpOutcome::Solved
    }

    fn accepted(&mut self, b: &StepBuffers, problem: &dyn Problem, _trust: f64) {
        self.quasi_newton.after_step(problem, &b.multipliers, &b.step_taken);
    }
}
