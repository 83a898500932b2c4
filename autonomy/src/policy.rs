//! The shared-autonomy policy loop (paper eq. 1-2): each control cycle
//! 1. read the human input `h_t` from an input source;
//! 2. compute the task value `phi_t = phi(x_t)`;
//! 3. set-up phase: the hooks move the scene and set other goals, this cycle's environment
//!    points reach the shaper, the input shaper gives `u_t`, and the named tasks get the goal
//!    `phi_t + u_t` (mapped to the world);
//!    A human input that is not finite (a dropped sample, a broken device) keeps the last good
//!    goal and is counted in the cycle (`input_rejected`); it never reaches the solver.
//! 4. solve phase: `x_{t+1} = argmin f(x; x_t, u_t, e_{0:t})`, warm-started at `x_t`; a failed
//!    solve keeps `x_t` and is counted;
//! 5. log `e_t = phi(x_{t+1})` into the environment history (visible after the delay, to the
//!    shaper and to the task maps alike) and `x_{t+1}` into the recent states.
//!
//! Time is simulated: the loop runs as fast as it can and records how long each phase took,
//! which is what a real 50 Hz controller would have to fit into its 20 ms.
//!
//! A scenario's input source and hooks share one `&mut C` context (its objects, its operator's
//! state) that the loop hands to both in turn.

use std::time::Instant;

use nalgebra::Point3;
use oxotica_core::{Goal, Kinematics, KinematicsError};
use oxotica_problems::{EndPoseProblem, ProblemError, TaskId};
use oxotica_solvers::{Solver, Status};
use serde::Serialize;

use crate::input_shaper::InputShaper;
use oxotica_problems::TaskProblem;

/// A problem the policy loop drives: goals and weights by task ([`TaskProblem`]), and the
/// loop's own record of its states (an end-pose problem keeps the last three solutions for
/// MotionSmooth).
pub trait PolicyProblem: TaskProblem {
    /// The loop starts at rest at `x`.
    fn start_at(&mut self, x: &[f64]);
    /// `x` is a cycle's new state.
    fn solved(&mut self, x: &[f64]);
}

impl PolicyProblem for EndPoseProblem {
    fn start_at(&mut self, x: &[f64]) {
        self.recent_mut().reset(x);
    }
    fn solved(&mut self, x: &[f64]) {
        self.recent_mut().push(x);
    }
}

/// Where the human input, the task value and the history points live (the 2-D wall coordinates
/// for spraying), and how its points map to the world points the goals are given in.
pub trait TaskSpace {
    fn dim(&self) -> usize;
    /// Registers the frames `phi` reads with the problem (once, before the loop).
    fn setup(&mut self, problem: &mut dyn TaskProblem) -> Result<(), KinematicsError>;
    /// `phi(x)` from kinematics updated at `x`; `false` where it is undefined (the nozzle's
    /// axis does not meet the wall).
    fn phi(&self, kinematics: &Kinematics, out: &mut [f64]) -> bool;
    fn task_to_world(&self, point: &[f64]) -> Point3<f64>;
    fn world_to_task(&self, point: &Point3<f64>, out: &mut [f64]);
}

/// Where the human input comes from.
pub trait InputSource<C = ()> {
    /// Writes `h_t` for cycle `t`, given the current task value `phi` (what an operator sees)
    /// and the scenario's context; `false` when the input has ended.
    fn next(&mut self, t: usize, phi: &[f64], context: &mut C, h: &mut [f64]) -> bool;
}

/// What the hooks may touch before shaping.
pub struct BeforeShaping<'a> {
    pub t: usize,
    /// `phi_t`.
    pub phi: &'a [f64],
    pub problem: &'a mut dyn TaskProblem,
    /// This cycle's environment points for the shaper (task space, flat), empty on entry.
    pub environment: &'a mut Vec<f64>,
}

