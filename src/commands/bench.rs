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

use crate::model::{Goal, TaskMap};
use crate::testing::TestEnvironment;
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

/// The spraying cost and constraint maps: name, parameters, and the goal the policy loop sets
/// each cycle (the target point, the wall direction, the nominal posture; `None`: no goal).
pub const SPRAY_SET: [(&str, &str, Option<&[f64]>); 7] = [
    ("LookAt", "frame: lwr_spray_nozzle", Some(&SPRAY_TARGET)),
    ("EffAxisAlign", "frame: lwr_spray_nozzle\ndirection: [1, 0, 0]", Some(&[1.0, 0.0, 0.0])),
    ("StandoffDist", "frame: lwr_spray_nozzle\ndistance: 0.3", Some(&SPRAY_TARGET)),
    ("JointPose", "nominal: [0.0, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0]", Some(&SPRAY_NOMINAL)),
    ("MotionSmooth", "weights: [1.0, 0.1, 0.01]", None),
    ("GazeAt", "frame: lwr_spray_nozzle\nhalf_angle: 0.35", Some(&SPRAY_TARGET)),
    ("AvoidLookAtSphere", "frame: lwr_spray_nozzle\nradius: 0.05", None),
];

const SPRAY_TARGET: [f64; 3] = [1.0, 0.05, 0.7];
/// The elbow-up posture the spraying set is evaluated around.
pub const SPRAY_NOMINAL: [f64; 7] = [0.0, 0.5, 0.0, -1.2, 0.0, 0.8, 0.0];

/// The spraying set on the LWR with a history of `points` sprayed points on a wall at x = 1 m,
/// set up once, with stacked `phi` and Jacobian buffers: what one evaluation of a spraying
/// problem does, for the benchmark and the allocation test.
pub struct SprayFixture {
    pub env: TestEnvironment,
    pub maps: Vec<Box<dyn TaskMap>>,
    pub rows: Vec<usize>,
    pub phi: Vec<f64>,
    pub jacobian: nalgebra::DMatrix<f64>,
}

impl SprayFixture {
    pub fn new(points: usize) -> Result<Self> {
        let robot = Arc::new(Robot::from_urdf_str(crate::KUKA_LWR_URDF)?);
        let mut env = TestEnvironment::new(robot);
        env.history.reserve(points);
        for k in 0..points {
            let s = k as f64 / points.max(1) as f64;
            env.history.log(nalgebra::Point3::new(1.0, -0.6 + 1.2 * s, 0.4 + 0.3 * (20.0 * s).sin()));
        }
        let mut maps = Vec::with_capacity(SPRAY_SET.len());
        for (name, params, _) in SPRAY_SET {
            let plugin = crate::task_map_plugin(name)?;
            let mut map = (plugin.build)(&serde_yaml_ng::from_str(params)?)?;
            env.setup(map.as_mut())?;
            maps.push(map);
        }
        env.update(&SPRAY_NOMINAL);
        let rows: Vec<usize> = maps.iter().map(|m| m.dim(&env.context())).collect();
        let total = rows.iter().sum();
        let jacobian = nalgebra::DMatrix::zeros(total, SPRAY_NOMINAL.len());
        Ok(SprayFixture { env, maps, rows, phi: vec![0.0; total], jacobian })
    }

    /// Sets the goals, runs the kinematics at `x` and fills the stacked `phi` and Jacobian.
    pub fn evaluate(&mut self, x: &[f64]) -> Result<()> {
        self.env.kinematics.update(x)?;
        self.env.kinematics.update_jacobians();
        let ctx = self.env.context();
        let mut offset = 0;
        for ((map, &m), (_, _, goal)) in self.maps.iter_mut().zip(&self.rows).zip(SPRAY_SET) {
            if let Some(goal) = goal {
                map.set_goal(Goal::Values(goal))?;
            }
            map.update(&ctx, &mut self.phi[offset..offset + m], Some(self.jacobian.rows_mut(offset, m)));
            offset += m;
        }
        Ok(())
    }
}

#[derive(Debug, clap::Args)]
pub struct TaskMapsBenchArgs {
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
    pub maps: Vec<&'static str>,
    pub history_points: usize,
    pub rows: usize,
    pub samples: usize,
    pub calls_per_sample: usize,
    /// Kinematics with Jacobians, goals, and phi and J of every map, stacked.
    pub evaluation: Timing,
}

pub fn task_maps(args: &TaskMapsBenchArgs) -> Result<TaskMapsBenchReport> {
    let mut fixture = SprayFixture::new(args.points)?;
    let robot = fixture.env.kinematics.robot().clone();
    let mut rng = StdRng::seed_from_u64(11);
    let states: Vec<Vec<f64>> = (0..256).map(|_| crate::testing::random_state(&robot, &mut rng)).collect();
    let evaluation = time_per_call(args.samples, args.batch, |i| {
        fixture.evaluate(black_box(&states[i % states.len()])).expect("valid states");
        black_box(&fixture.jacobian);
    });
    Ok(TaskMapsBenchReport {
        benchmark: "task_maps_spray_set",
        maps: SPRAY_SET.iter().map(|(name, _, _)| *name).collect(),
        history_points: args.points,
        rows: fixture.rows.iter().sum(),
        samples: args.samples,
        calls_per_sample: args.batch,
        evaluation,
    })
}
