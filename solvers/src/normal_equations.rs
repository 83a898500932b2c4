//! The Gauss–Newton normal equations `H = J^T J`, `g = J^T r` and the damped solve
//! `(H + lambda I) d = -g` on the free variables, for a dense or a sparse Jacobian.
//!
//! Dense: nalgebra, `n x n`. Sparse (time-indexed problems): `H`'s pattern (the pairs of
//! columns of `J` that share a row: block-banded for a trajectory) is found once, its
//! Cholesky set up once ([`SparseCholesky`]: band storage for a band), and every assembly and
//! numeric factorisation after that fills the same buffers: nothing allocates, nothing dense
//! in the `n` of a trajectory.

use nalgebra::{DMatrix, DVector};
use oxotica_core::dense::{cholesky_in_place, dot, solve_with_cholesky};

use crate::problem::{CscView, Jacobians, Problem};
use crate::sparse_cholesky::SparseCholesky;

/// `H = J^T J` of a sparse `J`: its upper triangle in compressed-column form, with the
/// factorisation's fixed parts.
pub struct SparseNormal {
    /// `J`'s pattern, to tell whether a later Jacobian still fits.
    jacobian_starts: Vec<usize>,
    jacobian_rows: Vec<usize>,
    /// Upper triangle of `H` (row indices ascending, the diagonal last in each column).
    pub column_starts: Vec<usize>,
    pub row_indices: Vec<usize>,
    pub values: Vec<f64>,
    /// The damped, masked system handed to the factorisation.
    system: Vec<f64>,
    cholesky: SparseCholesky,
    /// `J`'s column `j` scattered over the rows, for the column products.
    scattered: Vec<f64>,
}

impl SparseNormal {
    /// Finds `H`'s pattern from `J`'s and factorises it symbolically.
    pub fn new(j: CscView) -> Result<Self, String> {
        let n = j.columns;
        let (row_starts, row_entries) = j.rows_pattern();
        // Column c of H's upper triangle: every column i <= c sharing a row with c.
        let mut marked = vec![usize::MAX; n];
        let (mut column_starts, mut row_indices) = (vec![0usize], Vec::new());
        for c in 0..n {
            let first = row_indices.len();
            for &r in &j.row_indices[j.column_starts[c]..j.column_starts[c + 1]] {
                for &(_, i) in &row_entries[row_starts[r]..row_starts[r + 1]] {
                    if i < c && marked[i] != c {
                        marked[i] = c;
                        row_indices.push(i);
                    }
                }
            }
            row_indices[first..].sort_unstable();
            row_indices.push(c); // the diagonal, always there (the damping)
            column_starts.push(row_indices.len());
        }
        let cholesky =
            SparseCholesky::new(&column_starts, &row_indices).map_err(|e| format!("the normal equations: {e}"))?;
        let nnz = row_indices.len();
        Ok(SparseNormal {
            jacobian_starts: j.column_starts.to_vec(),
            jacobian_rows: j.row_indices.to_vec(),
            cholesky,
            values: vec![0.0; nnz],
            system: vec![0.0; nnz],
            column_starts,
            row_indices,
            scattered: vec![0.0; j.rows],
        })
    }

    /// Whether `j` has the pattern this was built for.
    pub fn fits(&self, j: CscView) -> bool {
        j.column_starts == self.jacobian_starts.as_slice() && j.row_indices == self.jacobian_rows.as_slice()
    }

    pub fn dof(&self) -> usize {
        self.column_starts.len() - 1
    }

    /// `H = J^T J` into `values`.
    pub fn assemble(&mut self, j: CscView) {
        let n = self.dof();
        for c in 0..n {
            let column = j.column_starts[c]..j.column_starts[c + 1];
            for (&r, &v) in j.row_indices[column.clone()].iter().zip(&j.values[column.clone()]) {
                self.scattered[r] = v;
            }
            for k in self.column_starts[c]..self.column_starts[c + 1] {
                let i = self.row_indices[k];
                let other = j.column_starts[i]..j.column_starts[i + 1];
                self.values[k] = j.row_indices[other.clone()]
                    .iter()
                    .zip(&j.values[other])
                    .map(|(&r, &v)| v * self.scattered[r])
                    .sum();
            }
            for &r in &j.row_indices[column] {
                self.scattered[r] = 0.0;
            }
        }
    }

    /// `s^T H s` from the upper triangle.
    pub fn quadratic_form(&self, s: &[f64]) -> f64 {
        let mut total = 0.0;
        for c in 0..self.dof() {
            for k in self.column_starts[c]..self.column_starts[c + 1] {
                let i = self.row_indices[k];
                let twice = if i == c { 1.0 } else { 2.0 };
                total += twice * self.values[k] * s[i] * s[c];
            }
        }
        total
    }

    /// `H`'s upper triangle with `values` in its pattern.
    pub fn view<'a>(&'a self, values: &'a [f64]) -> CscView<'a> {
        let n = self.dof();
        CscView { rows: n, columns: n, column_starts: &self.column_starts, row_indices: &self.row_indices, values }
    }

    /// Index of `H[(c, c)]` in `values`.
    pub fn diagonal_index(&self, c: usize) -> usize {
        self.column_starts[c + 1] - 1
    }

