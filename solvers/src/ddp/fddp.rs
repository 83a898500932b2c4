//! Feasibility-driven DDP (Mastalli et al., "Crocoddyl: an efficient and versatile framework
//! for multi-contact optimal control", ICRA 2020), with Box-FDDP's control limits.
//!
//! The trajectory is multiple-shooting: states `xs` and controls `us` may leave gaps
//! `g_0 = x_0 - xs_0`, `g_{t+1} = f_t(xs_t, us_t) - xs_{t+1}`. The backward pass is DDP's on
//! the local quadratic model with the gaps in the value gradient (`Vx_t += Vxx_t g_t`):
//! `Q_uu = L_uu + F_u^T V'_xx F_u (+ reg)`, `k = Q_uu^-1 Q_u`, `K = Q_uu^-1 Q_xu^T`,
//! `V_x = Q_x - K^T Q_u`, `V_xx = Q_xx - Q_xu K - K^T Q_xu^T + K^T Q_uu K` (`+ reg`); with
//! control limits `k` comes from the box QP of `(Q_uu, Q_u)` on `[lower - u, upper - u]` and
//! the clamped rows of `K` are zero. (`V_x` is Crocoddyl's: the model's gradient at the full
//! step, `Q_x - Q_xu k + K^T (Q_uu k - Q_u)`, is the same without limits, but with controls
//! clamped it carries their move too, and Box-FDDP took 89 iterations on the Panda reach
//! where this takes 28 and Crocoddyl 44.) The forward pass rolls out
//! `u = us - alpha k - K (x - xs)` from `x = f(...) + (alpha - 1) g` (closing the gaps by
//! `alpha`; a full step closes them), controls clamped into the limits; a step is taken
//! when the cost falls by a tenth of the expected improvement
//! `alpha (d1 + alpha d2 / 2)` (or `|d1|` is nil), or, for an ascent direction while gaps
//! are open, rises by less than twice its expected rise.
//! The regularisation falls after long steps and rises after the shortest and after a
//! backward pass with an indefinite `Q_uu`. Stops when the last step started feasible and a
//! full step's expected improvement `|d1 + d2 / 2|` falls below `stop_tolerance` (Crocoddyl
//! 3's criterion: the value function's predicted reduction).

use std::time::{Duration, Instant};

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::box_qp::BoxQp;
use super::{NodeDerivatives, NodeError, ShootingProblem};
use crate::solver::Status;
use oxotica_core::dense::{cholesky_in_place, gemm, solve_with_cholesky};

/// FDDP's settings (Crocoddyl's defaults).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FddpSettings {
    pub max_iterations: usize,
    /// Converged when feasible and a full step's expected improvement falls below this.
    pub stop_tolerance: f64,
    pub regularization_initial: f64,
    pub regularization_min: f64,
    pub regularization_max: f64,
    pub regularization_factor: f64,
    /// Seconds the solve may take (`None`: no budget).
    pub time_limit: Option<f64>,
}

impl Default for FddpSettings {
    fn default() -> Self {
        FddpSettings {
            max_iterations: 100,
            stop_tolerance: 1e-9,
            regularization_initial: 1e-9,
            regularization_min: 1e-9,
            regularization_max: 1e9,
            regularization_factor: 10.0,
            time_limit: None,
        }
    }
}

/// Accept a descent step that achieves this fraction of the expected improvement.
const ACCEPT_STEP: f64 = 0.1;
/// While gaps are open, accept a cost rise up to this multiple of the expected one.
const ACCEPT_NEGATIVE_STEP: f64 = 2.0;
/// Lower the regularisation after steps longer than this.
const LONG_STEP: f64 = 0.5;
/// An expected improvement this small is none (accept whatever the step gives).
const GRADIENT_THRESHOLD: f64 = 1e-12;
/// Step lengths tried: 1, 1/2, ..., 1/512.
const STEP_LENGTHS: usize = 10;

