//! The SQP's subproblem in Clarabel (an interior-point conic solver), for large or sparse QPs:
//! built once per size with its full pattern (structural zeros kept, presolve off), then
//! updated in place (`update_P/q/A/b`) before each solve. Dense QPs get dense blocks; a
//! sparse problem's QP keeps its Jacobians' and `J^T J`'s patterns.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};

use crate::problem::CscView;
use crate::subproblem::{QpMatrices, QpOutcome, Subproblem};

pub struct ClarabelQp {
    solver: DefaultSolver<f64>,
    p_values: Vec<f64>,
    q: Vec<f64>,
    a_values: Vec<f64>,
    b: Vec<f64>,
    /// A sparse problem's inequality rows in A (the others screened out); empty when dense.
    keep: Vec<bool>,
}

/// Clarabel's own settings the SQP passes on.
#[derive(Debug, Clone, Copy)]
pub struct ClarabelOptions {
    /// Interior-point iterations per QP.
    pub max_iter: u32,
    pub linear_solver: ClarabelLinearSolver,
}

/// The sparse LDL^T factorisation of Clarabel's KKT systems.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ClarabelLinearSolver {
    /// Clarabel's default, QDLDL.
    Qdldl,
    /// faer's supernodal LDL^T.
    Faer,
}

fn qp_settings(options: ClarabelOptions) -> DefaultSettings<f64> {
    let method = match options.linear_solver {
        ClarabelLinearSolver::Qdldl => "qdldl",
        ClarabelLinearSolver::Faer => "faer",
    };
    DefaultSettingsBuilder::default()
        .verbose(false)
        .presolve_enable(false)
        .input_sparse_dropzeros(false)
        .iterative_refinement_enable(false)
        .max_iter(options.max_iter)
        .direct_solve_method(method.into())
        .build()
        .expect("valid Clarabel settings")
}

impl ClarabelQp {
    /// Builds the pattern: P the dense upper triangle; A = [J_eq; J_in(selected); I; -I] dense
    /// in the Jacobian blocks.
    pub fn new(n: usize, equalities: usize, qp_inequalities: usize, options: ClarabelOptions) -> Result<Self, String> {
        let (mut colptr, mut rowval) = (vec![0], Vec::new());
        for j in 0..n {
            rowval.extend(0..=j);
            colptr.push(rowval.len());
        }
        let jacobian_rows = equalities + qp_inequalities;
        let (mut a_colptr, mut a_rowval) = (vec![0], Vec::new());
        for j in 0..n {
            a_rowval.extend(0..jacobian_rows);
            a_rowval.push(jacobian_rows + j);
            a_rowval.push(jacobian_rows + n + j);
            a_colptr.push(a_rowval.len());
        }
        Self::build(n, (colptr, rowval), (a_colptr, a_rowval), (equalities, qp_inequalities), options, Vec::new())
    }

    /// For a sparse problem: P in the pattern of `hessian` (an upper triangle, the diagonal last
    /// in each column), A = [J_eq; J_in(selected); I; -I] in the Jacobians' patterns
    /// (`selected` ascending).
    pub fn sparse(
        hessian: CscView,
        equality: CscView,
        inequality: CscView,
        selected: &[usize],
        options: ClarabelOptions,
    ) -> Result<Self, String> {
        let n = hessian.columns;
        let jacobian_rows = equality.rows + selected.len();
        // The A row of each kept inequality row.
        let mut position = vec![usize::MAX; inequality.rows];
        for (k, &row) in selected.iter().enumerate() {
            position[row] = equality.rows + k;
        }
        let (mut a_colptr, mut a_rowval) = (vec![0], Vec::new());
        for j in 0..n {
            a_rowval.extend_from_slice(&equality.row_indices[equality.column_starts[j]..equality.column_starts[j + 1]]);
            let rows = &inequality.row_indices[inequality.column_starts[j]..inequality.column_starts[j + 1]];
            a_rowval.extend(rows.iter().map(|&r| position[r]).filter(|&p| p != usize::MAX));
            a_rowval.push(jacobian_rows + j);
            a_rowval.push(jacobian_rows + n + j);
            a_colptr.push(a_rowval.len());
        }
        let p = (hessian.column_starts.to_vec(), hessian.row_indices.to_vec());
        let keep = position.iter().map(|&p| p != usize::MAX).collect();
        Self::build(n, p, (a_colptr, a_rowval), (equality.rows, selected.len()), options, keep)
    }

