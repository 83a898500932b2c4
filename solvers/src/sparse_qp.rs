//! Our primal-dual interior-point QP for sparse problems (time-indexed trajectories), on the
//! banded normal equations: Mehrotra's predictor-corrector for
//! ```text
//! min 1/2 d^T H d + g^T d   s.t.   J_in[selected] d <= -c_in[selected],   lower <= d <= upper
//! ```
//! (no equality rows: those QPs go to Clarabel). Each iteration solves, with `W = Z S^-1` the
//! rows' dual-over-slack weights,
//! ```text
//! (H + J_in^T W_in J_in + W_upper + W_lower) dd = rhs
//! ```
//! whose pattern is `H`'s joined with `J_in^T J_in`'s: block-banded for a trajectory, where an
//! inequality row touches one step (a collision row) or two (a velocity limit). The pattern,
//! its Cholesky set-up ([`SparseCholesky`]) and the slot of every product `J_ia J_ib` in it
//! are found once per pattern; an iteration is one pass over the rows' pairs, one numeric
//! factorisation and two solves (predictor, corrector), with no allocation.
//! [`SparseIpQp::solve_from_working_set`] solves over a few of the rows and adds the ones its
//! step violates: the SQP's way through a trajectory's thousands of mostly idle rows.

use crate::problem::CscView;
use crate::sparse_cholesky::SparseCholesky;
use crate::subproblem::{QpMatrices, QpOutcome, Subproblem};

/// The default iteration limit of one QP ([`SparseIpQp::max_iterations`]).
pub const DEFAULT_MAX_ITERATIONS: usize = 60;
/// The tolerance of one QP.
const TOLERANCE: f64 = 1e-9;
/// The mean complementarity `s^T z / rows` at the answer: its square root bounds how far an
/// almost-active row's slack or multiplier may be from 0.
const COMPLEMENTARITY_TOLERANCE: f64 = 1e-12;
/// The starting point: slacks at least `START_SLACK` from 0, duals at least `START_DUAL` (the
/// previous QP's multipliers when warm-started, else this).
const START_SLACK: f64 = 0.01;
const START_DUAL: f64 = 1e-3;

pub struct SparseIpQp {
    n: usize,
    /// The normal matrix's upper triangle (the diagonal last in each column).
    column_starts: Vec<usize>,
    row_indices: Vec<usize>,
    values: Vec<f64>,
    /// Where each entry of `H`'s upper triangle lands in `values`.
    hessian_slot: Vec<usize>,
    /// The inequality rows' entries, and the slot of each pair `a <= b` of a row's entries,
    /// `pair_slots[pair_starts[i]..]`.
    rows: RowPattern,
    pair_starts: Vec<usize>,
    pair_slots: Vec<usize>,
    /// The `H` and `J_in` patterns this was built for.
    hessian_pattern: (Vec<usize>, Vec<usize>),
    inequality_pattern: (Vec<usize>, Vec<usize>),
    cholesky: SparseCholesky,
    // Iterates and work vectors: rows are the selected inequality rows, then the n upper
    // bounds, then the n lower bounds.
    h: Vec<f64>,
    d: Vec<f64>,
    s: Vec<f64>,
    z: Vec<f64>,
    gd: Vec<f64>,
    residual_dual: Vec<f64>,
    residual_primal: Vec<f64>,
    complementarity: Vec<f64>,
    dd: Vec<f64>,
    ds: Vec<f64>,
    dz: Vec<f64>,
    ds_affine: Vec<f64>,
    dz_affine: Vec<f64>,
    work: Vec<f64>,
    weight: Vec<f64>,
    /// Start each solve's duals from the multipliers handed in (the previous QP's).
    pub warm_start: bool,
    /// Interior-point iterations of one QP (the SQP's `interior_point_max_iterations`).
    pub max_iterations: usize,
    /// Whether the box rows are in the QP being solved (see [`Self::solve`]).
    bounded: bool,
    /// `J_in d` of the last step over every inequality row, and the rows it violated
    /// ([`Self::solve_from_working_set`]).
    moved: Vec<f64>,
    added: Vec<usize>,
    /// Solves in the last [`Self::solve_from_working_set`].
    pub rounds: usize,
    /// Interior-point iterations of the last solve.
    pub iterations: usize,
}

