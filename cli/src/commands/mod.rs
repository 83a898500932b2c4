//! What the `oxotica` subcommands do, as library functions the CLI and the tests call.

pub mod bench;
pub mod bench_ik;
pub mod jacobians;
pub mod kinematics;
pub mod plugins;
pub mod solve;
