//! The spraying and grasping scenario files on any text (the first byte picks which): an error
//! naming the key, or a checked config; never a panic.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;
use oxotica_experiments::grasp::GraspConfig;
use oxotica_experiments::scenario::ScenarioConfig;
use oxotica_experiments::spray::SprayConfig;

fuzz_target!(|data: &[u8]| {
    let Some((&which, rest)) = data.split_first() else { return };
    let Ok(text) = std::str::from_utf8(rest) else { return };
    let file = Path::new("fuzzed.yaml");
    if which % 2 == 0 {
        let _ = SprayConfig::from_str(text, file);
    } else {
        let _ = GraspConfig::from_str(text, file);
    }
});
