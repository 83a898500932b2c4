//! One evaluation of a spraying cycle, for the task-map benchmark and the allocation test: the
//! real problem of `configs/problems/spray_tracking.yaml` (LookAt, EffAxisAlign, StandoffDist,
//! JointPose, MotionSmooth, GazeAt) with the inequality formulation's AvoidLookAtSphere row for
//! each of `points` sprayed points on the wall, its goals set as the policy loop sets them.

use std::path::Path;

use anyhow::Result;
use oxotica_core::Goal;
use oxotica_problems::TaskProblem;
use oxotica_problems::config::{Config, TaskConfig};
use oxotica_problems::{EndPoseProblem, TaskId};
use oxotica_solvers::Problem;

/// The goal the policy loop gives the spraying problem's target tasks each cycle.
const SPRAY_TARGET: [f64; 3] = [1.0, 0.05, 0.7];
/// The tasks of `configs/problems/spray_tracking.yaml` that take the target point.
const SPRAY_GOAL_TASKS: [&str; 3] = ["look", "standoff", "cone"];
/// A spraying posture the set is evaluated around.
pub const SPRAY_NOMINAL: [f64; 7] = [0.0, -0.4, 0.0, 0.8, 0.0, -0.4, 0.0];

pub struct SprayFixture {
    pub problem: EndPoseProblem,
    goals: Vec<TaskId>,
}

impl SprayFixture {
    pub fn new(config: &Path, points: usize) -> Result<Self> {
        let mut parsed = Config::from_file(config)?;
        parsed.problem.inequality.push(TaskConfig {
            map: "AvoidLookAtSphere".into(),
            name: Some("sprayed".into()),
            rho: None,
            goal: None,
            params: serde_yaml_ng::from_str("{frame: lwr_spray_nozzle, radius: 0.05}")?,
            schedule: Vec::new(),
            loss: None,
            origin: None,
        });
        let mut problem =
            oxotica_problems::compose(parsed, config).and_then(oxotica_problems::Composed::end_pose)?.problem;
        let history = problem.history_mut();
        history.reserve(points);
        for k in 0..points {
            let s = k as f64 / points.max(1) as f64;
            history.log(nalgebra::Point3::new(1.0, -0.5 + s, 0.4 + 0.3 * (20.0 * s).sin()));
        }
        let goals = SPRAY_GOAL_TASKS.iter().map(|t| problem.task_id(t)).collect::<Result<_, _>>()?;
        let mut fixture = SprayFixture { problem, goals };
        fixture.evaluate(&SPRAY_NOMINAL)?; // sizes the blocks
        Ok(fixture)
    }

    /// Sets the goals and evaluates every row and Jacobian at `x` (kinematics included).
    pub fn evaluate(&mut self, x: &[f64]) -> Result<()> {
        for &task in &self.goals {
            self.problem.set_goal_of(task, Goal::Values(&SPRAY_TARGET))?;
        }
        Ok(self.problem.evaluate(x, true)?)
    }

    /// Rows of the cost, equality and inequality blocks together.
    pub fn rows(&self) -> usize {
        self.problem.cost_residual().len() + self.problem.equality().len() + self.problem.inequality().len()
    }
}
