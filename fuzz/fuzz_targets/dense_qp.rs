//! See `oxotica_fuzz::dense_qp` (fuzz/src/lib.rs) for what this target checks.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| oxotica_fuzz::dense_qp(data));
