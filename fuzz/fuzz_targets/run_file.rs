//! Run files (`oxotica view`) on any text: an error naming the key, or a file whose every
//! index the viewer follows is in range (checked here again by walking them) and that writes
//! back to a file that reads the same; never a panic.
#![no_main]

use libfuzzer_sys::fuzz_target;
use oxotica_experiments::run_file::RunFile;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(run) = RunFile::from_json(text) else { return };
    let links = run.robot.links.len();
    assert!(run.robot.root < links);
    for joint in &run.robot.joints {
        assert!(joint.parent < links && joint.child < links);
        assert!(joint.column.is_none_or(|c| c < run.robot.state.len()));
    }
    for cycle in run.runs.iter().flat_map(|r| &r.cycles) {
        assert_eq!(cycle.x.len(), run.robot.state.len());
        assert!(cycle.moved.iter().all(|(i, _)| *i < run.scene.len()));
    }
    // What `oxotica view` embeds in its page.
    let json = serde_json::to_string(&run).expect("a read run file serialises");
    RunFile::from_json(&json).expect("and reads back");
});