/// The outcome of a solve.
#[derive(Debug, Clone, Serialize)]
pub struct ShootingResult {
    pub xs: Vec<Vec<f64>>,
    pub us: Vec<Vec<f64>>,
    pub status: Status,
    pub iterations: usize,
    pub cost: f64,
    /// The last full step's expected improvement `|d1 + d2 / 2|`.
    pub stop: f64,
    /// The largest gap `|g_t|_inf` left.
    pub max_gap: f64,
    pub solve_time: Duration,
    /// Why it stopped.
    pub message: String,
}

/// A solve's outcome without its trajectory, which stays in the solver ([`Fddp::xs`],
/// [`Fddp::us`]): what a control loop reads each cycle without allocating.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShootingSummary {
    pub status: Status,
    pub iterations: usize,
    pub cost: f64,
    pub stop: f64,
    pub max_gap: f64,
    pub solve_time: Duration,
    pub message: &'static str,
}

/// FDDP (controls unlimited) or Box-FDDP (the problem's control limits kept), with the buffers
/// of the last problem size it solved (made again when the size changes).
pub struct Fddp {
    pub settings: FddpSettings,
    /// Whether the problem's control limits are kept (Box-FDDP).
    pub box_limits: bool,
    work: Option<Workspace>,
}

impl Fddp {
    /// FDDP: control limits, if the problem has any, are not enforced.
    pub fn new(settings: FddpSettings) -> Self {
        Fddp { settings, box_limits: false, work: None }
    }

    /// Box-FDDP: the problem's control limits hold at every node.
    pub fn with_box_limits(settings: FddpSettings) -> Self {
        Fddp { settings, box_limits: true, work: None }
    }

    /// Solves from the initial guess (`xs`: `T + 1` states, `us`: `T` controls; shorter lists
    /// are completed with `x_0` held and zero controls); `feasible` says `xs` is `us`'s rollout.
    pub fn solve(
        &mut self,
        problem: &mut dyn ShootingProblem,
        xs: &[Vec<f64>],
        us: &[Vec<f64>],
        feasible: bool,
    ) -> ShootingResult {
        let size = (problem.horizon(), problem.state_dim(), problem.control_dim());
        let bounds = problem.control_bounds().filter(|_| self.box_limits).map(|(lo, hi)| (lo.to_vec(), hi.to_vec()));
        match &mut self.work {
            Some(work) if (work.horizon, work.nx, work.nu) == size => work.bounds = bounds,
            _ => self.work = Some(Workspace::new(size, bounds)),
        }
        let work = self.work.as_mut().expect("made above");
        let start = Instant::now();
        if let Err(message) = work.set_guess(problem, xs, us) {
            return ShootingResult {
                xs: Vec::new(),
                us: Vec::new(),
                status: Status::NumericalFailure,
                iterations: 0,
                cost: f64::NAN,
                stop: f64::NAN,
                max_gap: f64::NAN,
                solve_time: start.elapsed(),
                message,
            };
        }
        let feasible = feasible && us.len() == work.horizon;
        let summary = work.solve(&self.settings, problem, feasible, start);
        ShootingResult {
            xs: work.xs.iter().map(|x| x.as_slice().to_vec()).collect(),
            us: work.us.iter().map(|u| u.as_slice().to_vec()).collect(),
            status: summary.status,
            iterations: summary.iterations,
            cost: summary.cost,
            stop: summary.stop,
            max_gap: summary.max_gap,
            solve_time: summary.solve_time,
            message: summary.message.to_string(),
        }
    }

