//! A small dense convex QP solver: Goldfarb and Idnani's dual active-set method, in a
//! workspace allocated once, warm-started from the last active set.
//!
//! It solves
//! ```text
//! min 1/2 d^T H d + g^T d   s.t.   a_i^T d = b_i (i < equalities),   a_i^T d <= b_i (the rest),
//!                                  lower <= d <= upper
//! ```
//! for a positive definite `H` (the SQP's damped Hessian). The method (Goldfarb & Idnani,
//! Math. Programming 27, 1983) starts at the unconstrained minimum `-H^-1 g` and adds violated
//! constraints one at a time, dropping an active one whose multiplier would turn negative, so
//! every iterate is the optimum of the QP on its active set with non-negative multipliers: it
//! needs no feasible start, and its work grows with the rows that become active, not with all
//! rows (a scan of `a_i^T d` per addition is the only per-row cost). It keeps `J = L^-T Q` and
//! the triangular `R` of the active normals, updated by Givens rotations on each addition and
//! removal (the factors of eiquadprog / quadprog's `qpgen2`).
//!
//! Warm start: the constraints active at the previous solve are tried first, in their order,
//! when they are violated at the current iterate. Each addition is an ordinary step of the
//! method, so the answer is the same; what changes is that the rows that end active go in
//! first, and fewer are added only to be dropped again.
//!
//! A `Solved` answer is checked once before it is returned (finite, every row and bound met to
//! a thousand times the rounding threshold): data too badly scaled for the method ends
//! `Failed` instead (found by the `dense_qp` fuzz target: a gradient of 1e300). Nothing is
//! allocated after [`DenseQp::resize`].

use nalgebra::DMatrix;

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DenseQpStatus {
    Solved,
    /// No point meets the constraints (a violated row cannot be added, or the equalities are
    /// inconsistent).
    Infeasible,
    /// `H` is not numerically positive definite, the data is not finite, or the iteration
    /// limit was reached.
    Failed,
}

/// The problem, the answer and the workspace.
pub struct DenseQp {
    n: usize,
    equalities: usize,
    inequalities: usize,
    /// `H` (the lower triangle is read); `n x n`.
    pub hessian: DMatrix<f64>,
    pub gradient: Vec<f64>,
    /// Bounds on `d` (infinite where there is none).
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    /// Constraint rows `a_i`, column-major with column stride `capacity` (a scan of every
    /// row's `a_i^T d` runs down the columns).
    columns: Vec<f64>,
    capacity: usize,
    rhs: Vec<f64>,
    /// `a_i^T d` of every row at the current solution, and each row's norm.
    products: Vec<f64>,
    norms: Vec<f64>,
    /// The answer `d`.
    pub solution: Vec<f64>,
    /// Multipliers of the rows (see [`DenseQp::row_multipliers`]) and of the bounds (`upper`
    /// then `lower`, `>= 0`).
    row_multipliers: Vec<f64>,
    pub bound_multipliers: Vec<f64>,
    /// Additions and removals of the last solve.
    pub iterations: usize,
    /// Try the previous solve's active set first (on by default).
    pub warm_start: bool,

    // Workspace.
    factor: DMatrix<f64>,
    r: DMatrix<f64>,
    normal: Vec<f64>,
    d: Vec<f64>,
    z: Vec<f64>,
    dual_step: Vec<f64>,
    /// Multipliers by active position (`active[k]`'s multiplier is `u[k]`; `u[q]` the candidate's).
    u: Vec<f64>,
    active: Vec<usize>,
    is_active: Vec<bool>,
    /// Constraint ids active at the end of the last solve, in the order they were added.
    previous: Vec<usize>,
    previous_count: usize,
}

