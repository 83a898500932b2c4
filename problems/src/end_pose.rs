//! End-pose problems, as EXOTica has them: find one state `x` minimising
//! `sum_i rho_i ||phi_i(x)||^2` (unconstrained), within the joint limits (bounded), and subject
//! to `phi_eq(x) = 0`, `phi_in(x) <= 0` (constrained).
//!
//! Goals and weights of named tasks change between solves without rebuilding anything; the
//! rows live in the shared [`TaskStack`].

use std::sync::Arc;

use nalgebra::DMatrix;
use oxotica_core::{
    EnvironmentHistory, EvalContext, FrameId, FrameRequest, Goal, Kinematics, KinematicsError, RecentStates, Robot,
    Scene,
};
use oxotica_solvers::{DenseJacobians, EvaluationError, Jacobians, Problem};

use crate::task_stack::{ProblemError, Task, TaskId, TaskKind, TaskStack};

/// The three end-pose problem types.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EndPoseKind {
    /// Cost tasks only; no bounds (EXOTica's UnconstrainedEndPose).
    Unconstrained,
    /// Cost tasks within the joint limits (BoundedEndPose).
    Bounded,
    /// Cost tasks, equality and inequality constraints, joint limits (EndPose).
    Constrained,
}

impl EndPoseKind {
    /// EXOTica's name for the type.
    pub fn name(self) -> &'static str {
        match self {
            EndPoseKind::Unconstrained => "UnconstrainedEndPose",
            EndPoseKind::Bounded => "BoundedEndPose",
            EndPoseKind::Constrained => "EndPose",
        }
    }
}

pub struct EndPoseProblem {
    kind: EndPoseKind,
    kinematics: Kinematics,
    scene: Scene,
    recent: RecentStates,
    dt: f64,
    stack: TaskStack,
    lower: Vec<f64>,
    upper: Vec<f64>,
    start: Vec<f64>,
}

impl EndPoseProblem {
    /// A problem over `robot` in `scene`: sets every task's map up (its frames, its scene
    /// objects) and checks that the kind allows the tasks' blocks and that `start` is a state.
    pub fn new(
        kind: EndPoseKind,
        robot: Arc<Robot>,
        scene: Scene,
        tasks: Vec<Task>,
        start: Vec<f64>,
        dt: f64,
    ) -> Result<Self, ProblemError> {
        let n = robot.dof();
        check_start(&robot, &start)?;
        let (lower, upper) = match kind {
            EndPoseKind::Unconstrained => (vec![f64::NEG_INFINITY; n], vec![f64::INFINITY; n]),
            EndPoseKind::Bounded | EndPoseKind::Constrained => robot.position_limits(),
        };
        check_within_limits(&robot, &start, &lower, &upper)?;
        let mut kinematics = Kinematics::new(robot);
        let stack = TaskStack::new(tasks, &mut kinematics, &scene)?;
        if kind != EndPoseKind::Constrained && (stack.has(TaskKind::Equality) || stack.has(TaskKind::Inequality)) {
            return Err(ProblemError::Constraints { kind: kind.name() });
        }
        Ok(EndPoseProblem {
            kind,
            kinematics,
            scene,
            recent: RecentStates::at_rest(&start),
            dt,
            stack,
            lower,
            upper,
            start,
        })
    }

    pub fn kind(&self) -> EndPoseKind {
        self.kind
    }
    pub fn tasks(&self) -> &[Task] {
        self.stack.tasks()
    }
    pub fn kinematics(&self) -> &Kinematics {
        &self.kinematics
    }
    /// Registers one more frame (a task space's, a scenario's) with the problem's kinematics;
    /// the frames of the tasks keep their ids.
    pub fn add_frame(&mut self, request: FrameRequest) -> Result<FrameId, KinematicsError> {
        self.kinematics.add_frame(request)
    }
    /// Starts an empty environment history whose points become visible `delay` cycles late.
    pub fn set_history_delay(&mut self, delay: usize) {
        self.scene.set_history_delay(delay);
    }
    pub fn scene(&self) -> &Scene {
        &self.scene
    }
    /// Scene objects move (a carried object, a target that follows the human).
    pub fn scene_mut(&mut self) -> &mut Scene {
        &mut self.scene
    }
    /// The scene's environment history.
    pub fn history_mut(&mut self) -> &mut EnvironmentHistory {
        self.scene.history_mut()
    }
    pub fn history(&self) -> &EnvironmentHistory {
        self.scene.history()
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
        self.stack.task_rows()
    }

    pub fn task_id(&self, name: &str) -> Result<TaskId, ProblemError> {
        self.stack.task_id(name)
    }

