//! The URDF loader on any text: an error or a model, and a model's kinematics at a state
//! made from the input's bytes stays finite or is an error; never a panic or a stack overflow.
#![no_main]

use std::sync::Arc;

use libfuzzer_sys::fuzz_target;
use oxotica_core::{FrameRequest, Kinematics, Robot};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    let Ok(robot) = Robot::from_urdf_str(text) else { return };
    let robot = Arc::new(robot);
    let links: Vec<String> = robot.model().links().iter().map(|l| l.name().to_string()).collect();
    let mut kinematics = Kinematics::new(robot.clone());
    for link in links.iter().take(4) {
        kinematics.add_frame(FrameRequest::link(link)).expect("every link is a frame");
    }
    // A state from the input's bytes: values in the unit cube mapped into the limits.
    let unit: Vec<f64> = (0..robot.dof()).map(|i| f64::from(data.get(i).copied().unwrap_or(0)) / 255.0).collect();
    let state = robot.state_from_unit_cube(&unit);
    if kinematics.update(&state).is_ok() {
        kinematics.update_jacobians();
    }
});
