//! LevenbergMarquardt: our bounded Levenberg–Marquardt on the stacked weighted residual.
//!
//! Minimises `F(x) = 1/2 |r(x)|^2` over `lower <= x <= upper` (unconstrained and
//! bound-constrained problems; equality and inequality rows belong to Sqp).
//! Each iteration, with `g = J^T r` and `H = J^T J`:
//! * active set: a variable on a bound whose gradient pushes it outwards is held fixed;
//! * step: `(H + lambda I) d = -g` on the free variables (Cholesky: dense, or sparse, set up
//!   once, for a time-indexed problem's banded `H`, see [`crate::normal_equations`]), then the
//!   trial point `x + d` projected onto the bounds;
//! * gain ratio `q = (F(x) - F(x_new)) / (1/2 |r|^2 - 1/2 |r + J s|^2)` with `s` the projected
//!   step; accept when `q > 0` and shrink `lambda` by `max(1/3, 1 - (2q - 1)^3)`, otherwise grow it
//!   by `nu` and double `nu` (Nielsen's update, as in Madsen, Nielsen & Tingleff 2004);
//! * stop on a small projected gradient, a small step, a small relative cost decrease, a cost
//!   below `cost_tolerance`, the iteration limit or the time budget.
//!
//! It evaluates the cost rows alone (`Problem::evaluate_costs`) until the answer, where it
//! evaluates everything once (a caller, the SQP's relaxed start, reads the violation there).
//!
//! `restarts` random restarts (uniform within the bounds, seeded) are tried while the best cost
//! stays above `restart_above` and the time budget allows; IK uses them to escape local minima.
//! A run that stopped with an angle against a bound that spans a full turn (`Problem::full_turns`),
//! its gradient pushing out, restarts instead from its own answer with that angle carried round
//! to the other bound: the same pose, with room to go on (an arm whose joints all turn within
//! [-pi, pi] stops there in most of its local minima).

use std::time::{Duration, Instant};

use std::borrow::Cow;

use nalgebra::DVector;
use oxotica_core::params::{non_negative, positive};
use oxotica_core::{FromParams, ParamError};
use rand::SeedableRng;
use rand::rngs::StdRng;
use serde::{Deserialize, Serialize};

use crate::normal_equations::{NormalEquations, linearised_cost};
use crate::problem::Problem;
use crate::solver::{
    SetupError, SolveResult, Solver, SolverPlugin, Status, Unsupported, carry_full_turns, check_dense_size, clamp_into,
    deadline_after, random_state_within,
};

/// Settings, with the defaults `LevenbergMarquardt` uses when a key is absent.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct LevenbergMarquardtSettings {
    pub max_iterations: usize,
    /// Wall-clock budget of one solve, seconds, restarts included (none by default).
    pub time_budget: Option<f64>,
    /// Stop when the projected gradient's largest entry is below this.
    pub gradient_tolerance: f64,
    /// Stop when `|s| <= step_tolerance (|x| + step_tolerance)`.
    pub step_tolerance: f64,
    /// Stop when an accepted step lowers the cost by less than this fraction.
    pub relative_decrease_tolerance: f64,
    /// Stop when the cost `|r|^2` is below this: the goals are met.
    pub cost_tolerance: f64,
    /// Initial damping relative to the largest diagonal entry of `J^T J`.
    pub initial_damping: f64,
    /// Random restarts after a solve that ends above `restart_above`.
    pub restarts: usize,
    pub restart_above: f64,
    pub seed: u64,
}

impl Default for LevenbergMarquardtSettings {
    fn default() -> Self {
        LevenbergMarquardtSettings {
            max_iterations: 100,
            time_budget: None,
            gradient_tolerance: 1e-12,
            step_tolerance: 1e-12,
            relative_decrease_tolerance: 1e-12,
            cost_tolerance: 1e-20,
            initial_damping: 1e-3,
            restarts: 0,
            restart_above: 1e-10,
            seed: 0,
        }
    }
}

pub struct LevenbergMarquardt {
    settings: LevenbergMarquardtSettings,
    rng: StdRng,
    pub(crate) buffers: Buffers,
    /// Evaluate the Jacobians too at the answer (the SQP's relaxed start continues from there).
    pub(crate) final_jacobians: bool,
}