/// What a scenario does around each cycle, beyond the loop's own steps.
pub trait CycleHooks<C = ()> {
    /// After `phi_t` is known, before shaping: move scene objects, set goals of other tasks
    /// (intent prediction), give this cycle's environment points. Counted in the set-up phase.
    fn before_shaping(&mut self, _cycle: BeforeShaping<'_>, _context: &mut C) {}
    /// After the solve, with the problem evaluated at `x_{t+1}` and `reached = phi(x_{t+1})`;
    /// `true` ends the run.
    fn after_solve(&mut self, _t: usize, _problem: &mut dyn TaskProblem, _reached: &[f64], _context: &mut C) -> bool {
        false
    }
}

/// No hooks.
pub struct NoHooks;

impl<C> CycleHooks<C> for NoHooks {}

/// A recorded input: one point per cycle.
pub struct RecordedInput {
    pub points: Vec<Vec<f64>>,
}

impl<C> InputSource<C> for RecordedInput {
    fn next(&mut self, t: usize, _phi: &[f64], _context: &mut C, h: &mut [f64]) -> bool {
        match self.points.get(t) {
            Some(p) => {
                h.copy_from_slice(p);
                true
            }
            None => false,
        }
    }
}

/// One control cycle, as recorded.
#[derive(Debug, Clone, Serialize)]
pub struct Cycle {
    pub t: usize,
    pub h: Vec<f64>,
    pub phi: Vec<f64>,
    pub u: Vec<f64>,
    /// `phi_t + u_t`, the goal in task space.
    pub goal: Vec<f64>,
    /// `phi(x_{t+1})`: where the robot points after the cycle (the sprayed point).
    pub reached: Vec<f64>,
    pub x: Vec<f64>,
    /// Shaping and goal setting.
    pub setup_time: f64,
    pub solve_time: f64,
    pub iterations: usize,
    /// The QP solver's iterations in the solve (see `SolveResult::qp_iterations`).
    pub qp_iterations: usize,
    pub status: Status,
    /// Whether the solve was kept (a failed one keeps the previous state).
    pub accepted: bool,
    /// History points visible to the maps and the shaper during this cycle.
    pub history_points: usize,
    /// The human input (or the goal shaped from it) was not finite: the last good goal was
    /// kept instead (`phi_t` before any).
    pub input_rejected: bool,
    /// `phi(x_t)` was undefined or not finite (the nozzle turned away from the wall): the last
    /// defined task value stands in for it, and the cycle goes on from `x_t`.
    pub task_value_undefined: bool,
}

impl Cycle {
    /// The cycle's time in microseconds: shaping, goals and the solve.
    pub fn time_us(&self) -> f64 {
        (self.setup_time + self.solve_time) * 1e6
    }
}

#[derive(Debug, thiserror::Error)]
pub enum PolicyError {
    #[error(transparent)]
    Problem(#[from] ProblemError),
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    #[error("cycle {t}: {what}")]
    Cycle { t: usize, what: String },
}

/// The loop's parts: the problem and its solver, the shaper, the task space, and the tasks
/// whose goal is the shaped target. Built with [`PolicyLoop::builder`].
pub struct PolicyLoop<S: TaskSpace, P: PolicyProblem = EndPoseProblem> {
    problem: P,
    solver: Box<dyn Solver>,
    shaper: Box<dyn InputShaper>,
    space: S,
    goal_tasks: Vec<TaskId>,
    accept_violation: f64,
    log_history: bool,
}

/// Builds a [`PolicyLoop`]: its parts with the settings' defaults, then what is changed.
pub struct PolicyLoopBuilder<S: TaskSpace, P: PolicyProblem = EndPoseProblem> {
    policy: PolicyLoop<S, P>,
    goal_tasks: Vec<String>,
    history_delay: usize,
}

impl<S: TaskSpace, P: PolicyProblem> PolicyLoopBuilder<S, P> {
    /// The tasks that take `phi_t + u_t` as their goal (LookAt, StandoffDist, GazeAt for
    /// spraying; none by default).
    pub fn goal_tasks(mut self, names: &[String]) -> Self {
        self.goal_tasks = names.to_vec();
        self
    }
    /// Cycles before a logged point becomes visible (default 0).
    pub fn history_delay(mut self, cycles: usize) -> Self {
        self.history_delay = cycles;
        self
    }
    /// Largest constraint violation of a solve that is still applied (default 1e-4).
    pub fn accept_violation(mut self, violation: f64) -> Self {
        self.policy.accept_violation = violation;
        self
    }
    /// Log `phi(x_{t+1})` into the environment history each cycle (default on: spraying's
    /// sprayed points); off where the history means something else.
    pub fn log_history(mut self, log: bool) -> Self {
        self.policy.log_history = log;
        self
    }

