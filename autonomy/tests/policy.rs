//! The policy loop on the planar 3-link arm: the tip's (x, y) is the task space, an EffPos
//! task takes the shaped goal. What the loop promises its scenarios: the input source and the
//! hooks share one context, this cycle's environment points reach the shaper through their own
//! channel, a swapped shaper starts over with the visible history, and Direct tracks the input.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use nalgebra::Point3;
use oxotica_autonomy::{
    BeforeShaping, CycleHooks, InputShaper, InputShaperPlugin, InputSource, PolicyLoop, RecordedInput, TaskSpace,
};
use oxotica_core::{FrameId, FrameRequest, Kinematics, KinematicsError};
use oxotica_problems::config::{Config, PluginConfig};
use oxotica_problems::{Composed, EndPoseProblem, TaskProblem, compose};
use oxotica_solvers::Solver;

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

/// The tip's position in the plane.
#[derive(Default)]
struct TipXy {
    tip: Option<FrameId>,
    /// Tip x in this band: the task value is undefined (`false`), or NaN with `nan_in_band`.
    blind_band: Option<(f64, f64)>,
    nan_in_band: bool,
}

impl TaskSpace for TipXy {
    fn dim(&self) -> usize {
        2
    }
    fn setup(&mut self, problem: &mut dyn TaskProblem) -> Result<(), KinematicsError> {
        self.tip = Some(problem.add_frame(FrameRequest::link("planar_tip"))?);
        Ok(())
    }
    fn phi(&self, kinematics: &Kinematics, out: &mut [f64]) -> bool {
        let p = kinematics.pose(self.tip.unwrap()).translation.vector;
        out.copy_from_slice(&[p.x, p.y]);
        match self.blind_band {
            Some((from, to)) if from < p.x && p.x < to && self.nan_in_band => {
                out[0] = f64::NAN;
                true
            }
            Some((from, to)) => !(from < p.x && p.x < to),
            None => true,
        }
    }
    fn task_to_world(&self, p: &[f64]) -> Point3<f64> {
        Point3::new(p[0], p[1], 0.0)
    }
    fn world_to_task(&self, p: &Point3<f64>, out: &mut [f64]) {
        out.copy_from_slice(&[p.x, p.y]);
    }
}

fn problem() -> (EndPoseProblem, Box<dyn Solver>) {
    let file = repo("configs/problems/inline-policy-test.yaml");
    let text = "robot:\n  urdf: ../robots/planar_3link.urdf\n  start: [0.3, 0.6, 0.6]\nproblem:\n  type: BoundedEndPose\n  cost:\n    - {map: EffPos, name: tip, goal: [0.8, 0.4, 0.0], params: {frame: planar_tip}}\n    - {map: JointPose, name: posture, rho: 1.0e-6, params: {nominal: [0.3, 0.6, 0.6]}}\nsolver:\n  type: LevenbergMarquardt\n";
    let composed = compose(Config::from_str(text, &file).unwrap(), &file).and_then(Composed::end_pose).unwrap();
    (composed.problem, composed.solver)
}

fn shaper(kind: &str) -> Box<dyn InputShaper> {
    PluginConfig::new(kind).build::<InputShaperPlugin>().unwrap().1
}

/// A short path of reachable tip points.
fn path(cycles: usize) -> Vec<Vec<f64>> {
    (0..cycles).map(|t| vec![0.7 + 0.01 * t as f64, 0.5 - 0.01 * t as f64]).collect()
}

/// Direct control of the tip: the goal of `tip` is the human's point.
fn direct_loop() -> PolicyLoop<TipXy> {
    let (problem, solver) = problem();
    PolicyLoop::builder(problem, solver, shaper("Direct"), TipXy::default())
        .goal_tasks(&["tip".to_string()])
        .build()
        .unwrap()
}

#[test]
fn direct_control_tracks_the_human_input() {
    let mut policy = direct_loop();
    let start = policy.problem().start().to_vec();
    let cycles = policy.run(&mut RecordedInput { points: path(10) }, &start, 100, &mut |_| {}).unwrap();
    assert_eq!(cycles.len(), 10, "the input ends the run");
    for c in &cycles {
        assert!((c.reached[0] - c.h[0]).abs() < 1e-4 && (c.reached[1] - c.h[1]).abs() < 1e-4, "{c:?}");
    }
}

/// What an input source and the hooks exchange.
#[derive(Default)]
struct Shared {
    written: Vec<usize>,
    read: Vec<usize>,
}

struct Source;

impl InputSource<Shared> for Source {
    fn next(&mut self, t: usize, phi: &[f64], shared: &mut Shared, h: &mut [f64]) -> bool {
        shared.written.push(t);
        h.copy_from_slice(phi);
        t < 5
    }
}

/// Gives one environment point on even cycles, none on odd ones; reads what the source wrote.
struct EvenPoints;

impl CycleHooks<Shared> for EvenPoints {
    fn before_shaping(&mut self, cycle: BeforeShaping<'_>, shared: &mut Shared) {
        assert!(cycle.environment.is_empty(), "the loop empties the channel every cycle");
        shared.read.push(*shared.written.last().unwrap());
        if cycle.t.is_multiple_of(2) {
            cycle.environment.extend_from_slice(&[cycle.t as f64, 0.0]);
        }
    }
}

/// Records what it is told.
struct Recorder(Arc<Mutex<Vec<String>>>);

