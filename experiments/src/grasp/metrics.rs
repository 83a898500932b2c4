//! A trial's results, the per-mode summary and the table `oxotica grasp` prints.

use oxotica_autonomy::Cycle;
use serde::Serialize;

use super::objects::GraspState;
use crate::stats::{mean_sd, median};

/// One trial's results.
#[derive(Debug, Clone, Serialize)]
pub struct Trial {
    pub mode: String,
    pub seed: u64,
    pub completed: bool,
    /// Seconds to clear the table (the time limit if not completed).
    pub completion_time: f64,
    pub placed: usize,
    /// Cycles with the robot penetrating a post or an object.
    pub collision_cycles: usize,
    /// Times the robot went from clear to touching.
    pub contact_events: usize,
    pub min_clearance: f64,
    /// When each object was picked up, s.
    pub attach_times: Vec<f64>,
    pub median_cycle_time_us: f64,
    pub max_cycle_time_us: f64,
    /// End-effector path (x, y), for the figure.
    #[serde(skip)]
    pub path: Vec<[f64; 2]>,
    /// The operator's commands, `vx,vy,vz,yaw` per cycle (for `--record`).
    #[serde(skip)]
    pub commands: Vec<[f64; 4]>,
    /// For the viewer: `(cycle, object index, pose)` of each object move.
    #[serde(skip)]
    pub moves: Vec<(usize, usize, nalgebra::Isometry3<f64>)>,
    /// For the viewer: `(cycle, event)`.
    #[serde(skip)]
    pub events: Vec<(usize, String)>,
}

/// Per-mode summary over the trials.
#[derive(Debug, Clone, Serialize)]
pub struct ModeSummary {
    pub mode: String,
    pub trials: usize,
    pub completed: usize,
    pub completion_time_mean: f64,
    pub completion_time_sd: f64,
    pub collision_cycles_mean: f64,
    pub contact_events_mean: f64,
    pub min_clearance: f64,
    pub max_cycle_time_us: f64,
}

impl Trial {
    /// A trial's results from its cycles and the state it ended in.
    pub fn new(mode: &str, seed: u64, state: &GraspState, cycles: &[Cycle], dt: f64, commands: Vec<[f64; 4]>) -> Self {
        let collision_cycles = state.clearance.iter().filter(|&&d| d < 0.0).count();
        let contact_events = state.clearance.windows(2).filter(|w| w[0] >= 0.0 && w[1] < 0.0).count()
            + usize::from(state.clearance.first().is_some_and(|&d| d < 0.0));
        let mut times: Vec<f64> = cycles.iter().map(|c| c.time_us()).collect();
        Trial {
            mode: mode.to_string(),
            seed,
            completed: state.placed == state.objects.len(),
            completion_time: cycles.len() as f64 * dt,
            placed: state.placed,
            collision_cycles,
            contact_events,
            min_clearance: state.clearance.iter().copied().fold(f64::INFINITY, f64::min),
            attach_times: state.attach_times.clone(),
            max_cycle_time_us: times.iter().copied().fold(0.0, f64::max),
            median_cycle_time_us: median(&mut times),
            path: cycles.iter().map(|c| [c.reached[0], c.reached[1]]).collect(),
            commands,
            moves: state.moves.clone(),
            events: state.events.clone(),
        }
    }
}

/// The summary of one mode's trials.
pub fn summarise(mode: &str, runs: &[Trial]) -> ModeSummary {
    let times: Vec<f64> = runs.iter().map(|r| r.completion_time).collect();
    let (mean, sd) = mean_sd(&times);
    let mean_of = |value: fn(&Trial) -> usize| mean_sd(&runs.iter().map(|r| value(r) as f64).collect::<Vec<_>>()).0;
    ModeSummary {
        mode: mode.to_string(),
        trials: runs.len(),
        completed: runs.iter().filter(|r| r.completed).count(),
        completion_time_mean: mean,
        completion_time_sd: sd,
        collision_cycles_mean: mean_of(|r| r.collision_cycles),
        contact_events_mean: mean_of(|r| r.contact_events),
        min_clearance: runs.iter().map(|r| r.min_clearance).fold(f64::INFINITY, f64::min),
        max_cycle_time_us: runs.iter().map(|r| r.max_cycle_time_us).fold(0.0, f64::max),
    }
}

/// The summary table, one row per mode.
pub fn table(summaries: &[ModeSummary]) -> String {
    let mut out = format!(
        "{:<12} {:>7} {:>10} {:>18} {:>12} {:>10} {:>14} {:>14}\n",
        "mode", "trials", "completed", "completion s", "coll. cycles", "contacts", "min clear. mm", "max cycle us"
    );
    for s in summaries {
        out += &format!(
            "{:<12} {:>7} {:>10} {:>11.1} ± {:<4.1} {:>12.1} {:>10.1} {:>14.1} {:>14.0}\n",
            s.mode,
            s.trials,
            s.completed,
            s.completion_time_mean,
            s.completion_time_sd,
            s.collision_cycles_mean,
            s.contact_events_mean,
            1e3 * s.min_clearance,
            s.max_cycle_time_us
        );
    }
    out.trim_end().to_string()
}