    /// Solves again from the solver's own last trajectory (after [`Self::shift`], say), for a
    /// problem of the size it last solved: nothing is allocated. `feasible` says the kept
    /// states are the kept controls' rollout from the problem's `x_0` (after a shift and a new
    /// measured state they are not).
    pub fn solve_again(&mut self, problem: &mut dyn ShootingProblem, feasible: bool) -> ShootingSummary {
        let start = Instant::now();
        let size = (problem.horizon(), problem.state_dim(), problem.control_dim());
        match &mut self.work {
            Some(work) if (work.horizon, work.nx, work.nu) == size => {
                work.x0.copy_from_slice(problem.initial_state());
                work.solve(&self.settings, problem, feasible, start)
            }
            _ => ShootingSummary {
                status: Status::NumericalFailure,
                iterations: 0,
                cost: f64::NAN,
                stop: f64::NAN,
                max_gap: f64::NAN,
                solve_time: start.elapsed(),
                message: "no trajectory of this problem's size to start from: solve it first",
            },
        }
    }

    /// A receding horizon's next cycle: [`Self::shift`], then [`Self::solve_again`] with at most
    /// `iterations` iterations (the settings' budget is kept for later solves).
    pub fn solve_shifted(&mut self, problem: &mut dyn ShootingProblem, iterations: usize) -> ShootingSummary {
        self.shift();
        let budget = std::mem::replace(&mut self.settings.max_iterations, iterations);
        let summary = self.solve_again(problem, false);
        self.settings.max_iterations = budget;
        summary
    }

    /// Moves the kept trajectory one node earlier, the last state and control repeated: the
    /// warm start of a receding horizon's next cycle.
    pub fn shift(&mut self) {
        if let Some(work) = &mut self.work {
            work.xs.rotate_left(1);
            let t = work.horizon;
            let (head, last) = work.xs.split_at_mut(t);
            last[0].copy_from(&head[t - 1]);
            work.us.rotate_left(1);
            if t >= 2 {
                let (head, last) = work.us.split_at_mut(t - 1);
                last[0].copy_from(&head[t - 2]);
            }
        }
    }

    /// The last solve's states (`T + 1`) and controls (`T`); empty before any solve.
    pub fn xs(&self) -> &[DVector<f64>] {
        self.work.as_ref().map_or(&[], |w| &w.xs)
    }
    pub fn us(&self) -> &[DVector<f64>] {
        self.work.as_ref().map_or(&[], |w| &w.us)
    }
}

/// The buffers of one problem size.
struct Workspace {
    horizon: usize,
    nx: usize,
    nu: usize,
    x0: DVector<f64>,
    derivatives: Vec<NodeDerivatives>,
    xs: Vec<DVector<f64>>,
    us: Vec<DVector<f64>>,
    xs_try: Vec<DVector<f64>>,
    us_try: Vec<DVector<f64>>,
    gaps: Vec<DVector<f64>>,
    vx: Vec<DVector<f64>>,
    vxx: Vec<DMatrix<f64>>,
    k: Vec<DVector<f64>>,
    gains: Vec<DMatrix<f64>>,
    /// `Q_u . k` and `k^T Q_uu k` per node (the expected improvement's terms).
    qu_k: Vec<f64>,
    k_quu_k: Vec<f64>,
    // One node's temporaries.
    qx: DVector<f64>,
    qu: DVector<f64>,
    qxx: DMatrix<f64>,
    qxu: DMatrix<f64>,
    quu: DMatrix<f64>,
    quu_factor: DMatrix<f64>,
    fx_vxx: DMatrix<f64>,
    fu_vxx: DMatrix<f64>,
    fx_t: DMatrix<f64>,
    fu_t: DMatrix<f64>,
    gains_t: DMatrix<f64>,
    quu_k: DVector<f64>,
    row: DVector<f64>,
    reduced: Vec<f64>,
    dx: DVector<f64>,
    vxx_dx: DVector<f64>,
    box_qp: BoxQp,
    bounds: Option<(Vec<f64>, Vec<f64>)>,
    lower_step: Vec<f64>,
    upper_step: Vec<f64>,
}

