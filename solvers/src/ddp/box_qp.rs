//! `min 0.5 x^T H x + g^T x` subject to `lower <= x <= upper` by projected Newton (Bertsekas
//! 1982; Tassa, Mansard & Todorov, "Control-limited differential dynamic programming", ICRA
//! 2014): each iteration fixes the variables at a bound whose gradient pushes outwards, takes
//! the Newton step of the others, and backtracks along the projected arc (Armijo).

use oxotica_core::dense::{cholesky_in_place, solve_with_cholesky};

const MAX_ITERATIONS: usize = 100;
const GRADIENT_TOLERANCE: f64 = 1e-9;
const RELATIVE_IMPROVEMENT: f64 = 1e-10;
const ARMIJO: f64 = 0.1;
const BACKTRACK: f64 = 0.6;
const SMALLEST_STEP: f64 = 1e-20;

/// The box QP's buffers for up to `n` variables, and its answer: `x`, which variables are free
/// and the Cholesky factor of the free block of `H` (column-major, `free_count` square).
#[derive(Debug, Clone)]
pub(crate) struct BoxQp {
    pub x: Vec<f64>,
    pub free: Vec<bool>,
    pub free_count: usize,
    /// `L` with `L L^T = H_ff`, `free_count x free_count`.
    pub factor: Vec<f64>,
    gradient: Vec<f64>,
    step: Vec<f64>,
    trial: Vec<f64>,
    reduced: Vec<f64>,
}

impl BoxQp {
    pub fn new(n: usize) -> Self {
        BoxQp {
            x: vec![0.0; n],
            free: vec![true; n],
            free_count: n,
            factor: vec![0.0; n * n],
            gradient: vec![0.0; n],
            step: vec![0.0; n],
            trial: vec![0.0; n],
            reduced: vec![0.0; n],
        }
    }

    /// Solves from `start` (clamped into the box). `h` is column-major `n x n`, positive
    /// definite on the free variables; `Err(())` when a free block is not.
    pub fn solve(&mut self, h: &[f64], g: &[f64], lower: &[f64], upper: &[f64], start: &[f64]) -> Result<(), ()> {
        let n = g.len();
        for i in 0..n {
            self.x[i] = start[i].clamp(lower[i], upper[i]);
        }
        let mut value = objective(h, g, &self.x, n);
        for _ in 0..MAX_ITERATIONS {
            for i in 0..n {
                self.gradient[i] = g[i] + (0..n).map(|k| h[k * n + i] * self.x[k]).sum::<f64>();
            }
            let mut changed = false;
            for i in 0..n {
                let clamped = (self.x[i] <= lower[i] && self.gradient[i] > 0.0)
                    || (self.x[i] >= upper[i] && self.gradient[i] < 0.0);
                changed |= self.free[i] == clamped;
                self.free[i] = !clamped;
            }
            self.factor_free(h, n)?;
            if self.free_count == 0 {
                return Ok(());
            }
            let free_gradient: f64 = (0..n).filter(|&i| self.free[i]).map(|i| self.gradient[i].powi(2)).sum();
            if !changed && free_gradient.sqrt() < GRADIENT_TOLERANCE {
                return Ok(());
            }
            // Newton step of the free variables: -H_ff^-1 grad_f; the clamped ones stay.
            let mut m = 0;
            for i in 0..n {
                if self.free[i] {
                    self.reduced[m] = -self.gradient[i];
                    m += 1;
                }
            }
            solve_with_cholesky(&self.factor[..m * m], &mut self.reduced[..m], m);
            let mut m = 0;
            for i in 0..n {
                self.step[i] = if self.free[i] {
                    m += 1;
                    self.reduced[m - 1]
                } else {
                    0.0
                };
            }
            let slope: f64 = (0..n).map(|i| self.gradient[i] * self.step[i]).sum();
            if slope >= 0.0 {
                return Ok(()); // no descent left: at the minimum to rounding
            }
            let mut length = 1.0;
            loop {
                for i in 0..n {
                    self.trial[i] = (self.x[i] + length * self.step[i]).clamp(lower[i], upper[i]);
                }
                let trial_value = objective(h, g, &self.trial, n);
                if (trial_value - value) / (length * slope) >= ARMIJO {
                    self.x.copy_from_slice(&self.trial);
                    let improvement = value - trial_value;
                    value = trial_value;
                    if improvement <= RELATIVE_IMPROVEMENT * value.abs().max(1.0) {
                        // Settled: the free set and factor stand for the final x.
                        return self.refresh(h, g, lower, upper, n);
                    }
                    break;
                }
                length *= BACKTRACK;
                if length < SMALLEST_STEP {
                    return self.refresh(h, g, lower, upper, n);
                }
            }
        }
        self.refresh(h, g, lower, upper, n)
    }

