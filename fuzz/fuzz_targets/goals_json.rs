//! Goal-set JSON (`oxotica solve --goals`) on any text, applied to the bundled LWR reaching
//! problem and evaluated: an error naming the set and task, or goals the problem evaluates;
//! never a panic.
#![no_main]

use std::cell::RefCell;
use std::path::Path;

use libfuzzer_sys::fuzz_target;
use oxotica_problems::goals::{apply_goal_set, parse_goal_sets};
use oxotica_problems::{Composed, EndPoseProblem, TaskProblem, load};
use oxotica_solvers::Problem;

thread_local! {
    static PROBLEM: RefCell<EndPoseProblem> = RefCell::new(
        load(Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/problems/lwr_collision_reach.yaml")))
            .and_then(Composed::end_pose)
            .expect("the bundled config composes")
            .problem,
    );
}

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let file = Path::new("goals.json");
    let Ok(sets) = parse_goal_sets(text, file) else { return };
    PROBLEM.with_borrow_mut(|problem| {
        let start = problem.start().to_vec();
        for (i, set) in sets.iter().enumerate() {
            if apply_goal_set(problem, set, file, i).is_ok() {
                let _ = problem.evaluate(&start, true);
            }
        }
    });
});
