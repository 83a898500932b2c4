//! Input shaping (paper eq. 3-5): the human input `h_t`, the current task value `phi_t` and the
//! environment `e_{0:t}` become the control `u_t = g_H(h_t) + g_A(e_{0:t})`, whose sum with
//! `phi_t` is the goal of the next optimisation.
//!
//! All vectors live in one task space of dimension `d` (the 2-D wall coordinates for spraying,
//! 3-D positions for grasping). A shaper sees the environment through two channels:
//! * the history: [`InputShaper::observe`] feeds it one point at a time as points become
//!   visible, so that it can keep running sums or a spatial index instead of re-reading the
//!   whole history every cycle (spraying: the sprayed points);
//! * this cycle's points: [`InputShaper::set_current`] replaces last cycle's set (grasping: the
//!   closest points of the obstacles near the gripper, which move with it).
//!
//! Registering a shaper is one `inventory::submit!` of an [`InputShaperPlugin`], as for task maps.

/// A shaper. Implementations keep `shape` allocation-free.
pub trait InputShaper: Send {
    /// Starts over in a task space of dimension `dim` with no environment points.
    fn reset(&mut self, dim: usize);
    /// A history point `e_tau` became visible.
    fn observe(&mut self, point: &[f64]);
    /// This cycle's environment points (`dim` values each, flat), replacing the last cycle's.
    /// Shapers that ignore the environment need not implement it.
    fn set_current(&mut self, points: &[f64]) {
        let _ = points;
    }
    /// Writes `u_t` for the human input `h` and the task value `phi` (all of length `dim`).
    fn shape(&mut self, h: &[f64], phi: &[f64], u: &mut [f64]);
}

oxotica_core::plugin_kind! {
    /// A registered input-shaper plugin.
    pub struct InputShaperPlugin for dyn InputShaper, kind "input shaper"
}