/// Work buffers, sized on the first solve of a given problem size.
#[derive(Default)]
pub(crate) struct Buffers {
    /// The accepted state of the last run.
    pub(crate) x: Vec<f64>,
    trial: Vec<f64>,
    best: Vec<f64>,
    gradient: DVector<f64>,
    /// `J^T J` and its damped solve, in the problem's Jacobian form.
    normal: Option<NormalEquations>,
    step: DVector<f64>,
    free: Vec<bool>,
    /// `r + J s`, for the predicted decrease.
    linearised: Vec<f64>,
    /// The damping `lambda` where the last run stopped (the SQP's relaxed start hands it on).
    pub(crate) damping: f64,
    /// Whether the problem was evaluated at the last solve's answer.
    pub(crate) evaluated_at_answer: bool,
}

impl Buffers {
    /// Sizes for the problem as evaluated; allocates only when its size or Jacobian pattern
    /// changes.
    pub(crate) fn size(&mut self, problem: &dyn Problem) -> Result<(), SetupError> {
        let n = problem.dof();
        if self.x.len() != n {
            *self = Buffers {
                x: vec![0.0; n],
                trial: vec![0.0; n],
                best: vec![0.0; n],
                gradient: DVector::zeros(n),
                normal: None,
                step: DVector::zeros(n),
                free: vec![true; n],
                linearised: Vec::new(),
                damping: 0.0,
                evaluated_at_answer: false,
            };
        }
        if !self.normal.as_ref().is_some_and(|normal| normal.fits(problem)) {
            self.normal = Some(NormalEquations::for_problem(problem).map_err(SetupError::NormalEquations)?);
        }
        Ok(())
    }
}

impl FromParams for LevenbergMarquardt {
    type Params = LevenbergMarquardtSettings;
    fn from_params(settings: LevenbergMarquardtSettings) -> Result<Self, ParamError> {
        if settings.max_iterations == 0 {
            return Err(ParamError::at("max_iterations", "must be at least 1"));
        }
        crate::solver::check_restarts(settings.restarts)?;
        non_negative("gradient_tolerance", settings.gradient_tolerance)?;
        non_negative("step_tolerance", settings.step_tolerance)?;
        non_negative("relative_decrease_tolerance", settings.relative_decrease_tolerance)?;
        non_negative("cost_tolerance", settings.cost_tolerance)?;
        non_negative("restart_above", settings.restart_above)?;
        positive("initial_damping", settings.initial_damping)?;
        if let Some(t) = settings.time_budget {
            positive("time_budget", t)?;
        }
        Ok(LevenbergMarquardt::new(settings))
    }
}

impl LevenbergMarquardt {
    pub fn new(settings: LevenbergMarquardtSettings) -> Self {
        LevenbergMarquardt {
            rng: StdRng::seed_from_u64(settings.seed),
            settings,
            buffers: Buffers::default(),
            final_jacobians: false,
        }
    }

    pub fn settings(&self) -> &LevenbergMarquardtSettings {
        &self.settings
    }
}

/// `F = 1/2 |r|^2`.
fn half_cost(problem: &dyn Problem) -> f64 {
    0.5 * problem.cost()
}

