//! Time-indexed problems, as EXOTica has them: a trajectory `x_1 .. x_T` of `T` states `tau`
//! seconds apart, from a fixed start `x_0`, minimising
//! ```text
//! sum_t sum_i rho_i,t |phi_i(x_t)|^2                           (the tasks, per step)
//!   + sum_{t=1}^{T} (x_t - x_{t-1})^T W (x_t - x_{t-1}) / tau^2     (the transition cost)
//!   + sum_{t=1}^{T-1} |x_{t+1} - 2 x_t + x_{t-1}|^2_A / tau^4       (optional acceleration cost)
//! ```
//! (`W`, `A` diagonal, one weight per joint) — `TimeIndexed`; within the joint limits at every
//! step — `BoundedTimeIndexed`; and subject to each step's equality and inequality tasks and
//! joint velocity limits `|x_t - x_{t-1}| <= v_max tau` as linear rows —
//! `ConstrainedTimeIndexed`.
//!
//! Every task map works unchanged: the one [`TaskStack`] is evaluated at each step's state, its
//! goal set to that step's (when the schedule gives one) and its rows weighted by that step's
//! `sqrt(rho)` (0 leaves a step out; a constraint task can be inactive at a step, its rows then
//! `0 = 0` or `-1 <= 0`).
//!
//! The Jacobians are sparse and handed over in compressed-column form: step `t`'s task rows
//! touch its own `n` columns, a transition row two steps, an acceleration row three. A cost
//! task's rows have entries only at the steps that weigh it (`rho > 0`, active): a reach
//! weighted at the final step leaves the other steps' `J^T J` to the transition's band. The
//! pattern is built once (and again only when a map's row count or a cost schedule's weighted
//! steps change); each evaluation writes the values through a slot table, in the order the
//! pattern lists the entries: both walk the same row families ([`for_each_task_entry`] for a
//! step's task rows, `transition_rows::for_each_row` for the transition rows), so that order
//! is declared once. Nothing is dense in `T n`.

use std::sync::Arc;

use nalgebra::{DMatrix, Isometry3};
use oxotica_core::{EvalContext, Goal, RecentStates, Robot, Scene};
use oxotica_solvers::{CscView, EvaluationError, Jacobians, MAX_SPARSE_ENTRIES, Problem, SparseJacobians};

use crate::problem_core::{Allowed, ProblemCore, TaskProblem};
use crate::task_stack::{ProblemError, Task, TaskId, TaskKind, TaskPass};
use crate::transition_rows::for_each_row;

/// The three time-indexed problem types.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TimeIndexedKind {
    /// Cost tasks and the transition cost; no bounds (EXOTica's TimeIndexed... unbounded).
    Unconstrained,
    /// Within the joint limits at every step (BoundedTimeIndexed).
    Bounded,
    /// Plus each step's equality and inequality tasks and velocity limits
    /// (ConstrainedTimeIndexed).
    Constrained,
}

impl TimeIndexedKind {
    /// The type's name in a config.
    pub fn name(self) -> &'static str {
        match self {
            TimeIndexedKind::Unconstrained => "TimeIndexed",
            TimeIndexedKind::Bounded => "BoundedTimeIndexed",
            TimeIndexedKind::Constrained => "ConstrainedTimeIndexed",
        }
    }
}

/// The trajectory's shape and its transition terms.
#[derive(Debug, Clone)]
pub struct TrajectorySettings {
    /// `T`, the states solved for (the start `x_0` is fixed).
    pub steps: usize,
    /// Seconds between steps.
    pub tau: f64,
    /// `W`'s diagonal: one weight per joint (zeros: no transition cost).
    pub velocity_weight: Vec<f64>,
    /// `A`'s diagonal (zeros: no acceleration cost).
    pub acceleration_weight: Vec<f64>,
    /// Joint speed limits, rad/s or m/s, +inf for an unlimited joint (ConstrainedTimeIndexed
    /// only).
    pub velocity_limits: Option<Vec<f64>>,
    /// Waypoints the solve starts along ([`TimeIndexedProblem::initial_trajectory`]): `None`
    /// holds the start at every step.
    pub initial: Option<Vec<Vec<f64>>>,
}

impl TrajectorySettings {
    /// The joints with a finite speed limit (each gives two rows per step).
    pub fn limited_joints(&self) -> usize {
        self.velocity_limits.as_ref().map_or(0, |limits| limits.iter().filter(|l| l.is_finite()).count())
    }
}

