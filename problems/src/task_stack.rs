//! The task stack every problem type shares: named tasks, each a map in one block (cost,
//! equality, inequality) with its weight, and the stacked rows and Jacobians of the three blocks.
//!
//! A cost task contributes `sqrt(rho) phi` to the residual `r` (so the cost is
//! `|r|^2 = sum_i rho_i |phi_i|^2`) and `sqrt(rho) J` to `dr/dx`; constraint tasks contribute
//! `phi` and `J` unweighted. Each block's rows follow the task order. The buffers are allocated
//! once and resized only when a map's dimension changes (AvoidLookAtSphere as the history grows).

use nalgebra::DMatrix;
use oxotica_core::{EvalContext, Goal, GoalError, Kinematics, Scene, TaskMap, TaskMapError};
use oxotica_solvers::{EvaluationError, MAX_DENSE_ENTRIES};

/// Which block of a problem a task belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TaskKind {
    Cost,
    Equality,
    Inequality,
}

impl TaskKind {
    pub fn label(self) -> &'static str {
        match self {
            TaskKind::Cost => "cost",
            TaskKind::Equality => "equality",
            TaskKind::Inequality => "inequality",
        }
    }
}

/// What one evaluation pass does with a task (see [`TaskStack::evaluate_where`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TaskPass {
    Evaluate,
    /// Rows and Jacobian rows set to 0 without evaluating the map (a weight of 0).
    Zero,
    /// Rows left as the last pass left them (a block the caller does not read).
    Keep,
}

/// One task: a map in one block, with its weight.
pub struct Task {
    name: String,
    map_name: String,
    kind: TaskKind,
    rho: f64,
    map: Box<dyn TaskMap>,
}

impl Task {
    /// A task named `name` of the map registered as `map_name`; `rho` weighs cost tasks.
    pub fn new(name: &str, map_name: &str, kind: TaskKind, rho: f64, map: Box<dyn TaskMap>) -> Self {
        Task { name: name.into(), map_name: map_name.into(), kind, rho, map }
    }
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The registered map name.
    pub fn map_name(&self) -> &str {
        &self.map_name
    }
    pub fn kind(&self) -> TaskKind {
        self.kind
    }
    /// Weight (cost tasks only).
    pub fn rho(&self) -> f64 {
        self.rho
    }
    /// The map, for what it declares of itself ([`TaskMap::reads_recent_states`]).
    pub fn map(&self) -> &dyn TaskMap {
        &*self.map
    }
    /// The same task with another weight (a time-indexed problem keeps its weights per step
    /// and gives the stack 1).
    pub fn with_rho(mut self, rho: f64) -> Self {
        self.rho = rho;
        self
    }
}

/// Handle of a task, for allocation-free goal setting in a loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TaskId(usize);

impl TaskId {
    /// The task's position in the stack (file order: cost, equality, inequality).
    pub fn index(self) -> usize {
        self.0
    }
    pub(crate) fn from_index(index: usize) -> Self {
        TaskId(index)
    }
}