    /// Registers the task space's frames, resolves the goal tasks, starts the history with its
    /// delay and resets the shaper.
    pub fn build(self) -> Result<PolicyLoop<S, P>, PolicyError> {
        let PolicyLoopBuilder { mut policy, goal_tasks, history_delay } = self;
        policy.space.setup(&mut policy.problem)?;
        policy.goal_tasks = goal_tasks.iter().map(|name| policy.problem.task_id(name)).collect::<Result<_, _>>()?;
        policy.problem.set_history_delay(history_delay);
        policy.shaper.reset(policy.space.dim());
        Ok(policy)
    }
}

impl<S: TaskSpace, P: PolicyProblem> PolicyLoop<S, P> {
    pub fn builder(
        problem: P,
        solver: Box<dyn Solver>,
        shaper: Box<dyn InputShaper>,
        space: S,
    ) -> PolicyLoopBuilder<S, P> {
        let policy = PolicyLoop {
            problem,
            solver,
            shaper,
            space,
            goal_tasks: Vec::new(),
            accept_violation: 1e-4,
            log_history: true,
        };
        PolicyLoopBuilder { policy, goal_tasks: Vec::new(), history_delay: 0 }
    }

    pub fn problem(&self) -> &P {
        &self.problem
    }

    /// The problem, to move scene objects or set goals between runs.
    pub fn problem_mut(&mut self) -> &mut P {
        &mut self.problem
    }

    pub fn space(&self) -> &S {
        &self.space
    }

    /// Swaps the shaper; the new one starts in the task space with the history visible so far.
    pub fn set_shaper(&mut self, mut shaper: Box<dyn InputShaper>) {
        shaper.reset(self.space.dim());
        let mut point = vec![0.0; self.space.dim()];
        for visible in self.problem.history().points() {
            self.space.world_to_task(visible, &mut point);
            shaper.observe(&point);
        }
        self.shaper = shaper;
    }

    /// Runs from `x0` until the input ends or `max_cycles`; calls `progress` after each cycle.
    pub fn run(
        &mut self,
        input: &mut dyn InputSource,
        x0: &[f64],
        max_cycles: usize,
        progress: &mut dyn FnMut(&Cycle),
    ) -> Result<Vec<Cycle>, PolicyError> {
        self.run_with(input, &mut NoHooks, &mut (), x0, max_cycles, &mut |cycle, _| progress(cycle))
    }

