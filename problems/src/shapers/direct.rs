//! Direct: the human input alone, `u_t = g_H(h_t) = alpha_H (h_t - phi_t)` (paper eq. 4).
//!
//! With `alpha_H = 1` the goal `phi_t + u_t` is the human's point itself: plain teleoperation.

use oxotica_core::{FromShaperParams, InputShaper, InputShaperPlugin, ParamError};
use serde::Deserialize;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DirectParams {
    /// `alpha_H > 0`, the strength of the human part (default 1).
    #[serde(default = "one")]
    pub alpha_h: f64,
}

fn one() -> f64 {
    1.0
}

pub struct Direct {
    alpha_h: f64,
}

impl FromShaperParams for Direct {
    type Params = DirectParams;
    fn from_params(params: DirectParams) -> Result<Self, ParamError> {
        Ok(Direct { alpha_h: positive("alpha_h", params.alpha_h)? })
    }
}

pub(crate) fn positive(path: &str, v: f64) -> Result<f64, ParamError> {
    if v.is_finite() && v > 0.0 { Ok(v) } else { Err(ParamError::at(path, format!("must be positive, got {v}"))) }
}

/// `u = alpha_H (h - phi)`.
pub(crate) fn human_term(alpha_h: f64, h: &[f64], phi: &[f64], u: &mut [f64]) {
    for ((u, h), phi) in u.iter_mut().zip(h).zip(phi) {
        *u = alpha_h * (h - phi);
    }
}

impl InputShaper for Direct {
    fn reset(&mut self, _dim: usize) {}
    fn observe(&mut self, _point: &[f64]) {}
    fn shape(&mut self, h: &[f64], phi: &[f64], u: &mut [f64]) {
        human_term(self.alpha_h, h, phi, u);
    }
}

inventory::submit! { InputShaperPlugin::new::<Direct>("Direct", "u = alpha_H (h - phi): the human input alone (paper eq. 4).", "alpha_h: 1.0\n") }
