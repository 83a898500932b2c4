//! ClarabelSqp: sequential quadratic programming with Clarabel solving each subproblem.
//!
//! At `x`, with the weighted residual `r`, `J = dr/dx`, and the constraint rows `c_eq`, `c_in`
//! with their Jacobians, the step `d` solves the QP
//! ```text
//! min 1/2 d^T (J^T J + lambda I) d + (J^T r)^T d
//! s.t. J_eq d = -c_eq,            (zero cone)
//!      J_in d <= -c_in,           (non-negative cone)
//!      max(lower - x, -D) <= d <= min(upper - x, D)   (bounds and the trust region D)
//! ```
//! The Gauss–Newton Hessian `J^T J` keeps the QP convex; the damping `lambda` is adapted as in
//! Levenberg–Marquardt, from the ratio of the merit's actual to predicted decrease (a third
//! after a good full step, doubled after a poor or cut one). The QP is built
//! once per problem size with its full sparsity pattern (structural zeros kept, presolve off)
//! and then only updated in place (`update_P/q/A/b`). The step is accepted by a backtracking
//! line search on the l1 merit `1/2 |r|^2 + nu (|c_eq|_1 + |max(c_in, 0)|_1)`, with `nu` kept
//! above the QP's constraint multipliers. The trust region grows after full steps that reach
//! it and shrinks after cut steps. Stops on a step below `step_tolerance` with the constraints
//! satisfied to `feasibility_tolerance` (or a feasible step that lowers the merit by less than
//! `relative_decrease_tolerance`), the iteration limit or the time budget; an infeasible
//! QP at the largest trust region ends as `Infeasible`.
//!
//! `max_qp_inequalities` screens inequality rows: when there are more, the QP takes only the
//! rows closest to active (largest `c_in`); the merit function and the final check keep them all,
//! so a row left out that the step would violate is caught and enters the next QP.

use std::borrow::Cow;
use std::time::{Duration, Instant};

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::{DMatrix, DVector};
use oxotica_core::params::positive;
use oxotica_core::{FromParams, ParamError};
use rand::SeedableRng;
use rand::rngs::StdRng;
use serde::{Deserialize, Serialize};

use crate::levenberg_marquardt::{LevenbergMarquardt, LevenbergMarquardtSettings};
use crate::problem::Problem;
use crate::solver::{
    SolveResult, Solver, SolverPlugin, Status, Unsupported, check_dense_size, clamp_into, deadline_after,
    random_state_within,
};

/// Settings, with the defaults used when a key is absent.
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields, default)]
pub struct ClarabelSqpSettings {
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
    /// At most this many inequality rows enter each QP (the ones closest to active); all rows
    /// when absent.
    pub max_qp_inequalities: Option<usize>,
    /// Interior-point iterations per QP.
    pub qp_max_iterations: u32,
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
}

impl Default for ClarabelSqpSettings {
    fn default() -> Self {
        ClarabelSqpSettings {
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
            qp_max_iterations: 50,
            restarts: 0,
            restart_above: 1e-10,
            seed: 0,
            relaxed_start: false,
        }
    }
}

pub struct ClarabelSqp {
    settings: ClarabelSqpSettings,
    qp: Option<QpWorkspace>,
    rng: StdRng,
    /// The cost-only solver of `relaxed_start`.
    relaxed_solver: Option<LevenbergMarquardt>,
}

impl FromParams for ClarabelSqp {
    type Params = ClarabelSqpSettings;
    fn from_params(settings: ClarabelSqpSettings) -> Result<Self, ParamError> {
        positive("step_tolerance", settings.step_tolerance)?;
        positive("feasibility_tolerance", settings.feasibility_tolerance)?;
        positive("initial_trust_radius", settings.initial_trust_radius)?;
        positive("max_trust_radius", settings.max_trust_radius)?;
        positive("initial_damping", settings.initial_damping)?;
        if let Some(t) = settings.time_budget {
            positive("time_budget", t)?;
        }
        if settings.max_qp_inequalities == Some(0) {
            return Err(ParamError::at("max_qp_inequalities", "must be at least 1 (or absent for all rows)"));
        }
        Ok(ClarabelSqp::new(settings))
    }
}

impl ClarabelSqp {
    pub fn new(settings: ClarabelSqpSettings) -> Self {
        ClarabelSqp { rng: StdRng::seed_from_u64(settings.seed), settings, qp: None, relaxed_solver: None }
    }
}

