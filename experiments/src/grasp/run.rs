//! Running the grasping scenario: trials of every mode.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use oxotica_autonomy::{Cycle, InputShaperPlugin, PolicyLoop};
use oxotica_core::FrameRequest;
use oxotica_core::collision::placed_shape;
use oxotica_problems::EndPoseProblem;
use oxotica_problems::config::Config;
use oxotica_solvers::Problem;

use super::config::{GraspConfig, GraspModeConfig};
use super::grasp_frame::{GraspPoint, yaw_of};
use super::hooks::Hooks;
use super::metrics::{ModeSummary, Trial, summarise};
use super::objects::{GraspState, TrackedObject};
use super::operator::{Commands, LiveInput, Operator, read_commands};
use crate::scenario::ScenarioConfig as _;
use crate::scenario::{check_injected_task, check_shaper, check_task_map};
use oxotica_problems::TaskProblem;

pub struct GraspScenario {
    pub file: PathBuf,
    pub config: GraspConfig,
    pub problem_file: PathBuf,
    pub problem: Config,
}

impl GraspScenario {
    pub fn load(file: &Path) -> Result<Self> {
        let config = GraspConfig::from_file(file)?;
        let problem_file = crate::scenario::locate(file, "problem", &config.problem)?;
        let mut problem = Config::from_file(&problem_file)?;
        if let oxotica_problems::ProblemKind::EndPose(end_pose) = &mut problem.problem.kind {
            end_pose.dt = 1.0 / config.rate; // (a trajectory config is refused when composed)
        }
        let objects = config.objects.iter().enumerate().map(|(i, o)| (format!("objects[{i}].name"), &o.name));
        let order = config.order.iter().enumerate().map(|(i, name)| (format!("order[{i}]"), name));
        let posts = config.posts.iter().enumerate().map(|(i, name)| (format!("posts[{i}]"), name));
        for (key, name) in objects.chain(order.clone()).chain(posts) {
            if !problem.scene.iter().any(|o| &o.name == name) {
                bail!("{}: {key}: '{name}' is not a scene object of '{}'", file.display(), problem_file.display());
            }
        }
        for (key, name) in order {
            if !config.objects.iter().any(|o| &o.name == name) {
                bail!("{}: {key}: '{name}' is not one of `objects`", file.display());
            }
        }
        check_task_map(file, "reach_task", &config.reach_task, "EffPos", &problem, &problem_file)?;
        check_task_map(file, "orient_task", &config.orient_task, "EffOri", &problem, &problem_file)?;
        for (i, mode) in config.modes.iter().enumerate() {
            check_shaper(file, &format!("modes[{i}].shaper"), &mode.shaper)?;
            for (j, task) in mode.extra_costs.iter().enumerate() {
                check_injected_task(file, &format!("modes[{i}].extra_costs[{j}]"), task)?;
            }
        }
        Ok(GraspScenario { file: file.to_path_buf(), config, problem_file, problem })
    }

    /// The objects and posts as the scene of `problem` has them, nothing held or placed.
    fn build_state(&self, problem: &EndPoseProblem) -> Result<GraspState> {
        let c = &self.config;
        let scene = problem.scene();
        let find = |name: &str| scene.lookup(name).map_err(|e| anyhow::anyhow!("{}: {e}", self.file.display()));
        let mut objects = Vec::new();
        for o in &c.objects {
            let id = find(&o.name)?;
            let object = scene.object(id);
            let shape = object.shape().cloned().with_context(|| format!("object '{}' has no shape", o.name))?;
            objects.push(TrackedObject {
                name: o.name.clone(),
                id,
                colour: o.colour,
                grasp_yaw: o.grasp_yaw,
                symmetric: o.symmetric,
                pose: *object.pose(),
                shape,
                in_bin: false,
            });
        }
        let mut posts = Vec::new();
        for name in &c.posts {
            let id = find(name)?;
            let object = scene.object(id);
            posts.push((id, object.shape().cloned().context("posts need a shape")?, *object.pose()));
        }
        Ok(GraspState::new(objects, posts))
    }

    /// The state a trial starts from (for inspection and tests).
    pub fn initial_state(&self) -> Result<GraspState> {
        let composed = oxotica_problems::compose(self.problem.clone(), &self.problem_file)
            .and_then(oxotica_problems::Composed::end_pose)?;
        self.build_state(&composed.problem)
    }

    /// The gripper's yaw at the start state (where a live operator's yaw command starts).
    pub fn start_yaw(&self) -> Result<f64> {
        let mut problem = oxotica_problems::compose(self.problem.clone(), &self.problem_file)
            .and_then(oxotica_problems::Composed::end_pose)?
            .problem;
        let frame = problem.add_frame(FrameRequest::link(&self.config.grasp_frame))?;
        let start = problem.start().to_vec();
        problem.evaluate(&start, false)?;
        Ok(yaw_of(&problem.kinematics().pose(frame).rotation))
    }

