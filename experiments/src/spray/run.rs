//! Running the spraying scenario: every mode's policy loop over the human input.

use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use oxotica_autonomy::{Cycle, InputShaperPlugin, InputSource, PolicyLoop, RecordedInput};
use oxotica_problems::config::{Config, PluginConfig};

use super::config::{ModeConfig, SprayConfig};
use super::deposition::{Deposition, mean_step, nominal_layer};
use super::input::read_input;
use super::metrics::{SprayMetrics, metrics};
use super::wall::Wall;
use crate::scenario::ScenarioConfig as _;
use crate::scenario::{check_injected_task, check_shaper, check_task_name};
use oxotica_problems::TaskProblem;

/// One mode run: its cycles, deposition and metrics.
pub struct ModeRun {
    pub metrics: SprayMetrics,
    pub cycles: Vec<Cycle>,
    pub deposition: Deposition,
}

/// A scenario file with its input and problem config read.
pub struct Scenario {
    pub file: PathBuf,
    pub config: SprayConfig,
    pub input: Vec<Vec<f64>>,
    pub problem_file: PathBuf,
    pub problem: Config,
}

impl Scenario {
    pub fn load(file: &Path) -> Result<Self> {
        let config = SprayConfig::from_file(file)?;
        let input_file = crate::scenario::locate(file, "input", &config.input)?;
        let input = read_input(&input_file)?;
        let problem_file = crate::scenario::locate(file, "problem", &config.problem)?;
        let mut problem = Config::from_file(&problem_file)?;
        // The control period is the scenario's: MotionSmooth differentiates over it.
        if let oxotica_problems::ProblemKind::EndPose(end_pose) = &mut problem.problem.kind {
            end_pose.dt = 1.0 / config.rate; // (a trajectory config is refused when composed)
        }
        check_against_problem(file, &config, &problem, &problem_file)?;
        if mean_step(&input) <= 0.0 {
            bail!(
                "'{}': the input never moves (the metrics' nominal layer needs a stroke: at least two distinct points)",
                input_file.display()
            );
        }
        Ok(Scenario { file: file.to_path_buf(), config, input, problem_file, problem })
    }

    /// The policy loop of `shaper` on `problem` over the wall, and its start state.
    fn policy(&self, problem: &Config, shaper: &PluginConfig, label: &str) -> Result<(PolicyLoop<Wall>, Vec<f64>)> {
        let composed = oxotica_problems::compose(problem.clone(), &self.problem_file)
            .and_then(oxotica_problems::Composed::end_pose)?;
        let (_, shaper) = shaper.build::<InputShaperPlugin>().map_err(|e| {
            anyhow::anyhow!("{}: mode '{label}': shaper.{}: {}", self.file.display(), e.path, e.message)
        })?;
        let wall = Wall::new(&self.config.wall, &self.config.nozzle_frame)?;
        let start = composed.problem.start().to_vec();
        let policy = PolicyLoop::builder(composed.problem, composed.solver, shaper, wall)
            .goal_tasks(&self.config.goal_tasks)
            .history_delay(self.config.history_delay)
            .build()?;
        Ok((policy, start))
    }

    /// Runs the policy loop over the whole input with `shaper` on `problem`.
    pub fn run_mode(
        &self,
        problem: &Config,
        shaper: &PluginConfig,
        label: &str,
        progress: &mut dyn FnMut(usize, usize),
    ) -> Result<Vec<Cycle>> {
        let (mut policy, start) = self.policy(problem, shaper, label)?;
        let total = self.input.len();
        let mut input = RecordedInput { points: self.input.clone() };
        Ok(policy.run(&mut input, &start, total, &mut |c| progress(c.t + 1, total))?)
    }

    /// Runs mode `mode` (a name of the scenario's `modes`) for at most `cycles` cycles with
    /// the human input from `input` (a live source: a person, a script) instead of the file's.
    pub fn run_mode_with(&self, mode: &str, input: &mut dyn InputSource<()>, cycles: usize) -> Result<ModeRun> {
        self.run_mode_live(mode, input, cycles, &mut |_| {})
    }

    /// [`Scenario::run_mode_with`], calling `progress` after every cycle (a live view).
    pub fn run_mode_live(
        &self,
        mode: &str,
        input: &mut dyn InputSource<()>,
        cycles: usize,
        progress: &mut dyn FnMut(&Cycle),
    ) -> Result<ModeRun> {
        let m = self.mode(mode)?;
        let (mut policy, start) = self.policy(&self.problem, &m.shaper, mode)?;
        let cycles = policy.run(input, &start, cycles, progress)?;
        // The nominal layer is the file input's: the same yardstick for every run of the scenario.
        Ok(self.scored(mode, cycles))
    }

    /// The mode of that name; the error lists the modes.
    pub fn mode(&self, mode: &str) -> Result<&ModeConfig> {
        let Some(m) = self.config.modes.iter().find(|m| m.name == mode) else {
            let names: Vec<&str> = self.config.modes.iter().map(|m| m.name.as_str()).collect();
            bail!("{}: no mode named '{mode}'; modes: {}", self.file.display(), names.join(", "));
        };
        Ok(m)
    }

    /// A mode's cycles with their deposition and metrics.
    pub fn scored(&self, mode: &str, cycles: Vec<Cycle>) -> ModeRun {
        let config = &self.config;
        let mut deposition = Deposition::new(config.wall.size, &config.deposition);
        for c in &cycles {
            deposition.deposit(&c.reached);
        }
        let layer = nominal_layer(deposition.sigma, mean_step(&self.input));
        let metrics = metrics(mode, &cycles, &deposition, &config.target_area, layer);
        ModeRun { metrics, cycles, deposition }
    }
}

/// What the scenario adds to its problem (goal task names, modes' shapers, the timing task)
/// is checked at load, so errors name the scenario file and key.
fn check_against_problem(file: &Path, config: &SprayConfig, problem: &Config, problem_file: &Path) -> Result<()> {
    for (i, name) in config.goal_tasks.iter().enumerate() {
        check_task_name(file, &format!("goal_tasks[{i}]"), name, problem, problem_file)?;
    }
    for (i, mode) in config.modes.iter().enumerate() {
        check_shaper(file, &format!("modes[{i}].shaper"), &mode.shaper)?;
    }
    if let Some(timing) = &config.timing {
        check_injected_task(file, "timing.inequality", &timing.inequality)?;
        if !config.modes.iter().any(|m| m.name == timing.modulation_mode) {
            bail!("{}: timing.modulation_mode: '{}' is not a mode", file.display(), timing.modulation_mode);
        }
    }
    Ok(())
}

/// Runs every mode of a scenario file on its input.
pub fn run(file: &Path, progress: &mut dyn FnMut(&str, usize, usize)) -> Result<(Scenario, Vec<ModeRun>)> {
    let scenario = Scenario::load(file)?;
    let mut runs = Vec::with_capacity(scenario.config.modes.len());
    for mode in &scenario.config.modes {
        let cycles = scenario
            .run_mode(&scenario.problem, &mode.shaper, &mode.name, &mut |t, total| progress(&mode.name, t, total))?;
        runs.push(scenario.scored(&mode.name, cycles));
    }
    Ok((scenario, runs))
}
