//! Both solvers on their own, against problems whose answers are known in closed form: no
//! robot, no task map. Each problem is residual, equality and inequality rows with their
//! Jacobians, written out by hand.

use nalgebra::DMatrix;
use oxotica_solvers::curvature::HessianChoice;
use oxotica_solvers::levenberg_marquardt::{LevenbergMarquardt, LevenbergMarquardtSettings};
use oxotica_solvers::sqp::{QpSolverChoice, Sqp, SqpSettings};
use oxotica_solvers::{DenseJacobians, EvaluationError, Jacobians, Problem, Solver, Status};

/// The rows of one evaluation, filled by the problem's function.
struct Rows {
    r: Vec<f64>,
    jr: DMatrix<f64>,
    eq: Vec<f64>,
    jeq: DMatrix<f64>,
    ineq: Vec<f64>,
    jin: DMatrix<f64>,
}

type Rule = fn(&[f64], &mut Rows) -> bool;

/// A problem from a function that fills the rows (returning false where it cannot be evaluated).
struct Analytic {
    /// Which variables are angles whose bounds span a full turn (none by default).
    full_turns: Vec<bool>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    rows: Rows,
    rule: Rule,
}

impl Analytic {
    /// `n` variables, with `(cost, equality, inequality)` row counts.
    fn new(n: usize, (nr, ne, ni): (usize, usize, usize), rule: Rule) -> Self {
        Analytic {
            full_turns: Vec::new(),
            lower: vec![f64::NEG_INFINITY; n],
            upper: vec![f64::INFINITY; n],
            rows: Rows {
                r: vec![0.0; nr],
                jr: DMatrix::zeros(nr, n),
                eq: vec![0.0; ne],
                jeq: DMatrix::zeros(ne, n),
                ineq: vec![0.0; ni],
                jin: DMatrix::zeros(ni, n),
            },
            rule,
        }
    }

    fn bounded(mut self, lower: f64, upper: f64) -> Self {
        self.lower.fill(lower);
        self.upper.fill(upper);
        self
    }
}

impl Problem for Analytic {
    fn dof(&self) -> usize {
        self.lower.len()
    }
    fn bounds(&self) -> (&[f64], &[f64]) {
        (&self.lower, &self.upper)
    }
    fn full_turns(&self) -> &[bool] {
        &self.full_turns
    }
    fn evaluate(&mut self, x: &[f64], _jacobians: bool) -> Result<(), EvaluationError> {
        if (self.rule)(x, &mut self.rows) {
            Ok(())
        } else {
            Err(EvaluationError::NonFinite { task: "f".into(), map: "analytic".into(), row: 0 })
        }
    }
    fn cost_residual(&self) -> &[f64] {
        &self.rows.r
    }
    fn equality(&self) -> &[f64] {
        &self.rows.eq
    }
    fn inequality(&self) -> &[f64] {
        &self.rows.ineq
    }
    fn jacobians(&self) -> Jacobians<'_> {
        Jacobians::Dense(DenseJacobians { cost: &self.rows.jr, equality: &self.rows.jeq, inequality: &self.rows.jin })
    }
}

/// `r = x - a` for a point `a`: the cost `|x - a|^2`.
fn distance_to(a: &[f64], x: &[f64], rows: &mut Rows) {
    for i in 0..a.len() {
        rows.r[i] = x[i] - a[i];
        rows.jr[(i, i)] = 1.0;
    }
}

/// Row 0 of a constraint block: `|x|^2 - limit` and its gradient `2 x`.
fn norm_squared_row(x: &[f64], limit: f64, value: &mut [f64], jacobian: &mut DMatrix<f64>) {
    value[0] = x.iter().map(|v| v * v).sum::<f64>() - limit;
    for (k, v) in x.iter().enumerate() {
        jacobian[(0, k)] = 2.0 * v;
    }
}

/// Rosenbrock as least squares: `r = [10 (x1 - x0^2), 1 - x0]`, minimum 0 at (1, 1).
fn rosenbrock() -> Analytic {
    Analytic::new(2, (2, 0, 0), |x, rows| {
        rows.r[0] = 10.0 * (x[1] - x[0] * x[0]);
        rows.r[1] = 1.0 - x[0];
        rows.jr[(0, 0)] = -20.0 * x[0];
        rows.jr[(0, 1)] = 10.0;
        rows.jr[(1, 0)] = -1.0;
        rows.jr[(1, 1)] = 0.0;
        true
    })
}

fn lm(settings: LevenbergMarquardtSettings) -> LevenbergMarquardt {
    LevenbergMarquardt::new(settings)
}

