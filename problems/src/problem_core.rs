//! The core every problem type holds: the robot's kinematics, the scene, the task stack, the
//! joint bounds and the start state, with their checks written once; and [`TaskProblem`], the
//! one interface through which a problem of any type is read and given goals and weights.
//!
//! A problem type is this core plus what it adds (an end-pose problem: the policy loop's last
//! solutions; a time-indexed one: its steps, schedules and sparse rows) and its evaluation.

use std::sync::Arc;

use oxotica_core::{EnvironmentHistory, FrameId, FrameRequest, Goal, Kinematics, KinematicsError, Robot, Scene};
use oxotica_solvers::Problem;

use crate::task_stack::{ProblemError, Task, TaskId, TaskKind, TaskStack};

/// What a problem type allows of its tasks and state (checked once, in [`ProblemCore::new`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Allowed {
    /// The type's name in a config, for errors.
    pub name: &'static str,
    /// Whether the state stays within the joint limits.
    pub bounded: bool,
    /// Whether equality and inequality tasks are allowed.
    pub constraints: bool,
    /// Whether maps may read the policy loop's last solutions ([`oxotica_core::TaskMap::reads_recent_states`]):
    /// a trajectory has no such history (its steps' neighbours are the transition costs).
    pub recent_states: bool,
}

/// The kinematics, scene, tasks, bounds (per joint) and start state of a problem.
pub struct ProblemCore {
    kinematics: Kinematics,
    scene: Scene,
    stack: TaskStack,
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// Which bounded entries span a full turn ([`Robot::full_turns`]; none when unbounded).
    full_turns: Vec<bool>,
    start: Vec<f64>,
}

impl ProblemCore {
    /// Sets every task's map up against `robot` and `scene` and checks what `allowed` allows:
    /// `start` one finite value per controlled joint (within the limits when bounded), the
    /// tasks' blocks, the maps' needs.
    pub(crate) fn new(
        allowed: Allowed,
        robot: Arc<Robot>,
        scene: Scene,
        tasks: Vec<Task>,
        start: Vec<f64>,
    ) -> Result<Self, ProblemError> {
        let n = robot.dof();
        check_start(&robot, &start)?;
        let (lower, upper) = if allowed.bounded {
            robot.position_limits()
        } else {
            (vec![f64::NEG_INFINITY; n], vec![f64::INFINITY; n])
        };
        let full_turns = if allowed.bounded { robot.full_turns() } else { vec![false; n] };
        check_within_limits(&robot, &start, &lower, &upper)?;
        let reads_recent = |task: &&Task| task.map().reads_recent_states();
        if let Some((index, task)) =
            tasks.iter().enumerate().find(|(_, task)| !allowed.recent_states && reads_recent(task))
        {
            let (task, map) = (task.name().into(), task.map_name().into());
            return Err(ProblemError::RecentStates { task, map, index, kind: allowed.name });
        }
        let mut kinematics = Kinematics::new(robot);
        let stack = TaskStack::new(tasks, &mut kinematics, &scene)?;
        if !allowed.constraints && (stack.has(TaskKind::Equality) || stack.has(TaskKind::Inequality)) {
            return Err(ProblemError::Constraints { kind: allowed.name });
        }
        Ok(ProblemCore { kinematics, scene, stack, lower, upper, full_turns, start })
    }