    /// The free set and factor at the current `x`.
    fn refresh(&mut self, h: &[f64], g: &[f64], lower: &[f64], upper: &[f64], n: usize) -> Result<(), ()> {
        for i in 0..n {
            let gradient = g[i] + (0..n).map(|k| h[k * n + i] * self.x[k]).sum::<f64>();
            let clamped = (self.x[i] <= lower[i] && gradient > 0.0) || (self.x[i] >= upper[i] && gradient < 0.0);
            self.free[i] = !clamped;
        }
        self.factor_free(h, n)
    }

    fn factor_free(&mut self, h: &[f64], n: usize) -> Result<(), ()> {
        let m = self.free.iter().filter(|&&f| f).count();
        self.free_count = m;
        let free = &self.free;
        for (c, j) in (0..n).filter(|&j| free[j]).enumerate() {
            for (r, i) in (0..n).filter(|&i| free[i]).enumerate() {
                self.factor[c * m + r] = h[j * n + i];
            }
        }
        cholesky_in_place(&mut self.factor[..m * m], m).map_err(|_| ())
    }
}

fn objective(h: &[f64], g: &[f64], x: &[f64], n: usize) -> f64 {
    let mut value = 0.0;
    for j in 0..n {
        let hx: f64 = (0..n).map(|i| h[j * n + i] * x[i]).sum();
        value += x[j] * (0.5 * hx + g[j]);
    }
    value
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every coordinate at its bound or with zero gradient, pointing the right way: the KKT
    /// conditions of a box QP.
    fn assert_optimal(h: &[f64], g: &[f64], lower: &[f64], upper: &[f64], x: &[f64]) {
        let n = g.len();
        for i in 0..n {
            let gradient = g[i] + (0..n).map(|k| h[k * n + i] * x[k]).sum::<f64>();
            assert!(x[i] >= lower[i] - 1e-12 && x[i] <= upper[i] + 1e-12);
            if x[i] > lower[i] + 1e-9 && x[i] < upper[i] - 1e-9 {
                assert!(gradient.abs() < 1e-7, "interior {i}: gradient {gradient}");
            } else if x[i] <= lower[i] + 1e-9 {
                assert!(gradient >= -1e-7, "at lower {i}: gradient {gradient}");
            } else {
                assert!(gradient <= 1e-7, "at upper {i}: gradient {gradient}");
            }
        }
    }

    #[test]
    fn projected_newton_meets_the_kkt_conditions() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        for _ in 0..200 {
            let n = 4;
            let a: Vec<f64> = (0..n * n).map(|_| rng.random::<f64>() - 0.5).collect();
            // H = A^T A + 0.1 I, positive definite.
            let mut h = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    h[j * n + i] =
                        (0..n).map(|k| a[i * n + k] * a[j * n + k]).sum::<f64>() + if i == j { 0.1 } else { 0.0 };
                }
            }
            let g: Vec<f64> = (0..n).map(|_| 4.0 * (rng.random::<f64>() - 0.5)).collect();
            let lower = vec![-0.5; n];
            let upper = vec![0.3; n];
            let mut qp = BoxQp::new(n);
            qp.solve(&h, &g, &lower, &upper, &[0.0; 4]).unwrap();
            assert_optimal(&h, &g, &lower, &upper, &qp.x);
            assert_eq!(qp.free_count, qp.free.iter().filter(|&&f| f).count());
        }
    }
}
