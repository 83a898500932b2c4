//! Grasping trials as a run file for the viewer: the robot, the table, posts, objects and bin,
//! and each trial's cycles with the objects it moved and its attach and release events.

use anyhow::{Context, Result};
use nalgebra::Point3;
use oxotica_autonomy::Cycle;

use super::metrics::Trial;
use super::objects::GraspState;
use super::run::GraspScenario;
use crate::run_file::{BinView, CycleView, RunFile, RunView, cycle_view, pose, scene_view};
use oxotica_problems::TaskProblem;

impl GraspScenario {
    /// An empty run file for this scenario (robot, the scene with the objects' colours, the
    /// bin), and the run file's scene index of each of the scenario's objects.
    pub fn run_file_header(&self, kind: &str) -> Result<(RunFile, Vec<usize>)> {
        let composed = oxotica_problems::compose(self.problem.clone(), &self.problem_file)
            .and_then(oxotica_problems::Composed::end_pose)?;
        let problem = &composed.problem;
        let title = format!("grasping: {}", self.file.display());
        let mut file = RunFile::new(kind, &title, self.config.rate, problem.kinematics().robot(), problem.scene());
        let (_, drawn) = scene_view(problem.scene());
        let state = self.initial_state()?;
        let mut shape_of = Vec::with_capacity(state.objects.len());
        for (object, config) in state.objects.iter().zip(&self.config.objects) {
            let index = drawn[object.id.index()].with_context(|| format!("object '{}' has no shape", object.name))?;
            let [r, g, b] = config.colour.map(|c| c as f64 / 255.0);
            file.scene[index].rgba = Some([r, g, b, 1.0]);
            shape_of.push(index);
        }
        let bin = &self.config.bin;
        file.bin = Some(BinView { centre: bin.centre, half_size: bin.half_size, release_height: bin.release_height });
        Ok((file, shape_of))
    }

    /// A trial's cycles in the viewer's terms, with its objects' moves and its events;
    /// `shape_of` from [`GraspScenario::run_file_header`].
    pub fn run_view(&self, trial: &Trial, cycles: &[Cycle], shape_of: &[usize]) -> Result<RunView> {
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
        Ok(RunView {
            name: format!("{} (seed {})", trial.mode, trial.seed),
            cycles: views,
            metrics: serde_json::to_value(trial)?,
        })
    }

    /// A cycle as it happens, for a live view: its objects' moves and events this cycle.
    pub fn live_cycle_view(&self, cycle: &Cycle, state: &GraspState, shape_of: &[usize]) -> CycleView {
        let mut view = cycle_view(cycle, &world);
        // This cycle's entries are the last ones, in the order they happened.
        let moves = state.moves.iter().rposition(|(t, ..)| *t != cycle.t).map_or(0, |i| i + 1);
        view.moved.extend(state.moves[moves..].iter().map(|(_, i, p)| (shape_of[*i], pose(p))));
        let events = state.events.iter().rposition(|(t, _)| *t != cycle.t).map_or(0, |i| i + 1);
        view.events.extend(state.events[events..].iter().map(|(_, e)| e.clone()));
        view
    }

    /// The run file of `trials` (each with its cycles), one run per trial.
    pub fn run_file(&self, trials: &[(Trial, Vec<Cycle>)]) -> Result<RunFile> {
        let (mut file, shape_of) = self.run_file_header("grasp")?;
        for (trial, cycles) in trials {
            file.runs.push(self.run_view(trial, cycles, &shape_of)?);
        }
        Ok(file)
    }
}

/// The grasping task space is the world.
fn world(p: &[f64]) -> Point3<f64> {
    Point3::new(p[0], p[1], p[2])
}