impl Workspace {
    fn new((t, nx, nu): (usize, usize, usize), bounds: Option<(Vec<f64>, Vec<f64>)>) -> Self {
        let vectors = |count: usize, n: usize| vec![DVector::zeros(n); count];
        Workspace {
            horizon: t,
            nx,
            nu,
            x0: DVector::zeros(nx),
            derivatives: (0..=t).map(|_| NodeDerivatives::new(nx, nu)).collect(),
            xs: vectors(t + 1, nx),
            us: vectors(t, nu),
            xs_try: vectors(t + 1, nx),
            us_try: vectors(t, nu),
            gaps: vectors(t + 1, nx),
            vx: vectors(t + 1, nx),
            vxx: vec![DMatrix::zeros(nx, nx); t + 1],
            k: vectors(t, nu),
            gains: vec![DMatrix::zeros(nu, nx); t],
            qu_k: vec![0.0; t],
            k_quu_k: vec![0.0; t],
            qx: DVector::zeros(nx),
            qu: DVector::zeros(nu),
            qxx: DMatrix::zeros(nx, nx),
            qxu: DMatrix::zeros(nx, nu),
            quu: DMatrix::zeros(nu, nu),
            quu_factor: DMatrix::zeros(nu, nu),
            fx_vxx: DMatrix::zeros(nx, nx),
            fu_vxx: DMatrix::zeros(nu, nx),
            fx_t: DMatrix::zeros(nx, nx),
            fu_t: DMatrix::zeros(nu, nx),
            gains_t: DMatrix::zeros(nx, nu),
            quu_k: DVector::zeros(nu),
            row: DVector::zeros(nu),
            reduced: vec![0.0; nu],
            dx: DVector::zeros(nx),
            vxx_dx: DVector::zeros(nx),
            box_qp: BoxQp::new(nu),
            bounds,
            lower_step: vec![0.0; nu],
            upper_step: vec![0.0; nu],
        }
    }

    /// `x_0` and the initial guess (`x_0` held and zero controls past the lists' ends), or
    /// why the guess does not fit.
    fn set_guess(&mut self, problem: &dyn ShootingProblem, xs: &[Vec<f64>], us: &[Vec<f64>]) -> Result<(), String> {
        self.x0.copy_from_slice(problem.initial_state());
        let wrong_state = xs.iter().take(self.horizon + 1).position(|x| x.len() != self.nx);
        let wrong_control = us.iter().take(self.horizon).position(|u| u.len() != self.nu);
        if wrong_state.is_some() || wrong_control.is_some() {
            let message = match (wrong_state, wrong_control) {
                (Some(t), _) => {
                    format!("the initial guess's state {t} has {} values; the state has {}", xs[t].len(), self.nx)
                }
                (_, Some(t)) => {
                    format!("the initial guess's control {t} has {} values; a control has {}", us[t].len(), self.nu)
                }
                _ => unreachable!("one of them is wrong"),
            };
            return Err(message);
        }
        for t in 0..=self.horizon {
            match xs.get(t) {
                Some(x) => self.xs[t].copy_from_slice(x),
                None => self.xs[t].copy_from(&self.x0),
            }
        }
        for t in 0..self.horizon {
            match us.get(t) {
                Some(u) => self.us[t].copy_from_slice(u),
                None => self.us[t].fill(0.0),
            }
            if let Some((lo, hi)) = &self.bounds {
                crate::solver::clamp_into(self.us[t].as_mut_slice(), lo, hi);
            }
        }
        Ok(())
    }

    /// FDDP from the kept `xs`, `us` and `x0`.
    fn solve(
        &mut self,
        settings: &FddpSettings,
        problem: &mut dyn ShootingProblem,
        feasible: bool,
        start: Instant,
    ) -> ShootingSummary {
        let deadline = crate::solver::deadline_after(start, settings.time_limit);
        // `x0` is read by the passes while they borrow the rest: moved out for the solve.
        let x0 = std::mem::replace(&mut self.x0, DVector::zeros(0));
        let summary = self.iterate(settings, problem, feasible, start, deadline, x0.as_slice());
        self.x0 = x0;
        summary
    }