impl DenseQp {
    pub fn new(n: usize) -> Self {
        let mut qp = DenseQp {
            n: 0,
            equalities: 0,
            inequalities: 0,
            hessian: DMatrix::zeros(0, 0),
            gradient: Vec::new(),
            lower: Vec::new(),
            upper: Vec::new(),
            columns: Vec::new(),
            capacity: 0,
            rhs: Vec::new(),
            products: Vec::new(),
            norms: Vec::new(),
            solution: Vec::new(),
            row_multipliers: Vec::new(),
            bound_multipliers: Vec::new(),
            iterations: 0,
            warm_start: true,
            factor: DMatrix::zeros(0, 0),
            r: DMatrix::zeros(0, 0),
            normal: Vec::new(),
            d: Vec::new(),
            z: Vec::new(),
            dual_step: Vec::new(),
            u: Vec::new(),
            active: Vec::new(),
            is_active: Vec::new(),
            previous: Vec::new(),
            previous_count: 0,
        };
        qp.resize(n, 0, 0);
        qp
    }

    /// Sizes the problem: `n` variables, constraint rows (equalities first); the caller then
    /// fills the Hessian, gradient, bounds and rows before each solve. Allocates only when
    /// `n` changes (then the warm start is forgotten) or the rows pass every earlier count.
    pub fn resize(&mut self, n: usize, equalities: usize, inequalities: usize) {
        let m = equalities + inequalities;
        if n != self.n || self.solution.is_empty() {
            self.n = n;
            self.hessian = DMatrix::zeros(n, n);
            self.gradient = vec![0.0; n];
            self.lower = vec![f64::NEG_INFINITY; n];
            self.upper = vec![f64::INFINITY; n];
            self.solution = vec![0.0; n];
            self.bound_multipliers = vec![0.0; 2 * n];
            self.factor = DMatrix::zeros(n, n);
            self.r = DMatrix::zeros(n, n);
            self.normal = vec![0.0; n];
            self.d = vec![0.0; n];
            self.z = vec![0.0; n];
            self.dual_step = vec![0.0; n];
            self.u = vec![0.0; n + 1];
            self.active = vec![0; n + 1];
            self.previous = vec![0; n];
            self.previous_count = 0;
            self.capacity = 0;
            self.columns.clear();
            self.is_active = vec![false; 2 * n];
        }
        if m > self.capacity {
            // Grow geometrically: a history that gains a row per cycle reallocates rarely.
            let capacity = m.max(2 * self.capacity);
            let mut columns = vec![0.0; capacity * n];
            for c in 0..n {
                let old = &self.columns[c * self.capacity..(c + 1) * self.capacity];
                columns[c * capacity..c * capacity + self.capacity].copy_from_slice(old);
            }
            self.columns = columns;
            self.capacity = capacity;
            self.rhs.resize(capacity, 0.0);
            self.row_multipliers.resize(capacity, 0.0);
            self.products.resize(capacity, 0.0);
            self.norms.resize(capacity, 0.0);
            self.is_active.resize(2 * n + capacity, false);
        }
        self.equalities = equalities;
        self.inequalities = inequalities;
    }

    pub fn variables(&self) -> usize {
        self.n
    }

    /// The rows' multipliers in the Lagrangian `f + sum lambda_i (a_i^T d - b_i)`: `>= 0` for
    /// inequalities, zero where inactive.
    pub fn row_multipliers(&self) -> &[f64] {
        &self.row_multipliers[..self.equalities + self.inequalities]
    }

    /// Column `c` of the rows (one entry per row), to fill.
    pub fn column_mut(&mut self, c: usize) -> &mut [f64] {
        let m = self.equalities + self.inequalities;
        &mut self.columns[c * self.capacity..c * self.capacity + m]
    }

    /// The right-hand sides `b` (one per row), to fill.
    pub fn rhs_mut(&mut self) -> &mut [f64] {
        let m = self.equalities + self.inequalities;
        &mut self.rhs[..m]
    }

    /// Sets row `i`: `a_i^T d = b` for `i < equalities`, `a_i^T d <= b` after.
    pub fn set_row(&mut self, i: usize, a: &[f64], b: f64) {
        for (c, &v) in a.iter().enumerate() {
            self.columns[c * self.capacity + i] = v;
        }
        self.rhs[i] = b;
    }

    /// Row `i`'s coefficient `c`.
    fn at(&self, i: usize, c: usize) -> f64 {
        self.columns[c * self.capacity + i]
    }

    fn row_dot(&self, i: usize, v: &[f64]) -> f64 {
        v.iter().enumerate().map(|(c, x)| self.at(i, c) * x).sum()
    }