/// A goal one task holds at one step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepGoal {
    Values(Vec<f64>),
    Pose(Isometry3<f64>),
}

impl From<Goal<'_>> for StepGoal {
    fn from(goal: Goal<'_>) -> Self {
        match goal {
            Goal::Values(values) => StepGoal::Values(values.to_vec()),
            Goal::Pose(pose) => StepGoal::Pose(*pose),
        }
    }
}

impl StepGoal {
    pub fn as_goal(&self) -> Goal<'_> {
        match self {
            StepGoal::Values(values) => Goal::Values(values),
            StepGoal::Pose(pose) => Goal::Pose(pose),
        }
    }
}

/// One task's schedule: its weight (cost) or whether it holds (constraints), and its goal,
/// at each step.
#[derive(Debug, Clone)]
struct Schedule {
    rho: Vec<f64>,
    active: Vec<bool>,
    /// The goal at every step without one of its own (`None`: the map's own, never changed).
    base: Option<StepGoal>,
    /// A step's own goal.
    goals: Vec<Option<StepGoal>>,
}

/// One block's rows and their sparse Jacobian.
#[derive(Default)]
struct SparseBlock {
    values: Vec<f64>,
    column_starts: Vec<usize>,
    row_indices: Vec<usize>,
    jacobian: Vec<f64>,
    /// The position in `jacobian` of each entry in the order the evaluation writes them.
    slot: Vec<usize>,
}

impl SparseBlock {
    /// The block whose entries are `entries` `(row, column)` in writing order.
    fn from_entries(rows: usize, columns: usize, entries: &[(usize, usize)]) -> SparseBlock {
        let mut order: Vec<usize> = (0..entries.len()).collect();
        order.sort_unstable_by_key(|&k| (entries[k].1, entries[k].0));
        let mut slot = vec![0; entries.len()];
        let mut column_starts = vec![0usize; columns + 1];
        let mut row_indices = Vec::with_capacity(entries.len());
        for (position, &k) in order.iter().enumerate() {
            slot[k] = position;
            row_indices.push(entries[k].0);
            column_starts[entries[k].1 + 1] += 1;
        }
        for c in 0..columns {
            column_starts[c + 1] += column_starts[c];
        }
        SparseBlock { values: vec![0.0; rows], column_starts, row_indices, jacobian: vec![0.0; entries.len()], slot }
    }

    fn view(&self) -> CscView<'_> {
        CscView {
            rows: self.values.len(),
            columns: self.column_starts.len() - 1,
            column_starts: &self.column_starts,
            row_indices: &self.row_indices,
            values: &self.jacobian,
        }
    }
}

/// Rows per step of each block: the tasks' (cost, equality, inequality) and the transition's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
struct StepRows {
    tasks: [usize; 3],
}

pub struct TimeIndexedProblem {
    kind: TimeIndexedKind,
    core: ProblemCore,
    /// Held at the start: no accepted map reads it (maps that do are refused).
    recent: RecentStates,
    settings: TrajectorySettings,
    schedules: Vec<Schedule>,
    /// The joint bounds repeated at every step.
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// Indexed by `TaskKind as usize`.
    blocks: [SparseBlock; 3],
    /// The task rows the pattern was built for.
    rows: StepRows,
    /// Whether the cost pattern holds task `k`'s rows at step `s` (`[s * tasks + k]`): a cost
    /// task enters it only at the steps that weigh it, so a reach weighted at the final step
    /// alone adds no entries elsewhere (`J^T J` keeps the transition's band there).
    weighted: Vec<bool>,
    /// `sqrt(rho)` of each task cost row at the step being copied.
    row_weights: Vec<f64>,
}

