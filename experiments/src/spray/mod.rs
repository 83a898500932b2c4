//! The spraying scenario (paper Sec. V-B, VI-B): the LWR's nozzle follows a human path over a
//! wall, directly or with the input modulated by where it has already sprayed.
//!
//! Task space: 2-D wall coordinates `(a, b)` along the wall's `u` and `v` axes from its
//! origin. `phi(x)` is where the nozzle's approach axis (+z) meets the wall plane.
//!
//! Deposition: each cycle deposits one unit of material at the sprayed point `phi(x_{t+1})`,
//! spread as a Gaussian of standard deviation `sigma = standoff tan(cone_half_angle) / 2`
//! (the cone's footprint radius is two sigmas). A straight stroke at the human path's mean
//! step `ds` lays a centreline thickness `T0 = 1 / (sqrt(2 pi) sigma ds)`: one nominal layer.
//!
//! Metrics over the target area: coverage (share of cells at >= 0.5 T0), overlap (share beyond
//! one nominal layer, > 1.5 T0), homogeneity (coefficient of variation of the thickness),
//! tracking distance (mean `|phi - h|`), and per-cycle timings and iterations.

mod config;
mod deposition;
mod fixture;
mod input;
mod metrics;
mod run;
mod timing;
mod view;
mod wall;

pub use config::{AreaConfig, DepositionConfig, ModeConfig, SprayConfig, TimingConfig, WallConfig};
pub use deposition::{Deposition, mean_step, nominal_layer};
pub use fixture::{SPRAY_NOMINAL, SprayFixture};
pub use input::{generate_path, input_csv, parse_input, read_input};
pub use metrics::{SprayMetrics, metrics, table};
pub use run::{ModeRun, Scenario, run};
pub use timing::{TimingSeries, timing, timing_csv};
pub use wall::Wall;
