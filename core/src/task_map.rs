//! Task maps: `phi(x) in R^m` with its analytic Jacobian `J = dphi/dx` (m x n), the context they
//! are evaluated in, and the plugin registry they are found through.
//!
//! A map's `phi` is a residual: a cost term is `rho ||phi||^2`, an equality `phi = 0`, an
//! inequality `phi <= 0`. Goals (a target position, a target point to look at, a nominal
//! posture) are given to the map with [`TaskMap::set_goal`] and enter `phi` there, so a goal
//! can change every control cycle without rebuilding anything.
//!
//! Registering a map is one `inventory::submit!` beside its struct:
//! ```ignore
//! inventory::submit! { TaskMapPlugin::new::<EffPos>("EffPos", "Position of a frame minus its goal.", EFF_POS_EXAMPLE) }
//! ```
//! where `EffPos: FromParams` builds it from its parameter block ([`crate::plugin`]).

use crate::error::KinematicsError;
use crate::kinematics::Kinematics;
use crate::params::{immoderate, is_moderate};
use crate::scene::{Scene, SceneError};
use nalgebra::{DMatrix, DMatrixViewMut, Isometry3, Matrix6xX, Point3, UnitQuaternion, Vector3};

/// Everything a map may read when it is evaluated. The kinematics are already updated at
/// `x`, Jacobians included ([`Kinematics::frame_jacobian`]).
#[derive(Clone, Copy)]
pub struct EvalContext<'a> {
    pub x: &'a [f64],
    pub kinematics: &'a Kinematics,
    /// The scene, its environment history `e_{0:t}` included (`scene.history().points()`).
    pub scene: &'a Scene,
    /// The last solutions `x_t, x_{t-1}, x_{t-2}` of the policy loop; only a map that says so
    /// ([`TaskMap::reads_recent_states`]) may read them (a trajectory has none: there it holds
    /// the start).
    pub recent: &'a RecentStates,
    /// Control period, seconds.
    pub dt: f64,
}

/// The last three solutions of the policy loop, newest first, in fixed buffers.
#[derive(Debug, Clone)]
pub struct RecentStates {
    states: [Vec<f64>; 3],
    newest: usize,
}

impl RecentStates {
    /// All three equal to `x0` (the robot at rest before the first cycle).
    pub fn at_rest(x0: &[f64]) -> Self {
        RecentStates { states: [x0.to_vec(), x0.to_vec(), x0.to_vec()], newest: 0 }
    }

    /// All three back to `x` (a new run from rest).
    pub fn reset(&mut self, x: &[f64]) {
        for s in &mut self.states {
            s.copy_from_slice(x);
        }
    }

    /// Makes `x` the newest solution; the oldest is dropped. Does not allocate.
    pub fn push(&mut self, x: &[f64]) {
        self.newest = (self.newest + 2) % 3;
        self.states[self.newest].copy_from_slice(x);
    }

    /// `age` 0 is `x_t`, 1 is `x_{t-1}`, 2 is `x_{t-2}`.
    pub fn get(&self, age: usize) -> &[f64] {
        assert!(age < 3, "three states are kept");
        &self.states[(self.newest + age) % 3]
    }
}

