//! Sqp: sequential quadratic programming. Each subproblem goes to our dense active-set QP
//! solver (small dense problems), to Clarabel (large ones, or when asked), or to our sparse
//! interior point (sparse problems: trajectories). Configs may still name it `ClarabelSqp`,
//! its name before the QP solvers were ours (an alias in the registry).
//!
//! At `x`, with the weighted residual `r`, `J = dr/dx`, and the constraint rows `c_eq`, `c_in`
//! with their Jacobians, the step `d` solves the QP
//! ```text
//! min 1/2 d^T (J^T J + C + lambda I) d + (J^T r)^T d
//! s.t. J_eq d = -c_eq,  J_in d <= -c_in,
//!      max(lower - x, -D) <= d <= min(upper - x, D)   (bounds and the trust region D)
//! ```
//! `C` is the constraints' curvature when modelled (`hessian`, see [`crate::curvature`]; none
//! by default: Gauss–Newton). The damping `lambda` is adapted as in Levenberg–Marquardt, from
//! the ratio of the merit's actual to predicted decrease (a third after a good full step,
//! doubled after a poor or cut one). The step is accepted by a backtracking line search on the
//! l1 merit `1/2 |r|^2 + nu (|c_eq|_1 + |max(c_in, 0)|_1)`, with `nu` kept above the QP's
//! constraint multipliers; when the full step is rejected and made the constraints worse (their
//! curvature along `d`: the Maratos effect), a second-order correction is tried first: the QP
//! once more with `c(x + d) - J d` in place of `c(x)`. The trust region grows after full steps
//! that reach it and shrinks after cut steps. Stops on a step below `step_tolerance` with the
//! constraints satisfied to `feasibility_tolerance` (or a feasible step that lowers the merit by
//! less than `relative_decrease_tolerance`), the iteration limit or the time budget; an
//! infeasible QP at the largest trust region ends as `Infeasible`, unless `elastic`.
//!
//! `elastic: true`: a QP infeasible at the largest trust region is solved again with the
//! violated rows relaxed, each linearisation asked to remove only a share of its violation
//! (`J_eq d = -(1 - k) c_eq`, and `J_in d <= -(1 - k) c_in` where `c_in > 0`, for `k` = 0.5,
//! then 0.9, then 1: the last always feasible, `d = 0` meets it); the step and the merit's
//! predicted decrease take that share. A relaxed QP in the manner of Powell's and of Byrd and
//! Omojokun's normal step: like TrajOpt's l1 elastic variables, it keeps the solve reducing the
//! violation where the linearisation cannot remove it at once. A solve whose relaxed step
//! vanishes, or that finds no decrease, with the constraints unmet reports `Infeasible` (a local
//! minimum of the violation).
//!
//! The iteration, the merit and its line search, the damping, the trust region, restarts and
//! the relaxed start are here, once; the QP's algebra is a [`StepAlgebra`], one per file:
//! [`dense_step`] (an `n x n` Hessian, rows screened to the closest to active) and
//! [`sparse_step`] (the Hessian in the problem's sparse pattern, nothing dense in its size).
//!
//! The QP solver (`qp_solver`) of a dense problem: up to [`DENSE_QP_MAX_VARIABLES`] joints our Goldfarb–Idnani
//! dual active-set method ([`crate::dense_qp`]), exact, warm-started from the previous QP's
//! active set (from one iteration to the next and from one solve, a control cycle, to the
//! next), allocation-free, its work growing with the rows that become active; beyond, Clarabel,
//! its pattern built once per size and updated in place. The last QP's multipliers are kept
//! between solves too (the curvature model of a cycle's first QP uses them). Of a sparse
//! problem: our interior point ([`crate::sparse_qp`]) when it has no equality rows, Clarabel
//! otherwise.
//!
//! `max_qp_inequalities` screens inequality rows: when there are more, the QP takes only the
//! rows closest to active (largest `c_in`), and with the dense solver every violated row
//! beyond that; the merit function and the final check keep them all, so a row left out that
//! the step would violate is caught and enters the next QP.

use std::borrow::Cow;
use std::time::{Duration, Instant};

use nalgebra::DVector;
use oxotica_core::params::{non_negative, positive};
use oxotica_core::{FromParams, ParamError};
use rand::SeedableRng;
use rand::rngs::StdRng;
use serde::{Deserialize, Serialize};