impl Solver for LevenbergMarquardt {
    fn name(&self) -> &'static str {
        "LevenbergMarquardt"
    }

    fn supports(&self, problem: &dyn Problem) -> Result<(), Unsupported> {
        check_dense_size("LevenbergMarquardt", problem)?;
        let (eq, ineq) = problem.constraint_blocks();
        if eq || ineq {
            let kinds = match (eq, ineq) {
                (true, true) => "equality and inequality constraints",
                (true, false) => "equality constraints",
                _ => "inequality constraints",
            };
            return Err(Unsupported {
                solver: "LevenbergMarquardt",
                why: format!("it has {kinds}; use Sqp for constrained problems"),
            });
        }
        Ok(())
    }

    fn solve(&mut self, problem: &mut dyn Problem, x0: &[f64]) -> SolveResult {
        let setup_start = Instant::now();
        let (lower, upper) = {
            let (lo, hi) = problem.bounds();
            (lo.to_vec(), hi.to_vec())
        };
        // Size the buffers from one evaluation at the start.
        let mut start = x0.to_vec();
        clamp_into(&mut start, &lower, &upper);
        if let Err(e) = problem.evaluate_costs(&start, true) {
            return failed(start, setup_start.elapsed(), format!("the start state cannot be evaluated: {e}"));
        }
        if let Err(e) = self.buffers.size(problem) {
            return failed(start, setup_start.elapsed(), e.to_string());
        }
        let setup_time = setup_start.elapsed();

        let solve_start = Instant::now();
        let deadline = deadline_after(solve_start, self.settings.time_budget);
        let mut total_iterations = 0;
        let mut best_cost = f64::INFINITY;
        let mut best_status = Status::NumericalFailure;
        let mut best_reason = Cow::Borrowed("no attempt could be evaluated");
        let mut best_damping = 0.0;
        // A run that never evaluates leaves the start as the answer, not an unvisited state.
        self.buffers.best.copy_from_slice(&start);
        let mut carried = false;
        for attempt in 0..=self.settings.restarts {
            // One carry round per run from elsewhere: carried answers that stop against another
            // bound again go to a random state, not round and round.
            carried = attempt > 0
                && !carried
                && carried_round(problem.full_turns(), &self.buffers, (&lower, &upper), &mut start);
            if attempt > 0 && !carried {
                random_state_within(&mut self.rng, &lower, &upper, x0, &mut start);
            }
            let (status, reason, iterations, cost) = self.run(problem, &start, &lower, &upper, deadline);
            total_iterations += iterations;
            if cost < best_cost {
                best_cost = cost;
                best_status = status;
                best_reason = reason;
                self.buffers.best.copy_from_slice(&self.buffers.x);
                best_damping = self.buffers.damping;
            }
            let out_of_time = deadline.is_some_and(|d| Instant::now() >= d);
            if best_cost <= self.settings.restart_above || out_of_time {
                if out_of_time && best_cost > self.settings.restart_above && best_status != Status::Converged {
                    best_status = Status::TimeLimit;
                    best_reason = Cow::Borrowed("time budget spent");
                }
                break;
            }
        }
        self.buffers.damping = best_damping;
        let x = self.buffers.best.clone();
        // Leave the problem evaluated at the answer, so callers read consistent values.
        self.buffers.evaluated_at_answer = problem.evaluate(&x, self.final_jacobians).is_ok();
        SolveResult {
            cost: problem.cost(),
            max_violation: problem.max_violation(),
            x,
            status: best_status,
            iterations: total_iterations,
            qp_iterations: 0,
            setup_time,
            solve_time: solve_start.elapsed(),
            reason: best_reason,
        }
    }
}

/// The last run's answer with every full-turn angle it stopped against a bound, its gradient
/// pushing out, carried round to the same angle at the other end (`out`); false when none.
fn carried_round(turns: &[bool], last: &Buffers, bounds: (&[f64], &[f64]), out: &mut [f64]) -> bool {
    let (x, gradient) = (&last.x, &last.gradient);
    let pushes_out = |i: usize| if x[i] >= bounds.1[i] { gradient[i] < 0.0 } else { gradient[i] > 0.0 };
    carry_full_turns(turns, x, bounds, pushes_out, out)
}

fn failed(x: Vec<f64>, setup_time: Duration, why: String) -> SolveResult {
    SolveResult {
        x,
        status: Status::NumericalFailure,
        iterations: 0,
        qp_iterations: 0,
        cost: f64::NAN,
        max_violation: f64::NAN,
        setup_time,
        solve_time: Duration::ZERO,
        reason: Cow::Owned(why),
    }
}