    pub fn tasks(&self) -> &[Task] {
        self.stack.tasks()
    }
    /// Rows of each task at the last evaluation (per step, in a trajectory).
    pub fn task_rows(&self) -> &[usize] {
        self.stack.task_rows()
    }
    pub fn task_id(&self, name: &str) -> Result<TaskId, ProblemError> {
        self.stack.task_id(name)
    }
    pub fn kinematics(&self) -> &Kinematics {
        &self.kinematics
    }
    /// Registers one more frame (a task space's, a scenario's) with the problem's kinematics;
    /// the frames of the tasks keep their ids.
    pub fn add_frame(&mut self, request: FrameRequest) -> Result<FrameId, KinematicsError> {
        self.kinematics.add_frame(request)
    }
    pub fn scene(&self) -> &Scene {
        &self.scene
    }
    /// Scene objects move (a carried object, a target that follows the human).
    pub fn scene_mut(&mut self) -> &mut Scene {
        &mut self.scene
    }
    pub fn history(&self) -> &EnvironmentHistory {
        self.scene.history()
    }
    /// The scene's environment history `e_{0:t}`.
    pub fn history_mut(&mut self) -> &mut EnvironmentHistory {
        self.scene.history_mut()
    }
    /// Starts an empty environment history whose points become visible `delay` cycles late.
    pub fn set_history_delay(&mut self, delay: usize) {
        self.scene.set_history_delay(delay);
    }
    /// The start state: an end-pose problem's first guess and the policy loop's `x_0`, a
    /// trajectory's fixed first state.
    pub fn start(&self) -> &[f64] {
        &self.start
    }
    /// The joint bounds (`-inf`, `inf` where the type has none).
    pub fn joint_bounds(&self) -> (&[f64], &[f64]) {
        (&self.lower, &self.upper)
    }
    /// Which entries are revolute joints whose bounds span a full turn.
    pub fn full_turns(&self) -> &[bool] {
        &self.full_turns
    }
    /// A new start state, checked like the first (length, finite, within the bounds).
    pub fn set_start(&mut self, start: &[f64]) -> Result<(), ProblemError> {
        check_start(self.kinematics.robot(), start)?;
        check_within_limits(self.kinematics.robot(), start, &self.lower, &self.upper)?;
        self.start.copy_from_slice(start);
        Ok(())
    }

    pub(crate) fn stack(&self) -> &TaskStack {
        &self.stack
    }
    pub(crate) fn stack_mut(&mut self) -> &mut TaskStack {
        &mut self.stack
    }
    pub(crate) fn kinematics_mut(&mut self) -> &mut Kinematics {
        &mut self.kinematics
    }
    /// The kinematics and scene a context reads, beside the stack it is evaluated into.
    pub(crate) fn parts(&mut self) -> (&Kinematics, &Scene, &mut TaskStack) {
        (&self.kinematics, &self.scene, &mut self.stack)
    }
}

/// Every problem type, read and steered through its tasks: the core's parts, goals and weights
/// by task name or [`TaskId`]. The policy loop and the experiments take any `TaskProblem`.
pub trait TaskProblem: Problem {
    fn core(&self) -> &ProblemCore;
    fn core_mut(&mut self) -> &mut ProblemCore;
    /// Sets a task's goal (at every step of a trajectory); allocation-free in an end-pose problem.
    fn set_goal_of(&mut self, id: TaskId, goal: Goal<'_>) -> Result<(), ProblemError>;
    /// Sets a cost task's weight (at every step of a trajectory).
    fn set_rho(&mut self, name: &str, rho: f64) -> Result<(), ProblemError>;

    fn set_goal(&mut self, name: &str, goal: Goal<'_>) -> Result<(), ProblemError> {
        let id = self.core().task_id(name)?;
        self.set_goal_of(id, goal)
    }
    fn task_id(&self, name: &str) -> Result<TaskId, ProblemError> {
        self.core().task_id(name)
    }
    fn tasks(&self) -> &[Task] {
        self.core().tasks()
    }
    fn task_rows(&self) -> &[usize] {
        self.core().task_rows()
    }
    fn kinematics(&self) -> &Kinematics {
        self.core().kinematics()
    }
    fn add_frame(&mut self, request: FrameRequest) -> Result<FrameId, KinematicsError> {
        self.core_mut().add_frame(request)
    }
    fn scene(&self) -> &Scene {
        self.core().scene()
    }
    fn scene_mut(&mut self) -> &mut Scene {
        self.core_mut().scene_mut()
    }
    fn history(&self) -> &EnvironmentHistory {
        self.core().history()
    }
    fn history_mut(&mut self) -> &mut EnvironmentHistory {
        self.core_mut().history_mut()
    }
    fn set_history_delay(&mut self, delay: usize) {
        self.core_mut().set_history_delay(delay)
    }
    fn start(&self) -> &[f64] {
        self.core().start()
    }
    fn set_start(&mut self, start: &[f64]) -> Result<(), ProblemError> {
        self.core_mut().set_start(start)
    }
}

/// Checks that `start` is a state of `robot`: one finite value per controlled joint, and at
/// least one joint.
fn check_start(robot: &Robot, start: &[f64]) -> Result<(), ProblemError> {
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
fn check_within_limits(robot: &Robot, start: &[f64], lower: &[f64], upper: &[f64]) -> Result<(), ProblemError> {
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
