//! Problem YAML composition on any text, as if it were a file in `configs/problems/` (so its
//! relative robot paths resolve): a `ConfigError` or a problem, which then evaluates its start
//! state (an error or finite values); never a panic.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;
use oxotica_problems::{Composed, Config, TaskProblem, compose};
use oxotica_solvers::Problem;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let file = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/problems/fuzzed.yaml"));
    let Ok(config) = Config::from_str(text, file) else { return };
    let Ok(mut composed) = compose(config, file).and_then(Composed::end_pose) else { return };
    let start = composed.problem.start().to_vec();
    let _ = composed.problem.evaluate(&start, true);
});
