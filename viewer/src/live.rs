//! The scenarios `oxotica serve` runs live: spraying (the person's point on the wall, moved by
//! velocity or put by a drag) and grasping (the person's end-effector velocity and gripper
//! yaw rate, as the gamepad feature's operator), each paced by the server's [`Pacer`] and
//! streamed cycle by cycle.

use std::path::Path;

use anyhow::{Context, Result, bail};
use oxotica_autonomy::{InputSource, TaskSpace};
use oxotica_experiments::grasp::GraspScenario;
use oxotica_experiments::run_file::{CycleView, RunFile, cycle_view};
use oxotica_experiments::spray::{Scenario, Wall, input_csv, mean_step};

use crate::serve::{FinishedRun, Pacer};

/// The longest a single run may last, cycles (an hour at 50 Hz): the recording stays bounded.
const MAX_RUN_CYCLES: usize = 180_000;

/// A scenario run live: its modes, the person's input axes, one run at a time.
pub(crate) trait LiveScenario {
    fn kind(&self) -> &'static str;
    fn modes(&self) -> Vec<String>;
    /// Top speed of each axis of the person's velocity command.
    fn speeds(&self) -> Vec<f64>;
    /// The run file the session's runs are added to.
    fn header(&self) -> Result<RunFile>;
    /// One run of `mode`, paced by `pacer`, each cycle streamed; `None` if it ended before
    /// its first cycle.
    fn run(&self, mode: &str, pacer: &mut Pacer<'_>, stream: &mut dyn FnMut(&CycleView))
    -> Result<Option<FinishedRun>>;
}

/// A spraying or a grasping scenario file, told apart by its frame key.
pub(crate) fn load_scenario(path: &Path) -> Result<Box<dyn LiveScenario>> {
    let text = oxotica_core::files::read_text(path).with_context(|| format!("cannot read '{}'", path.display()))?;
    let value: serde_yaml_ng::Value =
        serde_yaml_ng::from_str(&text).with_context(|| format!("'{}' is not YAML", path.display()))?;
    if value.get("nozzle_frame").is_some() {
        let scenario = Scenario::load(path)?;
        let wall = Wall::new(&scenario.config.wall, &scenario.config.nozzle_frame)?;
        // The bundled path's own pace: how fast the scenario's person moves.
        let speed = mean_step(&scenario.input) * scenario.config.rate;
        Ok(Box::new(SprayLive { scenario, wall, speed }))
    } else if value.get("grasp_frame").is_some() {
        let scenario = GraspScenario::load(path)?;
        let (_, shape_of) = scenario.run_file_header("live")?;
        let start_yaw = scenario.start_yaw()?;
        Ok(Box::new(GraspLive { scenario, shape_of, start_yaw }))
    } else {
        bail!(
            "'{}': neither a spraying scenario (it has no `nozzle_frame`) nor a grasping one (no `grasp_frame`)",
            path.display()
        )
    }
}

struct SprayLive {
    scenario: Scenario,
    wall: Wall,
    speed: f64,
}

/// The person at the browser as the spraying loop's input: a point on the wall.
struct WallPoint<'p, 'a> {
    pacer: &'p mut Pacer<'a>,
    size: [f64; 2],
    h: [f64; 2],
}

impl InputSource for WallPoint<'_, '_> {
    fn next(&mut self, t: usize, phi: &[f64], _: &mut (), h: &mut [f64]) -> bool {
        let dt = self.pacer.dt();
        let Some(mut control) = self.pacer.next(t) else { return false };
        if t == 0 {
            self.h = [phi[0], phi[1]]; // the person starts where the nozzle points
        }
        match control.point.take() {
            Some(p) => self.h = p,
            None => {
                for k in 0..2 {
                    self.h[k] = (self.h[k] + control.velocity[k] * dt).clamp(0.0, self.size[k]);
                }
            }
        }
        h.copy_from_slice(&self.h);
        true
    }
}

impl LiveScenario for SprayLive {
    fn kind(&self) -> &'static str {
        "spray"
    }
    fn modes(&self) -> Vec<String> {
        self.scenario.config.modes.iter().map(|m| m.name.clone()).collect()
    }
    fn speeds(&self) -> Vec<f64> {
        vec![self.speed; 2]
    }
    fn header(&self) -> Result<RunFile> {
        self.scenario.run_file_header("live")
    }
    fn run(
        &self,
        mode: &str,
        pacer: &mut Pacer<'_>,
        stream: &mut dyn FnMut(&CycleView),
    ) -> Result<Option<FinishedRun>> {
        let mut input = WallPoint { pacer, size: self.scenario.config.wall.size, h: [0.0; 2] };
        let mut progress = |c: &oxotica_autonomy::Cycle| stream(&cycle_view(c, &|p| self.wall.task_to_world(p)));
        let run = self.scenario.run_mode_live(mode, &mut input, MAX_RUN_CYCLES, &mut progress)?;
        if run.cycles.is_empty() {
            return Ok(None);
        }
        let input_csv = input_csv(run.cycles.iter().map(|c| c.h.as_slice()));
        let cycle_us = run.cycles.iter().map(|c| c.time_us()).collect();
        Ok(Some(FinishedRun { view: self.scenario.run_view(&run)?, input_csv, cycle_us }))
    }
}

struct GraspLive {
    scenario: GraspScenario,
    shape_of: Vec<usize>,
    start_yaw: f64,
}

impl LiveScenario for GraspLive {
    fn kind(&self) -> &'static str {
        "grasp"
    }
    fn modes(&self) -> Vec<String> {
        self.scenario.config.modes.iter().map(|m| m.name.clone()).collect()
    }
    /// `vx, vy, vz` (m/s, world axes) and the gripper's yaw rate (rad/s).
    fn speeds(&self) -> Vec<f64> {
        let operator = &self.scenario.config.operator;
        vec![operator.speed, operator.speed, operator.speed, operator.yaw_rate]
    }
    fn header(&self) -> Result<RunFile> {
        Ok(self.scenario.run_file_header("live")?.0)
    }
    fn run(
        &self,
        mode: &str,
        pacer: &mut Pacer<'_>,
        stream: &mut dyn FnMut(&CycleView),
    ) -> Result<Option<FinishedRun>> {
        let config = self.scenario.config.modes.iter().find(|m| m.name == mode).context("a mode of the scenario")?;
        let dt = pacer.dt();
        let mut yaw = self.start_yaw;
        let mut live = |t: usize| {
            let control = pacer.next(t)?;
            let v = &control.velocity;
            yaw += v[3] * dt;
            Some([v[0], v[1], v[2], yaw])
        };
        let mut progress = |c: &oxotica_autonomy::Cycle, state: &oxotica_experiments::grasp::GraspState| {
            stream(&self.scenario.live_cycle_view(c, state, &self.shape_of))
        };
        let (trial, cycles) = self.scenario.trial_with(config, 0, Some(&mut live), &mut progress)?;
        if cycles.is_empty() {
            return Ok(None);
        }
        let cycle_us = cycles.iter().map(|c| c.time_us()).collect();
        let view = self.scenario.run_view(&trial, &cycles, &self.shape_of)?;
        let input_csv = oxotica_experiments::grasp::commands_csv(&trial.commands);
        Ok(Some(FinishedRun { view, input_csv, cycle_us }))
    }
}