/// The QP in Clarabel form, its pattern fixed for one problem size.
struct QpWorkspace {
    n: usize,
    equalities: usize,
    /// Inequality rows the QP holds (all, or the screening cap).
    qp_inequalities: usize,
    /// Inequality rows of the problem.
    inequalities: usize,
    solver: DefaultSolver<f64>,
    p_values: Vec<f64>,
    q: Vec<f64>,
    a_values: Vec<f64>,
    b: Vec<f64>,
    hessian: DMatrix<f64>,
    gradient: DVector<f64>,
    /// Problem rows in the QP's inequality block, closest to active first.
    selected: Vec<usize>,
    x: Vec<f64>,
    trial: Vec<f64>,
    step: Vec<f64>,
}

fn qp_settings(max_iter: u32) -> DefaultSettings<f64> {
    DefaultSettingsBuilder::default()
        .verbose(false)
        .presolve_enable(false)
        .input_sparse_dropzeros(false)
        .iterative_refinement_enable(false)
        .max_iter(max_iter)
        .build()
        .expect("valid Clarabel settings")
}

impl QpWorkspace {
    /// Builds the pattern: P the dense upper triangle; A = [J_eq; J_in(selected); I; -I] dense
    /// in the Jacobian blocks.
    fn new(
        n: usize,
        equalities: usize,
        inequalities: usize,
        qp_inequalities: usize,
        max_iter: u32,
    ) -> Result<Self, String> {
        let (mut colptr, mut rowval) = (vec![0], Vec::new());
        for j in 0..n {
            rowval.extend(0..=j);
            colptr.push(rowval.len());
        }
        let p_values = vec![0.0; rowval.len()];
        let p = CscMatrix::new(n, n, colptr, rowval, p_values.clone());

        let jacobian_rows = equalities + qp_inequalities;
        let rows = jacobian_rows + 2 * n;
        let (mut colptr, mut rowval) = (vec![0], Vec::new());
        for j in 0..n {
            rowval.extend(0..jacobian_rows);
            rowval.push(jacobian_rows + j);
            rowval.push(jacobian_rows + n + j);
            colptr.push(rowval.len());
        }
        // Start from a valid, nonsingular problem; the real values come before each solve.
        let mut a_values = vec![0.0; rowval.len()];
        for j in 0..n {
            let end = colptr[j + 1];
            a_values[end - 2] = 1.0;
            a_values[end - 1] = -1.0;
        }
        let a = CscMatrix::new(rows, n, colptr, rowval, a_values.clone());
        let q = vec![0.0; n];
        let b = vec![1.0; rows];
        let mut cones = Vec::new();
        if equalities > 0 {
            cones.push(SupportedConeT::ZeroConeT(equalities));
        }
        cones.push(SupportedConeT::NonnegativeConeT(qp_inequalities + 2 * n));
        let mut p_start = p.clone();
        for j in 0..n {
            // diagonal entry of column j is its last
            p_start.nzval[p.colptr[j + 1] - 1] = 1.0;
        }
        let solver =
            DefaultSolver::new(&p_start, &q, &a, &b, &cones, qp_settings(max_iter)).map_err(|e| e.to_string())?;
        Ok(QpWorkspace {
            n,
            equalities,
            qp_inequalities,
            inequalities,
            solver,
            p_values,
            q,
            a_values,
            b,
            hessian: DMatrix::zeros(n, n),
            gradient: DVector::zeros(n),
            selected: (0..inequalities).collect(),
            x: vec![0.0; n],
            trial: vec![0.0; n],
            step: vec![0.0; n],
        })
    }

    fn fits(&self, n: usize, equalities: usize, inequalities: usize, qp_inequalities: usize) -> bool {
        self.n == n
            && self.equalities == equalities
            && self.inequalities == inequalities
            && self.qp_inequalities == qp_inequalities
    }

