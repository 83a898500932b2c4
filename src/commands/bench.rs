//! `oxotica bench ...`: timing benchmarks whose medians go into the README's performance table.
//!
//! Each benchmark times batches of calls with a monotonic clock and reports the median (and the
//! 10th/90th percentiles) of the per-call time over the batches, so one noisy batch on a shared
//! machine moves nothing but its own sample.

use std::hint::black_box;
use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use anyhow::Result;
use nalgebra::Matrix6xX;
use rand::SeedableRng;
use rand::rngs::StdRng;
use serde::Serialize;

use std::path::Path;

use crate::model::Goal;
use crate::problems::config::{Config, TaskConfig};
use crate::problems::{EndPoseProblem, TaskId};
use crate::solvers::Problem;
use crate::{Kinematics, Robot};

#[derive(Debug, clap::Args)]
pub struct KinematicsBenchArgs {
    /// URDF to benchmark (default: the bundled KUKA LWR 4).
    #[arg(long)]
    pub urdf: Option<PathBuf>,
    /// Frame whose Jacobian is computed each call (default: the LWR flange).
    #[arg(long)]
    pub frame: Option<String>,
    /// Number of timed batches.
    #[arg(long, default_value_t = 200)]
    pub samples: usize,
    /// Calls per batch.
    #[arg(long, default_value_t = 2000)]
    pub batch: usize,
}

/// Per-call time statistics over the batches, in nanoseconds.
#[derive(Debug, Serialize)]
pub struct Timing {
    pub median_ns: f64,
    pub p10_ns: f64,
    pub p90_ns: f64,
}

#[derive(Debug, Serialize)]
pub struct KinematicsBenchReport {
    pub benchmark: &'static str,
    pub robot: String,
    pub dof: usize,
    /// Frames computed by each forward pass (every link).
    pub frames: usize,
    pub jacobian_frame: String,
    pub samples: usize,
    pub calls_per_sample: usize,
    /// Forward pass over every link frame plus the tip's 6 x n Jacobian: the headline number.
    pub fk_all_frames_and_tip_jacobian: Timing,
    /// Forward pass over every link frame alone.
    pub fk_all_frames: Timing,
}

/// Times `call` over `samples` batches of `batch` calls each.
pub fn time_per_call(samples: usize, batch: usize, mut call: impl FnMut(usize)) -> Timing {
    let batch = batch.max(1);
    for i in 0..batch {
        call(i); // warm-up
    }
    let mut per_call: Vec<f64> = (0..samples.max(1))
        .map(|_| {
            let start = Instant::now();
            for i in 0..batch {
                call(i);
            }
            start.elapsed().as_nanos() as f64 / batch as f64
        })
        .collect();
    per_call.sort_by(f64::total_cmp);
    let at = |q: f64| per_call[((per_call.len() - 1) as f64 * q).round() as usize];
    Timing { median_ns: at(0.5), p10_ns: at(0.1), p90_ns: at(0.9) }
}

pub fn kinematics(args: &KinematicsBenchArgs) -> Result<KinematicsBenchReport> {
    let robot = match &args.urdf {
        Some(path) => Robot::from_urdf_file(path)?,
        None => Robot::from_urdf_str(crate::KUKA_LWR_URDF)?,
    };
    let robot = Arc::new(robot);
    let tip_name = args.frame.clone().unwrap_or_else(|| crate::KUKA_LWR_FLANGE.to_string());
    let mut kin = Kinematics::with_all_links(robot.clone());
    let tip = kin.add_frame(crate::FrameRequest::link(&tip_name))?;

    let mut rng = StdRng::seed_from_u64(7);
    let states: Vec<Vec<f64>> = (0..1024).map(|_| crate::testing::random_state(&robot, &mut rng)).collect();
    let mut jacobian = Matrix6xX::zeros(robot.dof());

    let with_jacobian = time_per_call(args.samples, args.batch, |i| {
        kin.update(black_box(&states[i % states.len()])).expect("sampled states are valid");
        kin.jacobian(tip, &mut jacobian);
        black_box(&jacobian);
    });
    let fk_only = time_per_call(args.samples, args.batch, |i| {
        kin.update(black_box(&states[i % states.len()])).expect("sampled states are valid");
        black_box(kin.pose(tip));
    });
    Ok(KinematicsBenchReport {
        benchmark: "kinematics",
        robot: robot.model().name().to_string(),
        dof: robot.dof(),
        frames: kin.frame_count(),
        jacobian_frame: tip_name,
        samples: args.samples,
        calls_per_sample: args.batch,
        fk_all_frames_and_tip_jacobian: with_jacobian,
        fk_all_frames: fk_only,
    })
}

