//! Modulation: the human input modulated by the environment history (paper eq. 3-5),
//! `u_t = alpha_H (h_t - phi_t) + alpha_A sum_tau beta_tau (e_tau - phi_t)`.
//!
//! `beta_tau < 0` makes `e_tau` an obstacle (spraying: the places already sprayed), `> 0` a goal.
//! Two strategies for `beta`:
//! * `constant: b` — every `beta_tau = b`, what the paper ran. The sum is
//!   `b (sum_tau e_tau - N phi_t)`, kept as a running sum: O(1) per cycle however long the
//!   history, but every point ever sprayed keeps pulling (or pushing) with the same strength.
//! * `kernel: {gain: b, radius: R}` — ours: `beta_tau = b w(|e_tau - phi_t| / R)` with the
//!   compact, smooth `w(s) = (1 - s^2)^2` for `s < 1` and 0 beyond, so only points within `R`
//!   of the current position act, more strongly the closer they are. A uniform grid of cell
//!   `R` finds them: the cost per cycle depends on the local density, not on the history length.
//!   `spatial_index: false` sums over every point instead (the reference for the index).

use std::collections::HashMap;

use oxotica_core::params::positive;
use oxotica_core::{FromParams, ParamError};
use serde::Deserialize;

use crate::input_shaper::{InputShaper, InputShaperPlugin};
use crate::shapers::direct::{human_term, one};

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModulationParams {
    /// `alpha_H > 0` (default 1).
    #[serde(default = "one")]
    pub alpha_h: f64,
    /// `alpha_A > 0`.
    pub alpha_a: f64,
    /// The `beta` strategy: `{constant: b}` or `{kernel: {gain: b, radius: R}}`.
    pub beta: BetaStrategy,
    /// Kernel strategy: use the uniform-grid index (default true).
    #[serde(default = "yes")]
    pub spatial_index: bool,
    /// The point the history is weighed around: `phi` (the robot's own task value, eq. 5) or
    /// `human` (the human's point `h_t`: no feedback through the robot's motion, no chatter).
    #[serde(default)]
    pub around: Around,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Around {
    #[default]
    Phi,
    Human,
}

fn yes() -> bool {
    true
}

/// How `beta_tau` is chosen. In a parameter block a one-key map, `{constant: b}` or
/// `{kernel: {gain: b, radius: R}}`, in any format.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(try_from = "BetaBlock")]
pub enum BetaStrategy {
    Constant(f64),
    Kernel { gain: f64, radius: f64 },
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BetaBlock {
    #[serde(default)]
    constant: Option<f64>,
    #[serde(default)]
    kernel: Option<KernelBlock>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct KernelBlock {
    gain: f64,
    radius: f64,
}

impl TryFrom<BetaBlock> for BetaStrategy {
    type Error = &'static str;
    fn try_from(block: BetaBlock) -> Result<Self, Self::Error> {
        match (block.constant, block.kernel) {
            (Some(b), None) => Ok(BetaStrategy::Constant(b)),
            (None, Some(KernelBlock { gain, radius })) => Ok(BetaStrategy::Kernel { gain, radius }),
            _ => Err("give exactly one of `constant: b` or `kernel: {gain, radius}`"),
        }
    }
}

/// Environment points as a strategy reads them: a running sum (constant `beta`) or every point
/// with a uniform grid of cell `R` over them (kernel).
#[derive(Default)]
struct PointSet {
    /// Constant strategy: `sum_tau e_tau` and the count.
    sum: Vec<f64>,
    count: usize,
    /// Kernel strategy: every point (flat, `dim` per point) and the grid over them.
    points: Vec<f64>,
    grid: HashMap<[i64; 3], Vec<usize>>,
}

impl PointSet {
    /// Empties the set, keeping its buffers (no allocation once sized).
    fn reset(&mut self, dim: usize) {
        self.sum.clear();
        self.sum.resize(dim, 0.0);
        self.count = 0;
        self.points.clear();
        self.grid.clear();
    }

    fn is_empty(&self) -> bool {
        self.count == 0 && self.points.is_empty()
    }

    fn add(&mut self, point: &[f64], beta: BetaStrategy, dim: usize) {
        match beta {
            BetaStrategy::Constant(_) => {
                for (s, p) in self.sum.iter_mut().zip(point) {
                    *s += p;
                }
                self.count += 1;
            }
            BetaStrategy::Kernel { radius, .. } => {
                let index = self.points.len() / dim.max(1);
                self.points.extend_from_slice(point);
                self.grid.entry(cell(point, radius)).or_default().push(index);
            }
        }
    }

    /// Adds `alpha_A sum_tau beta_tau (e_tau - centre)` over the set to `u`.
    fn add_term(&self, m: &Modulation, centre: &[f64], u: &mut [f64]) {
        match m.beta {
            BetaStrategy::Constant(b) => {
                // alpha_A b (sum e - N centre)
                for k in 0..m.dim {
                    u[k] += m.alpha_a * b * (self.sum[k] - self.count as f64 * centre[k]);
                }
            }
            BetaStrategy::Kernel { gain, radius } => {
                self.kernel_sum(m.dim, m.spatial_index, centre, radius, m.alpha_a * gain, u)
            }
        }
    }

    /// `scale sum_tau w_tau (e_tau - centre)` over the points within `radius` of `centre`.
    fn kernel_sum(&self, dim: usize, spatial_index: bool, centre: &[f64], radius: f64, scale: f64, out: &mut [f64]) {
        let mut add = |index: usize| {
            let e = &self.points[index * dim..(index + 1) * dim];
            let d2: f64 = e.iter().zip(centre).map(|(a, b)| (a - b) * (a - b)).sum();
            let w = kernel_weight(d2, radius);
            if w > 0.0 {
                for k in 0..dim {
                    out[k] += scale * w * (e[k] - centre[k]);
                }
            }
        };
        if !spatial_index {
            (0..self.points.len() / dim.max(1)).for_each(add);
            return;
        }
        // The cells within one cell of the centre's cover the radius (cell size = radius).
        let middle = cell(centre, radius);
        let reach: [i64; 3] = std::array::from_fn(|k| if k < dim { 1 } else { 0 });
        for dx in -reach[0]..=reach[0] {
            for dy in -reach[1]..=reach[1] {
                for dz in -reach[2]..=reach[2] {
                    if let Some(cell) = self.grid.get(&[middle[0] + dx, middle[1] + dy, middle[2] + dz]) {
                        cell.iter().copied().for_each(&mut add);
                    }
                }
            }
        }
    }
}

/// The grid cell of a point (the first three coordinates).
fn cell(point: &[f64], radius: f64) -> [i64; 3] {
    let mut key = [0i64; 3];
    for (k, &v) in point.iter().enumerate().take(3) {
        key[k] = (v / radius).floor() as i64;
    }
    key
}

pub struct Modulation {
    alpha_h: f64,
    alpha_a: f64,
    beta: BetaStrategy,
    spatial_index: bool,
    around: Around,
    dim: usize,
    /// `e_{0:t}` as it became visible.
    history: PointSet,
    /// This cycle's points.
    current: PointSet,
}

impl FromParams for Modulation {
    type Params = ModulationParams;
    fn from_params(p: ModulationParams) -> Result<Self, ParamError> {
        let alpha_h = positive("alpha_h", p.alpha_h)?;
        let alpha_a = positive("alpha_a", p.alpha_a)?;
        match p.beta {
            BetaStrategy::Constant(b) if !b.is_finite() => {
                return Err(ParamError::at("beta.constant", "must be finite"));
            }
            BetaStrategy::Kernel { gain, .. } if !gain.is_finite() => {
                return Err(ParamError::at("beta.kernel.gain", "must be finite"));
            }
            BetaStrategy::Kernel { radius, .. } => {
                positive("beta.kernel.radius", radius)?;
            }
            BetaStrategy::Constant(_) => {}
        }
        Ok(Modulation {
            alpha_h,
            alpha_a,
            beta: p.beta,
            spatial_index: p.spatial_index,
            around: p.around,
            dim: 0,
            history: PointSet::default(),
            current: PointSet::default(),
        })
    }
}

/// `(1 - s^2)^2` inside the unit ball, 0 outside.
fn kernel_weight(distance_squared: f64, radius: f64) -> f64 {
    let s2 = distance_squared / (radius * radius);
    if s2 < 1.0 { (1.0 - s2) * (1.0 - s2) } else { 0.0 }
}

impl InputShaper for Modulation {
    fn reset(&mut self, dim: usize) {
        self.dim = dim;
        self.history.reset(dim);
        self.current.reset(dim);
    }

    fn observe(&mut self, point: &[f64]) {
        self.history.add(point, self.beta, self.dim);
    }

    fn set_current(&mut self, points: &[f64]) {
        if points.is_empty() && self.current.is_empty() {
            return; // nothing this cycle, nothing last cycle
        }
        self.current.reset(self.dim);
        for point in points.chunks_exact(self.dim.max(1)) {
            self.current.add(point, self.beta, self.dim);
        }
    }

    fn shape(&mut self, h: &[f64], phi: &[f64], u: &mut [f64]) {
        human_term(self.alpha_h, h, phi, u);
        let centre = if self.around == Around::Human { h } else { phi };
        self.history.add_term(self, centre, u);
        if !self.current.is_empty() {
            self.current.add_term(self, centre, u);
        }
    }
}

inventory::submit! { InputShaperPlugin::new::<Modulation>("Modulation", "u = alpha_H (h - phi) + alpha_A sum beta (e - phi): human input modulated by the history (paper eq. 3-5).", "alpha_h: 1.0\nalpha_a: 0.5\nbeta: {kernel: {gain: -1.0, radius: 0.08}}\n") }

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapers::direct::{Direct, DirectParams};

    fn modulation(beta: BetaStrategy, spatial_index: bool) -> Modulation {
        let mut m = Modulation::from_params(ModulationParams {
            alpha_h: 0.5,
            alpha_a: 0.1,
            beta,
            spatial_index,
            around: Around::Phi,
        })
        .unwrap();
        m.reset(2);
        m
    }

    #[test]
    fn direct_is_eq_4() {
        let mut d = Direct::from_params(DirectParams { alpha_h: 0.5 }).unwrap();
        let mut u = [0.0; 2];
        d.shape(&[1.0, 2.0], &[0.2, 0.4], &mut u);
        assert_eq!(u, [0.5 * 0.8, 0.5 * 1.6]);
    }

    #[test]
    fn constant_beta_is_eq_5_by_hand() {
        let mut m = modulation(BetaStrategy::Constant(-2.0), true);
        m.observe(&[0.0, 0.0]);
        m.observe(&[1.0, 0.0]);
        m.observe(&[0.0, 3.0]);
        let (h, phi) = ([1.0, 1.0], [0.5, 0.5]);
        let mut u = [0.0; 2];
        m.shape(&h, &phi, &mut u);
        // alpha_H (h - phi) + alpha_A beta sum (e - phi)
        let sum_e_minus_phi = [(0.0 - 0.5) + (1.0 - 0.5) + (0.0 - 0.5), (0.0 - 0.5) + (0.0 - 0.5) + (3.0 - 0.5)];
        let expected = [0.5 * 0.5 + 0.1 * -2.0 * sum_e_minus_phi[0], 0.5 * 0.5 + 0.1 * -2.0 * sum_e_minus_phi[1]];
        assert!((u[0] - expected[0]).abs() < 1e-15 && (u[1] - expected[1]).abs() < 1e-15, "{u:?} vs {expected:?}");
    }

    #[test]
    fn kernel_beta_by_hand() {
        let mut m = modulation(BetaStrategy::Kernel { gain: -1.0, radius: 0.2 }, true);
        m.observe(&[0.1, 0.0]); // 0.1 from phi: w = (1 - 0.25)^2
        m.observe(&[0.5, 0.0]); // beyond the radius: no effect
        let mut u = [0.0; 2];
        m.shape(&[0.0, 0.0], &[0.0, 0.0], &mut u);
        let (alpha_a, gain) = (0.1, -1.0);
        let expected = alpha_a * gain * 0.75f64.powi(2) * 0.1;
        assert!((u[0] - expected).abs() < 1e-15 && u[1] == 0.0, "{u:?}");
    }

    #[test]
    fn around_human_weighs_the_history_around_h() {
        let beta = BetaStrategy::Kernel { gain: -1.0, radius: 0.2 };
        let mut m = Modulation::from_params(ModulationParams {
            alpha_h: 0.5,
            alpha_a: 0.1,
            beta,
            spatial_index: true,
            around: Around::Human,
        })
        .unwrap();
        m.reset(2);
        m.observe(&[1.1, 0.0]); // 0.1 from h, 1.1 from phi
        let mut u = [0.0; 2];
        m.shape(&[1.0, 0.0], &[0.0, 0.0], &mut u);
        let (alpha_h, alpha_a, gain) = (0.5, 0.1, -1.0);
        let expected = alpha_h * 1.0 + alpha_a * gain * 0.75f64.powi(2) * 0.1;
        assert!((u[0] - expected).abs() < 1e-15 && u[1] == 0.0, "{u:?}");
    }

    #[test]
    fn the_grid_index_gives_the_brute_force_sum() {
        use rand::rngs::StdRng;
        use rand::{RngExt, SeedableRng};
        let beta = BetaStrategy::Kernel { gain: -1.5, radius: 0.07 };
        let (mut indexed, mut brute) = (modulation(beta, true), modulation(beta, false));
        let mut rng = StdRng::seed_from_u64(4);
        for _ in 0..2000 {
            let p = [rng.random::<f64>() * 1.2 - 0.6, rng.random::<f64>() * 0.9];
            indexed.observe(&p);
            brute.observe(&p);
        }
        for _ in 0..200 {
            let (h, phi) =
                ([rng.random::<f64>(), rng.random::<f64>()], [rng.random::<f64>() - 0.5, rng.random::<f64>()]);
            let (mut a, mut b) = ([0.0; 2], [0.0; 2]);
            indexed.shape(&h, &phi, &mut a);
            brute.shape(&h, &phi, &mut b);
            assert!((a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12, "{a:?} vs {b:?}");
        }
    }

    #[test]
    fn bad_params_name_the_key() {
        let e = Modulation::from_params(ModulationParams {
            alpha_h: 1.0,
            alpha_a: 1.0,
            beta: BetaStrategy::Kernel { gain: -1.0, radius: 0.0 },
            spatial_index: true,
            around: Around::Phi,
        })
        .err()
        .unwrap();
        assert_eq!(e.path, "beta.kernel.radius");
        let yaml: serde_yaml_ng::Value = serde_yaml_ng::from_str("alpha_a: 1\nbeta: {gaussian: 1}").unwrap();
        let mut params = <dyn oxotica_core::plugin::erased_serde::Deserializer>::erase(&yaml);
        let e = oxotica_core::plugin::parse_params::<ModulationParams>(&mut params).err().unwrap();
        assert!(e.message.contains("gaussian") && e.message.contains("kernel"), "{e}");
    }
}
