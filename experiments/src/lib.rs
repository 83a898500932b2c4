//! oxotica-experiments: the paper's shared-autonomy experiments, reproduced and extended:
//! spraying ([`spray`]: the wall as task space, the human path, deposition, coverage and overlap
//! metrics, the formulation timing of Fig. 7) and grasping ([`grasp`]: the synthetic operator,
//! attach and release, intent prediction and repulsion, completion times), each a folder of
//! small modules; their statistics ([`stats`]) and, with the `plots` feature, their figures.
//!
//! Not published: it is the project's own use of oxotica-autonomy, -problems and -solvers.
//! It must not depend on the command line (clap, indicatif); plotters only behind `plots`.

pub mod files;
pub mod grasp;
pub mod ik;
pub mod motionbenchmaker;
#[cfg(feature = "plots")]
pub mod plots;
pub mod run_file;
pub mod scenario;
pub mod spray;
pub mod stats;