/// The goal the policy loop gives the spraying problem's target tasks each cycle.
const SPRAY_TARGET: [f64; 3] = [1.0, 0.05, 0.7];
/// The tasks of `configs/problems/spray_tracking.yaml` that take the target point.
const SPRAY_GOAL_TASKS: [&str; 3] = ["look", "standoff", "cone"];
/// A spraying posture the set is evaluated around.
pub const SPRAY_NOMINAL: [f64; 7] = [0.0, -0.4, 0.0, 0.8, 0.0, -0.4, 0.0];

/// The spraying problem the policy loop solves (`configs/problems/spray_tracking.yaml`: LookAt,
/// EffAxisAlign, StandoffDist, JointPose, MotionSmooth, GazeAt) with the inequality
/// formulation's AvoidLookAtSphere row for each of `points` sprayed points on the wall: what one
/// evaluation of a spraying cycle does, for the benchmark and the allocation test.
pub struct SprayFixture {
    pub problem: EndPoseProblem,
    goals: Vec<TaskId>,
}

impl SprayFixture {
    pub fn new(config: &Path, points: usize) -> Result<Self> {
        crate::link_plugins();
        let mut parsed = Config::from_file(config)?;
        parsed.problem.inequality.push(TaskConfig {
            map: "AvoidLookAtSphere".into(),
            name: Some("sprayed".into()),
            rho: None,
            goal: None,
            params: serde_yaml_ng::from_str("{frame: lwr_spray_nozzle, radius: 0.05}")?,
        });
        let mut problem = crate::problems::compose(parsed, config)?.problem;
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

#[derive(Debug, clap::Args)]
pub struct TaskMapsBenchArgs {
    /// The spraying problem.
    #[arg(long, default_value = "configs/problems/spray_tracking.yaml")]
    pub config: std::path::PathBuf,
    /// Points in the environment history (AvoidLookAtSphere rows).
    #[arg(long, default_value_t = 469)]
    pub points: usize,
    #[arg(long, default_value_t = 200)]
    pub samples: usize,
    #[arg(long, default_value_t = 200)]
    pub batch: usize,
}

#[derive(Debug, Serialize)]
pub struct TaskMapsBenchReport {
    pub benchmark: &'static str,
    pub maps: Vec<String>,
    pub history_points: usize,
    pub rows: usize,
    pub samples: usize,
    pub calls_per_sample: usize,
    /// Kinematics with Jacobians, goals, and phi and J of every map, stacked.
    pub evaluation: Timing,
}

pub fn task_maps(args: &TaskMapsBenchArgs) -> Result<TaskMapsBenchReport> {
    let mut fixture = SprayFixture::new(&args.config, args.points)?;
    let robot = fixture.problem.kinematics().robot().clone();
    let mut rng = StdRng::seed_from_u64(11);
    let states: Vec<Vec<f64>> = (0..256).map(|_| crate::testing::random_state(&robot, &mut rng)).collect();
    let evaluation = time_per_call(args.samples, args.batch, |i| {
        fixture.evaluate(black_box(&states[i % states.len()])).expect("valid states");
        black_box(fixture.problem.inequality_jacobian());
    });
    Ok(TaskMapsBenchReport {
        benchmark: "task_maps_spray_set",
        maps: fixture.problem.tasks().iter().map(|t| t.map_name.clone()).collect(),
        history_points: args.points,
        rows: fixture.rows(),
        samples: args.samples,
        calls_per_sample: args.batch,
        evaluation,
    })
}
