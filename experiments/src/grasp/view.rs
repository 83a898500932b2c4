//! Grasping trials as a run file for the viewer: the robot, the table, posts, objects and bin,
//! and each trial's cycles with the objects it moved and its attach and release events.

use anyhow::{Context, Result};
use nalgebra::Point3;
use oxotica_autonomy::Cycle;

use super::metrics::Trial;
use super::run::GraspScenario;
use crate::run_file::{BinView, RunFile, RunView, cycle_view, pose, scene_view};

impl GraspScenario {
    /// The run file of `trials` (each with its cycles), one run per trial.
    pub fn run_file(&self, trials: &[(Trial, Vec<Cycle>)]) -> Result<RunFile> {
        let composed = oxotica_problems::compose(self.problem.clone(), &self.problem_file)?;
        let problem = &composed.problem;
        let title = format!("grasping: {}", self.file.display());
        let mut file = RunFile::new("grasp", &title, self.config.rate, problem.kinematics().robot(), problem.scene());
        let (_, drawn) = scene_view(problem.scene());
        let state = self.initial_state()?;
        // The viewer's index of each tracked object, and the objects' colours.
        let mut shape_of = Vec::with_capacity(state.objects.len());
        for (object, config) in state.objects.iter().zip(&self.config.objects) {
            let index = drawn[object.id.index()].with_context(|| format!("object '{}' has no shape", object.name))?;
            let [r, g, b] = config.colour.map(|c| c as f64 / 255.0);
            file.scene[index].rgba = Some([r, g, b, 1.0]);
            shape_of.push(index);
        }
        let bin = &self.config.bin;
        file.bin = Some(BinView { centre: bin.centre, half_size: bin.half_size, release_height: bin.release_height });
        let world = |p: &[f64]| Point3::new(p[0], p[1], p[2]);
        for (trial, cycles) in trials {
            let mut views: Vec<_> = cycles.iter().map(|c| cycle_view(c, &world)).collect();
            for (t, object, moved) in &trial.moves {
                if let Some(view) = views.get_mut(*t) {
                    view.moved.push((shape_of[*object], pose(moved)));
                }
            }
            for (t, event) in &trial.events {
                if let Some(view) = views.get_mut(*t) {
                    view.events.push(event.clone());
                }
            }
            file.runs.push(RunView {
                name: format!("{} (seed {})", trial.mode, trial.seed),
                cycles: views,
                metrics: serde_json::to_value(trial)?,
            });
        }
        Ok(file)
    }
}
