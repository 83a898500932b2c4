//! The registry-wide finite-difference suite, beside the maps: every registered task map,
//! built from its example parameters on the bundled LWR, checked at 200 seeded random states.

use nalgebra::DMatrixViewMut;
use oxotica_core::task_map::set_row;
use oxotica_core::testing::{JACOBIAN_TOLERANCE, check_jacobian};
use oxotica_core::{EvalContext, FrameId, FrameRequest, Kinematics, Scene, TaskMap, TaskMapError, TaskMapPlugin};

mod support;
use support::{build_example, lwr, plugin};

const EXPECTED: [&str; 15] = [
    "AvoidLookAtSphere",
    "CollisionDistance",
    "Distance",
    "EffAxisAlign",
    "EffFrame",
    "EffOri",
    "EffPos",
    "GazeAt",
    "JointLimit",
    "JointPose",
    "LookAt",
    "MotionSmooth",
    "PointToPlane",
    "SelfCollision",
    "StandoffDist",
];

/// Every registered map (the crate under test linked).
fn registered() -> Vec<&'static TaskMapPlugin> {
    oxotica_task_maps::link();
    TaskMapPlugin::all()
}

#[test]
fn every_expected_map_is_registered_exactly_once() {
    let names: Vec<&str> = registered().iter().map(|p| p.name).collect();
    for expected in EXPECTED {
        assert_eq!(names.iter().filter(|&&n| n == expected).count(), 1, "{expected} in {names:?}");
    }
}

#[test]
fn every_registered_map_matches_finite_differences() {
    let mut failures = Vec::new();
    for plugin in registered() {
        let mut map = build_example(plugin).unwrap_or_else(|e| panic!("{}: example params: {e}", plugin.name));
        let report =
            check_jacobian(map.as_mut(), lwr(), 200, 2024).unwrap_or_else(|e| panic!("{}: setup: {e}", plugin.name));
        println!(
            "{:<18} rows {:>3}  max abs {:.2e}  max rel {:.2e}  skipped {}",
            plugin.name, report.rows, report.max_abs_error, report.max_rel_error, report.skipped
        );
        assert!(report.rows > 0, "{} produced no rows", plugin.name);
        if !report.passed() {
            failures.push(format!("{}: {report:?}", plugin.name));
        }
    }
    assert!(failures.is_empty(), "tolerance {JACOBIAN_TOLERANCE}:\n{}", failures.join("\n"));
}

/// Wraps a map and breaks its Jacobian in one way.
struct Broken {
    inner: Box<dyn TaskMap>,
    breakage: Breakage,
}

#[derive(Clone, Copy, Debug)]
enum Breakage {
    /// A sign error in the whole Jacobian.
    FlipSign,
    /// A slightly wrong scale, as from a dropped small term.
    Scale(f64),
    /// The column of the joint that matters most at this state missing.
    DropLargestColumn,
}

impl TaskMap for Broken {
    fn setup(&mut self, kinematics: &mut Kinematics, scene: &Scene) -> Result<(), TaskMapError> {
        self.inner.setup(kinematics, scene)
    }
    fn dim(&self, ctx: &EvalContext) -> usize {
        self.inner.dim(ctx)
    }
    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        match jacobian {
            None => self.inner.update(ctx, phi, None),
            Some(mut j) => {
                self.inner.update(ctx, phi, Some(j.as_view_mut()));
                match self.breakage {
                    Breakage::FlipSign => j.neg_mut(),
                    Breakage::Scale(s) => j *= s,
                    Breakage::DropLargestColumn => {
                        let norms: Vec<f64> = j.column_iter().map(|c| c.amax()).collect();
                        let largest = (0..norms.len()).max_by(|&a, &b| norms[a].total_cmp(&norms[b])).unwrap();
                        j.column_mut(largest).fill(0.0);
                    }
                }
            }
        }
    }
    fn differentiable_at(&self, ctx: &EvalContext) -> bool {
        self.inner.differentiable_at(ctx)
    }
}

#[test]
fn a_broken_jacobian_of_any_registered_map_is_caught() {
    for plugin in registered() {
        for breakage in [Breakage::FlipSign, Breakage::Scale(1.0 + 1e-4), Breakage::DropLargestColumn] {
            let mut broken = Broken { inner: build_example(plugin).unwrap(), breakage };
            let report = check_jacobian(&mut broken, lwr(), 50, 7).unwrap();
            assert!(!report.passed(), "{} with {breakage:?} passed: {report:?}", plugin.name);
        }
    }
}

/// LookAt written with the rotational term of `dp/dx = R^T ([t - o] J_w - J_v)` forgotten.
struct LookAtWithoutRotation {
    frame: Option<FrameId>,
    target: nalgebra::Point3<f64>,
}

impl TaskMap for LookAtWithoutRotation {
    fn setup(&mut self, kinematics: &mut Kinematics, _scene: &Scene) -> Result<(), TaskMapError> {
        self.frame = Some(kinematics.add_frame(FrameRequest::link("lwr_spray_nozzle"))?);
        Ok(())
    }
    fn dim(&self, _ctx: &EvalContext) -> usize {
        2
    }
    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>) {
        let frame = self.frame.unwrap();
        let pose = ctx.kinematics.pose(frame);
        let p = pose.inverse_transform_point(&self.target);
        phi.copy_from_slice(&[p.x, p.y]);
        if let Some(mut j) = jacobian {
            for row in 0..2 {
                let d = pose.rotation * nalgebra::Vector3::ith(row, 1.0);
                set_row(&mut j, row, ctx.kinematics.frame_jacobian(frame), &-d, &nalgebra::Vector3::zeros());
            }
        }
    }
}

#[test]
fn a_map_with_a_missing_term_is_caught() {
    let mut map = LookAtWithoutRotation { frame: None, target: nalgebra::Point3::new(0.9, 0.1, 0.8) };
    let report = check_jacobian(&mut map, lwr(), 50, 3).unwrap();
    assert!(!report.passed());
    assert!(report.max_rel_error > 1e-2, "{report:?}");
}

#[test]
fn skipping_too_many_states_fails() {
    struct NeverDifferentiable(Box<dyn TaskMap>);
    impl TaskMap for NeverDifferentiable {
        fn setup(&mut self, k: &mut Kinematics, s: &Scene) -> Result<(), TaskMapError> {
            self.0.setup(k, s)
        }
        fn dim(&self, ctx: &EvalContext) -> usize {
            self.0.dim(ctx)
        }
        fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], j: Option<DMatrixViewMut<'_, f64>>) {
            self.0.update(ctx, phi, j)
        }
        fn differentiable_at(&self, ctx: &EvalContext) -> bool {
            ctx.x[0] > 0.5 // about 40% of the LWR's joint-1 range
        }
    }
    let mut map = NeverDifferentiable(build_example(plugin("EffPos")).unwrap());
    let report = check_jacobian(&mut map, lwr(), 100, 5).unwrap();
    assert!(report.skipped > 5 && report.max_rel_error <= JACOBIAN_TOLERANCE);
    assert!(!report.passed(), "{report:?}");
}
