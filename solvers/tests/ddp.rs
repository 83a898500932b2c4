//! FDDP and Box-FDDP on problems whose answer is known: a linear-quadratic regulator (the
//! Riccati solution, reached in one step from any guess, gaps included) and a pendulum swing-up
//! with and without torque limits.

use nalgebra::{DMatrix, DVector};
use oxotica_solvers::Status;
use oxotica_solvers::ddp::{Fddp, FddpSettings, NodeDerivatives, NodeError, ShootingProblem};

/// `x' = A x + B u`, `l = 0.5 (x^T Q x + u^T R u)` per node, `l_T = 0.5 x^T Qf x`.
struct Lqr {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    q: f64,
    r: f64,
    qf: f64,
    x0: Vec<f64>,
    horizon: usize,
}

impl ShootingProblem for Lqr {
    fn horizon(&self) -> usize {
        self.horizon
    }
    fn state_dim(&self) -> usize {
        self.a.nrows()
    }
    fn control_dim(&self) -> usize {
        self.b.ncols()
    }
    fn initial_state(&self) -> &[f64] {
        &self.x0
    }
    fn control_bounds(&self) -> Option<(&[f64], &[f64])> {
        None
    }
    fn running(&mut self, _: usize, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<f64, NodeError> {
        let (x, u) = (DVector::from_column_slice(x), DVector::from_column_slice(u));
        next.copy_from_slice((&self.a * &x + &self.b * &u).as_slice());
        Ok(0.5 * (self.q * x.norm_squared() + self.r * u.norm_squared()))
    }
    fn running_derivatives(
        &mut self,
        t: usize,
        x: &[f64],
        u: &[f64],
        d: &mut NodeDerivatives,
    ) -> Result<(), NodeError> {
        let mut next = vec![0.0; x.len()];
        d.cost = self.running(t, x, u, &mut next)?;
        d.next.copy_from_slice(&next);
        d.fx.copy_from(&self.a);
        d.fu.copy_from(&self.b);
        d.lx.copy_from_slice(x);
        d.lx *= self.q;
        d.lu.copy_from_slice(u);
        d.lu *= self.r;
        d.lxx.fill_with_identity();
        d.lxx *= self.q;
        d.luu.fill_with_identity();
        d.luu *= self.r;
        d.lxu.fill(0.0);
        Ok(())
    }
    fn terminal(&mut self, x: &[f64]) -> Result<f64, NodeError> {
        Ok(0.5 * self.qf * x.iter().map(|v| v * v).sum::<f64>())
    }
    fn terminal_derivatives(&mut self, x: &[f64], d: &mut NodeDerivatives) -> Result<(), NodeError> {
        d.cost = self.terminal(x)?;
        d.lx.copy_from_slice(x);
        d.lx *= self.qf;
        d.lxx.fill_with_identity();
        d.lxx *= self.qf;
        Ok(())
    }
}

fn lqr() -> Lqr {
    let dt = 0.1;
    Lqr {
        a: DMatrix::from_row_slice(2, 2, &[1.0, dt, 0.0, 1.0]),
        b: DMatrix::from_row_slice(2, 1, &[0.5 * dt * dt, dt]),
        q: 1.0,
        r: 0.1,
        qf: 100.0,
        x0: vec![1.0, -0.5],
        horizon: 30,
    }
}

/// The LQR's optimal controls by the backward Riccati recursion.
fn riccati(p: &Lqr) -> Vec<f64> {
    let n = p.a.nrows();
    let mut s = DMatrix::identity(n, n) * p.qf;
    let mut gains = Vec::new();
    for _ in 0..p.horizon {
        let bsb = p.b.transpose() * &s * &p.b + DMatrix::identity(1, 1) * p.r;
        let k = bsb.clone().try_inverse().unwrap() * p.b.transpose() * &s * &p.a;
        s = DMatrix::identity(n, n) * p.q + p.a.transpose() * &s * (&p.a - &p.b * &k);
        gains.push(k);
    }
    gains.reverse();
    let mut x = DVector::from_column_slice(&p.x0);
    gains
        .iter()
        .map(|k| {
            let u = -(k * &x);
            x = &p.a * &x + &p.b * &u;
            u[0]
        })
        .collect()
}

#[test]
fn fddp_solves_an_lqr_in_one_step_even_from_a_trajectory_with_gaps() {
    let mut problem = lqr();
    let expected = riccati(&problem);
    let mut solver = Fddp::new(FddpSettings::default());
    // A guess far from any rollout: every state a wrong constant.
    let guess: Vec<Vec<f64>> = (0..=problem.horizon).map(|_| vec![3.0, 2.0]).collect();
    let result = solver.solve(&mut problem, &guess, &[], false);
    assert_eq!(result.status, Status::Converged, "{}", result.message);
    // One full Newton step closes the gaps and solves it; the second confirms from a feasible start.
    assert!(result.iterations <= 2, "{} iterations", result.iterations);
    assert!(result.max_gap < 1e-12, "gaps closed: {}", result.max_gap);
    let worst = result.us.iter().zip(&expected).map(|(u, e)| (u[0] - e).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-8, "controls differ from Riccati's by {worst}");
    // A guess of the wrong size is a status naming it, not a panic.
    let bad = solver.solve(&mut problem, &[vec![1.0; 3]], &[], false);
    assert_eq!(bad.status, Status::NumericalFailure);
    assert!(bad.message.contains("state 0 has 3 values; the state has 2"), "{}", bad.message);
}

#[test]
fn a_kept_trajectory_shifts_by_a_node_and_solves_again_from_there() {
    let mut problem = lqr();
    let mut solver = Fddp::new(FddpSettings::default());
    // Before any solve there is nothing to start from: a status, not a panic.
    assert_eq!(solver.solve_again(&mut problem, false).status, Status::NumericalFailure);
    let result = solver.solve(&mut problem, &[], &[], false);
    let t = problem.horizon;
    solver.shift();
    for (k, x) in solver.xs().iter().enumerate() {
        assert_eq!(x.as_slice(), result.xs[(k + 1).min(t)].as_slice(), "state {k}");
    }
    for (k, u) in solver.us().iter().enumerate() {
        assert_eq!(u.as_slice(), result.us[(k + 1).min(t - 1)].as_slice(), "control {k}");
    }
    // The next cycle's measured state is the old x_1: from the shifted guess, the Riccati
    // answer of the problem started there, in at most two steps (an LQR).
    problem.x0 = result.xs[1].as_slice().to_vec();
    let again = solver.solve_again(&mut problem, false);
    assert_eq!(again.status, Status::Converged, "{}", again.message);
    assert!(again.iterations <= 2, "{} iterations", again.iterations);
    let expected = riccati(&problem);
    let worst = solver.us().iter().zip(&expected).map(|(u, e)| (u[0] - e).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-8, "controls differ from Riccati's by {worst}");
}

/// A pendulum `m l^2 th'' = u - m g l sin(th) - b th'` (th = 0 hanging), semi-implicit Euler.
struct Pendulum {
    horizon: usize,
    dt: f64,
    x0: Vec<f64>,
    limit: Option<(Vec<f64>, Vec<f64>)>,
}

const G_OVER_L: f64 = 9.81;
const DAMPING: f64 = 0.1;

impl Pendulum {
    fn step(&self, x: &[f64], u: &[f64]) -> [f64; 2] {
        let a = u[0] - G_OVER_L * x[0].sin() - DAMPING * x[1];
        let v = x[1] + self.dt * a;
        [x[0] + self.dt * v, v]
    }
    /// Running cost weights: control effort, and a pull towards upright.
    fn cost(&self, x: &[f64], u: &[f64]) -> f64 {
        0.5 * self.dt * (1e-2 * u[0] * u[0] + 1e-2 * ((x[0] - std::f64::consts::PI).powi(2) + 0.1 * x[1] * x[1]))
    }
}

impl ShootingProblem for Pendulum {
    fn horizon(&self) -> usize {
        self.horizon
    }
    fn state_dim(&self) -> usize {
        2
    }
    fn control_dim(&self) -> usize {
        1
    }
    fn initial_state(&self) -> &[f64] {
        &self.x0
    }
    fn control_bounds(&self) -> Option<(&[f64], &[f64])> {
        self.limit.as_ref().map(|(lo, hi)| (lo.as_slice(), hi.as_slice()))
    }
    fn running(&mut self, _: usize, x: &[f64], u: &[f64], next: &mut [f64]) -> Result<f64, NodeError> {
        next.copy_from_slice(&self.step(x, u));
        Ok(self.cost(x, u))
    }
    fn running_derivatives(
        &mut self,
        _: usize,
        x: &[f64],
        u: &[f64],
        d: &mut NodeDerivatives,
    ) -> Result<(), NodeError> {
        let dt = self.dt;
        d.next.copy_from_slice(&self.step(x, u));
        d.cost = self.cost(x, u);
        let (da_dq, da_dv) = (-G_OVER_L * x[0].cos(), -DAMPING);
        d.fx.copy_from_slice(&[1.0 + dt * dt * da_dq, dt * da_dq, dt + dt * dt * da_dv, 1.0 + dt * da_dv]);
        d.fu.copy_from_slice(&[dt * dt, dt]);
        d.lx.copy_from_slice(&[dt * 1e-2 * (x[0] - std::f64::consts::PI), dt * 1e-3 * x[1]]);
        d.lu[0] = dt * 1e-2 * u[0];
        d.lxx.copy_from_slice(&[dt * 1e-2, 0.0, 0.0, dt * 1e-3]);
        d.luu[(0, 0)] = dt * 1e-2;
        d.lxu.fill(0.0);
        Ok(())
    }
    fn terminal(&mut self, x: &[f64]) -> Result<f64, NodeError> {
        Ok(50.0 * ((x[0] - std::f64::consts::PI).powi(2) + x[1] * x[1]))
    }
    fn terminal_derivatives(&mut self, x: &[f64], d: &mut NodeDerivatives) -> Result<(), NodeError> {
        d.cost = self.terminal(x)?;
        d.lx.copy_from_slice(&[100.0 * (x[0] - std::f64::consts::PI), 100.0 * x[1]]);
        d.lxx.copy_from_slice(&[100.0, 0.0, 0.0, 100.0]);
        Ok(())
    }
}

#[test]
fn a_pendulum_swings_up_and_box_fddp_keeps_the_torque_limit_exactly() {
    for limit in [None, Some(4.0)] {
        let mut problem =
            Pendulum { horizon: 300, dt: 0.02, x0: vec![0.0, 0.0], limit: limit.map(|l: f64| (vec![-l], vec![l])) };
        let mut solver = Fddp::with_box_limits(FddpSettings { max_iterations: 300, ..FddpSettings::default() });
        let result = solver.solve(&mut problem, &[], &[], false);
        assert_eq!(result.status, Status::Converged, "limit {limit:?}: {} after {}", result.message, result.iterations);
        let last = result.xs.last().unwrap();
        assert!(
            (last[0] - std::f64::consts::PI).abs() < 0.05 && last[1].abs() < 0.2,
            "limit {limit:?}: ends at {last:?}"
        );
        let peak = result.us.iter().map(|u| u[0].abs()).fold(0.0, f64::max);
        match limit {
            // Gravity alone needs g/l = 9.81 to hold it sideways: 4 forces pumping, at the limit.
            Some(l) => assert!(peak <= l && peak == l, "peak torque {peak} with limit {l}"),
            None => assert!(peak > 4.0, "unlimited: a direct swing uses more ({peak})"),
        }
        assert!(result.max_gap < 1e-12);
    }
}