    /// `a_i^T d` of every row at the current solution, down the columns.
    fn update_products(&mut self) {
        let m = self.equalities + self.inequalities;
        let products = &mut self.products[..m];
        products.fill(0.0);
        for (c, &x) in self.solution.iter().enumerate() {
            if x == 0.0 {
                continue;
            }
            let column = &self.columns[c * self.capacity..c * self.capacity + m];
            for (p, a) in products.iter_mut().zip(column) {
                *p += a * x;
            }
        }
    }

    fn update_norms(&mut self) {
        let m = self.equalities + self.inequalities;
        let norms = &mut self.norms[..m];
        norms.fill(0.0);
        for c in 0..self.n {
            let column = &self.columns[c * self.capacity..c * self.capacity + m];
            for (s, a) in norms.iter_mut().zip(column) {
                *s += a * a;
            }
        }
        norms.iter_mut().for_each(|s| *s = s.sqrt());
    }

    /// Forgets the warm start.
    pub fn cold_start(&mut self) {
        self.previous_count = 0;
    }

    /// The constraint ids: `d_i <= upper_i` is `i`, `-d_i <= -lower_i` is `n + i`, row `k` is
    /// `2n + k` (so a row's id does not move when the row count does). Fills `self.normal` with
    /// the id's `-a` (the method's `n^T d >= b'` form) and returns `b' = -b`.
    fn load_normal(&mut self, id: usize) -> f64 {
        let n = self.n;
        if id >= 2 * n {
            let k = id - 2 * n;
            for c in 0..n {
                self.normal[c] = -self.columns[c * self.capacity + k];
            }
            -self.rhs[k]
        } else {
            self.normal.fill(0.0);
            if id < n {
                self.normal[id] = -1.0;
                -self.upper[id]
            } else {
                self.normal[id - n] = 1.0;
                self.lower[id - n]
            }
        }
    }

    /// `b - a^T d` of constraint `id` at the current solution (negative when violated).
    fn slack(&self, id: usize) -> f64 {
        let n = self.n;
        if id >= 2 * n {
            let k = id - 2 * n;
            self.rhs[k] - self.row_dot(k, &self.solution)
        } else if id < n {
            self.upper[id] - self.solution[id]
        } else {
            self.solution[id - n] - self.lower[id - n]
        }
    }

    /// Violation threshold of constraint `id`: the rounding of `a^T d` and `b` for a row, of the
    /// bound for a bound.
    fn tolerance(&self, id: usize) -> f64 {
        let n = self.n;
        let scale = if id >= 2 * n {
            let k = id - 2 * n;
            (0..n).map(|c| (self.at(k, c) * self.solution[c]).abs()).sum::<f64>() + self.rhs[k].abs()
        } else {
            let bound = if id < n { self.upper[id] } else { self.lower[id - n] };
            if bound.is_finite() { bound.abs() + 1.0 } else { 1.0 }
        };
        1e-12 * scale + 1e-15
    }

    /// The most violated inactive inequality (or bound), by violation over the row's norm.
    fn most_violated(&mut self) -> Option<usize> {
        let n = self.n;
        self.update_products();
        let mut best: Option<(usize, f64)> = None;
        let mut consider = |id: usize, slack: f64, norm: f64, qp: &DenseQp| {
            if slack >= 0.0 || qp.is_active[id] || slack >= -qp.tolerance(id) {
                return;
            }
            let scaled = slack / norm.max(1e-300);
            if best.is_none_or(|(_, s)| scaled < s) {
                best = Some((id, scaled));
            }
        };
        for i in 0..n {
            consider(i, self.upper[i] - self.solution[i], 1.0, self);
            consider(n + i, self.solution[i] - self.lower[i], 1.0, self);
        }
        for k in self.equalities..self.equalities + self.inequalities {
            consider(2 * n + k, self.rhs[k] - self.products[k], self.norms[k], self);
        }
        best.map(|(id, _)| id)
    }

