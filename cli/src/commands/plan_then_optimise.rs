//! Plan, then optimise: a planner's simplified path seeds a time-indexed trajectory problem
//! (a template config: its `problem` and `solver` blocks, the robot and scene of the plan's
//! problem), and the optimised trajectory counts only if it ends at the goal, keeps the
//! velocity limits and passes the same exact re-check as a plan (every state within the joint
//! limits and clear, every motion between consecutive steps checked at a tenth of the planning
//! resolution). An optimised motion that fails the planner's own motion check (proven clear at
//! the planning resolution: what a deployed pipeline would run) is pulled back towards
//! its seed (the first of [`BLENDS`] that passes; the seed itself last). The template's clearance
//! margins are the optimiser's means to that end, not part of it: a solve that stops short of
//! a margin in a passage narrower than it (the SQP's `Infeasible`) still counts when its
//! trajectory passes.
//!
//! The seed is the plan sampled at `T + 1` instants from rest to rest along the minimum-jerk
//! time law (`timing::smooth_samples`): a smooth motion already, at rest at both ends, whose
//! samples lie on the plan (consecutive ones cut the plan's corners, which the optimisation
//! and the checks see to). When neither its optimisation nor a blend passes, a second solve
//! starts from the plan at rest at every waypoint (`timing::resting_samples`), whose own
//! motions never leave the plan, so that its last blend, the seed, passes the re-check. The template names its goal task `goal` (any map taking the goal
//! state, e.g. JointPose as an equality or a heavy cost at the final step) and may name a task
//! `seed`, given the seed's state at every step (to hold the steps next to the start and the
//! goal where the seed has them). Its `tau` is the shortest step: a longer one is taken when
//! the seed would move a joint faster than [`SPEED_SHARE`] of its velocity limit.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use serde::Serialize;

use oxotica::model::Goal;
use oxotica::problems::config::{Config, InitialTrajectory, ProblemKind};
use oxotica::problems::{SamplingProblem, TaskProblem};
use oxotica::solvers::Status;
use oxotica::solvers::planning::timing::{peak_jerk, resting_samples, smooth_samples};
use oxotica::solvers::planning::{Plan, motion_valid, path_length};

/// The share of a joint's velocity limit the seed trajectory may use.
pub const SPEED_SHARE: f64 = 0.8;
/// How far the last state may be from the goal (rad or m, per joint).
pub const GOAL_TOLERANCE: f64 = 1e-6;
/// The blends `seed + alpha (optimised - seed)` tried, in order, when the optimised motion
/// fails the re-check.
pub const BLENDS: [f64; 4] = [0.5, 0.25, 0.125, 0.0];
/// How far past a velocity limit a step may be (relative).
pub const SPEED_TOLERANCE: f64 = 1e-6;

/// The template and what it fixes for every problem.
pub struct Optimiser {
    template: Config,
    file: PathBuf,
    steps: usize,
    tau: f64,
    /// The velocity limits the template's problem keeps (`None`: no limit rows).
    velocity_limits: Option<Vec<f64>>,
    /// The template has a task named `seed`, given the seed's state at every step.
    holds_seed: bool,
}

/// Where a solve starts: the plan timed from rest to rest as a whole, flowing through its
/// waypoints ([`smooth_samples`]: a smooth motion, whose samples cut the plan's corners), or
/// at rest at each waypoint ([`resting_samples`]: its motions never leave the plan).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SeedKind {
    Flowing,
    Resting,
}

/// One optimised trajectory and how it fared.
#[derive(Debug, Clone, Serialize)]
pub struct Optimised {
    pub status: Status,
    /// Why the solve stopped.
    pub reason: String,
    pub iterations: usize,
    /// The seed the trajectory comes from.
    pub seed: SeedKind,
    /// The solves, motion checks and blends, every attempt's (not the problems' set-up, nor
    /// the final re-check); and of that, the solves'.
    #[serde(skip)]
    pub time: Duration,
    #[serde(skip)]
    pub solve_time: Duration,
    pub tau: f64,
    /// `x_0` (the start) to `x_T`.
    pub states: Vec<Vec<f64>>,
    /// The template's constraints' largest violation (margins included).
    pub max_violation: f64,
    /// The largest step-to-step joint speed over its limit (at most 1 keeps the limits).
    pub speed_ratio: f64,
    /// The largest joint distance of `x_T` from the goal.
    pub goal_error: f64,
    /// Every motion between consecutive states (of the trajectory returned) passes the
    /// planner's motion check: what the pipeline knows.
    pub motions_valid: bool,
    /// ... and every state along them at a tenth of the planning resolution: the verdict.
    pub rechecked: bool,
    /// The seed alone passes the re-check.
    pub seed_rechecked: bool,
    /// The first step `t` whose optimised motion to `t + 1` failed the planner's motion check.
    pub failing_step: Option<usize>,
    /// How much of the optimisation the trajectory keeps: 1 the optimised motion, 0 the seed,
    /// between the first blend of [`BLENDS`] that passes the motion check.
    pub blend: f64,
    pub length: f64,
    pub peak_jerk: f64,
    pub duration_s: f64,
}

