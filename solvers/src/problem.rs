//! The interface every solver works on: a state with bounds, a stacked weighted cost residual,
//! and equality and inequality constraint rows, each with its Jacobian.
//!
//! The problem is `min_x ||r(x)||^2` subject to `c_eq(x) = 0`, `c_in(x) <= 0` and
//! `lower <= x <= upper`, where `r` stacks `sqrt(rho_i) phi_i(x)` over the cost terms (so the
//! cost is `sum_i rho_i ||phi_i||^2`). Buffers live in the problem, allocated once; a solver reads
//! them after each [`Problem::evaluate`].
//!
//! The Jacobians come dense (end-pose problems: a few rows by a few joints) or in
//! compressed-column form (time-indexed trajectories, whose `T n` columns each touch a few
//! steps' rows): [`Problem::jacobians`]. Each solver takes both.

use nalgebra::DMatrix;
use oxotica_core::KinematicsError;

/// What a solver sees of a problem after an evaluation.
pub trait Problem {
    /// Length of the state.
    fn dof(&self) -> usize;
    /// Lower and upper state bounds (`-inf` / `inf` where there are none).
    fn bounds(&self) -> (&[f64], &[f64]);
    /// Which state entries are angles whose bounds span a full turn: at a bound, the same angle
    /// as `2 pi` back inside it. A solver stopped against such a bound may restart from the
    /// state with the angle carried round. Empty (the default) when none is known.
    fn full_turns(&self) -> &[bool] {
        &[]
    }
    /// Evaluates every row at `x` (and the Jacobians when asked). Errors on a non-finite state.
    fn evaluate(&mut self, x: &[f64], jacobians: bool) -> Result<(), EvaluationError>;
    /// Evaluates the cost rows at `x` at least; the constraint blocks may keep older values.
    /// For a solver that reads only the costs (LevenbergMarquardt): a problem whose constraint
    /// rows are costly (collision distances) skips them. The default evaluates everything.
    fn evaluate_costs(&mut self, x: &[f64], jacobians: bool) -> Result<(), EvaluationError> {
        self.evaluate(x, jacobians)
    }
    /// Weighted cost residual `r`; the cost is `|r|^2`.
    fn cost_residual(&self) -> &[f64];
    /// `c_eq(x)`, driven to 0.
    fn equality(&self) -> &[f64];
    /// `c_in(x)`, kept `<= 0`.
    fn inequality(&self) -> &[f64];
    /// `dr/dx`, `dc_eq/dx`, `dc_in/dx` at the last evaluation with Jacobians: dense or sparse,
    /// always the same form for one problem.
    fn jacobians(&self) -> Jacobians<'_>;

    /// The dense Jacobians, `None` for a sparse problem.
    fn dense_jacobians(&self) -> Option<DenseJacobians<'_>> {
        match self.jacobians() {
            Jacobians::Dense(dense) => Some(dense),
            Jacobians::Sparse(_) => None,
        }
    }

    /// The sparse Jacobians, `None` for a dense problem.
    fn sparse_jacobians(&self) -> Option<SparseJacobians<'_>> {
        match self.jacobians() {
            Jacobians::Sparse(sparse) => Some(sparse),
            Jacobians::Dense(_) => None,
        }
    }

    /// Adds `sum_i lambda_i G_i` over the constraint rows to `hessian` (`multipliers`: the
    /// equality rows, then the inequality rows), `G_i` row `i`'s curvature where the problem
    /// models it (task maps' `add_curvature`), at the last evaluation (with Jacobians). False,
    /// adding nothing, when it models none (the default).
    fn add_constraint_curvature(&mut self, multipliers: &[f64], hessian: &mut DMatrix<f64>) -> bool {
        let _ = (multipliers, hessian);
        false
    }

    /// Whether the problem has equality and inequality rows at all (known before the first
    /// evaluation, when the blocks are still empty).
    fn constraint_blocks(&self) -> (bool, bool) {
        (!self.equality().is_empty(), !self.inequality().is_empty())
    }

    /// The cost `|r|^2` of the last evaluation.
    fn cost(&self) -> f64 {
        self.cost_residual().iter().map(|v| v * v).sum()
    }

    /// Largest constraint violation of the last evaluation: `max(|c_eq|, max(c_in, 0))`.
    fn max_violation(&self) -> f64 {
        let eq = self.equality().iter().fold(0.0f64, |m, v| m.max(v.abs()));
        self.inequality().iter().fold(eq, |m, &v| m.max(v))
    }
}

/// The three Jacobian blocks of a problem, in the form the problem keeps them.
#[derive(Debug, Clone, Copy)]
pub enum Jacobians<'a> {
    Dense(DenseJacobians<'a>),
    Sparse(SparseJacobians<'a>),
}

/// The three Jacobian blocks, dense: `rows x dof` each.
#[derive(Debug, Clone, Copy)]
pub struct DenseJacobians<'a> {
    pub cost: &'a DMatrix<f64>,
    pub equality: &'a DMatrix<f64>,
    pub inequality: &'a DMatrix<f64>,
}

