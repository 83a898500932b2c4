//! The constraints' curvature in the SQP's QP Hessian, which Gauss–Newton leaves out.
//!
//! The Lagrangian `L = 1/2 |r|^2 + lambda^T c` has the Hessian `J^T J + sum r_k grad^2 r_k +
//! sum lambda_i grad^2 c_i`. Gauss–Newton keeps `J^T J`; where constraints are active at the
//! answer, the last sum is what tells the QP how the constraint surface bends (an avoidance
//! row's multiplier times its concave `c`: less curvature along the surface than Gauss–Newton
//! assumes, and steps along it that come out too short: linear convergence). The choices:
//!
//! * `gauss_newton`: `J^T J` alone.
//! * `constraints`: `J^T J + sum lambda_i G_i` with `G_i` from the task maps that model their
//!   rows' curvature ([`Problem::add_constraint_curvature`]; AvoidLookAtSphere), the multipliers
//!   of the last QP (carried from the previous solve for its first iteration).
//! * `damped_bfgs`: `J^T J + S`, `S` by Powell's damped BFGS from the constraint gradients'
//!   change along each accepted step `s`, `y = (J_c(x + s) - J_c(x))^T lambda`, blended with
//!   `S s` so that `s^T y >= 0.2 s^T S s` (the first update sets `S = (y^T y / s^T y) I`):
//!   positive semidefinite, so it learns only the positive part of the curvature.
//!
//! Measured (README, `bench ik --hessian`, `spray --timing`): on the bundled problems
//! Gauss–Newton with the exact dense QP is the fastest; NL2SOL's sized secant update of the same
//! `S` (indefinite) was tried and was worse on every case, so it is not offered.
//!
//! Where the Hessian comes out indefinite the SQP raises its damping until it factorises.
//! Nothing allocates after `new`.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::problem::Problem;

/// The QP Hessian's model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum HessianChoice {
    GaussNewton,
    Constraints,
    DampedBfgs,
}

/// The QP Hessian's model (`choice`) and the quasi-Newton `S` of `damped_bfgs`.
pub struct QuasiNewton {
    pub choice: HessianChoice,
    /// `S`.
    pub matrix: DMatrix<f64>,
    started: bool,
    gradient_before: DVector<f64>,
    y: DVector<f64>,
    s_times: DVector<f64>,
}

impl QuasiNewton {
    pub fn new(n: usize, choice: HessianChoice) -> Self {
        QuasiNewton {
            choice,
            matrix: DMatrix::zeros(n, n),
            started: false,
            gradient_before: DVector::zeros(n),
            y: DVector::zeros(n),
            s_times: DVector::zeros(n),
        }
    }

    pub fn enabled(&self) -> bool {
        self.choice == HessianChoice::DampedBfgs
    }

    pub fn reset(&mut self) {
        self.matrix.fill(0.0);
        self.started = false;
    }

    /// Records `J_c(x)^T lambda` with the multipliers of the QP just solved (before the line
    /// search moves the problem's evaluation).
    pub fn before_step(&mut self, problem: &dyn Problem, multipliers: &[f64]) {
        if self.enabled() {
            constraint_gradient(problem, multipliers, &mut self.gradient_before);
        }
    }

    /// Updates `S` from the accepted step `step` (the problem evaluated at its end, Jacobians
    /// included) and the same multipliers.
    pub fn after_step(&mut self, problem: &dyn Problem, multipliers: &[f64], step: &[f64]) {
        if !self.enabled() {
            return;
        }
        constraint_gradient(problem, multipliers, &mut self.y);
        self.y -= &self.gradient_before;
        let s = nalgebra::DVectorView::from_slice(step, step.len());
        let n = step.len();
        let ys = self.y.dot(&s);
        self.matrix.mul_to(&s, &mut self.s_times);
        let sss = s.dot(&self.s_times);
        if ys.abs() <= 1e-12 * self.y.norm() * s.norm() || !ys.is_finite() {
            return; // too little curvature seen along this step to learn from
        }
        if !self.started {
            if ys > 0.0 {
                let scale = self.y.norm_squared() / ys;
                for i in 0..n {
                    self.matrix[(i, i)] = scale;
                }
                self.started = true;
            }
            return;
        }
        if sss <= 0.0 || sss.is_nan() {
            return;
        }
        let theta = if ys >= 0.2 * sss { 1.0 } else { 0.8 * sss / (sss - ys) };
        // y_hat = theta y + (1 - theta) S s, so s^T y_hat >= 0.2 s^T S s > 0.
        for i in 0..n {
            self.y[i] = theta * self.y[i] + (1.0 - theta) * self.s_times[i];
        }
        let sy_hat = s.dot(&self.y);
        for a in 0..n {
            for b in 0..n {
                self.matrix[(a, b)] += self.y[a] * self.y[b] / sy_hat - self.s_times[a] * self.s_times[b] / sss;
            }
        }
    }
}

/// `J_eq^T lambda_eq + J_in^T lambda_in` (multipliers: equalities, then every inequality row).
fn constraint_gradient(problem: &dyn Problem, multipliers: &[f64], out: &mut DVector<f64>) {
    out.fill(0.0);
    let equalities = problem.equality().len();
    let Some(jacobians) = problem.dense_jacobians() else {
        return; // the curvature models are dense; sparse problems take Gauss–Newton's Hessian
    };
    let (j_eq, j_in) = (jacobians.equality, jacobians.inequality);
    for (row, &lambda) in multipliers.iter().enumerate() {
        if lambda == 0.0 {
            continue;
        }
        let (matrix, i) = if row < equalities { (j_eq, row) } else { (j_in, row - equalities) };
        for k in 0..out.len() {
            out[k] += lambda * matrix[(i, k)];
        }
    }
}
