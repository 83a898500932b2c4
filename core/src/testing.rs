//! The finite-difference Jacobian suite, and a small evaluation environment for testing maps.
//!
//! [`check_jacobian`] compares a map's analytic Jacobian with central differences of its `phi`
//! at seeded random states within the joint limits. An entry passes when
//! `|J - J_fd| <= 1e-6 * max(1, |J|)`. States the map declares non-differentiable
//! ([`TaskMap::differentiable_at`]) are skipped and counted; a map that skips more than 5% of
//! the states fails.

use std::sync::Arc;

use nalgebra::{DMatrix, Isometry3, Point3, UnitQuaternion, Vector3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

use crate::kinematics::Kinematics;
use crate::robot::{Geometry, Robot};
use crate::scene::Scene;
use crate::task_map::{EvalContext, RecentStates, TaskMap, TaskMapError};

/// Relative tolerance per Jacobian entry.
pub const JACOBIAN_TOLERANCE: f64 = 1e-6;
/// Central-difference step.
pub const FD_STEP: f64 = 1e-6;
/// Largest share of states a map may declare non-differentiable.
pub const MAX_SKIPPED_SHARE: f64 = 0.05;

/// A robot with its kinematics, a scene (with its environment history) and recent states: what
/// a map needs to be evaluated outside a problem.
pub struct TestEnvironment {
    pub kinematics: Kinematics,
    pub scene: Scene,
    pub recent: RecentStates,
    pub dt: f64,
}

impl TestEnvironment {
    /// Empty scene and history, the robot at rest at zero, 50 Hz.
    pub fn new(robot: Arc<Robot>) -> Self {
        let recent = RecentStates::at_rest(&vec![0.0; robot.dof()]);
        TestEnvironment { kinematics: Kinematics::new(robot), scene: Scene::new(), recent, dt: 0.02 }
    }

    /// The environment the registry-wide suite uses: a few obstacles around an arm standing at
    /// the origin (two boxes, a sphere, a capsule, a floor below the base), a target marker, 40
    /// history points on a wall at x = 0.9 m, and three random recent states.
    ///
    /// No cylinder: parry's GJK stops at a relative gap of ~1e-8 on curved support maps, so a
    /// cylinder's distance is too coarse for a 1e-6 finite-difference check (spheres, capsules,
    /// boxes and half-spaces are computed exactly).
    pub fn standard(robot: Arc<Robot>) -> Self {
        let mut env = TestEnvironment::new(robot.clone());
        let pose = |x: f64, y: f64, z: f64, yaw: f64| {
            Isometry3::from_parts(
                nalgebra::Translation3::new(x, y, z),
                UnitQuaternion::from_euler_angles(0.2, -0.1, yaw),
            )
        };
        let objects = [
            ("test_box", pose(0.6, 0.3, 0.5, 0.4), Some(Geometry::Box { size: Vector3::new(0.2, 0.3, 0.25) })),
            ("test_sphere", pose(-0.4, 0.5, 0.9, 0.0), Some(Geometry::Sphere { radius: 0.12 })),
            ("test_cuboid", pose(0.1, -0.6, 0.7, 1.0), Some(Geometry::Box { size: Vector3::new(0.1, 0.1, 0.5) })),
            ("test_capsule", pose(-0.5, -0.4, 1.3, -0.6), Some(Geometry::Capsule { radius: 0.06, length: 0.3 })),
            ("test_floor", Isometry3::translation(0.0, 0.0, -0.05), Some(Geometry::HalfSpace { normal: Vector3::z() })),
            ("test_target", Isometry3::translation(0.9, 0.1, 0.8), None),
        ];
        for (name, pose, geometry) in objects {
            env.scene.add(name, pose, geometry, true).expect("distinct names");
        }
        for k in 0..40 {
            let (y, z) = (-0.6 + 0.03 * k as f64, 0.5 + 0.4 * (0.3 * k as f64).sin());
            env.scene.history_mut().log(Point3::new(0.9, y, z));
        }
        let mut rng = StdRng::seed_from_u64(99);
        for _ in 0..3 {
            env.recent.push(&random_state(&robot, &mut rng));
        }
        env
    }

    /// Sets the map up against this environment's kinematics and scene.
    pub fn setup(&mut self, map: &mut dyn TaskMap) -> Result<(), TaskMapError> {
        map.setup(&mut self.kinematics, &self.scene)
    }

    /// Updates the kinematics (with Jacobians) at `x`. Panics on an invalid state: tests pass
    /// valid ones.
    pub fn update(&mut self, x: &[f64]) {
        self.kinematics.update(x).expect("a valid state");
        self.kinematics.update_jacobians();
    }

    /// The context at the state of the last [`TestEnvironment::update`].
    pub fn context(&self) -> EvalContext<'_> {
        EvalContext {
            x: self.kinematics.state(),
            kinematics: &self.kinematics,
            scene: &self.scene,
            recent: &self.recent,
            dt: self.dt,
        }
    }

    /// Evaluates `phi` (and the Jacobian when asked) at `x`, sizing the buffers.
    pub fn evaluate(
        &mut self,
        map: &mut dyn TaskMap,
        x: &[f64],
        phi: &mut Vec<f64>,
        jacobian: Option<&mut DMatrix<f64>>,
    ) {
        self.update(x);
        let ctx = self.context();
        let m = map.dim(&ctx);
        phi.resize(m, 0.0);
        match jacobian {
            Some(j) => {
                j.resize_mut(m, x.len(), 0.0);
                j.fill(0.0);
                map.update(&ctx, phi, Some(j.as_view_mut()));
            }
            None => map.update(&ctx, phi, None),
        }
    }
}

