//! See `oxotica_fuzz::problem_yaml` (fuzz/src/lib.rs) for what this target checks.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| oxotica_fuzz::problem_yaml(data));