impl LevenbergMarquardt {
    /// One LM run from `start` (buffers sized for the problem); leaves the accepted state in
    /// `buffers.x`. Returns the status, why it stopped, the iterations and the final cost `|r|^2`.
    pub(crate) fn run(
        &mut self,
        problem: &mut dyn Problem,
        start: &[f64],
        lower: &[f64],
        upper: &[f64],
        deadline: Option<Instant>,
    ) -> (Status, Cow<'static, str>, usize, f64) {
        let s = &self.settings;
        let stop = |status, reason: &'static str, iterations, cost| (status, Cow::Borrowed(reason), iterations, cost);
        let b = &mut self.buffers;
        let n = start.len();
        b.x.copy_from_slice(start);
        if let Err(e) = problem.evaluate_costs(&b.x, true) {
            return (Status::NumericalFailure, Cow::Owned(format!("evaluation failed: {e}")), 0, f64::INFINITY);
        }
        let mut cost = half_cost(problem);
        let normal = b.normal.as_mut().expect("sized with the problem");
        normal.assemble(problem, &mut b.gradient);
        let max_diagonal = (0..n).map(|i| normal.diagonal(i)).fold(0.0f64, f64::max);
        b.damping = s.initial_damping * max_diagonal.max(1e-12);
        let mut growth = 2.0;
        // Whether the problem's residual and Jacobian are still x's (a rejected trial's
        // evaluation replaces them; g and H stay x's).
        let mut holds_x = true;

        for iteration in 0..s.max_iterations {
            if 2.0 * cost <= s.cost_tolerance {
                return stop(Status::Converged, "cost below cost_tolerance", iteration, 2.0 * cost);
            }
            if deadline.is_some_and(|d| Instant::now() >= d) {
                return stop(Status::TimeLimit, "time budget spent", iteration, 2.0 * cost);
            }
            // Active set: a variable on a bound whose descent direction leaves the box stays put.
            let mut gradient_norm = 0.0f64;
            for i in 0..n {
                let at_lower = b.x[i] <= lower[i] && b.gradient[i] > 0.0;
                let at_upper = b.x[i] >= upper[i] && b.gradient[i] < 0.0;
                b.free[i] = !(at_lower || at_upper);
                if b.free[i] {
                    gradient_norm = gradient_norm.max(b.gradient[i].abs());
                }
            }
            if gradient_norm <= s.gradient_tolerance {
                return stop(Status::Converged, "projected gradient below gradient_tolerance", iteration, 2.0 * cost);
            }

            // (H + lambda I) d = -g on the free variables; fixed ones get d = 0.
            for j in 0..n {
                b.step[j] = -b.gradient[j];
            }
            let factored = normal.solve(&b.free, b.damping, &mut b.step);
            if !factored || !b.step.iter().all(|v| v.is_finite()) {
                b.damping *= growth;
                growth *= 2.0;
                continue;
            }

            // Projected trial point and the step actually taken.
            for i in 0..n {
                b.trial[i] = (b.x[i] + b.step[i]).clamp(lower[i], upper[i]);
                b.step[i] = b.trial[i] - b.x[i];
            }
            let step_norm = b.step.norm();
            let x_norm = b.x.iter().map(|v| v * v).sum::<f64>().sqrt();
            if step_norm <= s.step_tolerance * (x_norm + s.step_tolerance) {
                return stop(Status::Converged, "step below step_tolerance", iteration, 2.0 * cost);
            }
            // Predicted decrease of the linear model at x: 1/2 |r|^2 - 1/2 |r + J s|^2, which is
            // -(g^T s + 1/2 s^T H s) once a rejected trial has overwritten the problem's r and J.
            let predicted = if holds_x {
                cost - 0.5 * linearised_cost(problem, b.step.as_slice(), &mut b.linearised)
            } else {
                normal.model_decrease(&b.gradient, &b.step)
            };
            // Evaluate the trial: the problem's rows are the trial's from here.
            holds_x = false;
            if let Err(e) = problem.evaluate_costs(&b.trial, true) {
                return (
                    Status::NumericalFailure,
                    Cow::Owned(format!("evaluation failed: {e}")),
                    iteration,
                    2.0 * cost,
                );
            }
            let trial_cost = half_cost(problem);
            let gain = if predicted > 0.0 { (cost - trial_cost) / predicted } else { -1.0 };
            if gain > 0.0 && trial_cost.is_finite() {
                let decrease = cost - trial_cost;
                b.x.copy_from_slice(&b.trial);
                holds_x = true;
                cost = trial_cost;
                normal.assemble(problem, &mut b.gradient);
                b.damping *= f64::max(1.0 / 3.0, 1.0 - (2.0 * gain - 1.0).powi(3));
                growth = 2.0;
                if decrease <= s.relative_decrease_tolerance * (cost + decrease) {
                    return stop(
                        Status::Converged,
                        "cost decrease below relative_decrease_tolerance",
                        iteration + 1,
                        2.0 * cost,
                    );
                }
            } else {
                // Rejected: the problem now holds the trial's values, but g and H are x's.
                b.damping *= growth;
                growth *= 2.0;
                if !b.damping.is_finite() {
                    return stop(Status::NumericalFailure, "damping overflowed", iteration + 1, 2.0 * cost);
                }
            }
        }
        stop(Status::IterationLimit, "iteration limit", s.max_iterations, 2.0 * cost)
    }
}

inventory::submit! { SolverPlugin::with_defaults::<LevenbergMarquardt>("LevenbergMarquardt", "Bounded Levenberg-Marquardt on the weighted cost residual (no constraint rows).") }