fn sqp(settings: SqpSettings) -> Sqp {
    Sqp::new(settings)
}

/// The SQP's pieces in every combination the analytic problems can tell apart: each QP
/// solver, with and without the second-order correction, and the damped BFGS curvature.
fn sqp_variants(base: SqpSettings) -> Vec<(String, SqpSettings)> {
    let mut out = Vec::new();
    for qp_solver in [QpSolverChoice::Dense, QpSolverChoice::Clarabel] {
        for second_order_correction in [true, false] {
            for hessian in [HessianChoice::GaussNewton, HessianChoice::DampedBfgs] {
                let label = format!("Sqp({qp_solver:?}, soc {second_order_correction}, {hessian:?})");
                out.push((label, SqpSettings { qp_solver, second_order_correction, hessian, ..base.clone() }));
            }
        }
    }
    out
}

/// LevenbergMarquardt and every SQP variant, with their labels.
fn both() -> Vec<(String, Box<dyn Solver>)> {
    let mut out: Vec<(String, Box<dyn Solver>)> = vec![(
        "LevenbergMarquardt".into(),
        Box::new(lm(LevenbergMarquardtSettings { max_iterations: 500, ..Default::default() })),
    )];
    for (label, settings) in sqp_variants(SqpSettings { max_iterations: 500, ..Default::default() }) {
        out.push((label, Box::new(sqp(settings))));
    }
    out
}

fn assert_near(x: &[f64], expected: &[f64], tolerance: f64, what: &str) {
    let error = x.iter().zip(expected).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(error <= tolerance, "{what}: {x:?} vs {expected:?} (error {error:.2e})");
}

#[test]
fn both_solvers_find_the_rosenbrock_minimum() {
    for (name, mut solver) in both() {
        let result = solver.solve(&mut rosenbrock(), &[-1.2, 1.0]);
        assert_eq!(result.status, Status::Converged, "{name}: {result:?}");
        assert_near(&result.x, &[1.0, 1.0], 1e-6, &name);
        assert!(result.cost < 1e-12 && !result.reason.is_empty(), "{result:?}");
    }
}

#[test]
fn a_bound_active_least_squares_stops_on_its_bounds() {
    // min |x - (2, -3, 0.5)|^2 within [-1, 1]^3: the projection (1, -1, 0.5).
    let problem = || {
        Analytic::new(3, (3, 0, 0), |x, rows| {
            distance_to(&[2.0, -3.0, 0.5], x, rows);
            true
        })
    };
    for (name, mut solver) in both() {
        let result = solver.solve(&mut problem().bounded(-1.0, 1.0), &[0.0, 0.0, 0.0]);
        assert_eq!(result.status, Status::Converged, "{name}: {result:?}");
        assert_near(&result.x, &[1.0, -1.0, 0.5], 1e-7, &name);
        assert!((result.cost - (1.0 + 4.0)).abs() < 1e-6, "{result:?}");
    }
}

#[test]
fn restarts_carry_an_angle_stopped_at_a_full_turn_bound_round_to_the_other_end() {
    // An angle in [-pi, pi] brought to -2.9 (r = its point on the circle less the goal's), from
    // 2.0: the descent climbs to pi, the same angle as -pi, and stops there against the bound.
    use std::f64::consts::PI;
    let goal = -2.9f64;
    let angle = |full_turns: Vec<bool>| {
        let mut problem = Analytic::new(1, (2, 0, 0), |x, rows| {
            let goal = -2.9f64;
            rows.r[0] = x[0].cos() - goal.cos();
            rows.r[1] = x[0].sin() - goal.sin();
            rows.jr[(0, 0)] = -x[0].sin();
            rows.jr[(1, 0)] = x[0].cos();
            true
        })
        .bounded(-PI, PI);
        problem.full_turns = full_turns;
        problem
    };
    let stuck = lm(LevenbergMarquardtSettings::default()).solve(&mut angle(vec![true]), &[2.0]);
    assert!((stuck.x[0] - PI).abs() < 1e-9 && stuck.cost > 1e-3, "{stuck:?}");
    // One restart: the answer carried round to -pi, from where the goal is downhill. The
    // random state a restart would draw is never drawn: every seed gives the same answer. The
    // SQP's restarts carry the same way.
    for seed in 0..8 {
        let settings = LevenbergMarquardtSettings { restarts: 1, seed, ..Default::default() };
        let sqp_settings = SqpSettings { restarts: 1, seed, restart_above: 1e-12, ..Default::default() };
        let solvers: [(&str, Box<dyn Solver>); 2] =
            [("LM", Box::new(lm(settings))), ("SQP", Box::new(sqp(sqp_settings)))];
        for (name, mut solver) in solvers {
            let carried = solver.solve(&mut angle(vec![true]), &[2.0]);
            assert_eq!(carried.status, Status::Converged, "{name}, seed {seed}: {carried:?}");
            assert!((carried.x[0] - goal).abs() < 1e-6, "{name}, seed {seed}: {carried:?}");
        }
    }
    // A problem that knows no full turns restarts at random (the answer then depends on the
    // seed: some of these restarts land where the descent leads back up to pi).
    let answers: Vec<f64> = (0..8)
        .map(|seed| {
            let settings = LevenbergMarquardtSettings { restarts: 1, seed, ..Default::default() };
            lm(settings).solve(&mut angle(Vec::new()), &[2.0]).x[0]
        })
        .collect();
    assert!(answers.iter().any(|x| (x - PI).abs() < 1e-9), "{answers:?}");
}