impl TimeIndexedProblem {
    /// A trajectory problem over `robot` in `scene` from `start`: checks the settings, sets
    /// every task's map up, and builds the sparse pattern from one evaluation at the start.
    pub fn new(
        kind: TimeIndexedKind,
        robot: Arc<Robot>,
        scene: Scene,
        tasks: Vec<Task>,
        start: Vec<f64>,
        settings: TrajectorySettings,
    ) -> Result<Self, ProblemError> {
        check_settings(kind, robot.dof(), &settings)?;
        let steps = settings.steps;
        // A trajectory's task may weigh 0 (its schedule gives the steps it counts at).
        if let Some((index, task)) = tasks.iter().enumerate().find(|(_, t)| !(t.rho().is_finite() && t.rho() >= 0.0)) {
            return Err(ProblemError::Weight { task: task.name().into(), index: Some(index), rho: task.rho() });
        }
        let schedules = tasks
            .iter()
            .map(|task| Schedule {
                rho: vec![task.rho(); steps],
                active: vec![true; steps],
                base: None,
                goals: vec![None; steps],
            })
            .collect();
        let tasks = tasks.into_iter().map(|task| task.with_rho(1.0)).collect();
        let allowed = Allowed {
            name: kind.name(),
            bounded: kind != TimeIndexedKind::Unconstrained,
            constraints: kind == TimeIndexedKind::Constrained,
            recent_states: false,
        };
        let recent = RecentStates::at_rest(&start);
        let core = ProblemCore::new(allowed, robot, scene, tasks, start)?;
        let (joint_lower, joint_upper) = core.joint_bounds();
        let mut problem = TimeIndexedProblem {
            kind,
            lower: joint_lower.repeat(steps),
            upper: joint_upper.repeat(steps),
            core,
            recent,
            settings,
            schedules,
            blocks: Default::default(),
            rows: StepRows { tasks: [usize::MAX; 3] },
            weighted: Vec::new(),
            row_weights: Vec::new(),
        };
        let at_rest = problem.hold_start();
        problem.evaluate(&at_rest, true).map_err(|e| ProblemError::Start(e.to_string()))?;
        Ok(problem)
    }

    pub fn kind(&self) -> TimeIndexedKind {
        self.kind
    }
    pub fn steps(&self) -> usize {
        self.settings.steps
    }
    pub fn tau(&self) -> f64 {
        self.settings.tau
    }
    pub fn settings(&self) -> &TrajectorySettings {
        &self.settings
    }
    /// Joints per step.
    pub fn joints(&self) -> usize {
        self.core.kinematics().dof()
    }

    /// A start trajectory: `x_0` held at every step.
    pub fn hold_start(&self) -> Vec<f64> {
        self.core.start().repeat(self.settings.steps)
    }

    /// Where a solve starts: the start held at every step, or the settings' waypoints
    /// resampled at `T` equal arc lengths (`x_t` at `t / T` of the way; `x_T` the last one).
    pub fn initial_trajectory(&self) -> Vec<f64> {
        let Some(path) = self.settings.initial.as_ref().filter(|p| p.len() >= 2) else {
            return self.hold_start();
        };
        let steps = self.settings.steps;
        let lengths: Vec<f64> = path
            .windows(2)
            .map(|w| w[0].iter().zip(&w[1]).map(|(a, b)| (a - b) * (a - b)).sum::<f64>().sqrt())
            .collect();
        let total: f64 = lengths.iter().sum();
        let mut out = Vec::with_capacity(steps * self.joints());
        let (mut segment, mut before) = (0, 0.0);
        for t in 1..=steps {
            let s = total * t as f64 / steps as f64;
            while segment + 1 < lengths.len() && s > before + lengths[segment] {
                before += lengths[segment];
                segment += 1;
            }
            let f = if lengths[segment] > 0.0 { ((s - before) / lengths[segment]).clamp(0.0, 1.0) } else { 1.0 };
            let (a, b) = (&path[segment], &path[segment + 1]);
            out.extend(a.iter().zip(b).map(|(x, y)| x + f * (y - x)));
        }
        out
    }

    /// Sets a task's goal at step `step` (`1..=T`: the step that solves `x_step`), checked
    /// against its map. Steps with no goal of their own take the task's ([`Self::set_goal`]);
    /// without one, the map's goal as it stands (see [`Self::goal_gap`]).
    pub fn set_goal_at(&mut self, name: &str, step: usize, goal: Goal<'_>) -> Result<(), ProblemError> {
        let id = self.core.task_id(name)?;
        let index = self.step_index(name, step)?;
        self.core.stack_mut().set_goal_of(id, goal)?;
        self.schedules[id.index()].goals[index] = Some(StepGoal::from(goal));
        Ok(())
    }

    /// The first task, with its first step, that has goals at some steps but neither a goal of
    /// its own nor one at that step (it would hold whichever goal was set last).
    pub fn goal_gap(&self) -> Option<(&str, usize)> {
        self.core.stack().tasks().iter().zip(&self.schedules).find_map(|(task, schedule)| {
            let some = schedule.goals.iter().any(Option::is_some);
            let gap = schedule.goals.iter().position(Option::is_none);
            match (schedule.base.is_none() && some, gap) {
                (true, Some(index)) => Some((task.name(), index + 1)),
                _ => None,
            }
        })
    }