impl SparseIpQp {
    /// For `H` (upper triangle, diagonal last per column) and `J_in` in these patterns.
    pub fn new(hessian: CscView, inequality: CscView) -> Result<Self, String> {
        let n = hessian.columns;
        let (row_starts, row_entries) = inequality.rows_pattern();
        // The pattern: H's entries and every pair of columns sharing a J_in row.
        let mut columns: Vec<Vec<usize>> = (0..n)
            .map(|c| hessian.row_indices[hessian.column_starts[c]..hessian.column_starts[c + 1]].to_vec())
            .collect();
        for r in 0..inequality.rows {
            let entries = &row_entries[row_starts[r]..row_starts[r + 1]];
            for &(_, a) in entries {
                for &(_, b) in entries {
                    if a <= b {
                        columns[b].push(a);
                    }
                }
            }
        }
        let (mut column_starts, mut row_indices) = (vec![0usize], Vec::new());
        for (c, column) in columns.iter_mut().enumerate() {
            column.push(c);
            column.sort_unstable();
            column.dedup();
            row_indices.extend_from_slice(column);
            column_starts.push(row_indices.len());
        }
        let slot = |row: usize, column: usize| -> usize {
            let range = column_starts[column]..column_starts[column + 1];
            range.start + row_indices[range].binary_search(&row).expect("in the pattern")
        };
        let hessian_slot = (0..n)
            .flat_map(|c| (hessian.column_starts[c]..hessian.column_starts[c + 1]).map(move |k| (k, c)))
            .map(|(k, c)| slot(hessian.row_indices[k], c))
            .collect();
        let (mut pair_starts, mut pair_slots) = (vec![0usize], Vec::new());
        for r in 0..inequality.rows {
            let entries = &row_entries[row_starts[r]..row_starts[r + 1]];
            for (i, &(_, a)) in entries.iter().enumerate() {
                for &(_, b) in &entries[i..] {
                    pair_slots.push(slot(a.min(b), a.max(b)));
                }
            }
            pair_starts.push(pair_slots.len());
        }
        let cholesky = SparseCholesky::new(&column_starts, &row_indices).map_err(|e| format!("the QP: {e}"))?;
        let rows = inequality.rows + 2 * n;
        Ok(SparseIpQp {
            n,
            values: vec![0.0; row_indices.len()],
            cholesky,
            column_starts,
            row_indices,
            hessian_slot,
            rows: RowPattern { starts: row_starts, entries: row_entries },
            pair_starts,
            pair_slots,
            hessian_pattern: (hessian.column_starts.to_vec(), hessian.row_indices.to_vec()),
            inequality_pattern: (inequality.column_starts.to_vec(), inequality.row_indices.to_vec()),
            h: vec![0.0; rows],
            d: vec![0.0; n],
            s: vec![0.0; rows],
            z: vec![0.0; rows],
            gd: vec![0.0; rows],
            residual_dual: vec![0.0; n],
            residual_primal: vec![0.0; rows],
            complementarity: vec![0.0; rows],
            dd: vec![0.0; n],
            ds: vec![0.0; rows],
            dz: vec![0.0; rows],
            ds_affine: vec![0.0; rows],
            dz_affine: vec![0.0; rows],
            work: vec![0.0; rows],
            weight: vec![0.0; rows],
            warm_start: false,
            max_iterations: DEFAULT_MAX_ITERATIONS,
            bounded: true,
            moved: vec![0.0; inequality.rows],
            added: Vec::with_capacity(inequality.rows),
            rounds: 0,
            iterations: 0,
        })
    }

    /// Whether `H` and `J_in` still have the patterns this was built for.
    pub fn fits(&self, hessian: CscView, inequality: CscView) -> bool {
        hessian.column_starts == self.hessian_pattern.0.as_slice()
            && hessian.row_indices == self.hessian_pattern.1.as_slice()
            && inequality.column_starts == self.inequality_pattern.0.as_slice()
            && inequality.row_indices == self.inequality_pattern.1.as_slice()
    }

