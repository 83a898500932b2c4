//! The rows a trajectory adds between its steps, as families that declare each row once: its
//! block, its place, its stencil over the states and its weight. The sparse pattern and every
//! evaluation walk the same [`for_each_row`], so the order in which entries are listed and the
//! order in which their values are written cannot drift apart.
//!
//! At step `s` (the step that solves `x_{s+1}`; `x_0` is the fixed start), per joint `j`:
//! * velocity (cost, when any `W_j > 0`): `sqrt(W_j) / tau (x_{s+1} - x_s)`;
//! * acceleration (cost, when any `A_j > 0`, for `s + 1 < T`):
//!   `sqrt(A_j) / tau^2 (x_{s+2} - 2 x_{s+1} + x_s)`;
//! * velocity limits (inequality, ConstrainedTimeIndexed): `±(x_{s+1} - x_s) - v_max tau <= 0`.
//!
//! A row's value is `weight * sum_k c_k x_{t_k} + constant` (summed in stencil order), its
//! Jacobian entries `weight * c_k` at the columns of `x_{t_k}` (none for the fixed start).

use crate::task_stack::TaskKind;
use crate::time_indexed::TrajectorySettings;

/// One transition row of one joint at one step.
pub(crate) struct TransitionRow {
    /// Its block: the cost or the inequalities.
    pub block: TaskKind,
    /// Its place among the step's transition rows of that block.
    pub row: usize,
    pub joint: usize,
    pub weight: f64,
    pub constant: f64,
    /// `(t, c)`: state `x_t` (0 the fixed start) with coefficient `c`.
    stencil: [(usize, f64); 3],
    len: usize,
}

impl TransitionRow {
    pub fn stencil(&self) -> &[(usize, f64)] {
        &self.stencil[..self.len]
    }

    /// The row's value, with `state(t)` the states of the trajectory (`x_0` the start).
    pub fn value<'a>(&self, state: impl Fn(usize) -> &'a [f64]) -> f64 {
        let mut terms = self.stencil().iter().map(|&(t, c)| c * state(t)[self.joint]);
        let first = terms.next().expect("a stencil has a term");
        let value = self.weight * terms.fold(first, |sum, term| sum + term);
        if self.constant == 0.0 { value } else { value + self.constant }
    }

    /// `(column, value)` of each Jacobian entry, in stencil order (the fixed start has none).
    pub fn entries(&self, n: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.stencil().iter().filter(|&&(t, _)| t > 0).map(move |&(t, c)| ((t - 1) * n + self.joint, self.weight * c))
    }
}

/// Calls `visit` with every transition row of step `s` of a trajectory of `n` joints, in the
/// families' order; returns how many rows the step has in the cost and the inequality block.
pub(crate) fn for_each_row(
    settings: &TrajectorySettings,
    n: usize,
    s: usize,
    mut visit: impl FnMut(&TransitionRow),
) -> (usize, usize) {
    let tau = settings.tau;
    let (mut cost, mut inequality) = (0, 0);
    let row = |block, row, joint, weight, constant, stencil: &[(usize, f64)]| {
        let mut padded = [(0, 0.0); 3];
        padded[..stencil.len()].copy_from_slice(stencil);
        TransitionRow { block, row, joint, weight, constant, stencil: padded, len: stencil.len() }
    };
    let difference = [(s + 1, 1.0), (s, -1.0)];
    if settings.velocity_weight.iter().any(|&w| w > 0.0) {
        for j in 0..n {
            visit(&row(TaskKind::Cost, cost + j, j, settings.velocity_weight[j].sqrt() / tau, 0.0, &difference));
        }
        cost += n;
    }
    if settings.acceleration_weight.iter().any(|&w| w > 0.0) && s + 1 < settings.steps {
        let second_difference = [(s + 2, 1.0), (s + 1, -2.0), (s, 1.0)];
        for j in 0..n {
            let weight = settings.acceleration_weight[j].sqrt() / (tau * tau);
            visit(&row(TaskKind::Cost, cost + j, j, weight, 0.0, &second_difference));
        }
        cost += n;
    }
    if let Some(limits) = &settings.velocity_limits {
        // Rows for the limited joints alone (an unlimited one, +inf, has none).
        let limited = settings.limited_joints();
        for (side, sign) in [1.0, -1.0].into_iter().enumerate() {
            let finite = limits.iter().enumerate().take(n).filter(|(_, l)| l.is_finite());
            for (k, (j, &limit)) in finite.enumerate() {
                visit(&row(TaskKind::Inequality, side * limited + k, j, sign, -(limit * tau), &difference));
            }
        }
        inequality += 2 * limited;
    }
    (cost, inequality)
}