    /// Sets a cost task's weight at one step; 0 leaves the step out.
    pub fn set_rho_at(&mut self, name: &str, step: usize, rho: f64) -> Result<(), ProblemError> {
        let id = self.core.stack().task_id(name)?;
        let index = self.step_index(name, step)?;
        if !(rho.is_finite() && rho >= 0.0) {
            return Err(ProblemError::Weight { task: name.into(), index: None, rho });
        }
        self.schedules[id.index()].rho[index] = rho;
        Ok(())
    }

    /// Whether a task holds at one step (a constraint's rows are left out where it does not; a
    /// cost task's weight is 0 there).
    pub fn set_active_at(&mut self, name: &str, step: usize, active: bool) -> Result<(), ProblemError> {
        let id = self.core.stack().task_id(name)?;
        let index = self.step_index(name, step)?;
        self.schedules[id.index()].active[index] = active;
        Ok(())
    }

    /// A task's weight at step `step` (`1..=T`; 0 where it is inactive).
    pub fn rho_at(&self, id: TaskId, step: usize) -> f64 {
        let schedule = &self.schedules[id.index()];
        let index = step - 1;
        if schedule.active[index] { schedule.rho[index] } else { 0.0 }
    }

    /// The schedule index of step `step` (`1..=T`).
    fn step_index(&self, name: &str, step: usize) -> Result<usize, ProblemError> {
        if step == 0 || step > self.settings.steps {
            return Err(ProblemError::Step { task: name.into(), step, steps: self.settings.steps });
        }
        Ok(step - 1)
    }

    /// Step `t`'s state in a trajectory (`t = 0` the start `x_0`, `1..=T` the solved ones).
    pub fn state<'a>(&'a self, trajectory: &'a [f64], t: usize) -> &'a [f64] {
        let n = self.joints();
        if t == 0 { self.core.start() } else { &trajectory[(t - 1) * n..t * n] }
    }

    /// Whether step `s` weighs cost task `task` (active, `rho > 0`): its rows enter the cost
    /// pattern there, and `copy_task_rows` writes their Jacobian entries.
    fn weighs(&self, task: usize, s: usize) -> bool {
        let schedule = &self.schedules[task];
        schedule.active[s] && schedule.rho[s] > 0.0
    }

    /// Whether the cost pattern was built for the schedules as they are (they change between
    /// solves: `set_rho_at`, `set_active_at`).
    fn pattern_is_current(&self) -> bool {
        let tasks = self.schedules.len();
        self.weighted.len() == tasks * self.settings.steps
            && (0..self.settings.steps).all(|s| (0..tasks).all(|k| self.weighted[s * tasks + k] == self.weighs(k, s)))
    }

    /// Builds the three blocks' patterns for `rows` task rows per step.
    fn build_pattern(&mut self, rows: StepRows) -> Result<(), EvaluationError> {
        let (n, steps) = (self.joints(), self.settings.steps);
        let columns = n * steps;
        let [cost_rows, equality_rows, inequality_rows] = rows.tasks;
        let tasks = self.schedules.len();
        self.weighted =
            (0..steps).flat_map(|s| (0..tasks).map(move |k| (s, k))).map(|(s, k)| self.weighs(k, s)).collect();
        // The cost rows' task, in the stack's order.
        let cost_row_task: Vec<usize> =
            (self.core.stack().tasks().iter().zip(self.core.stack().task_rows()).enumerate())
                .filter(|(_, (task, _))| task.kind() == TaskKind::Cost)
                .flat_map(|(k, (_, &m))| std::iter::repeat_n(k, m))
                .collect();
        // How many entries the pattern will hold, before any is allocated.
        let mut count = 0usize;
        for s in 0..steps {
            let weighted_cost_rows = cost_row_task.iter().filter(|&&k| self.weighted[s * tasks + k]).count();
            count = count.saturating_add(n * (weighted_cost_rows + equality_rows + inequality_rows));
            for_each_row(&self.settings, n, s, |row| count += row.entries(n).count());
            if count > MAX_SPARSE_ENTRIES {
                return Err(EvaluationError::SparseTooLarge { steps });
            }
        }
        let mut entries: [Vec<(usize, usize)>; 3] = Default::default();
        let mut totals = [0usize; 3];
        for s in 0..steps {
            let column = |j: usize, step: usize| step * n + j;
            // Task rows: dense in this step's columns (a cost row only where the step weighs
            // its task), written column by column.
            for (block, &m) in [cost_rows, equality_rows, inequality_rows].iter().enumerate() {
                let in_pattern =
                    |i: usize| block != TaskKind::Cost as usize || self.weighted[s * tasks + cost_row_task[i]];
                for_each_task_entry(n, m, in_pattern, |i, j| entries[block].push((totals[block] + i, column(j, s))));
                totals[block] += m;
            }
            // The transition rows, as their families declare them.
            let added = for_each_row(&self.settings, n, s, |row| {
                let b = row.block as usize;
                entries[b].extend(row.entries(n).map(|(column, _)| (totals[b] + row.row, column)));
            });
            totals[TaskKind::Cost as usize] += added.0;
            totals[TaskKind::Inequality as usize] += added.1;
        }
        for (block, list) in entries.iter().enumerate() {
            self.blocks[block] = SparseBlock::from_entries(totals[block], columns, list);
        }
        self.rows = rows;
        self.row_weights = vec![0.0; cost_rows];
        Ok(())
    }