    /// Solves `sub` (sparse matrices, no equality rows): the step goes to `step`, the
    /// inequality rows' multipliers to `multipliers` (problem order, zero for rows left out).
    ///
    /// The box `lower <= d <= upper` (the trust region and the joint limits: `2 n` rows, as
    /// many as a trajectory's other rows or far more) rarely binds an SQP step, so the QP is
    /// first solved without it; only a step that leaves the box is solved again with it.
    pub fn solve(&mut self, sub: &Subproblem, step: &mut [f64], multipliers: &mut [f64]) -> QpOutcome {
        let QpMatrices::Sparse { hessian, inequality_jacobian: j_in, .. } = sub.matrices else {
            return QpOutcome::Failed;
        };
        if !sub.equality.is_empty() || !self.fits(hessian, j_in) {
            return QpOutcome::Failed;
        }
        let mut iterations = 0;
        let mut outcome = QpOutcome::Failed;
        for bounded in [false, true] {
            self.bounded = bounded;
            outcome = self.interior_point(sub, hessian, j_in, multipliers);
            iterations += self.iterations;
            let inside = |(i, d): (usize, &f64)| *d >= sub.lower[i] && *d <= sub.upper[i];
            if outcome == QpOutcome::Solved && (bounded || self.d.iter().enumerate().all(inside)) {
                break;
            }
        }
        self.iterations = iterations;
        step.copy_from_slice(&self.d);
        multipliers.fill(0.0);
        for (k, &row) in sub.selected.iter().enumerate() {
            multipliers[row] = self.z[k];
        }
        outcome
    }

    /// Solves `sub` over all its selected rows (sorted) starting from the working set `working`
    /// of them (sorted; left holding the final one). While the step violates a selected row
    /// outside the set, the rows it moved within reach of 0 (`c_i + 2 |J_i d| >= 0`, the
    /// violated ones among them) join and the QP is solved again (warm). The answer is then the
    /// one over every selected row: it solves a QP over fewer rows and meets the others. A
    /// trajectory's step brings few of its thousands of rows near 0, so the working set stays
    /// small. After `ROUNDS` solves, the QP takes every row.
    pub fn solve_from_working_set(
        &mut self,
        sub: &Subproblem,
        working: &mut Vec<usize>,
        step: &mut [f64],
        multipliers: &mut [f64],
    ) -> QpOutcome {
        /// How far a linearised row may exceed 0 at the step and still count as met.
        const VIOLATION: f64 = 1e-9;
        const ROUNDS: usize = 20;
        let QpMatrices::Sparse { inequality_jacobian: j_in, .. } = sub.matrices else {
            return QpOutcome::Failed;
        };
        let mut iterations = 0;
        self.rounds = 0;
        loop {
            self.rounds += 1;
            if self.rounds > ROUNDS {
                working.clear();
                working.extend_from_slice(sub.selected);
            }
            let outcome = self.solve(&Subproblem { selected: working, ..*sub }, step, multipliers);
            iterations += self.iterations;
            self.iterations = iterations;
            if outcome != QpOutcome::Solved {
                return outcome;
            }
            self.moved.fill(0.0);
            j_in.mul_add(1.0, step, &mut self.moved);
            // The selected rows outside the working set (both sorted) the step brought near.
            self.added.clear();
            let mut violated = false;
            let mut inside = working.iter().peekable();
            for &i in sub.selected {
                let (c, moved) = (sub.inequality[i], self.moved[i]);
                if inside.next_if_eq(&&i).is_none() && c + 2.0 * moved.abs() >= 0.0 {
                    self.added.push(i);
                    violated |= c + moved > VIOLATION;
                }
            }
            if !violated {
                return outcome;
            }
            working.extend_from_slice(&self.added);
            working.sort_unstable();
        }
    }

    /// `J_in d` of the last [`Self::solve_from_working_set`]'s step, every inequality row.
    pub fn moved(&self) -> &[f64] {
        &self.moved
    }

    /// The rows of the QP now solved: the selected ones, and the box's `2 n` when bounded.
    fn rows(&self, selected: usize) -> usize {
        selected + if self.bounded { 2 * self.n } else { 0 }
    }

