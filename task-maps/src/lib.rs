//! oxotica-task-maps: the built-in task-map plugins, one file per map with its math in the
//! file's doc comment. Each file registers its map with one `inventory::submit!`; nothing else
//! names it. It depends on oxotica-core alone: no problem, solver or file format.
//!
//! [`link`] exists so that a crate depending on this one can force it to be linked (inventory
//! registrations of an unreferenced crate are dropped by the linker); `oxotica-problems`'
//! composition calls it, so a config finds the built-in maps without any set-up call.

mod common;

pub mod avoid_look_at_sphere;
pub mod collision_distance;
pub mod distance;
pub mod eff_axis_align;
pub mod eff_frame;
pub mod eff_ori;
pub mod eff_pos;
pub mod gaze_at;
pub mod joint_limit;
pub mod joint_pose;
pub mod look_at;
pub mod motion_smooth;
pub mod point_to_plane;
pub mod self_collision;
pub mod standoff_dist;

/// Call (or reference) from a binary or test to keep this crate's registrations linked.
#[inline(never)]
pub fn link() {}