    /// Writes step `s`'s task rows (the stack just evaluated at `x_s`) into the blocks at
    /// `offsets` and `cursors`, weighted by the step's schedule.
    fn copy_task_rows(
        &mut self,
        s: usize,
        offsets: &mut [usize; 3],
        cursors: &mut [usize; 3],
        jacobians: bool,
        costs_only: bool,
    ) {
        let n = self.joints();
        // sqrt(rho) of every cost row at this step (0 where its task is inactive).
        let mut row = 0;
        for ((task, &m), schedule) in
            self.core.stack().tasks().iter().zip(self.core.stack().task_rows()).zip(&self.schedules)
        {
            if task.kind() == TaskKind::Cost {
                let weight = if schedule.active[s] { schedule.rho[s].sqrt() } else { 0.0 };
                self.row_weights[row..row + m].fill(weight);
                row += m;
            }
        }
        let kinds: &[TaskKind] =
            if costs_only { &[TaskKind::Cost] } else { &[TaskKind::Cost, TaskKind::Equality, TaskKind::Inequality] };
        for &kind in kinds {
            let b = kind as usize;
            let m = self.rows.tasks[b];
            let values = self.core.stack().values(kind);
            let block = &mut self.blocks[b];
            let out = &mut block.values[offsets[b]..offsets[b] + m];
            out.copy_from_slice(values);
            if kind == TaskKind::Cost {
                out.iter_mut().zip(&self.row_weights).for_each(|(v, w)| *v *= w);
            } else {
                self.mask_inactive(kind, s, b, offsets[b]);
            }
            if jacobians {
                let block = &mut self.blocks[b];
                let jacobian = self.core.stack().jacobian(kind);
                let row_weights = &self.row_weights;
                // A cost row has entries only where the step weighs it (`weighs`: sqrt(rho) > 0
                // exactly when rho > 0, the pattern's filter).
                let weight = |i: usize| if kind == TaskKind::Cost { row_weights[i] } else { 1.0 };
                for_each_task_entry(
                    n,
                    m,
                    |i| weight(i) != 0.0,
                    |i, j| {
                        block.jacobian[block.slot[cursors[b]]] = weight(i) * jacobian[(i, j)];
                        cursors[b] += 1;
                    },
                );
                if kind != TaskKind::Cost {
                    self.mask_inactive_jacobian(kind, s, b, cursors[b] - n * m);
                }
            }
            offsets[b] += m;
        }
    }

    /// Rows of constraint tasks inactive at step `s`: `0 = 0`, `-1 <= 0`.
    fn mask_inactive(&mut self, kind: TaskKind, s: usize, b: usize, offset: usize) {
        let mut row = offset;
        let idle = if kind == TaskKind::Equality { 0.0 } else { -1.0 };
        for ((task, &m), schedule) in
            self.core.stack().tasks().iter().zip(self.core.stack().task_rows()).zip(&self.schedules)
        {
            if task.kind() == kind {
                if !schedule.active[s] {
                    self.blocks[b].values[row..row + m].fill(idle);
                }
                row += m;
            }
        }
    }