/// A matrix in compressed-column form: the row indices and values of column `j` are at
/// `column_starts[j]..column_starts[j + 1]`, row indices ascending within a column.
#[derive(Debug, Clone, Copy)]
pub struct CscView<'a> {
    pub rows: usize,
    pub columns: usize,
    pub column_starts: &'a [usize],
    pub row_indices: &'a [usize],
    pub values: &'a [f64],
}

impl<'a> CscView<'a> {
    /// `out += alpha * self * v`.
    pub fn mul_add(&self, alpha: f64, v: &[f64], out: &mut [f64]) {
        for (j, &vj) in v.iter().enumerate() {
            let scaled = alpha * vj;
            for k in self.column_starts[j]..self.column_starts[j + 1] {
                out[self.row_indices[k]] += self.values[k] * scaled;
            }
        }
    }

    /// The same pattern with other values (a saved copy of this matrix's).
    pub fn with_values<'b>(&self, values: &'b [f64]) -> CscView<'b>
    where
        'a: 'b,
    {
        CscView { values, ..*self }
    }

    /// The pattern by rows: each row's entries `(index into values, column)`, columns
    /// ascending, `entries[starts[r]..starts[r + 1]]`.
    pub fn rows_pattern(&self) -> (Vec<usize>, Vec<(usize, usize)>) {
        let mut starts = vec![0usize; self.rows + 1];
        for &r in self.row_indices {
            starts[r + 1] += 1;
        }
        for r in 0..self.rows {
            starts[r + 1] += starts[r];
        }
        let mut next = starts.clone();
        let mut entries = vec![(0, 0); self.row_indices.len()];
        for c in 0..self.columns {
            for k in self.column_starts[c]..self.column_starts[c + 1] {
                let r = self.row_indices[k];
                entries[next[r]] = (k, c);
                next[r] += 1;
            }
        }
        (starts, entries)
    }

    /// The largest squared column norm.
    pub fn largest_column_norm_squared(&self) -> f64 {
        (0..self.columns)
            .map(|j| self.values[self.column_starts[j]..self.column_starts[j + 1]].iter().map(|v| v * v).sum::<f64>())
            .fold(0.0, f64::max)
    }

    /// `out = self^T v`.
    pub fn tr_mul(&self, v: &[f64], out: &mut [f64]) {
        for (j, o) in out.iter_mut().enumerate() {
            let range = self.column_starts[j]..self.column_starts[j + 1];
            *o = self.row_indices[range.clone()].iter().zip(&self.values[range]).map(|(&r, &a)| a * v[r]).sum();
        }
    }

    /// Entry `(row, column)` (0 outside the pattern); a binary search down the column.
    pub fn get(&self, row: usize, column: usize) -> f64 {
        let range = self.column_starts[column]..self.column_starts[column + 1];
        match self.row_indices[range.clone()].binary_search(&row) {
            Ok(k) => self.values[range.start + k],
            Err(_) => 0.0,
        }
    }
}

/// The three Jacobian blocks of a problem, sparse.
#[derive(Debug, Clone, Copy)]
pub struct SparseJacobians<'a> {
    pub cost: CscView<'a>,
    pub equality: CscView<'a>,
    pub inequality: CscView<'a>,
}

/// Why a state could not be evaluated.
#[derive(Debug, PartialEq, thiserror::Error)]
pub enum EvaluationError {
    /// A state of the wrong length or with a non-finite value.
    #[error("cannot evaluate the problem: {0}")]
    State(#[from] KinematicsError),
    /// A task produced NaN or an infinity.
    #[error("cannot evaluate the problem: task '{task}' ({map}) gave a non-finite value in its row {row}")]
    NonFinite { task: String, map: String, row: usize },
    /// The dense Jacobian blocks would pass [`MAX_DENSE_ENTRIES`].
    #[error(
        "cannot evaluate the problem: its {rows} rows x {dof} joints pass the limit of {MAX_DENSE_ENTRIES} dense Jacobian entries (a shorter history, fewer collision pairs or joints)"
    )]
    TooLarge { rows: usize, dof: usize },
    /// A sparse problem's Jacobians would pass [`MAX_SPARSE_ENTRIES`].
    #[error(
        "cannot evaluate the problem: its sparse Jacobians would hold more than {MAX_SPARSE_ENTRIES} entries ({steps} steps; fewer steps, rows or collision pairs)"
    )]
    SparseTooLarge { steps: usize },
}

/// The most entries a sparse problem's Jacobians may hold together (a trajectory's: with their
/// row indices and slots some 800 MB), checked before any is allocated.
pub const MAX_SPARSE_ENTRIES: usize = 20_000_000;

/// The most joints a problem may control: the solvers' systems are dense `n x n` (at the
/// limit, 32 MB each, and a factorisation of some 10^9 operations per iteration).
pub const MAX_DENSE_VARIABLES: usize = 2000;

/// The most entries the dense Jacobian blocks of a problem may hold together (rows x joints;
/// 400 MB of doubles).
pub const MAX_DENSE_ENTRIES: usize = 50_000_000;