    /// Sets a task's goal (allocation-free with a [`TaskId`]).
    pub fn set_goal_of(&mut self, id: TaskId, goal: Goal<'_>) -> Result<(), ProblemError> {
        self.stack.set_goal_of(id, goal)
    }

    pub fn set_goal(&mut self, name: &str, goal: Goal<'_>) -> Result<(), ProblemError> {
        self.stack.set_goal(name, goal)
    }

    /// Changes a cost term's weight.
    pub fn set_rho(&mut self, name: &str, rho: f64) -> Result<(), ProblemError> {
        self.stack.set_rho(name, rho)
    }

    fn evaluate_blocks(&mut self, x: &[f64], jacobians: bool, costs_only: bool) -> Result<(), EvaluationError> {
        self.kinematics.update(x)?;
        if jacobians {
            self.kinematics.update_jacobians();
        }
        let ctx =
            EvalContext { x, kinematics: &self.kinematics, scene: &self.scene, recent: &self.recent, dt: self.dt };
        self.stack.evaluate_blocks(&ctx, jacobians, costs_only)
    }

    /// `dr/dx`, `cost rows x dof`, at the last evaluation with Jacobians.
    pub fn cost_jacobian(&self) -> &DMatrix<f64> {
        self.stack.jacobian(TaskKind::Cost)
    }
    pub fn equality_jacobian(&self) -> &DMatrix<f64> {
        self.stack.jacobian(TaskKind::Equality)
    }
    pub fn inequality_jacobian(&self) -> &DMatrix<f64> {
        self.stack.jacobian(TaskKind::Inequality)
    }
}

/// Checks that `start` is a state of `robot`: one finite value per controlled joint, and at
/// least one joint.
pub(crate) fn check_start(robot: &Robot, start: &[f64]) -> Result<(), ProblemError> {
    let n = robot.dof();
    if start.len() != n {
        return Err(ProblemError::Start(format!(
            "{} values given, the robot controls {n} joints ({})",
            start.len(),
            robot.controlled_joint_names().join(", ")
        )));
    }
    if let Some(i) = start.iter().position(|v| !v.is_finite()) {
        return Err(ProblemError::Start(format!("value {i} is not finite")));
    }
    if n == 0 {
        return Err(ProblemError::Start("the robot controls no joint: there is nothing to solve for".into()));
    }
    Ok(())
}

/// Checks that `start` lies within `[lower, upper]`, naming the joint that does not.
pub(crate) fn check_within_limits(
    robot: &Robot,
    start: &[f64],
    lower: &[f64],
    upper: &[f64],
) -> Result<(), ProblemError> {
    if let Some(i) = (0..start.len()).find(|&i| !(lower[i] <= start[i] && start[i] <= upper[i])) {
        return Err(ProblemError::Start(format!(
            "value {i} (joint '{}') is {}, outside its limits [{}, {}]",
            robot.controlled_joint_names()[i],
            start[i],
            lower[i],
            upper[i]
        )));
    }
    Ok(())
}

impl Problem for EndPoseProblem {
    fn dof(&self) -> usize {
        self.kinematics.dof()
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

    fn add_constraint_curvature(&mut self, multipliers: &[f64], hessian: &mut DMatrix<f64>) -> bool {
        let equalities = self.stack.values(TaskKind::Equality).len();
        let ctx = EvalContext {
            x: self.kinematics.state(),
            kinematics: &self.kinematics,
            scene: &self.scene,
            recent: &self.recent,
            dt: self.dt,
        };
        let (eq, ineq) = multipliers.split_at(equalities);
        let a = self.stack.add_curvature(&ctx, TaskKind::Equality, eq, hessian);
        let b = self.stack.add_curvature(&ctx, TaskKind::Inequality, ineq, hessian);
        a || b
    }

    fn constraint_blocks(&self) -> (bool, bool) {
        (self.stack.has(TaskKind::Equality), self.stack.has(TaskKind::Inequality))
    }

    fn cost_residual(&self) -> &[f64] {
        self.stack.values(TaskKind::Cost)
    }
    fn equality(&self) -> &[f64] {
        self.stack.values(TaskKind::Equality)
    }
    fn inequality(&self) -> &[f64] {
        self.stack.values(TaskKind::Inequality)
    }
    fn jacobians(&self) -> Jacobians<'_> {
        Jacobians::Dense(DenseJacobians {
            cost: self.cost_jacobian(),
            equality: self.equality_jacobian(),
            inequality: self.inequality_jacobian(),
        })
    }
}
