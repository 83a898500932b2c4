//! See `oxotica_fuzz::scenario_yaml` (fuzz/src/lib.rs) for what this target checks.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| oxotica_fuzz::scenario_yaml(data));
