//! The checks every plugin's parameters share, each naming the key at fault.

use nalgebra::{Point3, Vector3};

use crate::error::ParamError;

/// The largest magnitude a parameter, goal or pose may have: beyond it a value's square (a cost
/// term, a distance) overflows to infinity, so a number like 1e300 would pass as finite and
/// break every evaluation. No length, angle, weight or tolerance of a robot comes near it.
pub const LARGEST_MAGNITUDE: f64 = 1e150;

/// Finite and at most [`LARGEST_MAGNITUDE`] in magnitude.
pub fn is_moderate(v: f64) -> bool {
    v.is_finite() && v.abs() <= LARGEST_MAGNITUDE
}

/// Why `v` is not moderate (infinite, NaN, or too large).
pub fn immoderate(v: f64) -> String {
    if v.is_finite() {
        format!("{} is beyond {LARGEST_MAGNITUDE:e} in magnitude (its square overflows)", show(v))
    } else {
        "must be finite".into()
    }
}

/// Every value finite and moderate ([`is_moderate`]); the error names the first bad index
/// (`offset[2]`).
pub fn finite(path: &str, values: &[f64]) -> Result<(), ParamError> {
    match values.iter().position(|v| !is_moderate(*v)) {
        Some(i) => Err(ParamError::at(format!("{path}[{i}]"), immoderate(values[i]))),
        None => Ok(()),
    }
}

/// A finite, moderate, strictly positive number.
pub fn positive(path: &str, v: f64) -> Result<f64, ParamError> {
    if is_moderate(v) && v > 0.0 {
        Ok(v)
    } else if v.is_finite() && v > 0.0 {
        Err(ParamError::at(path, immoderate(v)))
    } else {
        Err(ParamError::at(path, format!("must be positive, got {}", show(v))))
    }
}

/// A finite, moderate number `>= 0`.
pub fn non_negative(path: &str, v: f64) -> Result<f64, ParamError> {
    if is_moderate(v) && v >= 0.0 {
        Ok(v)
    } else if v.is_finite() && v >= 0.0 {
        Err(ParamError::at(path, immoderate(v)))
    } else {
        Err(ParamError::at(path, format!("must be >= 0, got {}", show(v))))
    }
}

/// A number as an error message shows it: plain when moderate, in exponent form when huge or
/// tiny (1e308 has 309 digits).
pub fn show(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-4..1e9).contains(&v.abs()) { format!("{v}") } else { format!("{v:e}") }
}

/// A finite point.
pub fn point(path: &str, p: [f64; 3]) -> Result<Point3<f64>, ParamError> {
    finite(path, &p)?;
    Ok(Point3::from(p))
}

/// A finite, moderate, non-zero direction, normalised.
pub fn unit_vector(path: &str, v: [f64; 3]) -> Result<Vector3<f64>, ParamError> {
    finite(path, &v)?;
    let v = Vector3::from(v);
    // Scaled by its largest entry first, so that 1e300 does not overflow the norm to infinity.
    let largest = v.amax();
    if largest < 1e-9 {
        return Err(ParamError::at(path, "must be a non-zero direction"));
    }
    Ok((v / largest).normalize())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_name_the_key() {
        assert_eq!(finite("offset", &[0.0, f64::NAN]).unwrap_err().path, "offset[1]");
        assert_eq!(positive("radius", 0.0).unwrap_err().path, "radius");
        assert!(positive("radius", f64::INFINITY).is_err() && non_negative("margin", 0.0).is_ok());
        assert_eq!(show(1e308), "1e308");
        assert_eq!(show(-0.6), "-0.6");
        assert!(non_negative("margin", -1e-9).is_err());
        assert!(unit_vector("axis", [0.0; 3]).is_err());
        assert_eq!(unit_vector("axis", [0.0, 0.0, 2.0]).unwrap(), Vector3::z());
        assert_eq!(unit_vector("axis", [0.0, -1e150, 0.0]).unwrap(), -Vector3::y(), "no overflow");
        assert_eq!(unit_vector("axis", [0.0, -1e300, 0.0]).unwrap_err().path, "axis[1]");
        // Numbers whose squares overflow are refused, naming the key.
        let huge = point("offset", [0.0, 1e300, 0.0]).unwrap_err();
        assert_eq!(huge.path, "offset[1]");
        assert!(huge.message.contains("overflows"), "{}", huge.message);
        assert!(positive("radius", 1e200).unwrap_err().message.contains("overflows"));
        assert!(non_negative("margin", 1e151).is_err() && non_negative("margin", 1e150).is_ok());
        assert!(positive("radius", f64::INFINITY).unwrap_err().message.contains("got inf"));
    }
}
