//! Direct: the human input alone, `u_t = g_H(h_t) = alpha_H (h_t - phi_t)` (paper eq. 4).
//!
//! With `alpha_H = 1` the goal `phi_t + u_t` is the human's point itself: plain teleoperation.

use oxotica_core::params::positive;
use oxotica_core::{FromParams, ParamError};
use serde::{Deserialize, Serialize};

use crate::input_shaper::{InputShaper, InputShaperPlugin};

#[derive(Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DirectParams {
    /// `alpha_H > 0`, the strength of the human part (default 1).
    #[serde(default = "one")]
    pub alpha_h: f64,
}

impl Default for DirectParams {
    fn default() -> Self {
        DirectParams { alpha_h: 1.0 }
    }
}

pub(crate) fn one() -> f64 {
    1.0
}

pub struct Direct {
    alpha_h: f64,
}

impl FromParams for Direct {
    type Params = DirectParams;
    fn from_params(params: DirectParams) -> Result<Self, ParamError> {
        Ok(Direct { alpha_h: positive("alpha_h", params.alpha_h)? })
    }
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

inventory::submit! { InputShaperPlugin::with_defaults::<Direct>("Direct", "u = alpha_H (h - phi): the human input alone (paper eq. 4).") }