/// A goal given to a map at run time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Goal<'a> {
    /// A vector: a point `[x, y, z]`, a posture, a scalar.
    Values(&'a [f64]),
    /// A frame: position and orientation.
    Pose(&'a Isometry3<f64>),
}

impl Goal<'_> {
    /// A point: three values, or the position of a pose.
    pub fn point(&self) -> Result<Point3<f64>, GoalError> {
        match *self {
            Goal::Values(&[x, y, z]) => finite_point(x, y, z),
            Goal::Values(v) => Err(GoalError::Shape(format!("a point needs 3 values, got {}", v.len()))),
            Goal::Pose(p) => finite_point(p.translation.x, p.translation.y, p.translation.z),
        }
    }

    /// An orientation: a pose's rotation, or a quaternion as 4 values `[x, y, z, w]`.
    pub fn rotation(&self) -> Result<UnitQuaternion<f64>, GoalError> {
        match *self {
            Goal::Pose(p) => Ok(p.rotation),
            Goal::Values(&[x, y, z, w]) => {
                let q = nalgebra::Quaternion::new(w, x, y, z);
                if !q.coords.iter().all(|v| is_moderate(*v)) || q.norm() < 1e-9 {
                    return Err(GoalError::Shape("the quaternion must be finite and non-zero".into()));
                }
                Ok(UnitQuaternion::from_quaternion(q))
            }
            Goal::Values(v) => Err(GoalError::Shape(format!(
                "an orientation needs a pose or a quaternion [x, y, z, w], got {} values",
                v.len()
            ))),
        }
    }

    /// Exactly `n` finite values.
    pub fn values(&self, n: usize) -> Result<&[f64], GoalError> {
        match *self {
            Goal::Values(v) if v.len() == n && v.iter().all(|x| is_moderate(*x)) => Ok(v),
            Goal::Values(v) if v.len() == n => {
                let bad = v.iter().find(|x| !is_moderate(**x)).expect("one is not");
                Err(GoalError::Shape(format!("goal values: {}", immoderate(*bad))))
            }
            Goal::Values(v) => Err(GoalError::Shape(format!("{n} values needed, got {}", v.len()))),
            Goal::Pose(_) => Err(GoalError::Shape(format!("{n} values needed, got a pose"))),
        }
    }
}