impl Optimised {
    /// Ends at the goal, keeps the velocity limits and passes the re-check.
    pub fn succeeded(&self) -> bool {
        self.acceptable() && self.rechecked
    }

    /// What the pipeline can tell without the re-check: at the goal, within the velocity
    /// limits, every motion passing the planner's check.
    fn acceptable(&self) -> bool {
        self.goal_error <= GOAL_TOLERANCE && self.speed_ratio <= 1.0 + SPEED_TOLERANCE && self.motions_valid
    }
}

impl Optimiser {
    /// Reads the template: a time-indexed config with a task named `goal`, composed once here
    /// (its `initial` left out) so a mistake in it is reported before any problem.
    pub fn new(file: &Path) -> Result<Self> {
        let template = Config::from_file(file)?;
        let ProblemKind::TimeIndexed(t) = &template.problem.kind else {
            bail!("{}: --optimise takes a time-indexed problem (ConstrainedTimeIndexed)", file.display());
        };
        let (steps, tau) = (t.steps, t.tau);
        if !template.task_names().any(|name| name == "goal") {
            bail!("{}: the optimisation needs a task named 'goal' (e.g. JointPose at the final step)", file.display());
        }
        let holds_seed = template.task_names().any(|name| name == "seed");
        let mut held = template.clone();
        set_initial_held(&mut held);
        let composed = oxotica::problems::compose(held, file)?.time_indexed()?;
        let velocity_limits = composed.problem.settings().velocity_limits.clone();
        Ok(Optimiser { template, file: file.to_path_buf(), steps, tau, velocity_limits, holds_seed })
    }

    /// The time step for a seed: the template's, or longer so that no joint moves faster than
    /// [`SPEED_SHARE`] of its limit from one sample to the next.
    pub fn time_step(&self, samples: &[Vec<f64>]) -> f64 {
        let Some(limits) = &self.velocity_limits else {
            return self.tau;
        };
        let slowest = samples
            .windows(2)
            .flat_map(|w| (0..limits.len()).map(move |j| (w[1][j] - w[0][j]).abs() / (SPEED_SHARE * limits[j])))
            .fold(0.0, f64::max);
        self.tau.max(slowest)
    }

    /// The seed of `kind` for `path` at the template's steps (`None`: a resting seed with
    /// fewer steps than the path's segments).
    fn seed(&self, kind: SeedKind, path: &[Vec<f64>]) -> Option<Vec<Vec<f64>>> {
        match kind {
            SeedKind::Flowing => Some(smooth_samples(path, self.steps)),
            SeedKind::Resting => {
                let speeds: Vec<f64> = match &self.velocity_limits {
                    Some(limits) => limits.iter().map(|v| if v.is_finite() { *v } else { 1.0 }).collect(),
                    None => vec![1.0; path[0].len()],
                };
                resting_samples(path, self.steps, &speeds)
            }
        }
    }

    /// Optimises from `plan` for the problem `planning` describes (the robot, held joints and
    /// scene of its config, whose file names are relative to `planning_file`), and re-checks
    /// the result in `space`: from the flowing seed, then, when that fails, from the resting
    /// one (whose own motions never leave the plan). The time is both attempts'.
    pub fn optimise(
        &self,
        planning: &Config,
        planning_file: &Path,
        plan: &Plan,
        goal: &[f64],
        space: &mut SamplingProblem,
    ) -> Result<Optimised> {
        let flowing = self
            .attempt((planning, planning_file), SeedKind::Flowing, plan, goal, space)?
            .expect("a flowing seed for any path");
        if flowing.acceptable() {
            return Ok(flowing);
        }
        let Some(mut resting) = self.attempt((planning, planning_file), SeedKind::Resting, plan, goal, space)? else {
            return Ok(flowing);
        };
        resting.time += flowing.time;
        resting.solve_time += flowing.solve_time;
        if resting.acceptable() {
            return Ok(resting);
        }
        Ok(Optimised { time: resting.time, solve_time: resting.solve_time, ..flowing })
    }

