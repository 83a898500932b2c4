//! The hot path allocates nothing after set-up: evaluating the spraying problem (with
//! 469 AvoidLookAtSphere rows), goals and kinematics included, under a counting global allocator.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use oxotica_experiments::spray::{SPRAY_NOMINAL, SprayFixture};
use oxotica_problems::TaskProblem;
use oxotica_solvers::Problem;

/// Counts the allocations of the current thread (tests run in parallel threads).
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn count() {
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn evaluating_the_spraying_set_allocates_nothing() {
    let config = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/problems/spray_tracking.yaml");
    let mut fixture = SprayFixture::new(&config, 469).unwrap();
    assert_eq!(fixture.problem.inequality().len(), 2 + 469, "GazeAt and one AvoidLookAtSphere row per point");
    fixture.evaluate(&SPRAY_NOMINAL).unwrap();
    let before = allocations();
    for step in 0..10 {
        let mut x = SPRAY_NOMINAL;
        x[0] += 0.01 * step as f64;
        fixture.evaluate(&x).unwrap();
    }
    let allocations = allocations() - before;
    assert_eq!(allocations, 0, "the hot path allocated {allocations} times");
    assert!(fixture.problem.cost_residual().iter().all(|v| v.is_finite()));
    assert!(fixture.problem.inequality_jacobian().iter().any(|&v| v != 0.0));
}

#[test]
fn the_counter_sees_allocations() {
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 64]);
    assert!(allocations() > before && v.len() == 64);
}

/// Allocations of one solve of `config` from `start`, and its iteration count.
fn solve_allocations(
    composed: &mut oxotica_problems::ComposedProblem<oxotica_problems::EndPoseProblem>,
    start: &[f64],
) -> (usize, usize) {
    let before = allocations();
    let result = composed.solver.solve(&mut composed.problem, start);
    (allocations() - before, result.iterations)
}

/// Neither solver's iterations allocate: LevenbergMarquardt, and Sqp with its dense QP
/// solver (the default at this size), second-order correction included, with and without
/// constraint rows. (With `qp_solver: clarabel`, Clarabel's `solve` makes a few small
/// allocations per QP: that path is not held to this.)
#[test]
fn solver_iterations_allocate_nothing() {
    let far = vec![1.0, -0.5, 1.0, 1.0, -1.0, -0.5, 1.0];
    for (solver, file) in
        [("LevenbergMarquardt", "lwr_reach.yaml"), ("Sqp", "lwr_reach.yaml"), ("Sqp", "lwr_collision_reach.yaml")]
    {
        let config = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/problems").join(file);
        let parsed = oxotica_problems::Config::from_file(&config).unwrap().with_solver(solver);
        let mut composed =
            oxotica_problems::compose(parsed, &config).and_then(oxotica_problems::Composed::end_pose).unwrap();
        let near = composed.problem.start().to_vec();
        solve_allocations(&mut composed, &near); // first solve sizes the buffers
        let (short, few) = solve_allocations(&mut composed, &near);
        let (long, many) = solve_allocations(&mut composed, &far);
        assert_ne!(many, few, "{solver} on {file}: the two starts must take different numbers of iterations");
        // Set-up and result allocate a fixed amount; the iterations add nothing.
        assert_eq!(
            short, long,
            "{solver} on {file}: {few} iterations allocated {short} times, {many} allocated {long}"
        );
    }
}

/// Shaping a spraying cycle (no points of the cycle, a history of 469 points) allocates nothing,
/// with either beta strategy.
#[test]
fn shaping_allocates_nothing() {
    for params in
        ["{alpha_a: 0.15, beta: {kernel: {gain: -1.0, radius: 0.12}}}", "{alpha_a: 3.0e-4, beta: {constant: -1.0}}"]
    {
        let plugin = oxotica_autonomy::InputShaperPlugin::find("Modulation").unwrap();
        let mut shaper =
            oxotica_problems::config::build_plugin(plugin, &serde_yaml_ng::from_str(params).unwrap()).unwrap();
        shaper.reset(2);
        for k in 0..469 {
            let s = k as f64 / 469.0;
            shaper.observe(&[s, 0.3 + 0.2 * (20.0 * s).sin()]);
        }
        let mut u = [0.0; 2];
        let before = allocations();
        for k in 0..100 {
            let phi = [0.01 * k as f64, 0.4];
            shaper.set_current(&[]);
            shaper.shape(&[phi[0] + 0.01, phi[1]], &phi, &mut u);
        }
        assert_eq!(allocations() - before, 0, "{params}");
        assert!(u.iter().all(|v| v.is_finite()));
    }
}