    /// Mehrotra's iterations from the starting point; the answer stays in `d`, `s`, `z`.
    fn interior_point(&mut self, sub: &Subproblem, hessian: CscView, j_in: CscView, multipliers: &[f64]) -> QpOutcome {
        let (n, m) = (self.n, sub.selected.len());
        let rows = self.rows(m);
        // The right-hand sides of the rows: the selected inequalities, the upper bounds, the
        // lower bounds (as -d <= -lower).
        for (k, &r) in sub.selected.iter().enumerate() {
            self.h[k] = -sub.inequality[r];
        }
        if self.bounded {
            for i in 0..n {
                self.h[m + i] = sub.upper[i];
                self.h[m + n + i] = -sub.lower[i];
            }
        }
        if self.h[..rows].iter().any(|v| !v.is_finite()) {
            return QpOutcome::Failed;
        }
        let h_norm = self.h[..rows].iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let g_norm = sub.gradient.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        // Start at d = 0 (inside the trust box) with slacks at least START_SLACK from 0: an SQP
        // step's rows are near active (slacks of centimetres), and starting closer to them than
        // 1 saves a quarter of the iterations (posts trajectory, T = 100: 145 -> 105). Warm, the
        // duals start at the previous QP's multipliers (floored): rows active then are likely
        // active now (73 -> 54 iterations over that solve's 8 QPs); cold, at START_DUAL.
        self.d.fill(0.0);
        for k in 0..rows {
            self.s[k] = self.h[k].max(START_SLACK);
            self.z[k] = START_DUAL;
        }
        if self.warm_start {
            for (k, &row) in sub.selected.iter().enumerate() {
                self.z[k] = multipliers[row].max(START_DUAL);
            }
        }
        self.iterations = 0;
        let mut converged = false;
        for _ in 0..self.max_iterations {
            self.iterations += 1;
            // r_d = H d + g + G^T z and r_p = G d + s - h.
            symmetric_upper_mul(hessian, &self.d, &mut self.residual_dual);
            for (r, &g) in self.residual_dual.iter_mut().zip(sub.gradient) {
                *r += g;
            }
            self.rows.add_transpose_mul(j_in, sub.selected, self.bounded, &self.z, &mut self.residual_dual);
            self.rows.mul(j_in, sub.selected, self.bounded, &self.d, &mut self.gd);
            let mut primal = 0.0f64;
            for k in 0..rows {
                self.residual_primal[k] = self.gd[k] + self.s[k] - self.h[k];
                primal = primal.max(self.residual_primal[k].abs());
            }
            let dual = self.residual_dual.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            let mu = (0..rows).map(|k| self.s[k] * self.z[k]).sum::<f64>() / rows.max(1) as f64;
            if !(mu.is_finite() && primal.is_finite() && dual.is_finite()) {
                break;
            }
            if primal <= TOLERANCE * (1.0 + h_norm)
                && dual <= TOLERANCE * (1.0 + g_norm)
                && mu <= COMPLEMENTARITY_TOLERANCE
            {
                converged = true;
                break;
            }
            for k in 0..rows {
                self.weight[k] = self.z[k] / self.s[k];
            }
            if !self.factorise(hessian, j_in, sub.selected) {
                break;
            }
            // Predictor (affine scaling): r_c = S Z e.
            for k in 0..rows {
                self.complementarity[k] = self.s[k] * self.z[k];
            }
            self.newton_step(j_in, sub.selected);
            self.ds_affine[..rows].copy_from_slice(&self.ds[..rows]);
            self.dz_affine[..rows].copy_from_slice(&self.dz[..rows]);
            let alpha = step_length(&self.s[..rows], &self.z[..rows], &self.ds[..rows], &self.dz[..rows]);
            let mu_affine =
                (0..rows).map(|k| (self.s[k] + alpha * self.ds[k]) * (self.z[k] + alpha * self.dz[k])).sum::<f64>()
                    / rows.max(1) as f64;
            let sigma = (mu_affine / mu).powi(3).min(1.0);
            // Corrector: r_c = S Z e + dS_aff dZ_aff e - sigma mu e.
            for k in 0..rows {
                self.complementarity[k] = self.s[k] * self.z[k] + self.ds_affine[k] * self.dz_affine[k] - sigma * mu;
            }
            self.newton_step(j_in, sub.selected);
            let alpha =
                (0.99 * step_length(&self.s[..rows], &self.z[..rows], &self.ds[..rows], &self.dz[..rows])).min(1.0);
            for i in 0..n {
                self.d[i] += alpha * self.dd[i];
            }
            for k in 0..rows {
                self.s[k] += alpha * self.ds[k];
                self.z[k] += alpha * self.dz[k];
            }
        }
        if converged { QpOutcome::Solved } else { QpOutcome::Failed }
    }