    /// Zeroes the Jacobian entries of the constraint rows inactive at step `s` (written from
    /// `first`, column by column, `m` rows each).
    fn mask_inactive_jacobian(&mut self, kind: TaskKind, s: usize, b: usize, first: usize) {
        let (n, m) = (self.joints(), self.rows.tasks[b]);
        let mut row = 0;
        for ((task, &rows), schedule) in
            self.core.stack().tasks().iter().zip(self.core.stack().task_rows()).zip(&self.schedules)
        {
            if task.kind() == kind {
                if !schedule.active[s] {
                    let block = &mut self.blocks[b];
                    for j in 0..n {
                        for i in row..row + rows {
                            block.jacobian[block.slot[first + j * m + i]] = 0.0;
                        }
                    }
                }
                row += rows;
            }
        }
    }

    /// Writes step `s`'s transition rows (velocity, acceleration, velocity limits: the
    /// inequality rows not when `costs_only`), in the order [`for_each_row`] lists them.
    fn copy_transition_rows(
        &mut self,
        x: &[f64],
        s: usize,
        offsets: &mut [usize; 3],
        cursors: &mut [usize; 3],
        (jacobians, costs_only): (bool, bool),
    ) {
        let n = self.joints();
        let start = self.core.start();
        let state = |t: usize| -> &[f64] { if t == 0 { start } else { &x[(t - 1) * n..t * n] } };
        let blocks = &mut self.blocks;
        let added = for_each_row(&self.settings, n, s, |row| {
            let b = row.block as usize;
            if costs_only && row.block != TaskKind::Cost {
                return;
            }
            let block = &mut blocks[b];
            block.values[offsets[b] + row.row] = row.value(state);
            if jacobians {
                for (_, value) in row.entries(n) {
                    block.jacobian[block.slot[cursors[b]]] = value;
                    cursors[b] += 1;
                }
            }
        });
        offsets[TaskKind::Cost as usize] += added.0;
        if !costs_only {
            offsets[TaskKind::Inequality as usize] += added.1;
        }
    }

    /// The trajectory's largest step-to-step joint speed (rad/s), from the start.
    pub fn peak_speed(&self, trajectory: &[f64]) -> f64 {
        let n = self.joints();
        (1..=self.settings.steps)
            .flat_map(|t| {
                let (a, b) = (self.state(trajectory, t - 1), self.state(trajectory, t));
                (0..n).map(move |j| (b[j] - a[j]).abs())
            })
            .fold(0.0, f64::max)
            / self.settings.tau
    }

    /// The largest task inequality value (the collision rows, say: positive where they are
    /// violated) over the trajectory sampled `per_step` times per step, linearly between the
    /// steps from the start, each sample with the goals and active tasks of the step it leads
    /// to: a constraint check finer than the steps. `-inf` without inequality tasks.
    pub fn worst_between_steps(&mut self, trajectory: &[f64], per_step: usize) -> Result<f64, EvaluationError> {
        let n = self.joints();
        let mut state = vec![0.0; n];
        let mut worst = f64::NEG_INFINITY;
        for t in 1..=self.settings.steps {
            self.apply_step_goals(t - 1);
            for k in 1..=per_step {
                let f = k as f64 / per_step as f64;
                let (a, b) = (self.state(trajectory, t - 1), self.state(trajectory, t));
                for j in 0..n {
                    state[j] = a[j] + f * (b[j] - a[j]);
                }
                self.core.kinematics_mut().update(&state)?;
                let (kinematics, scene, stack) = self.core.parts();
                let ctx = EvalContext { x: &state, kinematics, scene, recent: &self.recent, dt: self.settings.tau };
                stack.evaluate(&ctx, false)?;
                let values = self.core.stack().values(TaskKind::Inequality);
                let mut row = 0;
                for ((task, &m), schedule) in
                    self.core.stack().tasks().iter().zip(self.core.stack().task_rows()).zip(&self.schedules)
                {
                    if task.kind() == TaskKind::Inequality {
                        if schedule.active[t - 1] {
                            worst = values[row..row + m].iter().fold(worst, |w, &v| w.max(v));
                        }
                        row += m;
                    }
                }
            }
        }
        Ok(worst)
    }

    /// Gives every task its goal at schedule index `s` (step `s + 1`).
    fn apply_step_goals(&mut self, s: usize) {
        for (index, schedule) in self.schedules.iter().enumerate() {
            if let Some(goal) = schedule.goals[s].as_ref().or(schedule.base.as_ref()) {
                // Checked when it was set.
                let _ = self.core.stack_mut().set_goal_of(TaskId::from_index(index), goal.as_goal());
            }
        }
    }