    /// Fills the QP at the problem's current evaluation (state `self.x`) and solves it.
    /// Returns the QP status; the step is in `self.step`, the largest constraint multiplier is
    /// returned alongside.
    fn solve_step(
        &mut self,
        problem: &dyn Problem,
        lower: &[f64],
        upper: &[f64],
        trust: f64,
        mu: f64,
    ) -> (SolverStatus, f64) {
        let n = self.n;
        let (r, j) = (problem.cost_residual(), problem.cost_jacobian());
        j.tr_mul_to(&nalgebra::DVectorView::from_slice(r, r.len()), &mut self.gradient);
        j.tr_mul_to(j, &mut self.hessian);
        let mut k = 0;
        for col in 0..n {
            for row in 0..=col {
                self.p_values[k] = self.hessian[(row, col)] + if row == col { mu } else { 0.0 };
                k += 1;
            }
            self.q[col] = self.gradient[col];
        }

        // Screening: the QP takes the inequality rows with the largest c_in.
        let c_in = problem.inequality();
        if self.qp_inequalities < self.inequalities {
            self.selected.sort_unstable_by(|&a, &b| c_in[b].total_cmp(&c_in[a]));
        }
        let (j_eq, j_in) = (problem.equality_jacobian(), problem.inequality_jacobian());
        let mut k = 0;
        for col in 0..n {
            for row in 0..self.equalities {
                self.a_values[k] = j_eq[(row, col)];
                k += 1;
            }
            for &row in &self.selected[..self.qp_inequalities] {
                self.a_values[k] = j_in[(row, col)];
                k += 1;
            }
            self.a_values[k] = 1.0;
            self.a_values[k + 1] = -1.0;
            k += 2;
        }
        let c_eq = problem.equality();
        for (i, v) in c_eq.iter().enumerate() {
            self.b[i] = -v;
        }
        for (i, &row) in self.selected[..self.qp_inequalities].iter().enumerate() {
            self.b[self.equalities + i] = -c_in[row];
        }
        let offset = self.equalities + self.qp_inequalities;
        for i in 0..n {
            self.b[offset + i] = (upper[i] - self.x[i]).min(trust);
            self.b[offset + n + i] = (self.x[i] - lower[i]).min(trust);
        }
        let updated = self.solver.update_P(&self.p_values).is_ok()
            && self.solver.update_q(&self.q).is_ok()
            && self.solver.update_A(&self.a_values).is_ok()
            && self.solver.update_b(&self.b).is_ok();
        if !updated {
            return (SolverStatus::NumericalError, 0.0);
        }
        self.solver.solve();
        let solution = &self.solver.solution;
        self.step.copy_from_slice(&solution.x);
        let multiplier = solution.z[..offset].iter().fold(0.0f64, |m, z| m.max(z.abs()));
        (solution.status, multiplier)
    }
}

/// `sum |c_eq| + sum max(c_in, 0)` over every row.
fn l1_violation(problem: &dyn Problem) -> f64 {
    problem.equality().iter().map(|v| v.abs()).sum::<f64>()
        + problem.inequality().iter().map(|v| v.max(0.0)).sum::<f64>()
}

