//! See `oxotica_fuzz::motionbenchmaker` (fuzz/src/lib.rs) for what this target checks.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| oxotica_fuzz::motionbenchmaker(data));
