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

use oxotica::problems::TaskProblem;
use oxotica::{Kinematics, Robot};
use oxotica_experiments::spray::SprayFixture;

#[derive(Debug, clap::Args)]
pub struct KinematicsBenchArgs {
    /// URDF to benchmark (default: the bundled KUKA LWR 4).
    #[arg(long)]
    pub urdf: Option<PathBuf>,
    /// Frame whose Jacobian is computed each call (default: the LWR flange).
    #[arg(long)]
    pub frame: Option<String>,
    /// Number of timed batches.
    #[arg(long, default_value_t = 200, value_parser = crate::commands::count::<1, 10_000>)]
    pub samples: usize,
    /// Calls per batch.
    #[arg(long, default_value_t = 2000, value_parser = crate::commands::count::<1, 100_000>)]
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
        None => Robot::from_urdf_str(oxotica::KUKA_LWR_URDF)?,
    };
    let robot = Arc::new(robot);
    let tip_name = args.frame.clone().unwrap_or_else(|| oxotica::KUKA_LWR_FLANGE.to_string());
    let mut kin = Kinematics::with_all_links(robot.clone());
    let tip = kin.add_frame(oxotica::FrameRequest::link(&tip_name))?;

    let mut rng = StdRng::seed_from_u64(7);
    let states: Vec<Vec<f64>> = (0..1024).map(|_| oxotica::testing::random_state(&robot, &mut rng)).collect();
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

#[derive(Debug, clap::Args)]
pub struct TaskMapsBenchArgs {
    /// The spraying problem.
    #[arg(long, default_value = "configs/problems/spray_tracking.yaml", value_parser = crate::bundled::parse)]
    pub config: std::path::PathBuf,
    /// Points in the environment history (AvoidLookAtSphere rows).
    #[arg(long, default_value_t = 469, value_parser = crate::commands::count::<0, 100_000>)]
    pub points: usize,
    #[arg(long, default_value_t = 200, value_parser = crate::commands::count::<1, 10_000>)]
    pub samples: usize,
    #[arg(long, default_value_t = 200, value_parser = crate::commands::count::<1, 100_000>)]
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
    let states: Vec<Vec<f64>> = (0..256).map(|_| oxotica::testing::random_state(&robot, &mut rng)).collect();
    let evaluation = time_per_call(args.samples, args.batch, |i| {
        fixture.evaluate(black_box(&states[i % states.len()])).expect("valid states");
        black_box(fixture.problem.inequality_jacobian());
    });
    Ok(TaskMapsBenchReport {
        benchmark: "task_maps_spray_set",
        maps: fixture.problem.tasks().iter().map(|t| t.map_name().to_string()).collect(),
        history_points: args.points,
        rows: fixture.rows(),
        samples: args.samples,
        calls_per_sample: args.batch,
        evaluation,
    })
}
