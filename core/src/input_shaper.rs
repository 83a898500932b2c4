//! Input shaping (paper eq. 3-5): the human input `h_t`, the current task value `phi_t` and the
//! environment history `e_{0:t}` become the control `u_t = g_H(h_t) + g_A(e_{0:t})`, whose
//! sum with `phi_t` is the goal of the next optimisation.
//!
//! All vectors live in one task space of dimension `d` (the 2-D wall coordinates for spraying,
//! 3-D positions for grasping). A shaper keeps its own view of the history, fed one point at a
//! time by [`InputShaper::observe`] as points become visible, so that it can keep running sums
//! or a spatial index instead of re-reading the whole history every cycle.
//!
//! Registering a shaper is one `inventory::submit!` of an [`InputShaperPlugin`], as for task maps.

use serde::de::DeserializeOwned;

use crate::error::ParamError;

pub trait InputShaper: Send {
    /// Starts over in a task space of dimension `dim` with an empty history.
    fn reset(&mut self, dim: usize);
    /// A history point `e_tau` became visible.
    fn observe(&mut self, point: &[f64]);
    /// Writes `u_t` for the human input `h` and the task value `phi` (all of length `dim`).
    fn shape(&mut self, h: &[f64], phi: &[f64], u: &mut [f64]);
}

/// A shaper built from its YAML parameter block (`#[serde(deny_unknown_fields)]`).
pub trait FromShaperParams: InputShaper + Sized + 'static {
    type Params: DeserializeOwned;
    fn from_params(params: Self::Params) -> Result<Self, ParamError>;
}

/// A registered input-shaper plugin.
pub struct InputShaperPlugin {
    pub name: &'static str,
    pub doc: &'static str,
    pub example_params: &'static str,
    pub build: fn(&serde_yaml_ng::Value) -> Result<Box<dyn InputShaper>, ParamError>,
}

impl InputShaperPlugin {
    pub const fn new<T: FromShaperParams>(name: &'static str, doc: &'static str, example_params: &'static str) -> Self {
        InputShaperPlugin { name, doc, example_params, build: build_from_yaml::<T> }
    }
}

fn build_from_yaml<T: FromShaperParams>(value: &serde_yaml_ng::Value) -> Result<Box<dyn InputShaper>, ParamError> {
    let params = crate::task_map::parse_params::<T::Params>(value)?;
    Ok(Box::new(T::from_params(params)?))
}

inventory::collect!(InputShaperPlugin);

impl crate::plugin::Named for InputShaperPlugin {
    fn plugin_name(&self) -> &'static str {
        self.name
    }
}

/// Every registered input shaper, sorted by name.
pub fn input_shaper_plugins() -> Vec<&'static InputShaperPlugin> {
    crate::plugin::sorted(inventory::iter::<InputShaperPlugin>)
}

/// The shaper registered under `name`; the error lists the registered names.
pub fn input_shaper_plugin(name: &str) -> Result<&'static InputShaperPlugin, ParamError> {
    crate::plugin::find(input_shaper_plugins(), name, "input shaper")
}