#[test]
fn sqp_reaches_the_kkt_point_of_a_nonlinear_equality() {
    // min |x - (2, 0)|^2 on the unit circle: x* = (1, 0), cost 1, multiplier of
    // grad f = 2 (x - a) = lambda grad c = lambda 2 x: lambda = -1.
    let mut problem = Analytic::new(2, (2, 1, 0), |x, rows| {
        distance_to(&[2.0, 0.0], x, rows);
        norm_squared_row(x, 1.0, &mut rows.eq, &mut rows.jeq);
        true
    });
    for (name, settings) in sqp_variants(Default::default()) {
        let result = sqp(settings).solve(&mut problem, &[0.3, 0.8]);
        assert_eq!(result.status, Status::Converged, "{name}: {result:?}");
        assert_near(&result.x, &[1.0, 0.0], 1e-5, &name);
        assert!((result.cost - 1.0).abs() < 1e-5 && result.max_violation <= 1e-6, "{name}: {result:?}");
    }
}

#[test]
fn constraint_curvature_turns_the_overshoot_along_a_circle_into_convergence() {
    // The same circle from far round it. Along the circle the Lagrangian's curvature is twice
    // the cost's (the multiplier times the circle's own), so every Gauss–Newton step lands
    // about as far past x* as it started before it: the merit cuts it and the iterations crawl.
    // The damped BFGS model learns the missing curvature from the constraint gradients.
    let circle = || {
        Analytic::new(2, (2, 1, 0), |x, rows| {
            distance_to(&[2.0, 0.0], x, rows);
            norm_squared_row(x, 1.0, &mut rows.eq, &mut rows.jeq);
            true
        })
    };
    let start = [(2.5f64).cos(), (2.5f64).sin()];
    for qp_solver in [QpSolverChoice::Dense, QpSolverChoice::Clarabel] {
        let solve = |hessian| {
            let settings = SqpSettings { qp_solver, hessian, max_iterations: 200, ..Default::default() };
            sqp(settings).solve(&mut circle(), &start)
        };
        let (curved, plain) = (solve(HessianChoice::DampedBfgs), solve(HessianChoice::GaussNewton));
        assert_eq!(curved.status, Status::Converged, "{qp_solver:?}: {curved:?}");
        assert_near(&curved.x, &[1.0, 0.0], 1e-6, "circle");
        assert!(
            curved.iterations <= 15 && 2 * curved.iterations < plain.iterations,
            "{qp_solver:?}: {} iterations with the curvature, {} without",
            curved.iterations,
            plain.iterations
        );
    }
}

#[test]
fn sqp_reaches_the_kkt_point_of_an_active_inequality() {
    // min |x - (2, 2)|^2 inside the disc |x|^2 <= 2: x* = (1, 1), cost 2; from the centre.
    let mut problem = Analytic::new(2, (2, 0, 1), |x, rows| {
        distance_to(&[2.0, 2.0], x, rows);
        norm_squared_row(x, 2.0, &mut rows.ineq, &mut rows.jin);
        true
    });
    for (name, settings) in sqp_variants(Default::default()) {
        let result = sqp(settings).solve(&mut problem, &[0.0, 0.0]);
        assert_eq!(result.status, Status::Converged, "{name}: {result:?}");
        assert_near(&result.x, &[1.0, 1.0], 1e-5, &name);
        assert!((result.cost - 2.0).abs() < 1e-5 && result.max_violation <= 1e-6, "{name}: {result:?}");
    }
    // An inactive inequality changes nothing: the disc |x|^2 <= 10 holds the free optimum.
    let mut loose = Analytic::new(2, (2, 0, 1), |x, rows| {
        distance_to(&[2.0, 2.0], x, rows);
        norm_squared_row(x, 10.0, &mut rows.ineq, &mut rows.jin);
        true
    });
    let free = sqp(Default::default()).solve(&mut loose, &[0.0, 0.0]);
    assert_near(&free.x, &[2.0, 2.0], 1e-6, "inactive disc");
}

