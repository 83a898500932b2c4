//! End-pose problems, as EXOTica has them: find one state `x` minimising
//! `sum_i rho_i ||phi_i(x)||^2` (UnconstrainedEndPose), within the joint limits
//! (BoundedEndPose), and subject to `phi_eq(x) = 0`, `phi_in(x) <= 0` (EndPose).
//!
//! Goals and weights of named tasks change between solves without rebuilding anything. The
//! stacked residual, constraint rows and Jacobians are allocated once and resized only when a
//! map's dimension changes (AvoidLookAtSphere as the history grows).

use nalgebra::DMatrix;
use oxotica_core::{EnvironmentHistory, EvalContext, Goal, GoalError, Kinematics, RecentStates, Scene, TaskMap};
use oxotica_solvers::{EvaluationError, Problem};

pub use crate::config::ProblemType;

/// Which block of the problem a task belongs to.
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

/// One task: a map in one block, with its weight.
pub struct Task {
    pub name: String,
    /// The registered map name.
    pub map_name: String,
    pub kind: TaskKind,
    /// Weight (cost terms only).
    pub rho: f64,
    pub map: Box<dyn TaskMap>,
}

/// Handle of a task, for allocation-free goal setting in a loop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TaskId(usize);

#[derive(Debug, thiserror::Error)]
pub enum ProblemError {
    #[error("no task named '{name}'; tasks: {valid}")]
    UnknownTask { name: String, valid: String },
    #[error("task '{task}': {source}")]
    Goal {
        task: String,
        #[source]
        source: GoalError,
    },
    #[error("task '{task}': the weight must be positive and finite, got {rho}")]
    Weight { task: String, rho: f64 },
}

/// Stacked rows of one block and their Jacobian.
#[derive(Default)]
struct Block {
    values: Vec<f64>,
    jacobian: DMatrix<f64>,
}

pub struct EndPoseProblem {
    kind: ProblemType,
    kinematics: Kinematics,
    scene: Scene,
    history: EnvironmentHistory,
    recent: RecentStates,
    dt: f64,
    tasks: Vec<Task>,
    /// Rows of each task at the last evaluation.
    rows: Vec<usize>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    start: Vec<f64>,
    cost: Block,
    equality: Block,
    inequality: Block,
}

impl EndPoseProblem {
    /// A problem over `kinematics` (its robot) whose tasks are already set up against it.
    pub fn new(
        kind: ProblemType,
        kinematics: Kinematics,
        scene: Scene,
        tasks: Vec<Task>,
        start: Vec<f64>,
        dt: f64,
    ) -> Self {
        let robot = kinematics.robot().clone();
        let n = robot.dof();
        let (lower, upper) = match kind {
            ProblemType::UnconstrainedEndPose => (vec![f64::NEG_INFINITY; n], vec![f64::INFINITY; n]),
            ProblemType::BoundedEndPose | ProblemType::EndPose => robot.position_limits(),
        };
        let recent = RecentStates::at_rest(&start);
        let empty = || Block { values: Vec::new(), jacobian: DMatrix::zeros(0, n) };
        EndPoseProblem {
            kind,
            kinematics,
            scene,
            history: EnvironmentHistory::with_delay(0),
            recent,
            dt,
            rows: vec![0; tasks.len()],
            tasks,
            lower,
            upper,
            start,
            cost: empty(),
            equality: empty(),
            inequality: empty(),
        }
    }

    pub fn kind(&self) -> ProblemType {
        self.kind
    }
    pub fn tasks(&self) -> &[Task] {
        &self.tasks
    }
    pub fn kinematics(&self) -> &Kinematics {
        &self.kinematics
    }
    /// For registering more frames (a task space's) after composition.
    pub fn kinematics_mut(&mut self) -> &mut Kinematics {
        &mut self.kinematics
    }
    /// Starts an empty environment history whose points become visible `delay` cycles late.
    pub fn set_history_delay(&mut self, delay: usize) {
        self.history = EnvironmentHistory::with_delay(delay);
    }
    pub fn scene(&self) -> &Scene {
        &self.scene
    }
    pub fn scene_mut(&mut self) -> &mut Scene {
        &mut self.scene
    }
    pub fn history_mut(&mut self) -> &mut EnvironmentHistory {
        &mut self.history
    }
    pub fn history(&self) -> &EnvironmentHistory {
        &self.history
    }
    /// The last solutions, read by MotionSmooth; the policy loop pushes each new one.
    pub fn recent_mut(&mut self) -> &mut RecentStates {
        &mut self.recent
    }
    pub fn start(&self) -> &[f64] {
        &self.start
    }

