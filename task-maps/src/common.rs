//! Parameter pieces and checks shared by the maps.

use nalgebra::{Isometry3, Point3, Vector3};
use oxotica_core::{FrameId, FrameRequest, ParamError};

/// `frame` (a link), an optional position `offset` on it, and an optional `relative_to` link.
pub fn frame_request(frame: &str, offset: Option<[f64; 3]>, relative_to: Option<&str>) -> FrameRequest {
    let mut request = FrameRequest::link(frame);
    if let Some([x, y, z]) = offset {
        request = request.with_offset(Isometry3::translation(x, y, z));
    }
    if let Some(base) = relative_to {
        request = request.relative_to(base, Isometry3::identity());
    }
    request
}

/// The frame a map registered in `setup`.
pub fn registered(frame: Option<FrameId>) -> FrameId {
    frame.expect("TaskMap::setup must run before the map is evaluated")
}

pub fn finite(path: &str, values: &[f64]) -> Result<(), ParamError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(ParamError::at(format!("{path}[{i}]"), "must be finite")),
        None => Ok(()),
    }
}

pub fn point(path: &str, p: [f64; 3]) -> Result<Point3<f64>, ParamError> {
    finite(path, &p)?;
    Ok(Point3::from(p))
}

pub fn unit_vector(path: &str, v: [f64; 3]) -> Result<Vector3<f64>, ParamError> {
    finite(path, &v)?;
    let v = Vector3::from(v);
    if v.norm() < 1e-9 {
        return Err(ParamError::at(path, "must be a non-zero direction"));
    }
    Ok(v.normalize())
}

pub fn positive(path: &str, v: f64) -> Result<f64, ParamError> {
    if v.is_finite() && v > 0.0 { Ok(v) } else { Err(ParamError::at(path, format!("must be positive, got {v}"))) }
}

pub fn non_negative(path: &str, v: f64) -> Result<f64, ParamError> {
    if v.is_finite() && v >= 0.0 { Ok(v) } else { Err(ParamError::at(path, format!("must be >= 0, got {v}"))) }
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
    out: &mut nalgebra::DMatrixViewMut<'_, f64>,
    row: usize,
    jac: &nalgebra::Matrix6xX<f64>,
    pose: &Isometry3<f64>,
    r: &Vector3<f64>,
    w: &Vector3<f64>,
) {
    let d = pose.rotation * w;
    oxotica_core::task_map::set_row(out, row, jac, &-d, &d.cross(r));
}