    /// Solves the QP held in the workspace.
    pub fn solve(&mut self) -> DenseQpStatus {
        let n = self.n;
        self.iterations = 0;
        self.active_reset();
        for (&lower, &upper) in self.lower.iter().zip(&self.upper) {
            if lower.is_nan() || upper.is_nan() {
                return DenseQpStatus::Failed;
            }
            if lower > upper || lower == f64::INFINITY || upper == f64::NEG_INFINITY {
                return DenseQpStatus::Infeasible;
            }
        }
        if !self.factorize() {
            return DenseQpStatus::Failed;
        }
        self.update_norms();
        // The unconstrained minimum: d = -H^-1 g = -J J^T g.
        for i in 0..n {
            self.d[i] = (0..=i).map(|k| self.factor[(k, i)] * self.gradient[k]).sum();
        }
        for i in 0..n {
            self.solution[i] = -(i..n).map(|k| self.factor[(i, k)] * self.d[k]).sum::<f64>();
        }
        let mut q = 0;
        for id in 2 * n..2 * n + self.equalities {
            let b = self.load_normal(id);
            self.directions(q);
            let (outside, inside) = self.split_norms(q);
            let slack = self.dot_normal_solution() - b;
            if outside <= 1e-12 * inside.max(1e-300) {
                // Dependent on the rows already in: consistent (skip it) or not.
                if slack.abs() <= self.tolerance(id) {
                    continue;
                }
                return DenseQpStatus::Infeasible;
            }
            let t = -slack / outside;
            self.take_step(q, t);
            if !self.add_constraint(q, id) {
                return DenseQpStatus::Failed;
            }
            q += 1;
        }
        let limit = 20 * (self.equalities + self.inequalities + 2 * n) + 100;
        let mut warm = 0;
        loop {
            // The next constraint to add: the previous solve's active ones first.
            let mut candidate = None;
            while self.warm_start && warm < self.previous_count {
                let id = self.previous[warm];
                warm += 1;
                let exists = id < 2 * n + self.equalities + self.inequalities && !self.is_equality(id);
                if exists && !self.is_active[id] && self.slack(id) < -self.tolerance(id) {
                    candidate = Some(id);
                    break;
                }
            }
            let Some(p) = candidate.or_else(|| self.most_violated()) else {
                break;
            };
            self.u[q] = 0.0;
            // Step towards constraint p, dropping blocking ones, until it is active.
            loop {
                self.iterations += 1;
                if self.iterations > limit {
                    return DenseQpStatus::Failed;
                }
                let b = self.load_normal(p);
                self.directions(q);
                let (outside, inside) = self.split_norms(q);
                // Largest dual step that keeps the active inequalities' multipliers >= 0.
                let mut partial: Option<(f64, usize)> = None;
                for k in 0..q {
                    if !self.is_equality(self.active[k]) && self.dual_step[k] > 0.0 {
                        let t = self.u[k] / self.dual_step[k];
                        if partial.is_none_or(|(best, _)| t < best) {
                            partial = Some((t, k));
                        }
                    }
                }
                let dependent = outside <= 1e-12 * inside.max(1e-300);
                let full = if dependent { None } else { Some(-(self.dot_normal_solution() - b) / outside) };
                match (full, partial) {
                    (None, None) => return DenseQpStatus::Infeasible,
                    (None, Some((t, k))) => {
                        // Only the multipliers move.
                        for j in 0..q {
                            self.u[j] -= t * self.dual_step[j];
                        }
                        self.u[q] += t;
                        self.remove_constraint(&mut q, k);
                    }
                    (Some(t_full), partial) => {
                        let (t, blocking) = match partial {
                            Some((t1, k)) if t1 < t_full => (t1, Some(k)),
                            _ => (t_full, None),
                        };
                        self.take_step(q, t);
                        match blocking {
                            None => {
                                if !self.add_constraint(q, p) {
                                    return DenseQpStatus::Failed;
                                }
                                q += 1;
                                break;
                            }
                            Some(k) => self.remove_constraint(&mut q, k),
                        }
                    }
                }
            }
        }
        if !self.verified() {
            return DenseQpStatus::Failed; // non-finite or badly scaled data
        }
        self.finish(q);
        DenseQpStatus::Solved
    }