#[derive(Debug, thiserror::Error)]
pub enum ProblemError {
    #[error("no task named '{name}'; tasks: {valid}")]
    UnknownTask { name: String, valid: String },
    #[error("task name '{name}' is used twice; give each task its own name")]
    DuplicateTask { name: String, index: usize },
    #[error("task '{task}': {source}")]
    Goal {
        task: String,
        #[source]
        source: GoalError,
    },
    #[error("task '{task}': the weight must be positive and finite, got {rho}")]
    Weight { task: String, index: Option<usize>, rho: f64 },
    /// A map could not be set up against the robot and scene (an unknown frame or object).
    #[error("task '{task}': {source}")]
    Setup {
        task: String,
        index: usize,
        #[source]
        source: TaskMapError,
    },
    #[error("the start state: {0}")]
    Start(String),
    /// A map that reads the policy loop's last solutions, in a problem type that has none.
    #[error(
        "task '{task}': {map} reads the policy loop's last solutions, which a {kind} problem does not have; \
         smooth a trajectory with the problem's transition_weight and acceleration_weight costs"
    )]
    RecentStates { task: String, map: String, index: usize, kind: &'static str },
    #[error("{kind} takes no constraints; use type EndPose")]
    Constraints { kind: &'static str },
    #[error("no tasks: give at least one cost, equality or inequality task")]
    NoTasks,
    #[error("task '{task}': there is no step {step}; the trajectory's steps are 1 to {steps}")]
    Step { task: String, step: usize, steps: usize },
    /// A bad trajectory setting (`steps`, `tau`, the transition weights, velocity limits).
    #[error("{key}: {why}")]
    Trajectory { key: String, why: String },
}

/// Stacked rows of one block and their Jacobian.
struct Block {
    values: Vec<f64>,
    jacobian: DMatrix<f64>,
}

impl Block {
    fn empty(n: usize) -> Self {
        Block { values: Vec::new(), jacobian: DMatrix::zeros(0, n) }
    }
}

pub struct TaskStack {
    tasks: Vec<Task>,
    /// Rows of each task at the last evaluation.
    rows: Vec<usize>,
    /// Indexed by `TaskKind as usize`.
    blocks: [Block; 3],
}

impl TaskStack {
    /// Checks the names (unique) and weights (positive) and sets every map up against the
    /// kinematics (registering its frames) and the scene. Errors carry the task's index.
    pub fn new(tasks: Vec<Task>, kinematics: &mut Kinematics, scene: &Scene) -> Result<Self, ProblemError> {
        if tasks.is_empty() {
            return Err(ProblemError::NoTasks);
        }
        let mut tasks = tasks;
        for index in 0..tasks.len() {
            let name = tasks[index].name.clone();
            if tasks[..index].iter().any(|t| t.name == name) {
                return Err(ProblemError::DuplicateTask { name, index });
            }
            let rho = tasks[index].rho;
            if !(rho.is_finite() && rho > 0.0) {
                return Err(ProblemError::Weight { task: name, index: Some(index), rho });
            }
            tasks[index].map.setup(kinematics, scene).map_err(|source| ProblemError::Setup {
                task: name,
                index,
                source,
            })?;
        }
        let n = kinematics.dof();
        Ok(TaskStack { rows: vec![0; tasks.len()], tasks, blocks: [Block::empty(n), Block::empty(n), Block::empty(n)] })
    }

    pub fn tasks(&self) -> &[Task] {
        &self.tasks
    }

    /// Rows of each task at the last evaluation.
    pub fn task_rows(&self) -> &[usize] {
        &self.rows
    }

    /// Whether any task is in the block (known before the first evaluation).
    pub fn has(&self, kind: TaskKind) -> bool {
        self.tasks.iter().any(|t| t.kind == kind)
    }

    pub fn task_id(&self, name: &str) -> Result<TaskId, ProblemError> {
        self.tasks.iter().position(|t| t.name == name).map(TaskId).ok_or_else(|| ProblemError::UnknownTask {
            name: name.into(),
            valid: self.tasks.iter().map(|t| t.name.as_str()).collect::<Vec<_>>().join(", "),
        })
    }

    /// Sets a task's goal (allocation-free with a [`TaskId`]).
    pub fn set_goal_of(&mut self, id: TaskId, goal: Goal<'_>) -> Result<(), ProblemError> {
        let task = &mut self.tasks[id.0];
        task.map.set_goal(goal).map_err(|source| ProblemError::Goal { task: task.name.clone(), source })
    }

    pub fn set_goal(&mut self, name: &str, goal: Goal<'_>) -> Result<(), ProblemError> {
        let id = self.task_id(name)?;
        self.set_goal_of(id, goal)
    }

    /// Changes a cost task's weight.
    pub fn set_rho(&mut self, name: &str, rho: f64) -> Result<(), ProblemError> {
        let id = self.task_id(name)?;
        if !(rho.is_finite() && rho > 0.0) {
            return Err(ProblemError::Weight { task: name.into(), index: None, rho });
        }
        self.tasks[id.0].rho = rho;
        Ok(())
    }

    /// Evaluates every task in `ctx` (kinematics already updated, with Jacobians when
    /// `jacobians`) and stacks the blocks; fails naming the task that gave a non-finite value.
    pub fn evaluate(&mut self, ctx: &EvalContext, jacobians: bool) -> Result<(), EvaluationError> {
        self.evaluate_blocks(ctx, jacobians, false)
    }

    /// [`Self::evaluate`], of the cost tasks alone when `costs_only` (the constraint blocks keep
    /// their last values: for a solver that reads only the costs).
    pub fn evaluate_blocks(
        &mut self,
        ctx: &EvalContext,
        jacobians: bool,
        costs_only: bool,
    ) -> Result<(), EvaluationError> {
        self.evaluate_where(ctx, jacobians, |_, kind| {
            if costs_only && kind != TaskKind::Cost { TaskPass::Keep } else { TaskPass::Evaluate }
        })
    }

    /// Evaluates the tasks `pass(task index, kind)` asks for and stacks the blocks; the others'
    /// rows are zeroed or keep their last values. (A trajectory skips the maps a step does not
    /// weigh.)
    pub fn evaluate_where(
        &mut self,
        ctx: &EvalContext,
        jacobians: bool,
        pass: impl Fn(usize, TaskKind) -> TaskPass,
    ) -> Result<(), EvaluationError> {
        let n = ctx.x.len();
        // Size the blocks for this context (they only reallocate when a dimension changes).
        let mut totals = [0usize; 3];
        for (task, rows) in self.tasks.iter().zip(self.rows.iter_mut()) {
            *rows = task.map.dim(ctx);
            totals[task.kind as usize] += *rows;
        }
        let rows: usize = totals.iter().sum();
        if rows.saturating_mul(n) > MAX_DENSE_ENTRIES {
            return Err(EvaluationError::TooLarge { rows, dof: n });
        }
        for (block, &total) in self.blocks.iter_mut().zip(&totals) {
            if block.values.len() != total {
                block.values.resize(total, 0.0);
                block.jacobian = DMatrix::zeros(total, n);
            }
        }
        let mut offsets = [0usize; 3];
        for (index, (task, &m)) in self.tasks.iter_mut().zip(&self.rows).enumerate() {
            let block = &mut self.blocks[task.kind as usize];
            let offset = &mut offsets[task.kind as usize];
            let values = &mut block.values[*offset..*offset + m];
            match pass(index, task.kind) {
                TaskPass::Keep => {}
                TaskPass::Zero => {
                    values.fill(0.0);
                    if jacobians {
                        block.jacobian.rows_mut(*offset, m).fill(0.0);
                    }
                }
                TaskPass::Evaluate => {
                    if jacobians {
                        let mut j = block.jacobian.rows_mut(*offset, m);
                        task.map.update(ctx, values, Some(j.as_view_mut()));
                        if task.kind == TaskKind::Cost {
                            j *= task.rho.sqrt();
                        }
                    } else {
                        task.map.update(ctx, values, None);
                    }
                    if task.kind == TaskKind::Cost {
                        let w = task.rho.sqrt();
                        values.iter_mut().for_each(|v| *v *= w);
                    }
                    if let Some(row) = values.iter().position(|v| !v.is_finite()) {
                        return Err(EvaluationError::NonFinite {
                            task: task.name.clone(),
                            map: task.map_name.clone(),
                            row,
                        });
                    }
                }
            }
            *offset += m;
        }
        Ok(())
    }

    /// Adds `sum_k weights[k] G_k` over the rows of `kind`'s block (`weights` one per row, in
    /// the block's order) to `hessian`, from every map that models its curvature
    /// ([`TaskMap::add_curvature`]); `ctx` the last evaluation's, with Jacobians. Whether any did.
    pub fn add_curvature(
        &mut self,
        ctx: &EvalContext,
        kind: TaskKind,
        weights: &[f64],
        hessian: &mut DMatrix<f64>,
    ) -> bool {
        let mut offset = 0;
        let mut any = false;
        for (task, &m) in self.tasks.iter_mut().zip(&self.rows) {
            if task.kind != kind {
                continue;
            }
            let rows = &weights[offset..offset + m];
            if rows.iter().any(|&w| w != 0.0) {
                any |= task.map.add_curvature(ctx, rows, hessian);
            }
            offset += m;
        }
        any
    }

    /// The stacked values of a block at the last evaluation (cost rows weighted by `sqrt(rho)`).
    pub fn values(&self, kind: TaskKind) -> &[f64] {
        &self.blocks[kind as usize].values
    }

    /// The stacked Jacobian of a block, `rows x dof`.
    pub fn jacobian(&self, kind: TaskKind) -> &DMatrix<f64> {
        &self.blocks[kind as usize].jacobian
    }
}