use crate::clarabel_qp::{ClarabelLinearSolver, ClarabelOptions};
use crate::curvature::HessianChoice;
use crate::levenberg_marquardt::{LevenbergMarquardt, LevenbergMarquardtSettings};
use crate::problem::{Jacobians, Problem};
use crate::solver::{
    SetupError, SolveResult, Solver, SolverPlugin, Status, Unsupported, carry_full_turns, check_dense_size, clamp_into,
    deadline_after, random_state_within,
};
use crate::subproblem::QpOutcome;

mod dense_step;
mod sparse_step;

pub use dense_step::DENSE_QP_MAX_VARIABLES;
use dense_step::DenseStep;
use sparse_step::SparseStep;

/// Settings, with the defaults used when a key is absent.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct SqpSettings {
    pub max_iterations: usize,
    /// Wall-clock budget of one solve, seconds (none by default).
    pub time_budget: Option<f64>,
    /// Converged when the step's largest entry is below this ...
    pub step_tolerance: f64,
    /// ... and no constraint is violated by more than this.
    pub feasibility_tolerance: f64,
    /// Converged also when the cost is below this with the constraints satisfied ...
    pub cost_tolerance: f64,
    /// ... or when an accepted step lowers the merit by less than this fraction.
    pub relative_decrease_tolerance: f64,
    pub initial_trust_radius: f64,
    pub max_trust_radius: f64,
    /// Initial damping `lambda`, relative to the largest diagonal entry of `J^T J`.
    pub initial_damping: f64,
    /// At most this many inequality rows enter each QP (the ones closest to active, and with
    /// the dense QP solver every violated one); all rows when absent.
    pub max_qp_inequalities: Option<usize>,
    /// The QP Hessian: `gauss_newton` (`J^T J`), `constraints` (plus the task maps' analytic
    /// constraint curvature) or `damped_bfgs` (plus Powell's damped BFGS model of it); see
    /// [`crate::curvature`].
    pub hessian: HessianChoice,
    /// When a full step is rejected and made the constraints worse, solve the QP once more with
    /// the constraint values at its end (a second-order correction) before cutting the step.
    pub second_order_correction: bool,
    /// The QP solver: `auto` (the dense active-set solver up to 64 joints, Clarabel beyond),
    /// `dense` or `clarabel`.
    pub qp_solver: QpSolverChoice,
    /// The dense solver starts from the previous QP's active set, our sparse interior point
    /// from its multipliers.
    pub qp_warm_start: bool,
    /// Clarabel's interior-point iterations per QP.
    pub qp_max_iterations: u32,
    /// Our sparse interior point's iterations per QP (trajectories).
    pub interior_point_max_iterations: usize,
    /// Clarabel's KKT factorisation: `qdldl` (its default) or `faer`.
    pub qp_linear_solver: ClarabelLinearSolver,
    /// Random restarts after a solve that does not converge feasibly to a cost below
    /// `restart_above`, within the time budget (seeded).
    pub restarts: usize,
    pub restart_above: f64,
    pub seed: u64,
    /// Solve the cost alone first (LevenbergMarquardt, same restarts, budget and seed); when its
    /// answer already satisfies every constraint it is the constrained optimum too, and no QP is
    /// solved. Otherwise the SQP starts from it. Pays off when few constraints are active at the
    /// solution (AvoidLookAtSphere rows far from the target, say).
    pub relaxed_start: bool,
    /// The relaxed solve's `relative_decrease_tolerance` (LevenbergMarquardt's default): a
    /// start for the SQP needs no precise optimum (a trajectory's tail of tiny LM steps).
    pub relaxed_tolerance: f64,
    /// An infeasible QP at the largest trust region is solved again with its violated rows
    /// relaxed (see the module's doc) instead of ending the solve.
    pub elastic: bool,
}

impl Default for SqpSettings {
    fn default() -> Self {
        SqpSettings {
            max_iterations: 50,
            time_budget: None,
            step_tolerance: 1e-8,
            feasibility_tolerance: 1e-6,
            cost_tolerance: 1e-20,
            relative_decrease_tolerance: 1e-10,
            initial_trust_radius: 0.5,
            max_trust_radius: 2.0,
            initial_damping: 1e-3,
            max_qp_inequalities: None,
            qp_solver: QpSolverChoice::Auto,
            qp_warm_start: true,
            hessian: HessianChoice::GaussNewton,
            second_order_correction: true,
            qp_max_iterations: 50,
            interior_point_max_iterations: crate::sparse_qp::DEFAULT_MAX_ITERATIONS,
            qp_linear_solver: ClarabelLinearSolver::Qdldl,
            restarts: 0,
            restart_above: 1e-10,
            seed: 0,
            relaxed_start: false,
            relaxed_tolerance: LevenbergMarquardtSettings::default().relative_decrease_tolerance,
            elastic: false,
        }
    }
}

