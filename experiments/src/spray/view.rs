//! A spraying run as a run file for the viewer: the robot, the wall with its deposition grid,
//! and each mode's cycles.

use anyhow::{Context, Result};
use oxotica_autonomy::TaskSpace;

use super::deposition::{mean_step, nominal_layer};
use super::run::{ModeRun, Scenario};
use super::wall::Wall;
use crate::run_file::{RunFile, RunView, WallView, cycle_view};
use oxotica_problems::TaskProblem;

impl Scenario {
    /// An empty run file for this scenario (robot, scene, wall), to which runs are added.
    pub fn run_file_header(&self, kind: &str) -> Result<RunFile> {
        let composed = oxotica_problems::compose(self.problem.clone(), &self.problem_file)
            .and_then(oxotica_problems::Composed::end_pose)?;
        let problem = &composed.problem;
        let title = format!("spraying: {}", self.file.display());
        let mut file = RunFile::new(kind, &title, self.config.rate, problem.kinematics().robot(), problem.scene());
        let c = &self.config;
        let (u, v) = c.wall.unit_axes().map_err(|e| anyhow::anyhow!("{}: {e}", self.file.display()))?;
        let robot = problem.kinematics().robot();
        let nozzle_link = robot.model().link_index(&c.nozzle_frame).with_context(|| {
            format!("{}: nozzle_frame: '{}' is not a link of the robot", self.file.display(), c.nozzle_frame)
        })?;
        let sigma = c.deposition.standoff * c.deposition.cone_half_angle.tan() / 2.0;
        file.wall = Some(WallView {
            origin: c.wall.origin,
            u: [u.x, u.y, u.z],
            v: [v.x, v.y, v.z],
            size: c.wall.size,
            cell: c.deposition.cell,
            sigma,
            nominal_layer: nominal_layer(sigma, mean_step(&self.input)),
            target_area: [c.target_area.min, c.target_area.max],
            nozzle_link,
            cone_half_angle: c.deposition.cone_half_angle,
        });
        Ok(file)
    }

    /// A mode's run in the viewer's terms.
    pub fn run_view(&self, run: &ModeRun) -> Result<RunView> {
        let wall = Wall::new(&self.config.wall, &self.config.nozzle_frame)?;
        Ok(RunView {
            name: run.metrics.mode.clone(),
            cycles: run.cycles.iter().map(|c| cycle_view(c, &|p| wall.task_to_world(p))).collect(),
            metrics: serde_json::to_value(&run.metrics)?,
        })
    }

    /// The whole run file of `runs`.
    pub fn run_file(&self, runs: &[ModeRun]) -> Result<RunFile> {
        let mut file = self.run_file_header("spray")?;
        file.runs = runs.iter().map(|r| self.run_view(r)).collect::<Result<_>>()?;
        Ok(file)
    }
}