impl Solver for ClarabelSqp {
    fn name(&self) -> &'static str {
        "ClarabelSqp"
    }

    fn supports(&self, problem: &dyn Problem) -> Result<(), Unsupported> {
        check_dense_size("ClarabelSqp", problem)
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
        if s.relaxed_start {
            let relaxed = self.relaxed_solver.get_or_insert_with(|| {
                LevenbergMarquardt::new(LevenbergMarquardtSettings {
                    restarts: s.restarts,
                    restart_above: s.restart_above,
                    time_budget: s.time_budget,
                    seed: s.seed,
                    ..Default::default()
                })
            });
            let result = relaxed.solve(problem, &x);
            if result.status == Status::Converged && result.max_violation <= s.feasibility_tolerance {
                return result;
            }
            relaxed_iterations = result.iterations;
            relaxed_time = result.solve_time;
            if result.max_violation.is_finite() {
                x = result.x;
            }
        }
        if let Err(e) = problem.evaluate(&x, true) {
            let why = Cow::Owned(format!("the start state cannot be evaluated: {e}"));
            return finish(problem, x, (Status::NumericalFailure, why), 0, setup_start.elapsed(), Duration::ZERO);
        }
        let (equalities, inequalities) = (problem.equality().len(), problem.inequality().len());
        let qp_inequalities = s.max_qp_inequalities.map_or(inequalities, |cap| cap.min(inequalities));
        if !self.qp.as_ref().is_some_and(|qp| qp.fits(n, equalities, inequalities, qp_inequalities)) {
            match QpWorkspace::new(n, equalities, inequalities, qp_inequalities, s.qp_max_iterations) {
                Ok(qp) => self.qp = Some(qp),
                Err(e) => {
                    let why = Cow::Owned(format!("Clarabel set-up failed: {e}"));
                    return finish(
                        problem,
                        x,
                        (Status::NumericalFailure, why),
                        0,
                        setup_start.elapsed(),
                        Duration::ZERO,
                    );
                }
            }
        }
        let setup_time = setup_start.elapsed();

        let start = Instant::now();
        let deadline = deadline_after(start, s.time_budget);
        let qp = self.qp.as_mut().expect("built above");
        let mut best: Option<(f64, (Status, &'static str), Vec<f64>)> = None;
        let mut total_iterations = 0;
        let mut restart = x.clone();
        for attempt in 0..=s.restarts {
            if attempt > 0 {
                random_state_within(&mut self.rng, &lower, &upper, x0, &mut restart);
                if problem.evaluate(&restart, true).is_err() {
                    continue;
                }
            }
            qp.x.copy_from_slice(if attempt == 0 { &x } else { &restart });
            let (status, iterations) = iterate(qp, problem, &s, &lower, &upper, deadline);
            total_iterations += iterations;
            // Rank attempts: feasible ones by cost, then infeasible ones by violation.
            let _ = problem.evaluate(&qp.x, false);
            let score = if problem.max_violation() <= s.feasibility_tolerance {
                problem.cost()
            } else {
                1e300 + problem.max_violation()
            };
            if best.as_ref().is_none_or(|(b, _, _)| score < *b) {
                best = Some((score, status, qp.x.clone()));
            }
            let (score, status, _) = best.as_ref().expect("set above");
            let good = status.0 == Status::Converged && *score <= s.restart_above;
            if good || deadline.is_some_and(|d| Instant::now() >= d) {
                break;
            }
        }
        let (_, (status, reason), x) = best.expect("at least one attempt");
        finish(
            problem,
            x,
            (status, Cow::Borrowed(reason)),
            relaxed_iterations + total_iterations,
            setup_time,
            relaxed_time + start.elapsed(),
        )
    }
}

/// SQP iterations from `qp.x` (where the problem is evaluated, Jacobians included); leaves the
/// last accepted state in `qp.x`. Returns the status with why it stopped, and the iterations.
fn iterate(
    qp: &mut QpWorkspace,
    problem: &mut dyn Problem,
    s: &ClarabelSqpSettings,
    lower: &[f64],
    upper: &[f64],
    deadline: Option<Instant>,
) -> ((Status, &'static str), usize) {
    let n = qp.n;

    let mut trust = s.initial_trust_radius;
    let mut penalty: f64 = 1.0;
    let largest_curvature = problem.cost_jacobian().column_iter().map(|c| c.norm_squared()).fold(0.0, f64::max);
    let mut damping = s.initial_damping * largest_curvature.max(1e-12);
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
        let (qp_status, multiplier) = qp.solve_step(problem, lower, upper, trust, damping);
        match qp_status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible if trust < s.max_trust_radius => {
                trust = s.max_trust_radius; // the linearised constraints may need a longer step
                continue;
            }
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                status = (Status::Infeasible, "the QP is infeasible at the largest trust region");
                break;
            }
            _ => {
                status = (Status::NumericalFailure, "the QP solve failed");
                break;
            }
        }
        let step_size = qp.step.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if step_size <= s.step_tolerance && max_violation <= s.feasibility_tolerance {
            status = (Status::Converged, "step below step_tolerance, constraints met");
            break;
        }
        penalty = penalty.max(1.1 * multiplier);
        let merit = 0.5 * problem.cost() + penalty * violation;
        // Directional derivative of the merit along a step that meets the linearisation.
        let linear = qp.gradient.iter().zip(&qp.step).map(|(g, d)| g * d).sum::<f64>();
        let slope = linear - penalty * violation;
        // The merit's decrease the Gauss–Newton model predicts for the full step.
        let curvature: f64 =
            (0..n).map(|i| qp.step[i] * (0..n).map(|k| qp.hessian[(i, k)] * qp.step[k]).sum::<f64>()).sum();
        let predicted = -(linear + 0.5 * curvature) + penalty * violation;
        let mut alpha = 1.0;
        let mut accepted = false;
        for _ in 0..12 {
            for i in 0..n {
                qp.trial[i] = (qp.x[i] + alpha * qp.step[i]).clamp(lower[i], upper[i]);
            }
            if problem.evaluate(&qp.trial, true).is_err() {
                break;
            }
            let trial_merit = 0.5 * problem.cost() + penalty * l1_violation(problem);
            if trial_merit <= merit + 1e-4 * alpha * slope.min(0.0) {
                accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if accepted {
            qp.x.copy_from_slice(&qp.trial);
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
            if problem.evaluate(&qp.x, true).is_err() {
                status = (Status::NumericalFailure, "the accepted state cannot be re-evaluated");
                break;
            }
            trust *= 0.25;
            damping *= 4.0;
            if trust < 1e-10 {
                status = if problem.max_violation() <= s.feasibility_tolerance {
                    (Status::Converged, "no merit decrease within the smallest trust region, constraints met")
                } else {
                    (Status::NumericalFailure, "no merit decrease within the smallest trust region")
                };
                break;
            }
        }
    }
    (status, iterations)
}

fn finish(
    problem: &mut dyn Problem,
    x: Vec<f64>,
    (status, reason): (Status, Cow<'static, str>),
    iterations: usize,
    setup_time: Duration,
    solve_time: Duration,
) -> SolveResult {
    let evaluated = problem.evaluate(&x, false).is_ok();
    SolveResult {
        cost: if evaluated { problem.cost() } else { f64::NAN },
        max_violation: if evaluated { problem.max_violation() } else { f64::NAN },
        x,
        status,
        iterations,
        setup_time,
        solve_time,
        reason,
    }
}

inventory::submit! { SolverPlugin::with_defaults::<ClarabelSqp>("ClarabelSqp", "SQP with Gauss-Newton Hessian, trust region and l1 merit line search; QPs by Clarabel.") }
