//! The experiments' input files on any text: the spraying input as CSV and as JSON, and the
//! grasping commands CSV; an error naming the file and line, or finite rows; never a panic.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;
use oxotica_experiments::files::parse_csv_rows;
use oxotica_experiments::spray::parse_input;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    for file in ["input.csv", "input.json"] {
        if let Ok(points) = parse_input(text, Path::new(file)) {
            assert!(!points.is_empty() && points.iter().all(|p| p.len() == 2 && p.iter().all(|v| v.is_finite())));
        }
    }
    if let Ok(rows) = parse_csv_rows(text, Path::new("commands.csv"), 4, "vx,vy,vz,yaw") {
        assert!(rows.iter().all(|r| r.len() == 4 && r.iter().all(|v| v.is_finite())));
    }
});