    /// Solves `(H + damping I) d = rhs` on the free variables (`d = 0` on the others), `rhs`
    /// in `step` on entry; false when the factorisation fails (not positive definite).
    pub fn solve(&mut self, free: &[bool], damping: f64, step: &mut [f64]) -> bool {
        let n = self.dof();
        for c in 0..n {
            for k in self.column_starts[c]..self.column_starts[c + 1] {
                let i = self.row_indices[k];
                self.system[k] = if free[i] && free[c] { self.values[k] } else { 0.0 };
            }
            let diagonal = self.diagonal_index(c);
            self.system[diagonal] += if free[c] { damping } else { 1.0 };
            if !free[c] {
                step[c] = 0.0;
            }
        }
        if !self.cholesky.factorise(&self.column_starts, &self.row_indices, &self.system) {
            return false;
        }
        self.cholesky.solve_in_place(step);
        true
    }
}

/// The normal equations of one problem, in its Jacobians' form.
pub enum NormalEquations {
    Dense { hessian: DMatrix<f64>, system: DMatrix<f64> },
    Sparse(Box<SparseNormal>),
}

impl NormalEquations {
    /// Built for the problem's Jacobians at its last evaluation.
    pub fn for_problem(problem: &dyn Problem) -> Result<Self, String> {
        Ok(match problem.jacobians() {
            Jacobians::Dense(_) => {
                let n = problem.dof();
                NormalEquations::Dense { hessian: DMatrix::zeros(n, n), system: DMatrix::zeros(n, n) }
            }
            Jacobians::Sparse(sparse) => NormalEquations::Sparse(Box::new(SparseNormal::new(sparse.cost)?)),
        })
    }

    /// Whether these buffers take the problem as it is now evaluated.
    pub fn fits(&self, problem: &dyn Problem) -> bool {
        match (self, problem.jacobians()) {
            (NormalEquations::Dense { hessian, .. }, Jacobians::Dense(_)) => hessian.nrows() == problem.dof(),
            (NormalEquations::Sparse(normal), Jacobians::Sparse(sparse)) => normal.fits(sparse.cost),
            _ => false,
        }
    }

    /// `g = J^T r` and `H = J^T J` from the problem's current cost rows.
    pub fn assemble(&mut self, problem: &dyn Problem, gradient: &mut DVector<f64>) {
        let r = problem.cost_residual();
        match (self, problem.jacobians()) {
            (NormalEquations::Dense { hessian, .. }, Jacobians::Dense(dense)) => {
                // Column dot products on the contiguous columns, the upper triangle mirrored:
                // nalgebra's generic products took 18 % of a pose IK solve's instructions.
                let (rows, n) = dense.cost.shape();
                let (j, h) = (dense.cost.as_slice(), hessian.as_mut_slice());
                let column = |c: usize| &j[c * rows..(c + 1) * rows];
                for c in 0..n {
                    let cc = column(c);
                    gradient[c] = dot(cc, r);
                    for i in 0..=c {
                        let value = dot(column(i), cc);
                        h[c * n + i] = value;
                        h[i * n + c] = value;
                    }
                }
            }
            (NormalEquations::Sparse(normal), Jacobians::Sparse(sparse)) => {
                sparse.cost.tr_mul(r, gradient.as_mut_slice());
                normal.assemble(sparse.cost);
            }
            _ => unreachable!("the normal equations are built for the problem's Jacobian form"),
        }
    }

    /// The decrease `-(g^T s + 1/2 s^T H s)` the Gauss–Newton model predicts for the step `s`,
    /// from the assembled `g` and `H` alone.
    pub fn model_decrease(&self, gradient: &DVector<f64>, step: &DVector<f64>) -> f64 {
        let curvature = match self {
            NormalEquations::Dense { hessian, .. } => {
                hessian.column_iter().zip(step.iter()).map(|(column, s_j)| s_j * column.dot(step)).sum()
            }
            NormalEquations::Sparse(normal) => normal.quadratic_form(step.as_slice()),
        };
        -(gradient.dot(step) + 0.5 * curvature)
    }

    /// `H[(i, i)]`.
    pub fn diagonal(&self, i: usize) -> f64 {
        match self {
            NormalEquations::Dense { hessian, .. } => hessian[(i, i)],
            NormalEquations::Sparse(normal) => normal.values[normal.diagonal_index(i)],
        }
    }

    /// Solves `(H + damping I) d = rhs` on the free variables (`d = 0` on the others), `rhs`
    /// in `step` on entry; false when the factorisation fails.
    pub fn solve(&mut self, free: &[bool], damping: f64, step: &mut DVector<f64>) -> bool {
        match self {
            NormalEquations::Dense { hessian, system } => {
                let n = free.len();
                for j in 0..n {
                    for i in 0..n {
                        system[(i, j)] = if free[i] && free[j] { hessian[(i, j)] } else { 0.0 };
                    }
                    system[(j, j)] += if free[j] { damping } else { 1.0 };
                    if !free[j] {
                        step[j] = 0.0;
                    }
                }
                let factored = cholesky_in_place(system.as_mut_slice(), n).is_ok();
                if factored {
                    solve_with_cholesky(system.as_slice(), step.as_mut_slice(), n);
                }
                factored
            }
            NormalEquations::Sparse(normal) => normal.solve(free, damping, step.as_mut_slice()),
        }
    }
}

/// `|r + J s|^2`: the cost the linear model predicts after the step `s`.
pub fn linearised_cost(problem: &dyn Problem, step: &[f64], scratch: &mut Vec<f64>) -> f64 {
    let r = problem.cost_residual();
    scratch.clear();
    scratch.extend_from_slice(r);
    match problem.jacobians() {
        Jacobians::Dense(dense) => {
            let mut out = nalgebra::DVectorViewMut::from_slice(scratch, r.len());
            out.gemv(1.0, dense.cost, &nalgebra::DVectorView::from_slice(step, step.len()), 1.0);
        }
        Jacobians::Sparse(sparse) => sparse.cost.mul_add(1.0, step, scratch),
    }
    scratch.iter().map(|v| v * v).sum()
}