/// min x^2 with x >= 1 and x <= -1: constraints nothing meets.
fn contradictory() -> Analytic {
    Analytic::new(1, (1, 0, 2), |x, rows| {
        distance_to(&[0.0], x, rows);
        rows.ineq[0] = 1.0 - x[0];
        rows.jin[(0, 0)] = -1.0;
        rows.ineq[1] = x[0] + 1.0;
        rows.jin[(1, 0)] = 1.0;
        true
    })
}

#[test]
fn an_infeasible_constraint_set_ends_infeasible() {
    let mut problem = contradictory();
    for (name, settings) in sqp_variants(Default::default()) {
        let result = sqp(settings).solve(&mut problem, &[0.0]);
        assert_eq!(result.status, Status::Infeasible, "{name}: {result:?}");
        assert!(result.max_violation >= 1.0 - 1e-9 && result.reason.contains("infeasible"), "{name}: {result:?}");
    }
}

#[test]
fn elastic_mode_carries_a_solve_past_a_linearisation_it_cannot_meet() {
    // min (x - 3)^2 with x^2 <= 1, from x = 10: the linearisation 99 + 20 d <= 0 needs a step
    // of 4.95, past the largest trust region (2). Without the elastic mode the solve ends there.
    let mut problem = Analytic::new(1, (1, 0, 1), |x, rows| {
        distance_to(&[3.0], x, rows);
        norm_squared_row(x, 1.0, &mut rows.ineq, &mut rows.jin);
        true
    });
    for (name, settings) in sqp_variants(Default::default()) {
        let stopped = sqp(settings.clone()).solve(&mut problem, &[10.0]);
        assert_eq!(stopped.status, Status::Infeasible, "{name}: {stopped:?}");
        let elastic = sqp(SqpSettings { elastic: true, ..settings }).solve(&mut problem, &[10.0]);
        assert_eq!(elastic.status, Status::Converged, "{name}: {elastic:?}");
        assert_near(&elastic.x, &[1.0], 1e-6, &name);
    }
    // Constraints nothing can meet (x >= 1 and x <= -1) still end Infeasible, not in a failure
    // or at the iteration limit: the relaxed steps stop reducing the violation.
    let mut contradictory = contradictory();
    for (name, settings) in sqp_variants(SqpSettings { elastic: true, max_iterations: 200, ..Default::default() }) {
        let result = sqp(settings).solve(&mut contradictory, &[0.0]);
        assert_eq!(result.status, Status::Infeasible, "{name}: {result:?}");
        assert!(result.max_violation >= 1.0 - 1e-9 && result.iterations < 200, "{name}: {result:?}");
    }
}

#[test]
fn budgets_that_run_out_say_so() {
    let few = lm(LevenbergMarquardtSettings { max_iterations: 2, ..Default::default() })
        .solve(&mut rosenbrock(), &[-1.2, 1.0]);
    assert_eq!((few.status, few.iterations), (Status::IterationLimit, 2), "{few:?}");
    assert_eq!(few.reason, "iteration limit");
    let instant = LevenbergMarquardtSettings { time_budget: Some(1e-12), ..Default::default() };
    let late = lm(instant).solve(&mut rosenbrock(), &[-1.2, 1.0]);
    assert_eq!(late.status, Status::TimeLimit, "{late:?}");
    let sqp_few = sqp(SqpSettings { max_iterations: 1, ..Default::default() }).solve(&mut rosenbrock(), &[-1.2, 1.0]);
    assert_eq!(sqp_few.status, Status::IterationLimit, "{sqp_few:?}");
}

#[test]
fn a_start_that_cannot_be_evaluated_is_kept_and_explained() {
    // Undefined beyond x0 = 5.
    let mut problem = Analytic::new(1, (1, 0, 0), |x, rows| {
        distance_to(&[0.0], x, rows);
        x[0] <= 5.0
    });
    for (name, mut solver) in both() {
        let result = solver.solve(&mut problem, &[7.0]);
        assert_eq!(result.status, Status::NumericalFailure, "{name}: {result:?}");
        assert_eq!(result.x, vec![7.0], "{name}: the start, not a state never visited");
        assert!(result.reason.contains("start state") && result.reason.contains("'f'"), "{result:?}");
    }
}