    /// Dense copies of the three Jacobians (tests, the Jacobian suite): `rows x T n`.
    pub fn jacobians_as_dense(&self) -> [DMatrix<f64>; 3] {
        self.blocks.each_ref().map(|block| {
            let view = block.view();
            DMatrix::from_fn(view.rows, view.columns, |r, c| view.get(r, c))
        })
    }
}

impl TimeIndexedProblem {
    /// Evaluates every step's rows; the constraint blocks are skipped when `costs_only`.
    fn evaluate_blocks(&mut self, x: &[f64], jacobians: bool, costs_only: bool) -> Result<(), EvaluationError> {
        let (n, steps) = (self.joints(), self.settings.steps);
        if x.len() != n * steps {
            return Err(EvaluationError::State(oxotica_core::KinematicsError::StateLength {
                expected: n * steps,
                got: x.len(),
                names: format!("{steps} steps of {n} joints"),
            }));
        }
        if !self.pattern_is_current() {
            self.rows = StepRows { tasks: [usize::MAX; 3] }; // rebuilt at the first step
        }
        let mut offsets = [0usize; 3];
        let mut cursors = [0usize; 3];
        for s in 0..steps {
            self.apply_step_goals(s);
            let state = &x[s * n..(s + 1) * n];
            // A cost task this step does not weigh is zeroed, not evaluated; a step with no map
            // to evaluate skips its kinematics too (a reach weighted at the final step alone).
            let schedules = &self.schedules;
            let pass = |task: usize, kind: TaskKind| {
                let schedule = &schedules[task];
                match kind {
                    TaskKind::Cost if !(schedule.active[s] && schedule.rho[s] > 0.0) => TaskPass::Zero,
                    TaskKind::Cost => TaskPass::Evaluate,
                    // Inactive constraint rows are masked after the copy.
                    _ if costs_only || !schedule.active[s] => TaskPass::Keep,
                    _ => TaskPass::Evaluate,
                }
            };
            let evaluated =
                self.core.stack().tasks().iter().enumerate().any(|(i, t)| pass(i, t.kind()) == TaskPass::Evaluate);
            if evaluated || state.iter().any(|v| !v.is_finite()) {
                let kinematics = self.core.kinematics_mut();
                kinematics.update(state)?; // (it names a non-finite joint)
                if jacobians {
                    kinematics.update_jacobians();
                }
            }
            let (kinematics, scene, stack) = self.core.parts();
            let ctx = EvalContext { x: state, kinematics, scene, recent: &self.recent, dt: self.settings.tau };
            stack.evaluate_where(&ctx, jacobians, pass).map_err(|e| match e {
                EvaluationError::NonFinite { task, map, row } => {
                    EvaluationError::NonFinite { task: format!("{task}' at step {}", s + 1), map, row }
                }
                other => other,
            })?;
            let rows = StepRows {
                tasks: [TaskKind::Cost, TaskKind::Equality, TaskKind::Inequality]
                    .map(|k| self.core.stack().values(k).len()),
            };
            if rows != self.rows {
                if s > 0 {
                    // A map's row count changed within one trajectory: rebuild and start over.
                    self.build_pattern(rows)?;
                    return self.evaluate_blocks(x, jacobians, costs_only);
                }
                self.build_pattern(rows)?;
            }
            self.copy_task_rows(s, &mut offsets, &mut cursors, jacobians, costs_only);
            self.copy_transition_rows(x, s, &mut offsets, &mut cursors, (jacobians, costs_only));
        }
        Ok(())
    }
}

/// A step's task rows of one block (`m` rows, dense in the step's `n` columns where
/// `in_pattern(row)`), in the order the pattern lists them and the evaluation writes them:
/// column by column.
fn for_each_task_entry(n: usize, m: usize, in_pattern: impl Fn(usize) -> bool, mut visit: impl FnMut(usize, usize)) {
    for j in 0..n {
        for i in (0..m).filter(|&i| in_pattern(i)) {
            visit(i, j);
        }
    }
}

/// The shortest time step a trajectory may take, seconds.
pub const MIN_TAU: f64 = 1e-6;