    /// [`PolicyLoop::run`] with a scenario's hooks, sharing `context` with its input source;
    /// `progress` sees each cycle with the context as the hooks left it.
    pub fn run_with<C>(
        &mut self,
        input: &mut dyn InputSource<C>,
        hooks: &mut dyn CycleHooks<C>,
        context: &mut C,
        x0: &[f64],
        max_cycles: usize,
        progress: &mut dyn FnMut(&Cycle, &C),
    ) -> Result<Vec<Cycle>, PolicyError> {
        let d = self.space.dim();
        let (mut h, mut phi, mut u, mut goal, mut reached, mut seen) =
            (vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d], vec![0.0; d]);
        let mut environment = Vec::new();
        let (mut last_goal, mut has_last_goal) = (vec![0.0; d], false);
        let mut x = x0.to_vec();
        self.problem.start_at(&x);
        let mut cycles = Vec::with_capacity(max_cycles.min(100_000));
        let (mut last_phi, mut phi_defined_before) = (vec![0.0; d], false);
        for t in 0..max_cycles {
            self.problem.evaluate(&x, false).map_err(|e| PolicyError::Cycle { t, what: e.to_string() })?;
            // An undefined task value keeps the last defined one (still in `phi`); without one,
            // at the start, there is nothing to shape the input against.
            last_phi.copy_from_slice(&phi);
            let task_value_undefined =
                !(self.space.phi(self.problem.kinematics(), &mut phi) && phi.iter().all(|v| v.is_finite()));
            if task_value_undefined {
                if !phi_defined_before {
                    return Err(PolicyError::Cycle {
                        t,
                        what: "the task value is undefined at the start state".into(),
                    });
                }
                phi.copy_from_slice(&last_phi);
            }
            phi_defined_before = true;
            if !input.next(t, &phi, context, &mut h) {
                break;
            }

            let setup_start = Instant::now();
            environment.clear();
            let cycle = BeforeShaping { t, phi: &phi, problem: &mut self.problem, environment: &mut environment };
            hooks.before_shaping(cycle, context);
            self.shaper.set_current(&environment);
            let input_finite = h.iter().all(|v| v.is_finite());
            if input_finite {
                self.shaper.shape(&h, &phi, &mut u);
                for k in 0..d {
                    goal[k] = phi[k] + u[k];
                }
            }
            // A NaN from the operator (or from shaping it) never reaches the solver.
            let input_rejected = !(input_finite && goal.iter().all(|v| v.is_finite()));
            if input_rejected {
                goal.copy_from_slice(if has_last_goal { &last_goal } else { &phi });
                u.iter_mut().zip(goal.iter().zip(&phi)).for_each(|(u, (g, p))| *u = g - p);
            } else {
                last_goal.copy_from_slice(&goal);
                has_last_goal = true;
            }
            let target = self.space.task_to_world(&goal);
            for &task in &self.goal_tasks {
                self.problem.set_goal_of(task, Goal::Values(target.coords.as_slice()))?;
            }
            let setup_time = setup_start.elapsed();

            let history_points = self.problem.history().points().len();
            let result = self.solver.solve(&mut self.problem, &x);
            let usable = matches!(result.status, Status::Converged | Status::IterationLimit | Status::TimeLimit)
                && result.max_violation <= self.accept_violation;
            if usable {
                x.copy_from_slice(&result.x);
            }
            self.problem.solved(&x);
            self.problem.evaluate(&x, false).map_err(|e| PolicyError::Cycle { t, what: e.to_string() })?;
            let defined =
                self.space.phi(self.problem.kinematics(), &mut reached) && reached.iter().all(|v| v.is_finite());
            let done = hooks.after_solve(t, &mut self.problem, &reached, context);
            if defined && self.log_history {
                let sprayed = self.space.task_to_world(&reached);
                if let Some(visible) = self.problem.history_mut().log(sprayed) {
                    self.space.world_to_task(&visible, &mut seen);
                    self.shaper.observe(&seen);
                }
            }
            let cycle = Cycle {
                t,
                h: h.clone(),
                phi: phi.clone(),
                u: u.clone(),
                goal: goal.clone(),
                reached: reached.clone(),
                x: x.clone(),
                setup_time: setup_time.as_secs_f64(),
                solve_time: result.solve_time.as_secs_f64(),
                iterations: result.iterations,
                qp_iterations: result.qp_iterations,
                status: result.status,
                accepted: usable,
                history_points,
                input_rejected,
                task_value_undefined,
            };
            progress(&cycle, context);
            cycles.push(cycle);
            if done {
                break;
            }
        }
        Ok(cycles)
    }
}