pub struct Sqp {
    settings: SqpSettings,
    qp: Option<Workspace>,
    rng: StdRng,
    /// The cost-only solver of `relaxed_start`.
    relaxed_solver: Option<LevenbergMarquardt>,
}

impl FromParams for Sqp {
    type Params = SqpSettings;
    fn from_params(settings: SqpSettings) -> Result<Self, ParamError> {
        if settings.max_iterations == 0 {
            return Err(ParamError::at("max_iterations", "must be at least 1"));
        }
        if settings.qp_max_iterations == 0 {
            return Err(ParamError::at("qp_max_iterations", "must be at least 1"));
        }
        if settings.interior_point_max_iterations == 0 {
            return Err(ParamError::at("interior_point_max_iterations", "must be at least 1"));
        }
        crate::solver::check_restarts(settings.restarts)?;
        positive("step_tolerance", settings.step_tolerance)?;
        positive("feasibility_tolerance", settings.feasibility_tolerance)?;
        positive("initial_trust_radius", settings.initial_trust_radius)?;
        positive("max_trust_radius", settings.max_trust_radius)?;
        if settings.max_trust_radius < settings.initial_trust_radius {
            return Err(ParamError::at(
                "max_trust_radius",
                format!(
                    "{} is below initial_trust_radius ({})",
                    settings.max_trust_radius, settings.initial_trust_radius
                ),
            ));
        }
        positive("initial_damping", settings.initial_damping)?;
        non_negative("cost_tolerance", settings.cost_tolerance)?;
        non_negative("relative_decrease_tolerance", settings.relative_decrease_tolerance)?;
        non_negative("restart_above", settings.restart_above)?;
        non_negative("relaxed_tolerance", settings.relaxed_tolerance)?;
        if let Some(t) = settings.time_budget {
            positive("time_budget", t)?;
        }
        if settings.max_qp_inequalities == Some(0) {
            return Err(ParamError::at("max_qp_inequalities", "must be at least 1 (or absent for all rows)"));
        }
        Ok(Sqp::new(settings))
    }
}

impl SqpSettings {
    fn clarabel_options(&self) -> ClarabelOptions {
        ClarabelOptions { max_iter: self.qp_max_iterations, linear_solver: self.qp_linear_solver }
    }
}

impl Sqp {
    pub fn new(settings: SqpSettings) -> Self {
        Sqp { rng: StdRng::seed_from_u64(settings.seed), settings, qp: None, relaxed_solver: None }
    }
}

/// Which QP solver takes the subproblems.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum QpSolverChoice {
    /// The dense active-set solver up to [`DENSE_QP_MAX_VARIABLES`] joints, Clarabel beyond;
    /// for a sparse problem without equality rows, our sparse interior point.
    Auto,
    Dense,
    Clarabel,
    /// Our primal-dual interior point on the banded normal equations (sparse problems without
    /// equality rows; [`crate::sparse_qp`]).
    InteriorPoint,
}

/// The buffers every step algebra shares: the state, the trial state, the step and its bounds,
/// the multipliers, the second-order correction's constraint values and step.
struct StepBuffers {
    n: usize,
    gradient: DVector<f64>,
    /// Bounds on the step: the state bounds and the trust region.
    step_lower: Vec<f64>,
    step_upper: Vec<f64>,
    /// The last QP's multipliers (equalities, then every inequality row), kept from one solve to
    /// the next: the first QP of a control cycle gets the curvature of the last one's answer.
    multipliers: Vec<f64>,
    x: Vec<f64>,
    trial: Vec<f64>,
    step: Vec<f64>,
    /// The accepted step (after the line search and the bounds).
    step_taken: Vec<f64>,
    /// The QP solver's iterations in this solve.
    qp_iterations: usize,
    /// The second-order correction's constraint values `c(x + d) - J d`, and its step.
    corrected_equality: Vec<f64>,
    corrected_inequality: Vec<f64>,
    correction: Vec<f64>,
}

