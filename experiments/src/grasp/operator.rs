//! The operator's commands: the synthetic operator, a recorded command file, or a live device,
//! turned into the human input `h_t = phi_t + v_t dt`.

use std::path::Path;

use anyhow::Result;
use nalgebra::Point3;
use oxotica_autonomy::InputSource;
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

use super::config::{BinConfig, OperatorConfig};
use super::grasp_frame::nearest_grasp_yaw;
use super::objects::GraspState;

/// The synthetic operator: heads for the next object in its order, grasps it, carries it to the
/// bin; velocity commands with noise, saturation and a reaction delay. Careful (unassisted), it
/// also slows near posts, crosses at a transit height and turns the gripper before descending.
pub struct Operator {
    config: OperatorConfig,
    order: Vec<usize>,
    careful: bool,
    dt: f64,
    delay: usize,
    seen: Vec<[f64; 3]>,
    rng: StdRng,
    /// The operator's own orientation command (careful mode).
    pub yaw: f64,
    bin: BinConfig,
}

impl Operator {
    /// The operator of a trial: `order` indexes the state's objects, `yaw` is the gripper's at
    /// the start, `seed` seeds the command noise.
    pub fn new(
        config: OperatorConfig,
        bin: BinConfig,
        order: Vec<usize>,
        careful: bool,
        dt: f64,
        seed: u64,
        yaw: f64,
    ) -> Self {
        let delay = (config.reaction_delay / dt).round() as usize;
        Operator { config, order, careful, dt, delay, seen: Vec::new(), rng: StdRng::seed_from_u64(seed), yaw, bin }
    }

    fn waypoint(&self, state: &GraspState, p: &Point3<f64>) -> (Point3<f64>, Option<f64>) {
        let high = self.config.transit_height;
        if state.held.is_some() {
            let bin = Point3::new(self.bin.centre[0], self.bin.centre[1], self.bin.release_height - 0.05);
            let over = (p.xy() - bin.xy()).norm() < 0.05;
            if self.careful && !over && p.z < high - 0.02 {
                return (Point3::new(p.x, p.y, high), None);
            }
            return (if over || !self.careful { bin } else { Point3::new(bin.x, bin.y, high) }, None);
        }
        let Some(&target) = self.order.iter().find(|&&i| !state.objects[i].in_bin) else {
            return (*p, None);
        };
        let object = &state.objects[target];
        let grasp = object.grasp_point();
        let above = Point3::new(grasp.x, grasp.y, grasp.z + 0.12);
        let horizontal = (p.xy() - grasp.xy()).norm();
        let yaw = if object.symmetric { None } else { Some(nearest_grasp_yaw(self.yaw, object.grasp_yaw)) };
        if !self.careful {
            return (if horizontal < 0.03 { grasp } else { above }, yaw);
        }
        if horizontal > 0.03 {
            if p.z < high - 0.02 && horizontal > 0.1 {
                return (Point3::new(p.x, p.y, high), yaw); // rise before crossing
            }
            return (Point3::new(grasp.x, grasp.y, high.max(above.z)), yaw);
        }
        // Above it: turn the gripper first, then descend.
        let aligned = yaw.is_none_or(|y| (self.yaw - y).abs() < 0.05);
        (if aligned { grasp } else { Point3::new(grasp.x, grasp.y, p.z) }, yaw)
    }
}

impl Operator {
    /// Writes `h = phi + (v + noise) dt` for what the operator sees of the robot (`phi`,
    /// `reaction_delay` late) and of the objects.
    pub fn command(&mut self, state: &GraspState, phi: &[f64], h: &mut [f64]) {
        self.seen.push([phi[0], phi[1], phi[2]]);
        let seen = self.seen[self.seen.len().saturating_sub(1 + self.delay)];
        let p = Point3::new(seen[0], seen[1], seen[2]);
        let (waypoint, yaw) = self.waypoint(state, &p);
        if let Some(target) = yaw {
            let step = self.config.yaw_rate * self.dt;
            self.yaw += (target - self.yaw).clamp(-step, step);
        }
        let mut speed = self.config.speed;
        if self.careful {
            let nearest = state.obstacle_points(&p, None).iter().map(|(_, d)| *d).fold(f64::INFINITY, f64::min);
            speed *= (nearest / self.config.careful_clearance).clamp(0.25, 1.0);
        }
        let mut v = (waypoint - p) * self.config.gain;
        if v.norm() > speed {
            v *= speed / v.norm();
        }
        for k in 0..3 {
            let noise = self.config.noise * (self.rng.random::<f64>() - 0.5) * 12f64.sqrt();
            h[k] = phi[k] + (v[k] + noise) * self.dt;
        }
    }
}

/// A live device's command for cycle `t`, `[vx, vy, vz, yaw]` (a gamepad, paced by the
/// caller); `None` ends the trial.
pub type LiveInput<'a> = &'a mut dyn FnMut(usize) -> Option<[f64; 4]>;

/// The trial's input source: a live device, else a recording, else the synthetic operator.
/// Every command is kept (for `--record`), and the yaw reaches the hooks through the state.
pub struct Commands<'a> {
    pub operator: Operator,
    pub replay: Option<Vec<[f64; 4]>>,
    pub live: Option<LiveInput<'a>>,
    pub dt: f64,
    /// `vx, vy, vz, yaw` per cycle.
    pub commands: Vec<[f64; 4]>,
}

impl InputSource<GraspState> for Commands<'_> {
    fn next(&mut self, t: usize, phi: &[f64], state: &mut GraspState, h: &mut [f64]) -> bool {
        let command = match (&mut self.live, &self.replay) {
            (Some(live), _) => Some(live(t)),
            (None, Some(rows)) => Some(rows.get(t).copied()),
            (None, None) => None,
        };
        let more = match command {
            Some(Some(r)) => {
                for k in 0..3 {
                    h[k] = phi[k] + r[k] * self.dt;
                }
                self.operator.yaw = r[3];
                true
            }
            Some(None) => false,
            None => {
                self.operator.command(state, phi, h);
                true
            }
        };
        state.operator_yaw = self.operator.yaw;
        if more {
            // Only cycles that run are recorded: a replay of the file runs exactly these.
            let v: [f64; 3] = std::array::from_fn(|k| (h[k] - phi[k]) / self.dt);
            self.commands.push([v[0], v[1], v[2], self.operator.yaw]);
        }
        more
    }
}

/// Recorded operator commands: velocity (m/s) and gripper yaw (rad) per cycle.
pub fn read_commands(file: &Path) -> Result<Vec<[f64; 4]>> {
    Ok(crate::files::read_csv_rows(file, 4, "vx,vy,vz,yaw")?.into_iter().map(|r| [r[0], r[1], r[2], r[3]]).collect())
}

/// `vx,vy,vz,yaw` rows for [`read_commands`].
pub fn commands_csv(commands: &[[f64; 4]]) -> String {
    let mut out = String::from("vx,vy,vz,yaw\n");
    for c in commands {
        out += &format!("{:.6},{:.6},{:.6},{:.6}\n", c[0], c[1], c[2], c[3]);
    }
    out
}