    /// Whether the answer is finite and meets every row and bound to `1e3` times the
    /// violation threshold (active ones included): what `Solved` promises, checked once.
    fn verified(&mut self) -> bool {
        if !self.solution.iter().all(|v| v.is_finite()) {
            return false;
        }
        let n = self.n;
        self.update_products();
        let rows = (0..self.equalities + self.inequalities).map(|k| (2 * n + k, self.rhs[k] - self.products[k]));
        let bounds =
            (0..n).flat_map(|i| [(i, self.upper[i] - self.solution[i]), (n + i, self.solution[i] - self.lower[i])]);
        rows.chain(bounds).all(|(id, slack)| {
            let allowed = 1e3 * self.tolerance(id);
            if self.is_equality(id) { slack.abs() <= allowed } else { slack >= -allowed }
        })
    }

    fn active_reset(&mut self) {
        self.is_active.fill(false);
        self.u.fill(0.0);
    }

    /// `H = L L^T` into `factor` as `J = L^-T` (upper triangular). False when `H` is not
    /// numerically positive definite.
    fn factorize(&mut self) -> bool {
        let n = self.n;
        let l = &mut self.r; // scratch for L, overwritten by R afterwards
        if !cholesky_lower(&self.hessian, l) {
            return false;
        }
        // L^T J = I, column by column (J is upper triangular).
        self.factor.fill(0.0);
        for c in 0..n {
            for i in (0..=c).rev() {
                let mut v = if i == c { 1.0 } else { 0.0 };
                for k in i + 1..=c {
                    v -= l[(k, i)] * self.factor[(k, c)];
                }
                self.factor[(i, c)] = v / l[(i, i)];
            }
        }
        self.r.fill(0.0);
        true
    }

    /// `d = J^T normal`, the primal direction `z = J_2 d_2` and the dual one `R^-1 d_1` for an
    /// active set of size `q`.
    fn directions(&mut self, q: usize) {
        let n = self.n;
        for i in 0..n {
            self.d[i] = (0..n).map(|k| self.factor[(k, i)] * self.normal[k]).sum();
        }
        for i in 0..n {
            self.z[i] = (q..n).map(|k| self.factor[(i, k)] * self.d[k]).sum();
        }
        for i in (0..q).rev() {
            let mut v = self.d[i];
            for k in i + 1..q {
                v -= self.r[(i, k)] * self.dual_step[k];
            }
            self.dual_step[i] = v / self.r[(i, i)];
        }
    }

    /// `|d_2|^2` (the normal's part outside the active span, `= z^T normal`) and `|d|^2`.
    fn split_norms(&self, q: usize) -> (f64, f64) {
        let outside: f64 = self.d[q..].iter().map(|v| v * v).sum();
        let inside: f64 = self.d.iter().map(|v| v * v).sum();
        (outside, inside)
    }

    fn dot_normal_solution(&self) -> f64 {
        self.normal.iter().zip(&self.solution).map(|(a, b)| a * b).sum()
    }

    /// Moves the solution by `t z` and the multipliers by `-t R^-1 d_1` (and the candidate's by `t`).
    fn take_step(&mut self, q: usize, t: f64) {
        for i in 0..self.n {
            self.solution[i] += t * self.z[i];
        }
        for j in 0..q {
            self.u[j] -= t * self.dual_step[j];
        }
        self.u[q] += t;
    }

    /// Adds constraint `id` (its `d = J^T normal` computed) at position `q`: Givens rotations
    /// zero `d[q+1..]`, applied to `J`'s columns; `R` gets `d[..=q]` as its column `q`.
    fn add_constraint(&mut self, q: usize, id: usize) -> bool {
        let n = self.n;
        for j in (q + 1..n).rev() {
            let (c, s) = (self.d[j - 1], self.d[j]);
            let h = c.hypot(s);
            if h == 0.0 {
                continue;
            }
            self.d[j] = 0.0;
            let (mut c, mut s) = (c / h, s / h);
            if c < 0.0 {
                c = -c;
                s = -s;
                self.d[j - 1] = -h;
            } else {
                self.d[j - 1] = h;
            }
            let ratio = s / (1.0 + c);
            for k in 0..n {
                let (t1, t2) = (self.factor[(k, j - 1)], self.factor[(k, j)]);
                let rotated = t1 * c + t2 * s;
                self.factor[(k, j - 1)] = rotated;
                self.factor[(k, j)] = ratio * (t1 + rotated) - t2;
            }
        }
        for i in 0..=q {
            self.r[(i, q)] = self.d[i];
        }
        let norm = (0..=q).map(|i| self.r[(i, i)].abs()).fold(0.0, f64::max);
        if self.d[q].abs() <= f64::EPSILON * norm {
            return false;
        }
        self.active[q] = id;
        self.is_active[id] = true;
        true
    }

