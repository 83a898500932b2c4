//! End-pose problems, as EXOTica has them: find one state `x` minimising
//! `sum_i rho_i ||phi_i(x)||^2` (unconstrained), within the joint limits (bounded), and subject
//! to `phi_eq(x) = 0`, `phi_in(x) <= 0` (constrained).
//!
//! Goals and weights of named tasks change between solves without rebuilding anything; the
//! rows live in the shared [`TaskStack`].

use std::sync::Arc;

use nalgebra::DMatrix;
use oxotica_core::{EvalContext, Goal, RecentStates, Robot, Scene};
use oxotica_solvers::{DenseJacobians, EvaluationError, Jacobians, Problem};

use crate::problem_core::{Allowed, ProblemCore, TaskProblem};
use crate::task_stack::{ProblemError, Task, TaskId, TaskKind};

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
    core: ProblemCore,
    recent: RecentStates,
    dt: f64,
}

impl EndPoseProblem {
    /// A problem over `robot` in `scene`: sets every task's map up (its frames, its scene
    /// objects) and checks that the kind allows the tasks' blocks and that `start` is a state.
    /// `dt` is the control period MotionSmooth divides by.
    pub fn new(
        kind: EndPoseKind,
        robot: Arc<Robot>,
        scene: Scene,
        tasks: Vec<Task>,
        start: Vec<f64>,
        dt: f64,
    ) -> Result<Self, ProblemError> {
        let allowed = Allowed {
            name: kind.name(),
            bounded: kind != EndPoseKind::Unconstrained,
            constraints: kind == EndPoseKind::Constrained,
            recent_states: true,
        };
        let recent = RecentStates::at_rest(&start);
        let core = ProblemCore::new(allowed, robot, scene, tasks, start)?;
        Ok(EndPoseProblem { kind, core, recent, dt })
    }

    pub fn kind(&self) -> EndPoseKind {
        self.kind
    }
    /// The last solutions, read by MotionSmooth; the policy loop pushes each new one.
    pub fn recent_mut(&mut self) -> &mut RecentStates {
        &mut self.recent
    }

    fn evaluate_blocks(&mut self, x: &[f64], jacobians: bool, costs_only: bool) -> Result<(), EvaluationError> {
        let kinematics = self.core.kinematics_mut();
        kinematics.update(x)?;
        if jacobians {
            kinematics.update_jacobians();
        }
        let (kinematics, scene, stack) = self.core.parts();
        let ctx = EvalContext { x, kinematics, scene, recent: &self.recent, dt: self.dt };
        stack.evaluate_blocks(&ctx, jacobians, costs_only)
    }

    /// `dr/dx`, `cost rows x dof`, at the last evaluation with Jacobians.
    pub fn cost_jacobian(&self) -> &DMatrix<f64> {
        self.core.stack().jacobian(TaskKind::Cost)
    }
    pub fn equality_jacobian(&self) -> &DMatrix<f64> {
        self.core.stack().jacobian(TaskKind::Equality)
    }
    pub fn inequality_jacobian(&self) -> &DMatrix<f64> {
        self.core.stack().jacobian(TaskKind::Inequality)
    }
}

impl TaskProblem for EndPoseProblem {
    fn core(&self) -> &ProblemCore {
        &self.core
    }
    fn core_mut(&mut self) -> &mut ProblemCore {
        &mut self.core
    }
    fn set_goal_of(&mut self, id: TaskId, goal: Goal<'_>) -> Result<(), ProblemError> {
        self.core.stack_mut().set_goal_of(id, goal)
    }
    fn set_rho(&mut self, name: &str, rho: f64) -> Result<(), ProblemError> {
        self.core.stack_mut().set_rho(name, rho)
    }
    /// A new start (checked), and the policy loop's last solutions back at rest there.
    fn set_start(&mut self, start: &[f64]) -> Result<(), ProblemError> {
        self.core.set_start(start)?;
        self.recent.reset(start);
        Ok(())
    }
}

impl Problem for EndPoseProblem {
    fn dof(&self) -> usize {
        self.core.kinematics().dof()
    }

    fn bounds(&self) -> (&[f64], &[f64]) {
        self.core.joint_bounds()
    }

    fn full_turns(&self) -> &[bool] {
        self.core.full_turns()
    }

    fn evaluate(&mut self, x: &[f64], jacobians: bool) -> Result<(), EvaluationError> {
        self.evaluate_blocks(x, jacobians, false)
    }

    fn evaluate_costs(&mut self, x: &[f64], jacobians: bool) -> Result<(), EvaluationError> {
        self.evaluate_blocks(x, jacobians, true)
    }

    fn add_constraint_curvature(&mut self, multipliers: &[f64], hessian: &mut DMatrix<f64>) -> bool {
        let equalities = self.core.stack().values(TaskKind::Equality).len();
        let (eq, ineq) = multipliers.split_at(equalities);
        let (kinematics, scene, stack) = self.core.parts();
        let ctx = EvalContext { x: kinematics.state(), kinematics, scene, recent: &self.recent, dt: self.dt };
        let a = stack.add_curvature(&ctx, TaskKind::Equality, eq, hessian);
        let b = stack.add_curvature(&ctx, TaskKind::Inequality, ineq, hessian);
        a || b
    }

    fn constraint_blocks(&self) -> (bool, bool) {
        (self.core.stack().has(TaskKind::Equality), self.core.stack().has(TaskKind::Inequality))
    }

    fn cost_residual(&self) -> &[f64] {
        self.core.stack().values(TaskKind::Cost)
    }
    fn equality(&self) -> &[f64] {
        self.core.stack().values(TaskKind::Equality)
    }
    fn inequality(&self) -> &[f64] {
        self.core.stack().values(TaskKind::Inequality)
    }
    fn jacobians(&self) -> Jacobians<'_> {
        Jacobians::Dense(DenseJacobians {
            cost: self.cost_jacobian(),
            equality: self.equality_jacobian(),
            inequality: self.inequality_jacobian(),
        })
    }
}