/// A trajectory's LM iterations (the sparse normal equations, the band Cholesky set up once),
/// the AugmentedLagrangian's outer iterations around them and the SQP's with our sparse
/// interior-point QPs (the posts reach: collision rows with a cutoff, the box-first QPs)
/// allocate nothing: solves of different lengths allocate alike.
#[test]
fn trajectory_iterations_allocate_nothing() {
    for (solver, file) in [
        ("LevenbergMarquardt", "lwr_smooth_motion.yaml"),
        ("AugmentedLagrangian", "spray_stroke_trajectory.yaml"),
        ("Sqp", "lwr_posts_trajectory.yaml"),
    ] {
        let config = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/problems").join(file);
        let parsed = oxotica_problems::Config::from_file(&config).unwrap().with_solver(solver);
        let oxotica_problems::Composed::TimeIndexed(mut composed) = oxotica_problems::compose(parsed, &config).unwrap()
        else {
            panic!("{file} is a trajectory");
        };
        let near = composed.problem.hold_start();
        let far: Vec<f64> = near.iter().enumerate().map(|(k, v)| v + 0.9 * (k as f64).sin()).collect();
        let mut solve = |start: &[f64]| {
            let before = allocations();
            let result = composed.solver.solve(&mut composed.problem, start);
            (allocations() - before, result.iterations)
        };
        solve(&near); // the first solve sizes the buffers and factorises symbolically
        let (short, few) = solve(&near);
        let (long, many) = solve(&far);
        assert_ne!(many, few, "{solver} on {file}: the two starts must take different numbers of iterations");
        assert_eq!(
            short, long,
            "{solver} on {file}: {few} iterations allocated {short} times, {many} allocated {long}"
        );
    }
}

#[test]
fn the_dynamics_and_their_derivatives_allocate_nothing() {
    let urdf = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/robots/panda.urdf");
    let joints: Vec<String> = (1..=7).map(|i| format!("panda_joint{i}")).collect();
    let robot = oxotica_core::Robot::from_urdf_file(urdf).unwrap().with_controlled_joints(&joints).unwrap();
    let mut dynamics = oxotica_core::Dynamics::new(std::sync::Arc::new(robot)).unwrap();
    let (q, v, a) = ([0.1, -0.5, 0.3, -2.0, 0.2, 1.5, 0.4], [0.5; 7], [-1.0; 7]);
    let before = allocations();
    for _ in 0..10 {
        dynamics.rnea(&q, &v, &a).unwrap();
        dynamics.gravity_torques(&q).unwrap();
        dynamics.mass_matrix(&q).unwrap();
        dynamics.aba(&q, &v, &a).unwrap();
        dynamics.rnea_derivatives(&q, &v, &a).unwrap();
        dynamics.aba_derivatives(&q, &v, &a).unwrap();
    }
    let allocations = allocations() - before;
    assert_eq!(allocations, 0, "the dynamics allocated {allocations} times");
    assert!(dynamics.aba(&q, &v, &a).unwrap().iter().all(|x| x.is_finite() && *x != 0.0));
}

#[test]
fn fddp_iterations_allocate_nothing() {
    // A solve allocates its result and nothing per iteration: one iteration or ten, the count
    // of allocations is the same.
    use oxotica_solvers::ShootingProblem;
    use oxotica_solvers::ddp::{Fddp, FddpSettings};
    let config = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/problems/panda_reach_dynamics.yaml");
    let mut composed = oxotica_problems::load(&config).unwrap().shooting().unwrap();
    let us = vec![composed.problem.gravity_controls().unwrap(); composed.problem.horizon()];
    let mut count = |iterations: usize| {
        let mut solver = Fddp::with_box_limits(FddpSettings { max_iterations: iterations, ..FddpSettings::default() });
        solver.solve(&mut composed.problem, &[], &us, false); // sizes the buffers
        let before = allocations();
        let result = solver.solve(&mut composed.problem, &[], &us, false);
        assert_eq!(result.iterations, iterations, "{}", result.message);
        allocations() - before
    };
    let (one, ten) = (count(1), count(10));
    assert_eq!(one, ten, "iterations allocated: {one} allocations for one, {ten} for ten");
}

#[test]
fn a_model_predictive_cycle_allocates_nothing() {
    // What `oxotica mpc` times each cycle: the measured state, a goal per node, one Box-FDDP
    // iteration from the kept solution shifted by a node, the first torque read.
    use oxotica_solvers::ShootingProblem;
    use oxotica_solvers::ddp::{Fddp, FddpSettings};
    let config = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/problems/panda_track_dynamics.yaml");
    let mut composed = oxotica_problems::load(&config).unwrap().shooting().unwrap();
    let problem = &mut composed.problem;
    let task = problem.task_id("reach").unwrap();
    let mut solver = Fddp::with_box_limits(FddpSettings::default());
    let us = vec![problem.gravity_controls().unwrap(); problem.horizon()];
    solver.solve(problem, &[], &us, false);
    let mut x = problem.initial_state().to_vec();
    let mut u = vec![0.0; problem.control_dim()];
    let mut cycle = |k: usize, problem: &mut oxotica_problems::DynamicShootingProblem| {
        x[7] = 0.01 * k as f64; // a measured state that moved
        problem.set_initial_state(&x).unwrap();
        for node in 0..=problem.horizon() {
            let goal = [0.307 + 1e-3 * (k + node) as f64, 0.0, 0.487];
            problem.set_goal_at(task, node, &goal).unwrap();
        }
        let summary = solver.solve_shifted(problem, 1);
        assert_eq!(summary.iterations, 1, "{}", summary.message);
        u.copy_from_slice(solver.us()[0].as_slice());
    };
    cycle(0, problem); // the goals per node sized once
    let before = allocations();
    for k in 1..6 {
        cycle(k, problem);
    }
    assert_eq!(allocations() - before, 0, "five cycles allocated");
}