fn finite_point(x: f64, y: f64, z: f64) -> Result<Point3<f64>, GoalError> {
    match [x, y, z].into_iter().find(|v| !is_moderate(*v)) {
        None => Ok(Point3::new(x, y, z)),
        Some(bad) => Err(GoalError::Shape(format!("point coordinates: {}", immoderate(bad)))),
    }
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GoalError {
    #[error("this map takes no goal")]
    NoGoal,
    #[error("{0}")]
    Shape(String),
}

/// Errors setting a map up against a robot and scene.
#[derive(Debug, thiserror::Error)]
pub enum TaskMapError {
    #[error(transparent)]
    Kinematics(#[from] KinematicsError),
    #[error(transparent)]
    Scene(#[from] SceneError),
    #[error("{0}")]
    Invalid(String),
}

/// A task map. Implementations keep their per-state work allocation-free: buffers they need are
/// sized in [`TaskMap::setup`].
pub trait TaskMap: Send {
    /// Registers the frames the map reads and resolves scene names. Called once, before any
    /// evaluation, and again if the robot or scene is rebuilt.
    fn setup(&mut self, kinematics: &mut Kinematics, scene: &Scene) -> Result<(), TaskMapError>;

    /// Number of rows of `phi` in this context (may change between cycles, e.g. with the
    /// environment history).
    fn dim(&self, ctx: &EvalContext) -> usize;

    /// Fills `phi` (length [`TaskMap::dim`]) and, when given, the Jacobian (`dim x n`).
    fn update(&mut self, ctx: &EvalContext, phi: &mut [f64], jacobian: Option<DMatrixViewMut<'_, f64>>);

    /// Sets the goal; maps without one refuse.
    fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        let _ = goal;
        Err(GoalError::NoGoal)
    }

    /// The parameter that gave the map its goal, when its parameter block gave one (EffPos's
    /// `target`, JointPose's `nominal`): a task entry's `goal` may not give it again.
    fn goal_param(&self) -> Option<&'static str> {
        None
    }

    /// Whether `phi` reads [`EvalContext::recent`], the policy loop's last solutions
    /// (MotionSmooth). Problems without that history (a trajectory, whose steps' neighbours are
    /// its transition costs) refuse such maps, naming the task.
    fn reads_recent_states(&self) -> bool {
        false
    }

    /// False where `phi` is not differentiable at `ctx.x` (a closest-feature switch, a
    /// singularity); the finite-difference suite skips, counts and reports those states.
    fn differentiable_at(&self, ctx: &EvalContext) -> bool {
        let _ = ctx;
        true
    }

    /// Adds `sum_k weights[k] G_k` to `hessian` (`n x n`), `G_k` the curvature of row `k` the
    /// SQP puts in its Lagrangian's Hessian (an active constraint row's weight is its
    /// multiplier). A row `h(p(x))` quadratic in a frame-bound point `p` gives it cheaply:
    /// `G = J_p^T (d^2 h / dp^2) J_p`, the kinematics' own second derivative left out as
    /// Gauss–Newton leaves it out of the cost (see AvoidLookAtSphere). Called after `update`
    /// with Jacobians in the same context; rows whose weight is zero cost nothing. Returns false,
    /// adding nothing, when the map models no curvature (the default).
    fn add_curvature(&mut self, ctx: &EvalContext, weights: &[f64], hessian: &mut DMatrix<f64>) -> bool {
        let _ = (ctx, weights, hessian);
        false
    }
}

crate::plugin_kind! {
    /// A registered task-map plugin: its name, one-line doc (what `phi` is), an example
    /// parameter block that builds it on the bundled LWR, and its builder.
    pub struct TaskMapPlugin for dyn TaskMap, kind "task map"
}

/// Writes row `row` of `out` as `a . J_v[:, k] + b . J_w[:, k]` for every column `k` of the
/// frame Jacobian `jac`. Every first-order motion of a frame-bound quantity has this form:
/// * a point `p` on the frame, seen along world direction `w`: `a = w`, `b = (p - o) x w`;
/// * a fixed world point `t` seen from the frame, along world direction `d`
///   (`d . d/dt[R^T (t - o)]` in frame terms): `a = -d`, `b = d x (t - o)`;
/// * an axis `u` turning with the frame, seen along `w`: `a = 0`, `b = u x w`.
#[inline]
pub fn set_row(
    out: &mut DMatrixViewMut<'_, f64>,
    row: usize,
    jac: &Matrix6xX<f64>,
    a: &Vector3<f64>,
    b: &Vector3<f64>,
) {
    fill_row(out.row_mut(row).iter_mut(), jac, a, b);
}

/// [`set_row`] into a slice: `out[k] = a . J_v[:, k] + b . J_w[:, k]`.
#[inline]
pub fn row_into(out: &mut [f64], jac: &Matrix6xX<f64>, a: &Vector3<f64>, b: &Vector3<f64>) {
    fill_row(out.iter_mut(), jac, a, b);
}

#[inline]
fn fill_row<'a>(out: impl Iterator<Item = &'a mut f64>, jac: &Matrix6xX<f64>, a: &Vector3<f64>, b: &Vector3<f64>) {
    for (o, column) in out.zip(jac.column_iter()) {
        *o = a.x * column[0] + a.y * column[1] + a.z * column[2] + b.x * column[3] + b.y * column[4] + b.z * column[5];
    }
}

/// `hessian += scale * v v^T`.
pub fn add_outer(hessian: &mut DMatrix<f64>, scale: f64, v: &[f64]) {
    for (c, &vc) in v.iter().enumerate() {
        for (r, &vr) in v.iter().enumerate() {
            hessian[(r, c)] += scale * vr * vc;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recent_states_rotate_without_reallocating() {
        let mut recent = RecentStates::at_rest(&[0.0, 0.0]);
        recent.push(&[1.0, 1.0]);
        recent.push(&[2.0, 2.0]);
        assert_eq!((recent.get(0), recent.get(1), recent.get(2)), (&[2.0, 2.0][..], &[1.0, 1.0][..], &[0.0, 0.0][..]));
        recent.push(&[3.0, 3.0]);
        assert_eq!((recent.get(0), recent.get(2)), (&[3.0, 3.0][..], &[1.0, 1.0][..]));
    }

    #[test]
    fn goal_shapes() {
        assert_eq!(Goal::Values(&[1.0, 2.0, 3.0]).point().unwrap(), Point3::new(1.0, 2.0, 3.0));
        assert!(Goal::Values(&[1.0, 2.0]).point().is_err());
        assert!(Goal::Values(&[0.0, 0.0, 0.0, 0.0]).rotation().is_err());
        let q = Goal::Values(&[0.0, 0.0, 1.0, 1.0]).rotation().unwrap();
        assert!((q.angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
        assert!(Goal::Values(&[f64::NAN]).values(1).is_err());
        // Values whose squares overflow (the cost) are refused like NaN.
        assert!(Goal::Values(&[0.0, 1e300, 0.0]).point().unwrap_err().to_string().contains("overflows"));
        assert!(Goal::Values(&[1e300]).values(1).is_err() && Goal::Values(&[1e150]).values(1).is_ok());
        assert!(Goal::Values(&[0.0, 0.0, 1e300, 1.0]).rotation().is_err());
    }
}