/// Checks the trajectory settings against the type and the robot's `n` joints.
fn check_settings(kind: TimeIndexedKind, n: usize, s: &TrajectorySettings) -> Result<(), ProblemError> {
    let bad = |key: &str, why: String| Err(ProblemError::Trajectory { key: key.into(), why });
    if s.steps == 0 {
        return bad("steps", "must be at least 1".into());
    }
    if !(s.tau.is_finite() && s.tau > 0.0) {
        return bad("tau", format!("must be a positive time step in seconds, got {}", s.tau));
    }
    // The acceleration cost divides by tau^4: below a microsecond it overflows long before
    // any robot needs such a step.
    if s.tau < MIN_TAU {
        return bad("tau", format!("{} s: at least {MIN_TAU} s", s.tau));
    }
    for (key, weights) in [("transition_weight", &s.velocity_weight), ("acceleration_weight", &s.acceleration_weight)] {
        if weights.len() != n {
            return bad(key, format!("{} weights for {n} joints", weights.len()));
        }
        if let Some(w) = weights.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
            return bad(key, format!("weights must be finite and >= 0, got {w}"));
        }
    }
    if let Some(path) = &s.initial {
        if let Some(w) = path.iter().find(|w| w.len() != n) {
            return bad("initial", format!("a waypoint of {} values for {n} joints", w.len()));
        }
        if let Some(v) = path.iter().flatten().find(|v| !v.is_finite()) {
            return bad("initial", format!("waypoints must be finite, got {v}"));
        }
    }
    if let Some(limits) = &s.velocity_limits {
        if kind != TimeIndexedKind::Constrained {
            return bad(
                "velocity_limits",
                format!("are linear rows: {} takes none; use ConstrainedTimeIndexed", kind.name()),
            );
        }
        if limits.len() != n {
            return bad("velocity_limits", format!("{} limits for {n} joints", limits.len()));
        }
        // +inf leaves a joint unlimited (a URDF joint without `<limit velocity>`).
        if let Some(v) = limits.iter().find(|v| v.is_nan() || **v <= 0.0) {
            return bad("velocity_limits", format!("must be positive (or .inf for none), got {v}"));
        }
    }
    Ok(())
}

impl TaskProblem for TimeIndexedProblem {
    fn core(&self) -> &ProblemCore {
        &self.core
    }
    fn core_mut(&mut self) -> &mut ProblemCore {
        &mut self.core
    }
    /// Sets a task's goal at every step (the steps' own goals are dropped).
    fn set_goal_of(&mut self, id: TaskId, goal: Goal<'_>) -> Result<(), ProblemError> {
        self.core.stack_mut().set_goal_of(id, goal)?;
        let schedule = &mut self.schedules[id.index()];
        schedule.base = Some(StepGoal::from(goal));
        schedule.goals.fill(None);
        Ok(())
    }
    /// Sets a cost task's weight at every step.
    fn set_rho(&mut self, name: &str, rho: f64) -> Result<(), ProblemError> {
        for step in 1..=self.settings.steps {
            self.set_rho_at(name, step, rho)?;
        }
        Ok(())
    }
}

impl Problem for TimeIndexedProblem {
    fn dof(&self) -> usize {
        self.joints() * self.settings.steps
    }

    fn bounds(&self) -> (&[f64], &[f64]) {
        (&self.lower, &self.upper)
    }

    fn evaluate(&mut self, x: &[f64], jacobians: bool) -> Result<(), EvaluationError> {
        self.evaluate_blocks(x, jacobians, false)
    }

    fn evaluate_costs(&mut self, x: &[f64], jacobians: bool) -> Result<(), EvaluationError> {
        self.evaluate_blocks(x, jacobians, true)
    }

    fn cost_residual(&self) -> &[f64] {
        &self.blocks[TaskKind::Cost as usize].values
    }
    fn equality(&self) -> &[f64] {
        &self.blocks[TaskKind::Equality as usize].values
    }
    fn inequality(&self) -> &[f64] {
        &self.blocks[TaskKind::Inequality as usize].values
    }
    fn jacobians(&self) -> Jacobians<'_> {
        let [cost, equality, inequality] = self.blocks.each_ref().map(SparseBlock::view);
        Jacobians::Sparse(SparseJacobians { cost, equality, inequality })
    }
    fn constraint_blocks(&self) -> (bool, bool) {
        (
            self.core.stack().has(TaskKind::Equality),
            self.core.stack().has(TaskKind::Inequality) || self.settings.limited_joints() > 0,
        )
    }
}
