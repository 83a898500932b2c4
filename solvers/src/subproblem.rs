//! The SQP's QP subproblem as the SQP fills it, and the solvers behind it: our dense dual
//! active-set method for small QPs, Clarabel for large ones, our sparse interior point for
//! trajectories.

use nalgebra::DMatrix;

use crate::clarabel_qp::ClarabelQp;
use crate::dense_qp::{DenseQp, DenseQpStatus};
use crate::problem::CscView;
use crate::sparse_qp::SparseIpQp;

/// `min 1/2 d^T H d + g^T d` s.t. `J_eq d = -c_eq`, `J_in[selected] d <= -c_in[selected]`,
/// `lower <= d <= upper`.
pub struct Subproblem<'a> {
    pub matrices: QpMatrices<'a>,
    pub gradient: &'a [f64],
    pub equality: &'a [f64],
    pub inequality: &'a [f64],
    /// The inequality rows the QP takes (every row, in order, for sparse matrices).
    pub selected: &'a [usize],
    pub lower: &'a [f64],
    pub upper: &'a [f64],
}

/// `H` and the constraint Jacobians of a subproblem.
#[derive(Clone, Copy)]
pub enum QpMatrices<'a> {
    Dense {
        /// Full symmetric `H`.
        hessian: &'a DMatrix<f64>,
        equality_jacobian: &'a DMatrix<f64>,
        inequality_jacobian: &'a DMatrix<f64>,
    },
    /// A sparse problem's (Clarabel only).
    Sparse {
        /// `H`'s upper triangle, in the pattern the Clarabel workspace was built with.
        hessian: CscView<'a>,
        equality_jacobian: CscView<'a>,
        inequality_jacobian: CscView<'a>,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QpOutcome {
    Solved,
    Infeasible,
    Failed,
}

/// The QP solver an SQP workspace holds.
pub enum QpBackend {
    Dense(Box<DenseQp>),
    Clarabel(Box<ClarabelQp>),
    /// Our interior point on a sparse problem's banded normal equations.
    SparseInteriorPoint(Box<SparseIpQp>),
}

impl QpBackend {
    /// Solves `sub`: the step goes to `step`, the rows' multipliers (equalities, then every
    /// inequality row in problem order, zero where left out or inactive) to `multipliers`, of
    /// the Lagrangian `f + lambda^T (c + J d)`.
    pub fn solve(&mut self, sub: &Subproblem, step: &mut [f64], multipliers: &mut [f64]) -> QpOutcome {
        match self {
            QpBackend::Clarabel(qp) => qp.solve(sub, step, multipliers),
            QpBackend::Dense(qp) => solve_dense(qp, sub, step, multipliers),
            QpBackend::SparseInteriorPoint(qp) => qp.solve(sub, step, multipliers),
        }
    }

    /// The last solve's iterations: the dense solver's additions and removals of active rows,
    /// Clarabel's interior-point iterations.
    pub fn iterations(&self) -> usize {
        match self {
            QpBackend::Dense(qp) => qp.iterations,
            QpBackend::Clarabel(qp) => qp.iterations(),
            QpBackend::SparseInteriorPoint(qp) => qp.iterations,
        }
    }
}

fn solve_dense(qp: &mut DenseQp, sub: &Subproblem, step: &mut [f64], multipliers: &mut [f64]) -> QpOutcome {
    let QpMatrices::Dense { hessian, equality_jacobian, inequality_jacobian } = sub.matrices else {
        return QpOutcome::Failed; // the dense solver is never given a sparse problem's QP
    };
    let n = step.len();
    let equalities = sub.equality.len();
    qp.resize(n, equalities, sub.selected.len());
    qp.hessian.copy_from(hessian);
    qp.gradient.copy_from_slice(sub.gradient);
    qp.lower.copy_from_slice(sub.lower);
    qp.upper.copy_from_slice(sub.upper);
    let in_order = sub.selected.len() == sub.inequality.len() && sub.selected.iter().enumerate().all(|(i, &r)| i == r);
    for c in 0..n {
        let column = qp.column_mut(c);
        let (eq, ineq) = column.split_at_mut(equalities);
        eq.copy_from_slice(equality_jacobian.column(c).as_slice());
        let j_in = inequality_jacobian.column(c);
        if in_order {
            ineq.copy_from_slice(j_in.as_slice()); // every row, in order
        } else {
            for (out, &row) in ineq.iter_mut().zip(sub.selected) {
                *out = j_in[row];
            }
        }
    }
    let rhs = qp.rhs_mut();
    for (out, &value) in rhs.iter_mut().zip(sub.equality) {
        *out = -value;
    }
    for (out, &row) in rhs[equalities..].iter_mut().zip(sub.selected) {
        *out = -sub.inequality[row];
    }
    let status = qp.solve();
    step.copy_from_slice(&qp.solution);
    multipliers.fill(0.0);
    let solved = qp.row_multipliers();
    multipliers[..equalities].copy_from_slice(&solved[..equalities]);
    for (i, &problem_row) in sub.selected.iter().enumerate() {
        multipliers[equalities + problem_row] = solved[equalities + i];
    }
    match status {
        DenseQpStatus::Solved => QpOutcome::Solved,
        DenseQpStatus::Infeasible => QpOutcome::Infeasible,
        DenseQpStatus::Failed => QpOutcome::Failed,
    }
}
