//! Deposition: each cycle deposits one unit of material at the sprayed point, spread as a
//! Gaussian of standard deviation `sigma = standoff tan(cone_half_angle) / 2` (the cone's
//! footprint radius is two sigmas). A straight stroke at step `ds` lays a centreline thickness
//! `T0 = 1 / (sqrt(2 pi) sigma ds)`: one nominal layer.

use super::config::{AreaConfig, DepositionConfig};

/// Material on a grid over the wall.
pub struct Deposition {
    pub cell: f64,
    pub columns: usize,
    pub rows: usize,
    pub sigma: f64,
    /// Row-major, `rows x columns`, units per m^2.
    pub thickness: Vec<f64>,
}

impl Deposition {
    pub fn new(wall_size: [f64; 2], config: &DepositionConfig) -> Self {
        let columns = (wall_size[0] / config.cell).ceil() as usize;
        let rows = (wall_size[1] / config.cell).ceil() as usize;
        let sigma = config.standoff * config.cone_half_angle.tan() / 2.0;
        Deposition { cell: config.cell, columns, rows, sigma, thickness: vec![0.0; columns * rows] }
    }

    /// Deposits one unit around `p` (cut at four sigmas).
    pub fn deposit(&mut self, p: &[f64]) {
        let reach = (4.0 * self.sigma / self.cell).ceil() as isize;
        let (ci, ri) = ((p[0] / self.cell).floor() as isize, (p[1] / self.cell).floor() as isize);
        let norm = 1.0 / (2.0 * std::f64::consts::PI * self.sigma * self.sigma);
        for r in (ri - reach).max(0)..=(ri + reach).min(self.rows as isize - 1) {
            for c in (ci - reach).max(0)..=(ci + reach).min(self.columns as isize - 1) {
                let (x, y) = ((c as f64 + 0.5) * self.cell, (r as f64 + 0.5) * self.cell);
                let d2 = (x - p[0]).powi(2) + (y - p[1]).powi(2);
                self.thickness[r as usize * self.columns + c as usize] +=
                    norm * (-d2 / (2.0 * self.sigma * self.sigma)).exp();
            }
        }
    }

    /// Cells whose centres lie in the target area.
    pub fn in_area<'a>(&'a self, area: &'a AreaConfig) -> impl Iterator<Item = f64> + 'a {
        (0..self.rows).flat_map(move |r| {
            (0..self.columns).filter_map(move |c| {
                let (x, y) = ((c as f64 + 0.5) * self.cell, (r as f64 + 0.5) * self.cell);
                let inside = x >= area.min[0] && x <= area.max[0] && y >= area.min[1] && y <= area.max[1];
                inside.then(|| self.thickness[r * self.columns + c])
            })
        })
    }
}

/// Nominal layer: the centreline thickness of a straight stroke at step `ds`.
pub fn nominal_layer(sigma: f64, ds: f64) -> f64 {
    1.0 / ((2.0 * std::f64::consts::PI).sqrt() * sigma * ds)
}

/// Mean distance between consecutive points of a path.
pub fn mean_step(points: &[Vec<f64>]) -> f64 {
    let total: f64 =
        points.windows(2).map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt()).sum();
    total / (points.len().saturating_sub(1)).max(1) as f64
}