    /// One optimisation from the seed of `kind`, re-checked and pulled back towards its seed
    /// when it fails (`None`: no such seed).
    fn attempt(
        &self,
        (planning, planning_file): (&Config, &Path),
        kind: SeedKind,
        plan: &Plan,
        goal: &[f64],
        space: &mut SamplingProblem,
    ) -> Result<Option<Optimised>> {
        let Some(samples) = self.seed(kind, &plan.path) else {
            return Ok(None);
        };
        let tau = self.time_step(&samples);
        let mut config = self.template.clone();
        config.robot = planning.robot.clone();
        config.scene = planning.scene.clone();
        set_initial_held(&mut config);
        if let ProblemKind::TimeIndexed(t) = &mut config.problem.kind {
            t.tau = tau;
        }
        // The template's blocks were checked against its own file in `new`; the robot's file
        // names are the planning config's.
        let mut composed = oxotica::problems::compose(config, planning_file)?.time_indexed()?;
        let problem = &mut composed.problem;
        problem
            .set_goal("goal", Goal::Values(goal))
            .with_context(|| format!("{}: task 'goal'", self.file.display()))?;
        // The time from here on: the solve, the motion checks, the blends (not the set-up).
        let began = Instant::now();
        let seed: Vec<f64> = samples[1..].concat();
        if self.holds_seed {
            // The steps where `seed` is active keep the planner's states (e.g. the approach to
            // a goal close to an obstacle: on the plan's last segment, it cannot cut a corner).
            for t in 1..=problem.steps() {
                let state = &seed[(t - 1) * goal.len()..t * goal.len()];
                problem.set_goal_at("seed", t, Goal::Values(state))?;
            }
        }
        let result = composed.solver.solve(problem, &seed);
        let optimised: Vec<Vec<f64>> = (0..=problem.steps()).map(|t| problem.state(&result.x, t).to_vec()).collect();
        // The pipeline's own check, the planner's motion check (its resolution and clearance):
        // a motion that fails is pulled back towards the seed, a blend of the two keeping the
        // velocity limits (linear rows both meet), the start and the goal.
        let mut scratch = oxotica::solvers::planning::MotionScratch::default();
        let mut first_invalid = |states: &[Vec<f64>]| {
            (0..states.len() - 1).find(|&t| !motion_valid(space, &states[t], &states[t + 1], &mut scratch))
        };
        let failing_step = first_invalid(&optimised);
        let blended = |alpha: f64| -> Vec<Vec<f64>> {
            samples
                .iter()
                .zip(&optimised)
                .map(|(s, o)| s.iter().zip(o).map(|(a, b)| a + alpha * (b - a)).collect())
                .collect()
        };
        // The resting seed moves only along the plan's segments, each proven clear as a whole:
        // its motions are parts of those and need no check of their own (a part's ends may sit
        // closer to an obstacle than a proof at the resolution can tell apart).
        let on_the_plan = |alpha: f64| kind == SeedKind::Resting && alpha == 0.0;
        let (blend, states) = match failing_step {
            None => (1.0, optimised.clone()),
            Some(_) => BLENDS
                .iter()
                .map(|&alpha| (alpha, blended(alpha)))
                .find(|(alpha, states)| on_the_plan(*alpha) || first_invalid(states).is_none())
                .unwrap_or_else(|| (1.0, optimised.clone())),
        };
        let motions_valid = failing_step.is_none() || blend < 1.0;
        let time = began.elapsed();
        // The verdict, as for plans (not timed): every state at a tenth of the resolution.
        let rechecked = super::plan::recheck(space, &states);
        let seed_rechecked = super::plan::recheck(space, &samples);
        let last = states.last().expect("a start");
        let goal_error = last.iter().zip(goal).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        let speed_ratio = match &self.velocity_limits {
            None => 0.0,
            Some(limits) => states
                .windows(2)
                .flat_map(|w| (0..limits.len()).map(move |j| (w[1][j] - w[0][j]).abs() / (tau * limits[j])))
                .fold(0.0, f64::max),
        };
        Ok(Some(Optimised {
            seed: kind,
            time,
            solve_time: result.solve_time,
            status: result.status,
            reason: result.reason.to_string(),
            iterations: result.iterations,
            tau,
            max_violation: result.max_violation,
            speed_ratio,
            goal_error,
            motions_valid,
            rechecked,
            seed_rechecked,
            failing_step,
            blend,
            length: path_length(&states),
            peak_jerk: peak_jerk(&states, tau),
            duration_s: tau * problem.steps() as f64,
            states,
        }))
    }
}

/// The template's own `initial` (often `{plan: ...}`, for running it alone) is not planned:
/// the bench gives the plan.
fn set_initial_held(config: &mut Config) {
    if let ProblemKind::TimeIndexed(t) = &mut config.problem.kind {
        t.initial = InitialTrajectory::Held;
    }
}