    /// The solver for the patterns of P (upper, diagonal last per column) and A (each column's
    /// bound rows `I`, `-I` last), over `rows` equality and inequality rows.
    fn build(
        n: usize,
        (colptr, rowval): (Vec<usize>, Vec<usize>),
        (a_colptr, a_rowval): (Vec<usize>, Vec<usize>),
        (equalities, inequalities): (usize, usize),
        options: ClarabelOptions,
        keep: Vec<bool>,
    ) -> Result<Self, String> {
        let p_values = vec![0.0; rowval.len()];
        // Start from a valid, nonsingular problem; the real values come before each solve.
        let mut p_start = CscMatrix::new(n, n, colptr, rowval, p_values.clone());
        for j in 0..n {
            p_start.nzval[p_start.colptr[j + 1] - 1] = 1.0;
        }
        let mut a_values = vec![0.0; a_rowval.len()];
        for j in 0..n {
            let end = a_colptr[j + 1];
            a_values[end - 2] = 1.0;
            a_values[end - 1] = -1.0;
        }
        let rows = equalities + inequalities + 2 * n;
        let a = CscMatrix::new(rows, n, a_colptr, a_rowval, a_values.clone());
        let q = vec![0.0; n];
        let b = vec![1.0; rows];
        let mut cones = Vec::new();
        if equalities > 0 {
            cones.push(SupportedConeT::ZeroConeT(equalities));
        }
        cones.push(SupportedConeT::NonnegativeConeT(inequalities + 2 * n));
        let solver =
            DefaultSolver::new(&p_start, &q, &a, &b, &cones, qp_settings(options)).map_err(|e| e.to_string())?;
        Ok(ClarabelQp { solver, p_values, q, a_values, b, keep })
    }

    /// The last solve's interior-point iterations.
    pub fn iterations(&self) -> usize {
        self.solver.info.iterations as usize
    }

    /// Solves the subproblem (its row counts those of `new`); the step goes to `step`, the
    /// rows' multipliers to `multipliers` (problem order, zero for rows left out).
    pub fn solve(&mut self, sub: &Subproblem, step: &mut [f64], multipliers: &mut [f64]) -> QpOutcome {
        let n = step.len();
        self.q.copy_from_slice(sub.gradient);
        let equalities = sub.equality.len();
        let mut k = 0;
        match sub.matrices {
            QpMatrices::Dense { hessian, equality_jacobian, inequality_jacobian } => {
                for col in 0..n {
                    for row in 0..=col {
                        self.p_values[k] = hessian[(row, col)];
                        k += 1;
                    }
                }
                k = 0;
                for col in 0..n {
                    for row in 0..equalities {
                        self.a_values[k] = equality_jacobian[(row, col)];
                        k += 1;
                    }
                    for &row in sub.selected {
                        self.a_values[k] = inequality_jacobian[(row, col)];
                        k += 1;
                    }
                    self.a_values[k] = 1.0;
                    self.a_values[k + 1] = -1.0;
                    k += 2;
                }
            }
            QpMatrices::Sparse { hessian, equality_jacobian, inequality_jacobian } => {
                self.p_values.copy_from_slice(hessian.values);
                for col in 0..n {
                    let eq = &equality_jacobian.values
                        [equality_jacobian.column_starts[col]..equality_jacobian.column_starts[col + 1]];
                    self.a_values[k..k + eq.len()].copy_from_slice(eq);
                    k += eq.len();
                    let range = inequality_jacobian.column_starts[col]..inequality_jacobian.column_starts[col + 1];
                    for (&row, &v) in
                        inequality_jacobian.row_indices[range.clone()].iter().zip(&inequality_jacobian.values[range])
                    {
                        if self.keep[row] {
                            self.a_values[k] = v;
                            k += 1;
                        }
                    }
                    self.a_values[k] = 1.0;
                    self.a_values[k + 1] = -1.0;
                    k += 2;
                }
            }
        }
        for (i, v) in sub.equality.iter().enumerate() {
            self.b[i] = -v;
        }
        for (i, &row) in sub.selected.iter().enumerate() {
            self.b[equalities + i] = -sub.inequality[row];
        }
        let offset = equalities + sub.selected.len();
        for i in 0..n {
            self.b[offset + i] = sub.upper[i];
            self.b[offset + n + i] = -sub.lower[i];
        }
        let updated = self.solver.update_P(&self.p_values).is_ok()
            && self.solver.update_q(&self.q).is_ok()
            && self.solver.update_A(&self.a_values).is_ok()
            && self.solver.update_b(&self.b).is_ok();
        if !updated {
            return QpOutcome::Failed;
        }
        self.solver.solve();
        let solution = &self.solver.solution;
        step.copy_from_slice(&solution.x);
        multipliers.fill(0.0);
        multipliers[..equalities].copy_from_slice(&solution.z[..equalities]);
        for (i, &row) in sub.selected.iter().enumerate() {
            multipliers[equalities + row] = solution.z[equalities + i];
        }
        match solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => QpOutcome::Solved,
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => QpOutcome::Infeasible,
            _ => QpOutcome::Failed,
        }
    }
}