impl InputShaper for Recorder {
    fn reset(&mut self, dim: usize) {
        self.0.lock().unwrap().push(format!("reset {dim}"));
    }
    fn observe(&mut self, point: &[f64]) {
        self.0.lock().unwrap().push(format!("observe {point:?}"));
    }
    fn set_current(&mut self, points: &[f64]) {
        self.0.lock().unwrap().push(format!("current {points:?}"));
    }
    fn shape(&mut self, _h: &[f64], _phi: &[f64], u: &mut [f64]) {
        u.fill(0.0);
    }
}

#[test]
fn the_source_and_the_hooks_share_one_context_and_points_of_the_cycle_replace_the_last() {
    let (problem, solver) = problem();
    let log = Arc::new(Mutex::new(Vec::new()));
    let mut policy = PolicyLoop::builder(problem, solver, Box::new(Recorder(log.clone())), TipXy::default())
        .log_history(false)
        .build()
        .unwrap();
    let start = policy.problem().start().to_vec();
    let mut shared = Shared::default();
    let cycles = policy.run_with(&mut Source, &mut EvenPoints, &mut shared, &start, 100, &mut |_, _| {}).unwrap();
    assert_eq!(cycles.len(), 5);
    assert_eq!(shared.read, vec![0, 1, 2, 3, 4], "each cycle's hooks see what its input wrote");
    let log = log.lock().unwrap().clone();
    assert_eq!(log[0], "reset 2");
    let current: Vec<&String> = log.iter().filter(|l| l.starts_with("current")).collect();
    assert_eq!(current, ["current [0.0, 0.0]", "current []", "current [2.0, 0.0]", "current []", "current [4.0, 0.0]"]);
    assert!(!log.iter().any(|l| l.starts_with("observe")), "no history logged");
}

#[test]
fn a_swapped_shaper_starts_over_with_the_visible_history() {
    let (problem, solver) = problem();
    let mut policy = PolicyLoop::builder(problem, solver, shaper("Direct"), TipXy::default())
        .goal_tasks(&["tip".to_string()])
        .history_delay(2)
        .build()
        .unwrap();
    let start = policy.problem().start().to_vec();
    policy.run(&mut RecordedInput { points: path(6) }, &start, 100, &mut |_| {}).unwrap();
    let visible = policy.problem().history().points().len();
    assert_eq!(visible, 6 - 2, "six points logged, two still delayed");
    let log = Arc::new(Mutex::new(Vec::new()));
    policy.set_shaper(Box::new(Recorder(log.clone())));
    let log = log.lock().unwrap().clone();
    assert_eq!(log[0], "reset 2");
    assert_eq!(log.iter().filter(|l| l.starts_with("observe")).count(), visible, "{log:?}");
}

#[test]
fn an_unknown_goal_task_is_an_error_at_build() {
    let (problem, solver) = problem();
    let e = PolicyLoop::builder(problem, solver, shaper("Direct"), TipXy::default())
        .goal_tasks(&["nozzle".to_string()])
        .build()
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("nozzle") && e.contains("tip, posture"), "{e}");
}

#[test]
fn a_non_finite_human_input_keeps_the_last_good_goal() {
    let mut policy = direct_loop();
    let start = policy.problem().start().to_vec();
    let mut points = path(6);
    points[2] = vec![f64::NAN, 0.5];
    points[3] = vec![0.7, f64::INFINITY];
    let cycles = policy.run(&mut RecordedInput { points }, &start, 100, &mut |_| {}).unwrap();
    let rejected: Vec<bool> = cycles.iter().map(|c| c.input_rejected).collect();
    assert_eq!(rejected, [false, false, true, true, false, false]);
    for c in &cycles[2..4] {
        assert_eq!(c.goal, cycles[1].goal, "the last good goal");
        assert!(c.x.iter().all(|v| v.is_finite()) && c.accepted, "{c:?}");
    }
    assert!((cycles[4].reached[0] - 0.74).abs() < 1e-4, "tracking resumes: {:?}", cycles[4]);
}

#[test]
fn an_undefined_task_value_keeps_the_last_one_and_the_loop_goes_on() {
    for nan_in_band in [false, true] {
        let (problem, solver) = problem();
        // The tip reaches x = 0.72 after cycle 2: phi is undefined at cycle 3 only.
        let space = TipXy { blind_band: Some((0.715, 0.725)), nan_in_band, ..TipXy::default() };
        let mut policy = PolicyLoop::builder(problem, solver, shaper("Direct"), space)
            .goal_tasks(&["tip".to_string()])
            .build()
            .unwrap();
        let start = policy.problem().start().to_vec();
        let cycles = policy.run(&mut RecordedInput { points: path(6) }, &start, 100, &mut |_| {}).unwrap();
        let undefined: Vec<bool> = cycles.iter().map(|c| c.task_value_undefined).collect();
        assert_eq!(undefined, [false, false, false, true, false, false], "nan: {nan_in_band}");
        assert_eq!(cycles[3].phi, cycles[2].phi, "the last defined task value stands in");
        assert!(cycles.iter().all(|c| c.goal.iter().all(|v| v.is_finite()) && c.accepted));
        assert!((cycles[3].reached[0] - 0.73).abs() < 1e-4, "tracking goes on: {:?}", cycles[3]);
    }
}

#[test]
fn an_undefined_task_value_at_the_start_is_an_error() {
    let (problem, solver) = problem();
    let space = TipXy { blind_band: Some((-10.0, 10.0)), ..TipXy::default() };
    let mut policy =
        PolicyLoop::builder(problem, solver, shaper("Direct"), space).goal_tasks(&["tip".to_string()]).build().unwrap();
    let start = policy.problem().start().to_vec();
    let error = policy.run(&mut RecordedInput { points: path(3) }, &start, 100, &mut |_| {}).unwrap_err();
    assert!(error.to_string().contains("undefined at the start state"), "{error}");
}
