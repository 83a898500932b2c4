//! Parameter pieces and checks shared by the maps.

use nalgebra::{DMatrixViewMut, Isometry3, Matrix6xX, Point3, Vector3};
use oxotica_core::{EvalContext, FrameId, FrameRequest, Goal, GoalError, Kinematics, ParamError, TaskMapError};

pub use oxotica_core::params::{finite, non_negative, point, positive, unit_vector};

/// The frame a map reads: a link, an optional position `offset` on it, optionally expressed in
/// a `relative_to` link's frame; registered with the kinematics in `setup`.
pub struct FrameRef {
    request: FrameRequest,
    id: Option<FrameId>,
}

impl FrameRef {
    pub fn new(frame: &str, offset: Option<[f64; 3]>, relative_to: Option<&str>) -> Result<Self, ParamError> {
        let mut request = FrameRequest::link(frame);
        if let Some(offset) = offset {
            finite("offset", &offset)?;
            let [x, y, z] = offset;
            request = request.with_offset(Isometry3::translation(x, y, z));
        }
        if let Some(base) = relative_to {
            request = request.relative_to(base, Isometry3::identity());
        }
        Ok(FrameRef { request, id: None })
    }

    /// The link's own frame in world axes.
    pub fn link(frame: &str) -> Self {
        FrameRef { request: FrameRequest::link(frame), id: None }
    }

    pub fn setup(&mut self, kinematics: &mut Kinematics) -> Result<(), TaskMapError> {
        self.id = Some(kinematics.add_frame(self.request.clone())?);
        Ok(())
    }

    /// The registered frame; evaluating a map before its `setup` is a programming error.
    pub fn id(&self) -> FrameId {
        self.id.expect("TaskMap::setup must run before the map is evaluated")
    }
}

/// A frame and a fixed world target point seen from it: what LookAt, StandoffDist and GazeAt
/// share. The target is the map's goal.
pub struct FrameTarget {
    pub frame: FrameRef,
    pub target: Point3<f64>,
    /// Whether the params gave the target (then a task entry's `goal` may not).
    pub target_given: bool,
}

impl FrameTarget {
    /// `target` defaults to a point 1 m along world x.
    pub fn new(frame: &str, target: Option<[f64; 3]>) -> Result<Self, ParamError> {
        let target_given = target.is_some();
        Ok(FrameTarget {
            frame: FrameRef::link(frame),
            target: point("target", target.unwrap_or([1.0, 0.0, 0.0]))?,
            target_given,
        })
    }

    pub fn set_goal(&mut self, goal: Goal<'_>) -> Result<(), GoalError> {
        self.target = goal.point()?;
        Ok(())
    }

    /// `target` when the params gave it.
    pub fn goal_param(&self) -> Option<&'static str> {
        self.target_given.then_some("target")
    }

    /// The target in frame coordinates at the current state, with what its Jacobian rows need.
    pub fn view<'a>(&self, ctx: &EvalContext<'a>) -> TargetView<'a> {
        let id = self.frame.id();
        let pose = ctx.kinematics.pose(id);
        let (p, r) = target_in_frame(pose, &self.target);
        TargetView { pose, jacobian: ctx.kinematics.frame_jacobian(id), p, r }
    }
}

/// A target seen from a frame: `p = R^T (t - o)` and `r = t - o`.
pub struct TargetView<'a> {
    pub pose: &'a Isometry3<f64>,
    pub jacobian: &'a Matrix6xX<f64>,
    /// The target in frame coordinates.
    pub p: Vector3<f64>,
    /// `t - o`, world axes.
    pub r: Vector3<f64>,
}

impl TargetView<'_> {
    /// Writes the Jacobian row of `w . p` (`w` in frame coordinates); see [`set_target_row`].
    pub fn set_row(&self, out: &mut DMatrixViewMut<'_, f64>, row: usize, w: &Vector3<f64>) {
        set_target_row(out, row, self.jacobian, self.pose, &self.r, w);
    }
}

/// Orientation residual `phi = log(R*^T R)` (rotation vector, rad) and the 3x3 matrix `M` with
/// `dphi/dx = M J_w`: `M = J_l^-1(phi) R*^T`, where `J_l^-1` is the inverse left Jacobian of
/// SO(3), `I - [phi]/2 + (1/t^2 - (1 + cos t) / (2 t sin t)) [phi]^2`, `t = |phi|`.
/// Exact; singular at `t = pi`, where the logarithm jumps.
pub fn rotation_residual(
    target: &nalgebra::UnitQuaternion<f64>,
    rotation: &nalgebra::UnitQuaternion<f64>,
) -> (Vector3<f64>, nalgebra::Matrix3<f64>) {
    let error = target.inverse() * rotation;
    let phi = error.scaled_axis();
    let t = phi.norm();
    // The coefficient tends to 1/12; its series avoids 0/0 near the identity.
    let c = if t < 1e-4 { 1.0 / 12.0 + t * t / 720.0 } else { 1.0 / (t * t) - (1.0 + t.cos()) / (2.0 * t * t.sin()) };
    let skew = phi.cross_matrix();
    let inverse_left_jacobian = nalgebra::Matrix3::identity() - 0.5 * skew + c * skew * skew;
    (phi, inverse_left_jacobian * target.inverse().to_rotation_matrix().matrix())
}

/// States within this angle of `pi` count as non-differentiable for the orientation residual.
pub const LOG_SINGULARITY_MARGIN: f64 = 1e-4;

/// A fixed world point `t` seen from a frame at `pose`: its frame coordinates
/// `p = R^T (t - o)`, and `r = t - o` (world) for [`set_target_row`].
pub fn target_in_frame(pose: &Isometry3<f64>, t: &Point3<f64>) -> (Vector3<f64>, Vector3<f64>) {
    let r = t.coords - pose.translation.vector;
    (pose.rotation.inverse() * r, r)
}

/// Row `row` of the Jacobian of `w . p`, `p = R^T (t - o)` with `w` a fixed vector in frame
/// coordinates: `dp/dt = R^T ([r] J_w - J_v) xdot`, so with `d = R w` the row is
/// `-d . J_v + (d x r) . J_w`.
pub fn set_target_row(
    out: &mut DMatrixViewMut<'_, f64>,
    row: usize,
    jac: &Matrix6xX<f64>,
    pose: &Isometry3<f64>,
    r: &Vector3<f64>,
    w: &Vector3<f64>,
) {
    let d = pose.rotation * w;
    oxotica_core::task_map::set_row(out, row, jac, &-d, &d.cross(r));
}

/// Distance below which a pair counts as touching (or at a kink of its row).
pub const TOUCHING: f64 = 1e-7;

/// Whether a collision row `margin - d` (or its hinge) is differentiable at this separation:
/// not where the shapes just touch (the closest features degenerate) nor, for a hinge, where
/// `d = margin`.
pub fn collision_row_differentiable(s: &oxotica_core::collision::Separation, margin: f64, hinge: bool) -> bool {
    let at_hinge = hinge && (s.distance - margin).abs() <= TOUCHING;
    s.distance.abs() > TOUCHING && !at_hinge
}