impl StepBuffers {
    fn new(n: usize, equalities: usize, inequalities: usize) -> Self {
        StepBuffers {
            n,
            gradient: DVector::zeros(n),
            step_lower: vec![0.0; n],
            step_upper: vec![0.0; n],
            multipliers: vec![0.0; equalities + inequalities],
            x: vec![0.0; n],
            trial: vec![0.0; n],
            step: vec![0.0; n],
            step_taken: vec![0.0; n],
            qp_iterations: 0,
            corrected_equality: vec![0.0; equalities],
            corrected_inequality: vec![0.0; inequalities],
            correction: vec![0.0; n],
        }
    }
}

/// One algebra's half of an SQP step: the QP's Hessian, rows and solver for a dense problem
/// ([`dense_step`]) or a sparse one ([`sparse_step`]). The iteration, the merit and its line
/// search, the damping and the trust region are the SQP's, whatever the algebra.
trait StepAlgebra: Send {
    /// Whether it takes the problem's sizes `(equalities, inequalities, qp_inequalities)` now,
    /// adapting its row buffers (and `b`'s) when it can.
    fn fits(&mut self, b: &mut StepBuffers, problem: &dyn Problem, rows: (usize, usize, usize)) -> bool;
    /// A new run of iterations, from a trust region `trust`.
    fn begin(&mut self, trust: f64);
    /// Fills the QP at the problem's current evaluation (state `b.x`, the step bounds in `b`)
    /// with damping `mu` and solves it: the step into `b.step`, the multipliers into
    /// `b.multipliers`, the gradient `J^T r` into `b.gradient`.
    fn solve_step(&mut self, b: &mut StepBuffers, problem: &mut dyn Problem, mu: f64) -> QpOutcome;
    /// `d^T J^T J d` for the QP's step `d`: the Gauss–Newton model's curvature along it.
    fn model_curvature(&mut self, b: &StepBuffers, problem: &dyn Problem) -> f64;
    /// After the QP, before the line search moves the problem (a curvature model's gradient).
    fn after_qp(&mut self, problem: &dyn Problem, multipliers: &[f64]);
    /// Keeps the constraint Jacobians at `x` for a second-order correction (the line search's
    /// evaluations overwrite the problem's).
    fn save_constraint_jacobians(&mut self, problem: &dyn Problem);
    /// The second-order correction of the step `b.step` rejected at `x + d`: the same QP from
    /// `x` with `b.corrected_*` (`c(x + d)`, minus `J d` here, `J` the saved Jacobians) in place
    /// of `c(x)`, whose step also meets the constraints' curvature along `d` (Fletcher; Nocedal
    /// & Wright, 18.3). The step goes to `b.correction`; false when the QP fails.
    fn second_order_correction(&mut self, b: &mut StepBuffers, problem: &dyn Problem) -> bool;
    /// After an accepted step `b.step_taken` within trust region `trust`.
    fn accepted(&mut self, b: &StepBuffers, problem: &dyn Problem, trust: f64);
}

/// The SQP's buffers and the step algebra of the problem it was built for.
struct Workspace {
    b: StepBuffers,
    algebra: Box<dyn StepAlgebra>,
}

impl Workspace {
    fn new(n: usize, rows: (usize, usize, usize), s: &SqpSettings, problem: &dyn Problem) -> Result<Self, SetupError> {
        let (algebra, equalities, inequalities): (Box<dyn StepAlgebra>, _, _) = match problem.sparse_jacobians() {
            Some(jacobians) => {
                let (equalities, inequalities) = (jacobians.equality.rows, jacobians.inequality.rows);
                (Box::new(SparseStep::new(&jacobians, s)?), equalities, inequalities)
            }
            None => (Box::new(DenseStep::new(n, rows, s)?), rows.0, rows.1),
        };
        Ok(Workspace { b: StepBuffers::new(n, equalities, inequalities), algebra })
    }

    fn fits(&mut self, problem: &dyn Problem, rows: (usize, usize, usize)) -> bool {
        self.b.n == problem.dof() && self.algebra.fits(&mut self.b, problem, rows)
    }

    /// The step bounds (the state bounds, the trust region), then the algebra's QP.
    fn solve_step(
        &mut self,
        problem: &mut dyn Problem,
        lower: &[f64],
        upper: &[f64],
        trust: f64,
        mu: f64,
    ) -> QpOutcome {
        let b = &mut self.b;
        for i in 0..b.n {
            b.step_upper[i] = (upper[i] - b.x[i]).min(trust);
            b.step_lower[i] = (lower[i] - b.x[i]).max(-trust);
        }
        self.algebra.solve_step(b, problem, mu)
    }

