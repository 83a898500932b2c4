//! See `oxotica_fuzz::server` (fuzz/src/lib.rs) for what this target checks.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| oxotica_fuzz::server(data));
