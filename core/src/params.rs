//! The checks every plugin's parameters share, each naming the key at fault.

use nalgebra::{Point3, Vector3};

use crate::error::ParamError;

/// Every value finite; the error names the first bad index (`offset[2]`).
pub fn finite(path: &str, values: &[f64]) -> Result<(), ParamError> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(ParamError::at(format!("{path}[{i}]"), "must be finite")),
        None => Ok(()),
    }
}

/// A finite, strictly positive number.
pub fn positive(path: &str, v: f64) -> Result<f64, ParamError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(ParamError::at(path, format!("must be positive, got {}", show(v))))
    }
}

/// A finite number `>= 0`.
pub fn non_negative(path: &str, v: f64) -> Result<f64, ParamError> {
    if v.is_finite() && v >= 0.0 { Ok(v) } else { Err(ParamError::at(path, format!("must be >= 0, got {}", show(v)))) }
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

/// A finite, non-zero direction, normalised.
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
        assert_eq!(unit_vector("axis", [0.0, -1e300, 0.0]).unwrap(), -Vector3::y(), "no overflow");
    }
}