    /// Removes the active constraint at position `k` (shifting the later ones and the
    /// candidate's multiplier down) and restores `R`'s triangle with Givens rotations.
    fn remove_constraint(&mut self, q: &mut usize, k: usize) {
        let n = self.n;
        self.is_active[self.active[k]] = false;
        for i in k..*q {
            self.active[i] = self.active[i + 1];
            self.u[i] = self.u[i + 1];
            if i + 1 < *q {
                for row in 0..n {
                    self.r[(row, i)] = self.r[(row, i + 1)];
                }
            }
        }
        self.u[*q] = 0.0;
        for row in 0..n {
            self.r[(row, *q - 1)] = 0.0;
        }
        *q -= 1;
        for j in k..*q {
            let (c, s) = (self.r[(j, j)], self.r[(j + 1, j)]);
            let h = c.hypot(s);
            if h == 0.0 {
                continue;
            }
            let (mut c, mut s) = (c / h, s / h);
            self.r[(j + 1, j)] = 0.0;
            if c < 0.0 {
                self.r[(j, j)] = -h;
                c = -c;
                s = -s;
            } else {
                self.r[(j, j)] = h;
            }
            let ratio = s / (1.0 + c);
            for col in j + 1..*q {
                let (t1, t2) = (self.r[(j, col)], self.r[(j + 1, col)]);
                let rotated = t1 * c + t2 * s;
                self.r[(j, col)] = rotated;
                self.r[(j + 1, col)] = ratio * (t1 + rotated) - t2;
            }
            for row in 0..n {
                let (t1, t2) = (self.factor[(row, j)], self.factor[(row, j + 1)]);
                let rotated = t1 * c + t2 * s;
                self.factor[(row, j)] = rotated;
                self.factor[(row, j + 1)] = ratio * (rotated + t1) - t2;
            }
        }
    }

    fn is_equality(&self, id: usize) -> bool {
        (2 * self.n..2 * self.n + self.equalities).contains(&id)
    }

    /// Multipliers by constraint, and the active set kept for the next warm start.
    fn finish(&mut self, q: usize) {
        let n = self.n;
        let m = self.equalities + self.inequalities;
        self.row_multipliers[..m].fill(0.0);
        self.bound_multipliers.fill(0.0);
        self.previous_count = 0;
        for k in 0..q {
            let id = self.active[k];
            if id >= 2 * n {
                self.row_multipliers[id - 2 * n] = self.u[k];
            } else {
                self.bound_multipliers[id] = self.u[k];
            }
            if !self.is_equality(id) {
                self.previous[self.previous_count] = id;
                self.previous_count += 1;
            }
        }
    }
}

/// The Cholesky factor `L` of `h` (its lower triangle read) into `l` (same size); false when
/// `h` is not numerically positive definite (a pivot below `1e-14` of the largest diagonal
/// entry, or not finite).
pub fn cholesky_lower(h: &DMatrix<f64>, l: &mut DMatrix<f64>) -> bool {
    let n = h.nrows();
    l.fill(0.0);
    let largest = (0..n).map(|i| h[(i, i)].abs()).fold(0.0, f64::max);
    for j in 0..n {
        let mut diagonal = h[(j, j)];
        for k in 0..j {
            diagonal -= l[(j, k)] * l[(j, k)];
        }
        if diagonal <= 1e-14 * largest || !diagonal.is_finite() {
            return false;
        }
        let pivot = diagonal.sqrt();
        l[(j, j)] = pivot;
        for i in j + 1..n {
            let mut v = h[(i, j)];
            for k in 0..j {
                v -= l[(i, k)] * l[(j, k)];
            }
            l[(i, j)] = v / pivot;
        }
    }
    true
}
