//! The built-in input-shaper plugins (paper eq. 3-5). Each file registers its shaper with one
//! `inventory::submit!`.

pub mod direct;
pub mod modulation;