    /// Rows of each task at the last evaluation.
    pub fn task_rows(&self) -> &[usize] {
        &self.rows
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

    /// Changes a cost term's weight.
    pub fn set_rho(&mut self, name: &str, rho: f64) -> Result<(), ProblemError> {
        let id = self.task_id(name)?;
        if !(rho.is_finite() && rho > 0.0) {
            return Err(ProblemError::Weight { task: name.into(), rho });
        }
        self.tasks[id.0].rho = rho;
        Ok(())
    }
}

impl Problem for EndPoseProblem {
    fn dof(&self) -> usize {
        self.kinematics.dof()
    }

    fn bounds(&self) -> (&[f64], &[f64]) {
        (&self.lower, &self.upper)
    }

    fn evaluate(&mut self, x: &[f64], jacobians: bool) -> Result<(), EvaluationError> {
        self.kinematics.update(x).map_err(|e| EvaluationError(e.to_string()))?;
        if jacobians {
            self.kinematics.update_jacobians();
        }
        let n = x.len();
        let ctx = EvalContext {
            x,
            kinematics: &self.kinematics,
            scene: &self.scene,
            history: self.history.points(),
            recent: &self.recent,
            dt: self.dt,
        };
        // Size the blocks for this context (they only reallocate when a dimension changes).
        let mut totals = [0usize; 3];
        for (task, rows) in self.tasks.iter().zip(self.rows.iter_mut()) {
            *rows = task.map.dim(&ctx);
            totals[task.kind as usize] += *rows;
        }
        for (block, &total) in [&mut self.cost, &mut self.equality, &mut self.inequality].into_iter().zip(&totals) {
            if block.values.len() != total {
                block.values.resize(total, 0.0);
                block.jacobian = DMatrix::zeros(total, n);
            }
        }
        let mut offsets = [0usize; 3];
        for (task, &m) in self.tasks.iter_mut().zip(&self.rows) {
            let block = match task.kind {
                TaskKind::Cost => &mut self.cost,
                TaskKind::Equality => &mut self.equality,
                TaskKind::Inequality => &mut self.inequality,
            };
            let offset = &mut offsets[task.kind as usize];
            let values = &mut block.values[*offset..*offset + m];
            if jacobians {
                let mut j = block.jacobian.rows_mut(*offset, m);
                task.map.update(&ctx, values, Some(j.as_view_mut()));
                if task.kind == TaskKind::Cost {
                    j *= task.rho.sqrt();
                }
            } else {
                task.map.update(&ctx, values, None);
            }
            if task.kind == TaskKind::Cost {
                let w = task.rho.sqrt();
                values.iter_mut().for_each(|v| *v *= w);
            }
            *offset += m;
        }
        let finite =
            [&self.cost, &self.equality, &self.inequality].iter().all(|b| b.values.iter().all(|v| v.is_finite()));
        if !finite {
            return Err(EvaluationError("a task map produced a non-finite value".into()));
        }
        Ok(())
    }

    fn constraint_blocks(&self) -> (bool, bool) {
        let has = |kind| self.tasks.iter().any(|t| t.kind == kind);
        (has(TaskKind::Equality), has(TaskKind::Inequality))
    }

    fn cost_residual(&self) -> &[f64] {
        &self.cost.values
    }
    fn cost_jacobian(&self) -> &DMatrix<f64> {
        &self.cost.jacobian
    }
    fn equality(&self) -> &[f64] {
        &self.equality.values
    }
    fn equality_jacobian(&self) -> &DMatrix<f64> {
        &self.equality.jacobian
    }
    fn inequality(&self) -> &[f64] {
        &self.inequality.values
    }
    fn inequality_jacobian(&self) -> &DMatrix<f64> {
        &self.inequality.jacobian
    }
}
