//! The wall as the task space: 2-D wall coordinates `(a, b)` along the wall's `u` and `v` axes
//! from its origin; `phi(x)` is where the nozzle's approach axis (+z) meets the wall plane.

use anyhow::Result;
use nalgebra::{Point3, Vector3};
use oxotica_autonomy::TaskSpace;
use oxotica_core::{FrameId, FrameRequest, Kinematics, KinematicsError};

use super::config::WallConfig;
use oxotica_problems::TaskProblem;

/// The wall as the task space.
pub struct Wall {
    origin: Point3<f64>,
    u: Vector3<f64>,
    v: Vector3<f64>,
    normal: Vector3<f64>,
    nozzle_frame: String,
    nozzle: Option<FrameId>,
}

impl Wall {
    pub fn new(config: &WallConfig, nozzle_frame: &str) -> Result<Self> {
        let (u, v) = config.unit_axes().map_err(|e| anyhow::anyhow!("{e}"))?;
        Ok(Wall {
            origin: Point3::from(config.origin),
            u,
            v,
            normal: u.cross(&v),
            nozzle_frame: nozzle_frame.into(),
            nozzle: None,
        })
    }

    /// The world direction the nozzle should face: into the wall.
    pub fn into_wall(&self) -> Vector3<f64> {
        self.normal
    }
}

impl TaskSpace for Wall {
    fn dim(&self) -> usize {
        2
    }

    fn setup(&mut self, problem: &mut dyn TaskProblem) -> Result<(), KinematicsError> {
        self.nozzle = Some(problem.add_frame(FrameRequest::link(&self.nozzle_frame))?);
        Ok(())
    }

    fn phi(&self, kinematics: &Kinematics, out: &mut [f64]) -> bool {
        let pose = kinematics.pose(self.nozzle.expect("set up"));
        let axis = pose.rotation * Vector3::z();
        let o = pose.translation.vector;
        let facing = axis.dot(&self.normal);
        if facing <= 1e-6 {
            return false;
        }
        let t = (self.origin.coords - o).dot(&self.normal) / facing;
        let hit = o + axis * t;
        out[0] = (hit - self.origin.coords).dot(&self.u);
        out[1] = (hit - self.origin.coords).dot(&self.v);
        t > 0.0
    }

    fn task_to_world(&self, p: &[f64]) -> Point3<f64> {
        self.origin + self.u * p[0] + self.v * p[1]
    }

    fn world_to_task(&self, p: &Point3<f64>, out: &mut [f64]) {
        out[0] = (p - self.origin).dot(&self.u);
        out[1] = (p - self.origin).dot(&self.v);
    }
}