    /// One trial of one mode with the operator's noise seeded by `seed`.
    pub fn trial(&self, mode: &GraspModeConfig, seed: u64) -> Result<(Trial, Vec<Cycle>)> {
        self.trial_with(mode, seed, None, &mut |_, _| {})
    }

    /// A trial driven live: `live(t)` gives cycle `t`'s `[vx, vy, vz, yaw]` (a gamepad, a
    /// browser, paced by the caller), `None` to stop; `progress` sees every cycle with the
    /// objects as it left them.
    pub fn trial_with(
        &self,
        mode: &GraspModeConfig,
        seed: u64,
        live: Option<LiveInput<'_>>,
        progress: &mut dyn FnMut(&Cycle, &GraspState),
    ) -> Result<(Trial, Vec<Cycle>)> {
        let c = &self.config;
        let mut problem_config = self.problem.clone();
        let mode_key = match c.modes.iter().position(|m| m.name == mode.name) {
            Some(i) => format!("modes[{i}]"),
            None => format!("mode '{}'", mode.name),
        };
        problem_config.problem.cost.extend(
            mode.extra_costs
                .iter()
                .enumerate()
                .map(|(j, task)| task.clone().injected_from(&self.file, format!("{mode_key}.extra_costs[{j}]"))),
        );
        let composed = oxotica_problems::compose(problem_config, &self.problem_file)
            .and_then(oxotica_problems::Composed::end_pose)?;
        let mut problem = composed.problem;
        let dt = 1.0 / c.rate;
        let mut state = self.build_state(&problem)?;
        let order = c
            .order
            .iter()
            .map(|n| {
                state
                    .objects
                    .iter()
                    .position(|o| &o.name == n)
                    .with_context(|| format!("order: '{n}' is not an object"))
            })
            .collect::<Result<Vec<_>>>()?;
        let frame = problem.add_frame(FrameRequest::link(&c.grasp_frame))?;
        let robot = problem.kinematics().robot().clone();
        let mut robot_shapes = Vec::new();
        for link in ["lwr_link_5", "lwr_link_6", "lwr_link_7", "lwr_gripper"] {
            let index = robot.model().link_index(link).context("the LWR's links")?;
            let id = problem.add_frame(FrameRequest::link(link))?;
            for collision in robot.model().links()[index].collisions() {
                if let Some(shape) = placed_shape(&collision.geometry, &collision.origin) {
                    robot_shapes.push((id, shape));
                }
            }
        }
        let orient = problem.task_id(&c.orient_task)?;
        let (_, shaper) = mode
            .shaper
            .build::<InputShaperPlugin>()
            .map_err(|e| anyhow::anyhow!("mode '{}': shaper.{}: {}", mode.name, e.path, e.message))?;
        let start = problem.start().to_vec();
        let space = GraspPoint::new(&c.grasp_frame);
        let mut policy = PolicyLoop::builder(problem, composed.solver, shaper, space)
            .goal_tasks(std::slice::from_ref(&c.reach_task))
            .log_history(false)
            .build()?;
        policy.problem_mut().evaluate(&start, false)?;
        let start_pose = *policy.problem().kinematics().pose(frame);
        state.grasp_pose = start_pose;
        state.operator_yaw = yaw_of(&start_pose.rotation);
        let operator = Operator::new(
            c.operator.clone(),
            c.bin.clone(),
            order,
            !mode.assisted,
            dt,
            seed,
            yaw_of(&start_pose.rotation),
        );
        let cycles_max = (c.time_limit / dt).ceil() as usize;
        let mut hooks = Hooks {
            frame,
            orient,
            assisted: mode.assisted,
            tolerance: c.tolerance.clone(),
            bin: c.bin.clone(),
            dt,
            robot_shapes,
            repulsion_radius: mode.repulsion_radius,
            t_end: cycles_max,
        };
        let replay = match &mode.input {
            Some(file) => {
                let key =
                    format!("modes[{}].input", self.config.modes.iter().position(|m| m.name == mode.name).unwrap_or(0));
                Some(read_commands(&crate::scenario::locate(&self.file, &key, file)?)?)
            }
            None => None,
        };
        let mut input = Commands { operator, replay, live, dt, commands: Vec::new() };
        let cycles = policy.run_with(&mut input, &mut hooks, &mut state, &start, cycles_max, progress)?;
        Ok((Trial::new(&mode.name, seed, &state, &cycles, dt, input.commands), cycles))
    }
}

/// Runs `trials` trials of every mode (seeds `seed`, `seed + 1`, ...).
pub fn run(file: &Path, trials: usize, seed: u64) -> Result<(GraspScenario, Vec<Trial>, Vec<ModeSummary>)> {
    if trials == 0 {
        bail!("trials: give at least 1");
    }
    let scenario = GraspScenario::load(file)?;
    let mut all = Vec::new();
    let mut summaries = Vec::new();
    for mode in &scenario.config.modes {
        let mut runs = Vec::new();
        for k in 0..trials {
            runs.push(scenario.trial(mode, seed + k as u64)?.0);
        }
        summaries.push(summarise(&mode.name, &runs));
        all.extend(runs);
    }
    Ok((scenario, all, summaries))
}