#[test]
fn levenberg_marquardt_refuses_constraint_rows_and_names_the_solver_that_takes_them() {
    let problem = Analytic::new(1, (1, 1, 0), |_, _| true);
    let refusal = lm(Default::default()).supports(&problem).unwrap_err().to_string();
    assert!(refusal.contains("equality") && refusal.contains("Sqp"), "{refusal}");
    assert!(sqp(Default::default()).supports(&problem).is_ok());
}

#[test]
fn a_budget_beyond_the_clock_is_no_budget() {
    let huge = LevenbergMarquardtSettings { time_budget: Some(1e30), ..Default::default() };
    assert_eq!(lm(huge).solve(&mut rosenbrock(), &[-1.2, 1.0]).status, Status::Converged);
    let huge = SqpSettings { time_budget: Some(1e300), max_iterations: 500, ..Default::default() };
    assert_eq!(sqp(huge).solve(&mut rosenbrock(), &[-1.2, 1.0]).status, Status::Converged);
}

#[test]
fn auto_gives_small_problems_the_dense_qp_solver_and_large_ones_clarabel() {
    // min |x - 0.1|^2 from 0: the step stays inside the trust region, so the dense solver adds
    // no row (0 QP iterations) while Clarabel's interior point always iterates.
    let shifted = |n| {
        Analytic::new(n, (n, 0, 0), |x, rows| {
            for (i, v) in x.iter().enumerate() {
                rows.r[i] = v - 0.1;
                rows.jr[(i, i)] = 1.0;
            }
            true
        })
    };
    let dense_limit = oxotica_solvers::sqp::DENSE_QP_MAX_VARIABLES;
    for (n, dense) in [(7, true), (dense_limit, true), (dense_limit + 1, false)] {
        let result = sqp(Default::default()).solve(&mut shifted(n), &vec![0.0; n]);
        assert_eq!(result.status, Status::Converged, "{n} variables: {result:?}");
        assert_near(&result.x, &vec![0.1; n], 1e-8, "shifted");
        assert_eq!(result.qp_iterations == 0, dense, "{n} variables: {} QP iterations", result.qp_iterations);
    }
}

/// `r = atan(x - 3)` from 0: the Gauss–Newton steps (12.5) overshoot to where the slope is
/// nearly flat and are rejected five times while the damping grows. Each next step must be
/// judged by the model at x, not at the rejected trial (whose residual alone exceeds the cost
/// at x, so any step looks like an increase): 13 iterations; 19 when the stale model cost every
/// rejection a second one.
#[test]
fn levenberg_marquardt_judges_steps_after_a_rejection_by_the_model_at_x() {
    let mut problem = Analytic::new(1, (1, 0, 0), |x, rows| {
        rows.r[0] = (x[0] - 3.0).atan();
        rows.jr[(0, 0)] = 1.0 / (1.0 + (x[0] - 3.0).powi(2));
        true
    });
    let result = lm(LevenbergMarquardtSettings::default()).solve(&mut problem, &[0.0]);
    assert_eq!(result.status, Status::Converged, "{}", result.reason);
    assert_near(&result.x, &[3.0], 1e-6, "atan");
    assert!(result.iterations <= 13, "{} iterations", result.iterations);
}

#[test]
fn sqp_settings_out_of_range_are_refused_naming_the_key() {
    use oxotica_core::FromParams;

    let refused = |settings: SqpSettings| Sqp::from_params(settings).err().expect("refused").path;
    let d = SqpSettings::default;
    assert_eq!(refused(SqpSettings { max_iterations: 0, ..d() }), "max_iterations");
    assert_eq!(refused(SqpSettings { qp_max_iterations: 0, ..d() }), "qp_max_iterations");
    assert_eq!(refused(SqpSettings { step_tolerance: f64::NAN, ..d() }), "step_tolerance");
    assert_eq!(refused(SqpSettings { feasibility_tolerance: -1.0, ..d() }), "feasibility_tolerance");
    assert_eq!(refused(SqpSettings { cost_tolerance: f64::NAN, ..d() }), "cost_tolerance");
    assert_eq!(refused(SqpSettings { relative_decrease_tolerance: -1e-3, ..d() }), "relative_decrease_tolerance");
    assert_eq!(refused(SqpSettings { restart_above: f64::NAN, ..d() }), "restart_above");
    assert_eq!(refused(SqpSettings { max_trust_radius: 0.1, initial_trust_radius: 0.5, ..d() }), "max_trust_radius");
    assert_eq!(refused(SqpSettings { restarts: usize::MAX, ..d() }), "restarts");
    let lm = LevenbergMarquardtSettings { restarts: 1 << 40, ..Default::default() };
    assert_eq!(LevenbergMarquardt::from_params(lm).err().expect("refused").path, "restarts");
    assert!(Sqp::from_params(d()).is_ok());
}