    /// The correction of the step rejected where the problem was just evaluated.
    fn second_order_correction(&mut self, problem: &dyn Problem) -> bool {
        self.b.corrected_equality.copy_from_slice(problem.equality());
        self.b.corrected_inequality.copy_from_slice(problem.inequality());
        self.algebra.second_order_correction(&mut self.b, problem)
    }
}

/// The shares of each violated row's value a relaxed QP lets its linearisation keep, in order.
const ELASTIC_SHARES: [f64; 3] = [0.5, 0.9, 1.0];

/// The QP at `x` once more with the violated rows relaxed (`elastic`), the first share of
/// [`ELASTIC_SHARES`] whose QP is feasible; its step goes to `qp.b.step`. Returns the share of
/// the violation the step removes to first order (`1 - k`), `None` when every QP fails.
fn relaxed_step(qp: &mut Workspace, problem: &dyn Problem) -> Option<f64> {
    // The second-order correction's QP takes constraint values of our choosing, from `x`
    // (the saved Jacobians are `x`'s; a zero step subtracts nothing from the values).
    qp.algebra.save_constraint_jacobians(problem);
    qp.b.step.fill(0.0);
    for keep in ELASTIC_SHARES {
        for (relaxed, &c) in qp.b.corrected_equality.iter_mut().zip(problem.equality()) {
            *relaxed = (1.0 - keep) * c;
        }
        for (relaxed, &c) in qp.b.corrected_inequality.iter_mut().zip(problem.inequality()) {
            *relaxed = if c > 0.0 { (1.0 - keep) * c } else { c };
        }
        if qp.algebra.second_order_correction(&mut qp.b, problem) {
            qp.b.step.copy_from_slice(&qp.b.correction);
            return Some(1.0 - keep);
        }
    }
    None
}

/// `sum |c_eq| + sum max(c_in, 0)` over every row.
fn l1_violation(problem: &dyn Problem) -> f64 {
    problem.equality().iter().map(|v| v.abs()).sum::<f64>()
        + problem.inequality().iter().map(|v| v.max(0.0)).sum::<f64>()
}