/// A uniformly random state within the position limits (unbounded joints in `[-pi, pi]`).
pub fn random_state(robot: &Robot, rng: &mut StdRng) -> Vec<f64> {
    let unit: Vec<f64> = (0..robot.dof()).map(|_| rng.random::<f64>()).collect();
    robot.state_from_unit_cube(&unit)
}

/// The worst Jacobian entry found.
#[derive(Debug, Clone, PartialEq)]
pub struct WorstEntry {
    pub state: Vec<f64>,
    pub row: usize,
    pub column: usize,
    pub analytic: f64,
    pub numeric: f64,
}

/// The outcome of [`check_jacobian`].
#[derive(Debug, Clone, PartialEq)]
pub struct JacobianReport {
    pub samples: usize,
    /// States compared; `samples - skipped`.
    pub checked: usize,
    /// States the map declared non-differentiable.
    pub skipped: usize,
    /// Largest number of rows seen.
    pub rows: usize,
    pub max_abs_error: f64,
    /// Largest `|J - J_fd| / max(1, |J|)`.
    pub max_rel_error: f64,
    pub worst: Option<WorstEntry>,
    /// Problems that fail the check whatever the errors: `phi` that differs with and without
    /// the Jacobian, a dimension that changes under a tiny step, non-finite values.
    pub inconsistencies: Vec<String>,
}

impl JacobianReport {
    pub fn passed(&self) -> bool {
        self.checked > 0
            && self.inconsistencies.is_empty()
            && self.max_rel_error <= JACOBIAN_TOLERANCE
            && (self.skipped as f64) <= MAX_SKIPPED_SHARE * self.samples as f64
    }
}

/// Checks a map on `robot` in the [`TestEnvironment::standard`] environment.
pub fn check_jacobian(
    map: &mut dyn TaskMap,
    robot: Arc<Robot>,
    samples: usize,
    seed: u64,
) -> Result<JacobianReport, TaskMapError> {
    let mut env = TestEnvironment::standard(robot);
    check_jacobian_in(map, &mut env, samples, seed)
}

/// Checks a map in a given environment.
pub fn check_jacobian_in(
    map: &mut dyn TaskMap,
    env: &mut TestEnvironment,
    samples: usize,
    seed: u64,
) -> Result<JacobianReport, TaskMapError> {
    env.setup(map)?;
    let robot = env.kinematics.robot().clone();
    let n = robot.dof();
    let mut rng = StdRng::seed_from_u64(seed);
    let mut report = JacobianReport {
        samples,
        checked: 0,
        skipped: 0,
        rows: 0,
        max_abs_error: 0.0,
        max_rel_error: 0.0,
        worst: None,
        inconsistencies: Vec::new(),
    };
    let (mut phi, mut phi_only, mut plus, mut minus) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut jacobian = DMatrix::zeros(0, n);
    for _ in 0..samples {
        let x = random_state(&robot, &mut rng);
        env.update(&x);
        if !map.differentiable_at(&env.context()) {
            report.skipped += 1;
            continue;
        }
        report.checked += 1;
        env.evaluate(map, &x, &mut phi, Some(&mut jacobian));
        env.evaluate(map, &x, &mut phi_only, None);
        let m = phi.len();
        report.rows = report.rows.max(m);
        let mut note = |what: String| {
            if report.inconsistencies.len() < 5 {
                report.inconsistencies.push(format!("{what} at x = {x:?}"));
            }
        };
        if phi != phi_only {
            note("phi differs when the Jacobian is requested".into());
        }
        if !phi.iter().chain(jacobian.iter()).all(|v| v.is_finite()) {
            note("non-finite phi or Jacobian".into());
            continue;
        }
        let mut probe = x.clone();
        for column in 0..n {
            probe[column] = x[column] + FD_STEP;
            env.evaluate(map, &probe, &mut plus, None);
            probe[column] = x[column] - FD_STEP;
            env.evaluate(map, &probe, &mut minus, None);
            probe[column] = x[column];
            if plus.len() != m || minus.len() != m {
                note(format!("dimension changes under a step of joint {column}"));
                break;
            }
            for row in 0..m {
                let numeric = (plus[row] - minus[row]) / (2.0 * FD_STEP);
                let analytic = jacobian[(row, column)];
                let abs = (analytic - numeric).abs();
                let rel = abs / analytic.abs().max(1.0);
                report.max_abs_error = report.max_abs_error.max(abs);
                if rel > report.max_rel_error || !rel.is_finite() {
                    report.max_rel_error = if rel.is_finite() { rel } else { f64::INFINITY };
                    report.worst = Some(WorstEntry { state: x.clone(), row, column, analytic, numeric });
                }
            }
        }
    }
    Ok(report)
}
