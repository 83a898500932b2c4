//! A real gamepad as the grasping operator (cargo feature `gamepad`; needs Debian's
//! libudev-dev to build). Logitech F710 (XInput mode) mapping: left stick = horizontal
//! velocity (up: +x away from the robot, left: +y), right stick vertical = up/down, shoulder
//! buttons LB/RB turn the gripper. Velocities scale to `speed` m/s; a dead zone of 0.1.

use anyhow::{Result, anyhow};
use gilrs::{Axis, Button, Gilrs};

pub struct Gamepad {
    gilrs: Gilrs,
    pub speed: f64,
    pub yaw_rate: f64,
    pub yaw: f64,
}

impl Gamepad {
    /// The first connected gamepad; an error when there is none.
    pub fn connect(speed: f64, yaw_rate: f64, yaw: f64) -> Result<Self> {
        let gilrs = Gilrs::new().map_err(|e| anyhow!("cannot open the gamepad library: {e}"))?;
        if gilrs.gamepads().next().is_none() {
            return Err(anyhow!("no gamepad connected"));
        }
        Ok(Gamepad { gilrs, speed, yaw_rate, yaw })
    }

    /// The commanded velocity (m/s) and yaw after one cycle of `dt` seconds.
    pub fn read(&mut self, dt: f64) -> [f64; 3] {
        while self.gilrs.next_event().is_some() {} // keep the state current
        let Some((_, pad)) = self.gilrs.gamepads().next() else { return [0.0; 3] };
        let axis = |a: Axis| {
            let v = pad.value(a) as f64;
            if v.abs() < 0.1 { 0.0 } else { v }
        };
        if pad.is_pressed(Button::LeftTrigger) {
            self.yaw += self.yaw_rate * dt;
        }
        if pad.is_pressed(Button::RightTrigger) {
            self.yaw -= self.yaw_rate * dt;
        }
        [
            axis(Axis::LeftStickY) * self.speed,
            -axis(Axis::LeftStickX) * self.speed,
            axis(Axis::RightStickY) * self.speed,
        ]
    }
}