impl Solver for Sqp {
    fn name(&self) -> &'static str {
        "Sqp"
    }

    fn supports(&self, problem: &dyn Problem) -> Result<(), Unsupported> {
        check_dense_size("Sqp", problem)?;
        if problem.sparse_jacobians().is_none() && self.settings.qp_solver == QpSolverChoice::InteriorPoint {
            return Err(Unsupported {
                solver: "Sqp",
                why: "qp_solver: interior_point takes sparse (time-indexed) problems; use auto, dense or clarabel"
                    .into(),
            });
        }
        if problem.sparse_jacobians().is_some() {
            let s = &self.settings;
            let refuse =
                |why: &str| Err(Unsupported { solver: "Sqp", why: format!("it is sparse (time-indexed): {why}") });
            if s.qp_solver == QpSolverChoice::Dense {
                return refuse("its QPs go to the sparse solvers; use qp_solver: auto, interior_point or clarabel");
            }
            if s.qp_solver == QpSolverChoice::InteriorPoint && problem.constraint_blocks().0 {
                return refuse("the interior point takes no equality rows; use qp_solver: auto or clarabel");
            }
            if s.hessian != HessianChoice::GaussNewton {
                return refuse("its QPs take the Gauss-Newton Hessian only; use hessian: gauss_newton");
            }
            if s.max_qp_inequalities.is_some() {
                return refuse("every inequality row enters its QPs; leave max_qp_inequalities out");
            }
        }
        Ok(())
    }

    fn solve(&mut self, problem: &mut dyn Problem, x0: &[f64]) -> SolveResult {
        let setup_start = Instant::now();
        let s = self.settings.clone();
        let n = problem.dof();
        let (lower, upper) = {
            let (lo, hi) = problem.bounds();
            (lo.to_vec(), hi.to_vec())
        };
        let mut x = x0.to_vec();
        clamp_into(&mut x, &lower, &upper);
        let mut relaxed_iterations = 0;
        let mut relaxed_time = Duration::ZERO;
        // The damping the relaxed LM ended at: its Gauss–Newton model of the same costs near
        // the same state, where the SQP starts (8 -> 6 SQP iterations on the posts trajectory).
        let mut relaxed_damping = None;
        // Whether the problem is evaluated at x, Jacobians included (the relaxed LM leaves it so).
        let mut evaluated = false;
        if s.relaxed_start {
            let relaxed = self.relaxed_solver.get_or_insert_with(|| {
                let mut lm = LevenbergMarquardt::new(LevenbergMarquardtSettings {
                    restarts: s.restarts,
                    restart_above: s.restart_above,
                    time_budget: s.time_budget,
                    seed: s.seed,
                    relative_decrease_tolerance: s.relaxed_tolerance,
                    ..Default::default()
                });
                lm.final_jacobians = true;
                lm
            });
            let result = relaxed.solve(problem, &x);
            if result.status == Status::Converged && result.max_violation <= s.feasibility_tolerance {
                return result;
            }
            relaxed_iterations = result.iterations;
            relaxed_time = result.solve_time;
            if result.max_violation.is_finite() {
                x = result.x;
                relaxed_damping = Some(relaxed.buffers.damping);
                evaluated = relaxed.buffers.evaluated_at_answer;
            }
        }
        if let Err(e) = if evaluated { Ok(()) } else { problem.evaluate(&x, true) } {
            let why = Cow::Owned(format!("the start state cannot be evaluated: {e}"));
            let failed = (Status::NumericalFailure, why);
            return finish((problem, false), x, failed, (0, 0), setup_start.elapsed(), Duration::ZERO);
        }
        let (equalities, inequalities) = (problem.equality().len(), problem.inequality().len());
        let qp_inequalities = s.max_qp_inequalities.map_or(inequalities, |cap| cap.min(inequalities));
        if !self.qp.as_mut().is_some_and(|qp| qp.fits(problem, (equalities, inequalities, qp_inequalities))) {
            match Workspace::new(n, (equalities, inequalities, qp_inequalities), &s, problem) {
                Ok(qp) => self.qp = Some(qp),
                Err(e) => {
                    let why = Cow::Owned(e.to_string());
                    return finish(
                        (problem, false),
                        x,
                        (Status::NumericalFailure, why),
                        (0, 0),
                        setup_start.elapsed(),
                        Duration::ZERO,
                    );
                }
            }
        }
        // The relaxed solve's iterations count as solve time, not set-up.
        let setup_time = setup_start.elapsed().saturating_sub(relaxed_time);

        let start = Instant::now();
        let deadline = deadline_after(start, s.time_budget);
        let qp = self.qp.as_mut().expect("built above");
        qp.b.qp_iterations = 0;
        let mut best: Option<(f64, (Status, &'static str), Vec<f64>)> = None;
        let mut total_iterations = 0;
        let mut restart = x.clone();
        // Whether the problem is evaluated at the best attempt's answer (finish needs no other).
        let mut holds_best = false;
        // One carry round per attempt from elsewhere (as LevenbergMarquardt's restarts): an
        // attempt that ended with a full-turn angle on a bound goes on from the other end.
        let mut carried = false;
        for attempt in 0..=s.restarts {
            if attempt > 0 {
                holds_best = false;
                carried = !carried
                    && carry_full_turns(problem.full_turns(), &qp.b.x, (&lower, &upper), |_| true, &mut restart);
                if !carried {
                    random_state_within(&mut self.rng, &lower, &upper, x0, &mut restart);
                }
                if problem.evaluate(&restart, true).is_err() {
                    continue;
                }
            }
            qp.b.x.copy_from_slice(if attempt == 0 { &x } else { &restart });
            let damping = if attempt == 0 { relaxed_damping } else { None };
            let (status, iterations, at_x) = iterate(qp, problem, &s, (&lower, &upper), deadline, damping);
            total_iterations += iterations;
            // Rank attempts: feasible ones by cost, then infeasible ones by violation.
            if !at_x {
                let _ = problem.evaluate(&qp.b.x, false);
            }
            let score = if problem.max_violation() <= s.feasibility_tolerance {
                problem.cost()
            } else {
                1e300 + problem.max_violation()
            };
            holds_best = best.as_ref().is_none_or(|(b, _, _)| score < *b);
            if holds_best {
                best = Some((score, status, qp.b.x.clone()));
            }
            let (score, status, _) = best.as_ref().expect("set above");
            let good = status.0 == Status::Converged && *score <= s.restart_above;
            if good || deadline.is_some_and(|d| Instant::now() >= d) {
                break;
            }
        }
        let (_, (status, reason), x) = best.expect("at least one attempt");
        finish(
            (problem, holds_best),
            x,
            (status, Cow::Borrowed(reason)),
            (relaxed_iterations + total_iterations, qp.b.qp_iterations),
            setup_time,
            relaxed_time + start.elapsed(),
        )
    }
}

/// SQP iterations from `qp.x` (where the problem is evaluated, Jacobians included), with the
/// damping `initial_damping` sets unless one is handed in; leaves the last accepted state in
/// `qp.x`. Returns the status with why it stopped, the iterations, and whether the problem is
/// still evaluated at `qp.x` (false only after an evaluation failed).
fn iterate(
    qp: &mut Workspace,
    problem: &mut dyn Problem,
    s: &SqpSettings,
    (lower, upper): (&[f64], &[f64]),
    deadline: Option<Instant>,
    damping: Option<f64>,
) -> ((Status, &'static str), usize, bool) {
    let n = qp.b.n;
    let mut at_x = true;
    let mut trust = s.initial_trust_radius;
    qp.algebra.begin(trust);
    let mut penalty: f64 = 1.0;
    let largest_curvature = match problem.jacobians() {
        Jacobians::Dense(dense) => dense.cost.column_iter().map(|c| c.norm_squared()).fold(0.0, f64::max),
        Jacobians::Sparse(sparse) => sparse.cost.largest_column_norm_squared(),
    };
    let mut damping = damping.unwrap_or(s.initial_damping * largest_curvature.max(1e-12)).max(1e-15);
    let mut status = (Status::IterationLimit, "iteration limit");
    let mut iterations = 0;
    while iterations < s.max_iterations {
        if deadline.is_some_and(|d| Instant::now() >= d) {
            status = (Status::TimeLimit, "time budget spent");
            break;
        }
        iterations += 1;
        let violation = l1_violation(problem);
        let max_violation = problem.max_violation();
        if problem.cost() <= s.cost_tolerance && max_violation <= s.feasibility_tolerance {
            status = (Status::Converged, "cost below cost_tolerance, constraints met");
            break;
        }
        // The share of the violation the step removes to first order (less when relaxed).
        let mut removed = 1.0;
        match qp.solve_step(problem, lower, upper, trust, damping) {
            QpOutcome::Solved => {}
            QpOutcome::Infeasible if trust < s.max_trust_radius => {
                trust = s.max_trust_radius; // the linearised constraints may need a longer step
                continue;
            }
            QpOutcome::Infeasible if s.elastic => match relaxed_step(qp, problem) {
                Some(share) => removed = share,
                None => {
                    status = (Status::NumericalFailure, "the relaxed QP solve failed");
                    break;
                }
            },
            QpOutcome::Infeasible => {
                status = (Status::Infeasible, "the QP is infeasible at the largest trust region");
                break;
            }
            QpOutcome::Failed => {
                status = (Status::NumericalFailure, "the QP solve failed");
                break;
            }
        }
        let multiplier = qp.b.multipliers.iter().fold(0.0f64, |m, z| m.max(z.abs()));
        qp.algebra.after_qp(problem, &qp.b.multipliers);
        let step_size = qp.b.step.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if step_size <= s.step_tolerance && max_violation <= s.feasibility_tolerance {
            status = (Status::Converged, "step below step_tolerance, constraints met");
            break;
        }
        if step_size <= s.step_tolerance && removed < 1.0 {
            status = (
                Status::Infeasible,
                "the relaxed step vanishes with the constraints unmet (a local minimum of the violation)",
            );
            break;
        }
        penalty = penalty.max(1.1 * multiplier);
        let merit = 0.5 * problem.cost() + penalty * violation;
        // Directional derivative of the merit along a step that meets the linearisation.
        let linear = qp.b.gradient.iter().zip(&qp.b.step).map(|(g, d)| g * d).sum::<f64>();
        let slope = linear - penalty * removed * violation;
        // The merit's decrease the Gauss–Newton model predicts for the full step.
        let curvature = qp.algebra.model_curvature(&qp.b, problem);
        let predicted = -(linear + 0.5 * curvature) + penalty * removed * violation;
        let mut alpha = 1.0;
        let mut accepted = false;
        if s.second_order_correction {
            qp.algebra.save_constraint_jacobians(problem);
        }
        at_x = false;
        for _ in 0..12 {
            for i in 0..n {
                qp.b.trial[i] = (qp.b.x[i] + alpha * qp.b.step[i]).clamp(lower[i], upper[i]);
            }
            if problem.evaluate(&qp.b.trial, true).is_err() {
                break;
            }
            let trial_merit = 0.5 * problem.cost() + penalty * l1_violation(problem);
            if trial_merit <= merit + 1e-4 * alpha * slope.min(0.0) {
                accepted = true;
                break;
            }
            // The full step made the constraints worse (their curvature, the Maratos effect):
            // correct it once before cutting it.
            if alpha == 1.0
                && s.second_order_correction
                && l1_violation(problem) > violation
                && qp.second_order_correction(problem)
            {
                for i in 0..n {
                    qp.b.trial[i] = (qp.b.x[i] + qp.b.correction[i]).clamp(lower[i], upper[i]);
                }
                if problem.evaluate(&qp.b.trial, true).is_ok() {
                    let corrected_merit = 0.5 * problem.cost() + penalty * l1_violation(problem);
                    if corrected_merit <= merit + 1e-4 * slope.min(0.0) {
                        accepted = true;
                        break;
                    }
                }
            }
            alpha *= 0.5;
        }
        if accepted {
            for i in 0..n {
                qp.b.step_taken[i] = qp.b.trial[i] - qp.b.x[i];
            }
            qp.algebra.accepted(&qp.b, problem, trust);
            qp.b.x.copy_from_slice(&qp.b.trial);
            at_x = true;
            let new_merit = 0.5 * problem.cost() + penalty * l1_violation(problem);
            if merit - new_merit <= s.relative_decrease_tolerance * merit.max(1e-300)
                && problem.max_violation() <= s.feasibility_tolerance
            {
                status = (Status::Converged, "merit decrease below relative_decrease_tolerance, constraints met");
                break;
            }
            let ratio = if predicted > 0.0 { (merit - new_merit) / predicted } else { 0.0 };
            if alpha == 1.0 && ratio > 0.75 {
                damping = (damping / 3.0).max(1e-15);
            } else if alpha < 1.0 || ratio < 0.25 {
                damping *= 2.0;
            }
            if alpha == 1.0 && step_size >= 0.9 * trust {
                trust = (2.0 * trust).min(s.max_trust_radius);
            } else if alpha < 0.5 {
                trust = (0.5 * trust).max(1e-6);
            }
        } else {
            // No decrease along the step: restore x, shrink the region and try again.
            if problem.evaluate(&qp.b.x, true).is_err() {
                status = (Status::NumericalFailure, "the accepted state cannot be re-evaluated");
                break;
            }
            at_x = true;
            trust *= 0.25;
            damping *= 4.0;
            if trust < 1e-10 {
                status = if problem.max_violation() <= s.feasibility_tolerance {
                    (Status::Converged, "no merit decrease within the smallest trust region, constraints met")
                } else if s.elastic {
                    (Status::Infeasible, "no merit decrease within the smallest trust region, constraints unmet")
                } else {
                    (Status::NumericalFailure, "no merit decrease within the smallest trust region")
                };
                break;
            }
        }
    }
    (status, iterations, at_x)
}

/// The result at `x`, evaluating the problem there unless it already is (`evaluated_at_x`).
fn finish(
    (problem, evaluated_at_x): (&mut dyn Problem, bool),
    x: Vec<f64>,
    (status, reason): (Status, Cow<'static, str>),
    (iterations, qp_iterations): (usize, usize),
    setup_time: Duration,
    solve_time: Duration,
) -> SolveResult {
    let evaluated = evaluated_at_x || problem.evaluate(&x, false).is_ok();
    SolveResult {
        cost: if evaluated { problem.cost() } else { f64::NAN },
        max_violation: if evaluated { problem.max_violation() } else { f64::NAN },
        x,
        status,
        iterations,
        qp_iterations,
        setup_time,
        solve_time,
        reason,
    }
}

inventory::submit! { SolverPlugin::with_defaults::<Sqp>("Sqp", "SQP: Gauss-Newton Hessian, trust region, l1 merit line search with a second-order correction; QPs by our dense active-set solver (small), Clarabel (large) or our sparse interior point (trajectories).").with_aliases(&["ClarabelSqp"]) }