    /// `H + G^T W G` into `values` and its numeric Cholesky; false when it fails.
    fn factorise(&mut self, hessian: CscView, j_in: CscView, selected: &[usize]) -> bool {
        let (n, m) = (self.n, selected.len());
        self.values.fill(0.0);
        for (k, &v) in hessian.values.iter().enumerate() {
            self.values[self.hessian_slot[k]] += v;
        }
        for (k, &r) in selected.iter().enumerate() {
            let w = self.weight[k];
            let entries = self.rows.of(r);
            let mut pair = self.pair_starts[r];
            for (i, &(a, _)) in entries.iter().enumerate() {
                let wa = w * j_in.values[a];
                for &(b, _) in &entries[i..] {
                    self.values[self.pair_slots[pair]] += wa * j_in.values[b];
                    pair += 1;
                }
            }
        }
        if self.bounded {
            for i in 0..n {
                let diagonal = self.column_starts[i + 1] - 1;
                self.values[diagonal] += self.weight[m + i] + self.weight[m + n + i];
            }
        }
        self.cholesky.factorise(&self.column_starts, &self.row_indices, &self.values)
    }

    /// The Newton step for the complementarity residual in `complementarity` (the factorised
    /// normal matrix at hand): `dd`, `ds`, `dz`.
    fn newton_step(&mut self, j_in: CscView, selected: &[usize]) {
        let rows = self.rows(selected.len());
        // rhs = -r_d - G^T S^-1 (Z r_p - r_c)
        for k in 0..rows {
            self.work[k] = (self.z[k] * self.residual_primal[k] - self.complementarity[k]) / self.s[k];
        }
        self.dd.fill(0.0);
        self.rows.add_transpose_mul(j_in, selected, self.bounded, &self.work, &mut self.dd);
        for (out, &r) in self.dd.iter_mut().zip(&self.residual_dual) {
            *out = -r - *out;
        }
        self.cholesky.solve_in_place(&mut self.dd);
        // ds = -r_p - G dd, dz = S^-1 (-r_c - Z ds)
        self.rows.mul(j_in, selected, self.bounded, &self.dd, &mut self.gd);
        for k in 0..rows {
            self.ds[k] = -self.residual_primal[k] - self.gd[k];
            self.dz[k] = (-self.complementarity[k] - self.z[k] * self.ds[k]) / self.s[k];
        }
    }
}

/// `G = [J_in[selected]; I; -I]` by rows: each inequality row's entries (the index of its value
/// in the Jacobian's and its column), `entries[starts[i]..starts[i + 1]]`.
struct RowPattern {
    starts: Vec<usize>,
    entries: Vec<(usize, usize)>,
}

impl RowPattern {
    fn of(&self, row: usize) -> &[(usize, usize)] {
        &self.entries[self.starts[row]..self.starts[row + 1]]
    }

    /// `out += G^T v` (`v` over the QP's rows, `out` over the columns).
    fn add_transpose_mul(&self, j_in: CscView, selected: &[usize], bounded: bool, v: &[f64], out: &mut [f64]) {
        let (n, m) = (out.len(), selected.len());
        for (k, &r) in selected.iter().enumerate() {
            for &(index, column) in self.of(r) {
                out[column] += j_in.values[index] * v[k];
            }
        }
        if bounded {
            for (i, o) in out.iter_mut().enumerate() {
                *o += v[m + i] - v[m + n + i];
            }
        }
    }

    /// `out = G x` (`x` over the columns, `out` over the QP's rows).
    fn mul(&self, j_in: CscView, selected: &[usize], bounded: bool, x: &[f64], out: &mut [f64]) {
        let (n, m) = (x.len(), selected.len());
        for (k, &r) in selected.iter().enumerate() {
            out[k] = self.of(r).iter().map(|&(index, column)| j_in.values[index] * x[column]).sum();
        }
        if bounded {
            for (i, &xi) in x.iter().enumerate() {
                out[m + i] = xi;
                out[m + n + i] = -xi;
            }
        }
    }
}

/// `out = H x` from `H`'s upper triangle.
fn symmetric_upper_mul(h: CscView, x: &[f64], out: &mut [f64]) {
    out.fill(0.0);
    for c in 0..h.columns {
        for k in h.column_starts[c]..h.column_starts[c + 1] {
            let (r, v) = (h.row_indices[k], h.values[k]);
            out[r] += v * x[c];
            if r != c {
                out[c] += v * x[r];
            }
        }
    }
}

/// The largest `alpha <= 1` keeping `s + alpha ds` and `z + alpha dz` non-negative.
fn step_length(s: &[f64], z: &[f64], ds: &[f64], dz: &[f64]) -> f64 {
    let mut alpha = 1.0f64;
    for (v, dv) in s.iter().zip(ds).chain(z.iter().zip(dz)) {
        if *dv < 0.0 {
            alpha = alpha.min(-v / dv);
        }
    }
    alpha
}
