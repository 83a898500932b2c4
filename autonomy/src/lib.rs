//! oxotica-autonomy: shared autonomy (the paper's eq. 1-5). The [`InputShaper`] trait and its
//! plugin kind, the built-in shapers ([`shapers`]: Direct, Modulation), and the policy loop
//! ([`policy`]: task space, input sources, per-cycle hooks) that turns a human's input into the
//! goals of one optimisation per control cycle.
//!
//! It builds on oxotica-problems (the problem each cycle solves), the solvers and core; it knows
//! nothing of a particular experiment, plots or the command line (those are `experiments/` and
//! `cli/`).

pub mod input_shaper;
pub mod policy;
pub mod shapers;

pub use input_shaper::{InputShaper, InputShaperPlugin};
pub use policy::{
    BeforeShaping, Cycle, CycleHooks, InputSource, NoHooks, PolicyError, PolicyLoop, PolicyLoopBuilder, PolicyProblem,
    RecordedInput, TaskSpace,
};