    fn iterate(
        &mut self,
        settings: &FddpSettings,
        problem: &mut dyn ShootingProblem,
        feasible: bool,
        start: Instant,
        deadline: Option<Instant>,
        x0: &[f64],
    ) -> ShootingSummary {
        let mut is_feasible = feasible;
        let mut was_feasible = false;
        let mut regularization = settings.regularization_initial;
        let mut cost = f64::NAN;
        let mut stop = f64::INFINITY;
        let mut recalc = true;
        let mut outcome = (Status::IterationLimit, "iteration limit reached");
        let mut iterations = 0;
        'iterations: for iteration in 0..settings.max_iterations {
            iterations = iteration + 1;
            if deadline.is_some_and(|d| Instant::now() >= d) {
                outcome = (Status::TimeLimit, "time limit reached");
                break;
            }
            if recalc {
                match self.calc_derivatives(problem, x0, is_feasible, was_feasible) {
                    Ok(c) => cost = c,
                    Err(_) => {
                        outcome = (Status::NumericalFailure, "the dynamics or costs failed at the current trajectory");
                        break;
                    }
                }
            }
            // Backward passes until one succeeds.
            loop {
                match self.backward_pass(regularization, is_feasible) {
                    Ok(()) => break,
                    Err(()) => {
                        regularization =
                            (regularization * settings.regularization_factor).min(settings.regularization_max);
                        if regularization >= settings.regularization_max {
                            outcome =
                                (Status::NumericalFailure, "Q_uu stayed indefinite at the largest regularisation");
                            break 'iterations;
                        }
                    }
                }
            }
            let (dg, dq) = self.gap_terms(is_feasible);
            let mut improvement = (dg, dq);
            recalc = false;
            let mut length = 1.0;
            for attempt in 0..STEP_LENGTHS {
                length = 0.5f64.powi(attempt as i32);
                let Ok(trial_cost) = self.forward_pass(problem, x0, length, is_feasible) else { continue };
                let dv = self.trial_gap_term(is_feasible);
                let (d1, d2) = (dg + dv, dq - 2.0 * dv);
                improvement = (d1, d2);
                let expected = length * (d1 + 0.5 * length * d2);
                let actual = cost - trial_cost;
                // Crocoddyl's rule: a descent direction's step must give a share of the expected
                // decrease (or the gradient be nil); an ascent direction is taken only to close
                // gaps, for a cost increase within a multiple of the expected one. Without the
                // |d1| a direction with a hugely negative d1 (a poor model) passed as "nil".
                let accept = if expected >= 0.0 {
                    d1.abs() < GRADIENT_THRESHOLD || actual > ACCEPT_STEP * expected
                } else {
                    !is_feasible && actual > ACCEPT_NEGATIVE_STEP * expected
                };
                if accept {
                    was_feasible = is_feasible;
                    is_feasible = was_feasible || length == 1.0;
                    std::mem::swap(&mut self.xs, &mut self.xs_try);
                    std::mem::swap(&mut self.us, &mut self.us_try);
                    cost = trial_cost;
                    recalc = true;
                    break;
                }
            }
            if length > LONG_STEP {
                regularization = (regularization / settings.regularization_factor).max(settings.regularization_min);
            }
            if length == 0.5f64.powi(STEP_LENGTHS as i32 - 1) {
                regularization = (regularization * settings.regularization_factor).min(settings.regularization_max);
                if regularization >= settings.regularization_max {
                    outcome = (Status::NumericalFailure, "no step length decreased the cost");
                    break;
                }
            }
            stop = (improvement.0 + 0.5 * improvement.1).abs();
            if was_feasible && stop < settings.stop_tolerance {
                outcome = (Status::Converged, "expected improvement below stop_tolerance");
                break;
            }
        }
        // The trajectory's own cost and gaps (values only: no derivatives).
        let (cost, max_gap) = match self.evaluate(problem, x0) {
            Ok(evaluated) => evaluated,
            Err(_) => (cost, f64::NAN),
        };
        ShootingSummary {
            status: outcome.0,
            iterations,
            cost,
            stop,
            max_gap,
            solve_time: start.elapsed(),
            message: outcome.1,
        }
    }

    /// The cost of `(xs, us)` and its largest gap, from the nodes' values alone.
    fn evaluate(&mut self, problem: &mut dyn ShootingProblem, x0: &[f64]) -> Result<(f64, f64), NodeError> {
        let mut max_gap = self.xs[0].iter().zip(x0).map(|(x, x0)| (x0 - x).abs()).fold(0.0, f64::max);
        let mut cost = 0.0;
        for t in 0..self.horizon {
            cost += problem.running(t, self.xs[t].as_slice(), self.us[t].as_slice(), self.dx.as_mut_slice())?;
            self.dx -= &self.xs[t + 1];
            max_gap = max_gap.max(self.dx.amax());
        }
        cost += problem.terminal(self.xs[self.horizon].as_slice())?;
        Ok((cost, max_gap))
    }

    /// Every node's derivatives at `(xs, us)`, the gaps (zero when feasible), the cost.
    fn calc_derivatives(
        &mut self,
        problem: &mut dyn ShootingProblem,
        x0: &[f64],
        is_feasible: bool,
        was_feasible: bool,
    ) -> Result<f64, NodeError> {
        let mut cost = 0.0;
        for t in 0..self.horizon {
            let d = &mut self.derivatives[t];
            problem.running_derivatives(t, self.xs[t].as_slice(), self.us[t].as_slice(), d)?;
            cost += d.cost;
        }
        let terminal = &mut self.derivatives[self.horizon];
        problem.terminal_derivatives(self.xs[self.horizon].as_slice(), terminal)?;
        cost += terminal.cost;
        if !is_feasible {
            for (g, (x, x0)) in self.gaps[0].iter_mut().zip(self.xs[0].iter().zip(x0)) {
                *g = x0 - x;
            }
            for t in 0..self.horizon {
                let (next, x) = (&self.derivatives[t].next, &self.xs[t + 1]);
                self.gaps[t + 1].copy_from(next);
                self.gaps[t + 1] -= x;
            }
        } else if !was_feasible {
            self.gaps.iter_mut().for_each(|g| g.fill(0.0));
        }
        if !cost.is_finite() {
            return Err(NodeError { node: self.horizon, message: format!("the cost is {cost}").into() });
        }
        Ok(cost)
    }

    /// The backward pass; `Err` when a `Q_uu` is not positive definite.
    fn backward_pass(&mut self, regularization: f64, is_feasible: bool) -> Result<(), ()> {
        let (nx, nu, t_end) = (self.nx, self.nu, self.horizon);
        let terminal = &self.derivatives[t_end];
        self.vxx[t_end].copy_from(&terminal.lxx);
        add_diagonal(&mut self.vxx[t_end], regularization);
        self.vx[t_end].copy_from(&terminal.lx);
        if !is_feasible {
            self.vx[t_end].gemv(1.0, &self.vxx[t_end], &self.gaps[t_end], 1.0);
        }
        for t in (0..t_end).rev() {
            let d = &self.derivatives[t];
            let (vx_next, vxx_next) = (&self.vx[t + 1], &self.vxx[t + 1]);
            // Transposed copies first, so that every product below reads its columns in order.
            d.fx.transpose_to(&mut self.fx_t);
            d.fu.transpose_to(&mut self.fu_t);
            gemm(1.0, &self.fx_t, vxx_next, 0.0, &mut self.fx_vxx);
            gemm(1.0, &self.fu_t, vxx_next, 0.0, &mut self.fu_vxx);
            self.qxx.copy_from(&d.lxx);
            gemm(1.0, &self.fx_vxx, &d.fx, 1.0, &mut self.qxx);
            self.qxu.copy_from(&d.lxu);
            gemm(1.0, &self.fx_vxx, &d.fu, 1.0, &mut self.qxu);
            self.quu.copy_from(&d.luu);
            gemm(1.0, &self.fu_vxx, &d.fu, 1.0, &mut self.quu);
            self.qx.copy_from(&d.lx);
            self.qx.gemv_tr(1.0, &d.fx, vx_next, 1.0);
            self.qu.copy_from(&d.lu);
            self.qu.gemv_tr(1.0, &d.fu, vx_next, 1.0);
            add_diagonal(&mut self.quu, regularization);
            if !self.qu.iter().all(|v| v.is_finite()) || !self.quu.iter().all(|v| v.is_finite()) {
                return Err(());
            }
            let (k, gains) = (&mut self.k[t], &mut self.gains[t]);
            match &self.bounds {
                None => {
                    self.quu_factor.copy_from(&self.quu);
                    cholesky_in_place(self.quu_factor.as_mut_slice(), nu).map_err(|_| ())?;
                    k.copy_from(&self.qu);
                    solve_with_cholesky(self.quu_factor.as_slice(), k.as_mut_slice(), nu);
                    for j in 0..nx {
                        for i in 0..nu {
                            self.row[i] = self.qxu[(j, i)];
                        }
                        solve_with_cholesky(self.quu_factor.as_slice(), self.row.as_mut_slice(), nu);
                        gains.set_column(j, &self.row);
                    }
                }
                Some((lower, upper)) => {
                    let u = &self.us[t];
                    for i in 0..nu {
                        self.lower_step[i] = lower[i] - u[i];
                        self.upper_step[i] = upper[i] - u[i];
                    }
                    // Warm start from the last pass's step (-k).
                    for i in 0..nu {
                        self.row[i] = -k[i];
                    }
                    let qp = &mut self.box_qp;
                    qp.solve(
                        self.quu.as_slice(),
                        self.qu.as_slice(),
                        &self.lower_step,
                        &self.upper_step,
                        self.row.as_slice(),
                    )?;
                    for i in 0..nu {
                        k[i] = -qp.x[i];
                    }
                    // Free rows: H_ff^-1 Q_xu^T rows; clamped rows: zero.
                    gains.fill(0.0);
                    let m = qp.free_count;
                    let reduced = &mut self.reduced[..m];
                    for j in 0..nx {
                        for (r, i) in (0..nu).filter(|&i| qp.free[i]).enumerate() {
                            reduced[r] = self.qxu[(j, i)];
                        }
                        solve_with_cholesky(&qp.factor[..m * m], reduced, m);
                        for (r, i) in (0..nu).filter(|&i| qp.free[i]).enumerate() {
                            gains[(i, j)] = reduced[r];
                        }
                    }
                }
            }
            // Value function: V_x = Q_x - K^T Q_u (Crocoddyl's), V_xx as in the module doc.
            self.quu_k.gemv(1.0, &self.quu, k, 0.0);
            self.qu_k[t] = self.qu.dot(k);
            self.k_quu_k[t] = k.dot(&self.quu_k);
            let (vx, vxx) = (&mut self.vx[t], &mut self.vxx[t]);
            vx.copy_from(&self.qx);
            vx.gemv_tr(-1.0, gains, &self.qu, 1.0);
            // Q_xx - 2 Q_xu K + K^T Q_uu K, symmetrised: Q_xx - Q_xu K - (Q_xu K)^T + K^T Q_uu K.
            vxx.copy_from(&self.qxx);
            gemm(-2.0, &self.qxu, gains, 1.0, vxx);
            gemm(1.0, &self.quu, gains, 0.0, &mut self.fu_vxx); // scratch: Q_uu K
            gains.transpose_to(&mut self.gains_t);
            gemm(1.0, &self.gains_t, &self.fu_vxx, 1.0, vxx);
            symmetrise(vxx);
            add_diagonal(vxx, regularization);
            if !is_feasible {
                vx.gemv(1.0, vxx, &self.gaps[t], 1.0);
            }
            if !vx.iter().all(|v| v.is_finite()) {
                return Err(());
            }
        }
        Ok(())
    }

    /// `(dg, dq)`: the expected improvement's terms of the controls and of the gaps.
    fn gap_terms(&mut self, is_feasible: bool) -> (f64, f64) {
        let mut dg: f64 = self.qu_k.iter().sum();
        let mut dq: f64 = -self.k_quu_k.iter().sum::<f64>();
        if !is_feasible {
            for t in 0..=self.horizon {
                dg -= self.vx[t].dot(&self.gaps[t]);
                self.dx.gemv(1.0, &self.vxx[t], &self.gaps[t], 0.0);
                dq += self.gaps[t].dot(&self.dx);
            }
        }
        (dg, dq)
    }

    /// `-sum_t g_t . V_xx,t (xs_t - xs_try,t)`: how the trial's shift of states moves the
    /// expected improvement while gaps are open.
    fn trial_gap_term(&mut self, is_feasible: bool) -> f64 {
        if is_feasible {
            return 0.0;
        }
        let mut dv = 0.0;
        for t in 0..=self.horizon {
            self.dx.copy_from(&self.xs[t]);
            self.dx -= &self.xs_try[t];
            self.vxx_dx.gemv(1.0, &self.vxx[t], &self.dx, 0.0);
            dv -= self.gaps[t].dot(&self.vxx_dx);
        }
        dv
    }

    /// The rollout at step length `alpha` into `xs_try`, `us_try`; its cost.
    fn forward_pass(
        &mut self,
        problem: &mut dyn ShootingProblem,
        x0: &[f64],
        alpha: f64,
        is_feasible: bool,
    ) -> Result<f64, NodeError> {
        let mut cost = 0.0;
        let close = is_feasible || alpha == 1.0;
        self.dx.copy_from_slice(x0); // the next state of the rollout
        for t in 0..=self.horizon {
            let x_try = &mut self.xs_try[t];
            x_try.copy_from(&self.dx);
            if !close {
                x_try.axpy(alpha - 1.0, &self.gaps[t], 1.0);
            }
            if t == self.horizon {
                cost += problem.terminal(x_try.as_slice())?;
                break;
            }
            let u_try = &mut self.us_try[t];
            u_try.copy_from(&self.us[t]);
            u_try.axpy(-alpha, &self.k[t], 1.0);
            // - K (x_try - xs), with dx as the difference first, the next state after.
            self.dx.copy_from(x_try);
            self.dx -= &self.xs[t];
            u_try.gemv(-1.0, &self.gains[t], &self.dx, 1.0);
            if let Some((lo, hi)) = &self.bounds {
                crate::solver::clamp_into(u_try.as_mut_slice(), lo, hi);
            }
            let step_cost = problem.running(t, x_try.as_slice(), u_try.as_slice(), self.dx.as_mut_slice())?;
            cost += step_cost;
            if !cost.is_finite() || !self.dx.iter().all(|v| v.is_finite()) {
                return Err(NodeError { node: t, message: "the rollout diverged".into() });
            }
        }
        Ok(cost)
    }
}

fn add_diagonal(m: &mut DMatrix<f64>, value: f64) {
    for i in 0..m.nrows() {
        m[(i, i)] += value;
    }
}

fn symmetrise(m: &mut DMatrix<f64>) {
    let n = m.nrows();
    for j in 0..n {
        for i in j + 1..n {
            let mean = 0.5 * (m[(i, j)] + m[(j, i)]);
            m[(i, j)] = mean;
            m[(j, i)] = mean;
        }
    }
}
