//! The grasping scenario (paper Sec. V-A, VI-A): an operator clears five objects from a table
//! into a bin, in a colour order only they know, past posts standing between the objects.
//!
//! Task space: the grasp frame's world position. The operator commands end-effector velocities
//! (50 Hz); the input is the point `phi_t + v_t dt`, so `Direct` gives `u_t = alpha_H v_t dt`.
//! * `direct`: the operator alone keeps clear of the posts (slowing down near them, rising to a
//!   transit height before crossing) and turns the gripper to each object's grasp angle
//!   (at a limited rate) before descending.
//! * `modulation`: the same operator heads straight for the waypoints; the shaper repels the
//!   target point from the closest points of the posts and the other objects (eq. 3 with
//!   `beta < 0`, from parry distances), intent prediction sets the orientation goal to the
//!   closest object's grasp orientation (paper eq. 8), and a CollisionDistance cost keeps the
//!   arm's links clear (null-space motion).
//!
//! An object attaches when the grasp frame is within `tolerance` of its grasp pose, moves with
//! the gripper, and is released (and leaves the scene) over the bin. A trial ends when every
//! object is in the bin or at the time limit.

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::rc::Rc;

use anyhow::{Context, Result, bail};
use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use serde::{Deserialize, Serialize};

use crate::model::collision::{PlacedShape, placed_shape, separation};
use crate::problems::config::{Config, TaskConfig};
use crate::problems::policy::{Cycle, CycleHooks, InputSource, PolicyLoop, TaskSpace};
use crate::problems::{EndPoseProblem, TaskId};
use crate::scenarios::mean_sd;
use crate::scenarios::spray::ShaperConfig;
use crate::solvers::Problem;
use crate::{FrameId, FrameRequest, Kinematics, KinematicsError};
use oxotica_core::{Goal, InputShaper, ObjectId};

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspConfig {
    /// The problem (robot, scene, tasks, solver), relative to this file.
    pub problem: PathBuf,
    pub grasp_frame: String,
    #[serde(default = "default_rate")]
    pub rate: f64,
    /// Seconds before a trial is called off.
    pub time_limit: f64,
    /// The EffPos task that takes `phi + u`, and the EffOri task that takes the grasp orientation.
    pub reach_task: String,
    pub orient_task: String,
    pub objects: Vec<ObjectConfig>,
    /// The operator's order (object names).
    pub order: Vec<String>,
    pub posts: Vec<String>,
    pub bin: BinConfig,
    pub tolerance: ToleranceConfig,
    pub operator: OperatorConfig,
    pub modes: Vec<GraspModeConfig>,
}

fn default_rate() -> f64 {
    50.0
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObjectConfig {
    /// A scene object of the problem.
    pub name: String,
    /// RGB, for the figures.
    pub colour: [u8; 3],
    /// The gripper's yaw for a grasp (rad); `symmetric: true` objects take any yaw.
    #[serde(default)]
    pub grasp_yaw: f64,
    #[serde(default)]
    pub symmetric: bool,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BinConfig {
    pub centre: [f64; 2],
    pub half_size: [f64; 2],
    /// The gripper releases over the bin below this height.
    pub release_height: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToleranceConfig {
    pub position: f64,
    pub yaw: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperatorConfig {
    /// Top speed, m/s.
    pub speed: f64,
    /// Proportional gain towards the waypoint, 1/s.
    pub gain: f64,
    /// Standard deviation of the velocity noise, m/s.
    pub noise: f64,
    /// The operator sees the robot this late, s.
    pub reaction_delay: f64,
    /// Height crossed at when careful, m.
    pub transit_height: f64,
    /// Careful: full speed only this far from a post, m.
    pub careful_clearance: f64,
    /// Careful: how fast the operator turns the gripper, rad/s.
    pub yaw_rate: f64,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraspModeConfig {
    pub name: String,
    pub shaper: ShaperConfig,
    /// Assisted: collision repulsion, intent prediction, the operator heads straight.
    pub assisted: bool,
    /// Extra cost terms for this mode (CollisionDistance).
    #[serde(default)]
    pub extra_costs: Vec<TaskConfig>,
    /// Repulsion reach, m (assisted).
    #[serde(default = "default_repulsion_radius")]
    pub repulsion_radius: f64,
    /// Replay recorded commands (CSV `vx,vy,vz,yaw` per cycle, as `oxotica grasp --record`
    /// writes them, relative to the scenario file) instead of the synthetic operator.
    #[serde(default)]
    pub input: Option<PathBuf>,
}

/// Recorded operator commands: velocity (m/s) and gripper yaw (rad) per cycle.
pub fn read_commands(file: &Path) -> Result<Vec<[f64; 4]>> {
    Ok(super::read_csv_rows(file, 4, "vx,vy,vz,yaw")?.into_iter().map(|r| [r[0], r[1], r[2], r[3]]).collect())
}

/// `vx,vy,vz,yaw` rows for [`read_commands`].
pub fn commands_csv(commands: &[[f64; 4]]) -> String {
    let mut out = String::from("vx,vy,vz,yaw\n");
    for c in commands {
        out += &format!("{:.6},{:.6},{:.6},{:.6}\n", c[0], c[1], c[2], c[3]);
    }
    out
}

fn default_repulsion_radius() -> f64 {
    0.1
}

impl GraspConfig {
    pub fn from_file(file: &Path) -> Result<Self> {
        super::read_yaml(file)
    }
}

/// The grasp frame's position as the task space.
pub struct GraspPoint {
    frame_name: String,
    frame: Option<FrameId>,
}

impl TaskSpace for GraspPoint {
    fn dim(&self) -> usize {
        3
    }
    fn setup(&mut self, kinematics: &mut Kinematics) -> Result<(), KinematicsError> {
        self.frame = Some(kinematics.add_frame(FrameRequest::link(&self.frame_name))?);
        Ok(())
    }
    fn phi(&self, kinematics: &Kinematics, out: &mut [f64]) -> bool {
        out.copy_from_slice(kinematics.pose(self.frame.expect("set up")).translation.vector.as_slice());
        true
    }
    fn task_to_world(&self, p: &[f64]) -> Point3<f64> {
        Point3::new(p[0], p[1], p[2])
    }
    fn world_to_task(&self, p: &Point3<f64>, out: &mut [f64]) {
        out.copy_from_slice(p.coords.as_slice());
    }
}

/// The grasp orientation for a yaw: approach axis (+z of the grasp frame) pointing down.
pub fn grasp_rotation(yaw: f64) -> UnitQuaternion<f64> {
    UnitQuaternion::from_euler_angles(0.0, 0.0, yaw) * UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0)
}

/// The yaw of a grasp-frame rotation whose approach axis points down.
pub fn yaw_of(rotation: &UnitQuaternion<f64>) -> f64 {
    let x = rotation * Vector3::x();
    x.y.atan2(x.x)
}

/// Smallest angle between two yaws, modulo the object's symmetry (pi/2 for a box seen from
/// the top: the fingers may straddle either pair of faces; any yaw for a cylinder).
pub fn yaw_error(a: f64, b: f64, symmetric: bool) -> f64 {
    if symmetric {
        return 0.0;
    }
    let period = std::f64::consts::FRAC_PI_2;
    let d = (a - b).rem_euclid(period);
    d.min(period - d)
}

/// The yaw nearest to `from` among `yaw + k pi/2`.
pub fn nearest_grasp_yaw(from: f64, yaw: f64) -> f64 {
    let period = std::f64::consts::FRAC_PI_2;
    yaw + ((from - yaw) / period).round() * period
}

/// What the hooks and the operator share during a trial.
pub struct GraspState {
    pub objects: Vec<TrackedObject>,
    /// Index into `objects` of the held one.
    pub held: Option<usize>,
    /// The held object's pose in the grasp frame.
    held_offset: Isometry3<f64>,
    pub placed: usize,
    /// The grasp frame's pose after the last solve.
    pub grasp_pose: Isometry3<f64>,
    pub posts: Vec<(ObjectId, PlacedShape, Isometry3<f64>)>,
    /// A point-sized ball, for distances from a point to the obstacles (built once).
    probe: PlacedShape,
    /// Per cycle: the smallest signed distance between the robot and the scene (m).
    pub clearance: Vec<f64>,
    pub attach_times: Vec<f64>,
}

pub struct TrackedObject {
    pub name: String,
    pub id: ObjectId,
    pub colour: [u8; 3],
    pub grasp_yaw: f64,
    pub symmetric: bool,
    pub pose: Isometry3<f64>,
    pub shape: PlacedShape,
    pub in_bin: bool,
}

impl TrackedObject {
    /// Where the grasp frame goes to take it: the object's centre.
    pub fn grasp_point(&self) -> Point3<f64> {
        Point3::from(self.pose.translation.vector)
    }
}

impl GraspState {
    /// The unplaced, unheld object whose grasp point is closest to `p` (intent prediction).
    pub fn closest_object(&self, p: &Point3<f64>) -> Option<usize> {
        (0..self.objects.len()).filter(|&i| !self.objects[i].in_bin && self.held != Some(i)).min_by(|&a, &b| {
            let da = (self.objects[a].grasp_point() - p).norm();
            let db = (self.objects[b].grasp_point() - p).norm();
            da.total_cmp(&db)
        })
    }

    /// Closest point of every obstacle (posts and the objects other than `except`) to `p`,
    /// with its distance.
    pub fn obstacle_points(&self, p: &Point3<f64>, except: Option<usize>) -> Vec<(Point3<f64>, f64)> {
        let probe = &self.probe;
        let at = Isometry3::translation(p.x, p.y, p.z);
        let mut out = Vec::new();
        for (_, shape, pose) in &self.posts {
            if let Some(s) = separation(probe, &at, shape, pose) {
                out.push((s.point_b, s.distance));
            }
        }
        for (i, o) in self.objects.iter().enumerate() {
            if o.in_bin || Some(i) == except || Some(i) == self.held {
                continue;
            }
            if let Some(s) = separation(probe, &at, &o.shape, &o.pose) {
                out.push((s.point_b, s.distance));
            }
        }
        out
    }
}

/// The synthetic operator: heads for the next object in its order, grasps it, carries it to the
/// bin; velocity commands with noise, saturation and a reaction delay. Careful (unassisted), it
/// also slows near posts, crosses at a transit height and turns the gripper before descending.
pub struct Operator {
    state: Rc<RefCell<GraspState>>,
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
    fn waypoint(&self, p: &Point3<f64>) -> (Point3<f64>, Option<f64>) {
        let state = self.state.borrow();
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

impl InputSource for Operator {
    fn next(&mut self, _t: usize, phi: &[f64], h: &mut [f64]) -> bool {
        self.seen.push([phi[0], phi[1], phi[2]]);
        let seen = self.seen[self.seen.len().saturating_sub(1 + self.delay)];
        let p = Point3::new(seen[0], seen[1], seen[2]);
        let (waypoint, yaw) = self.waypoint(&p);
        if let Some(target) = yaw {
            let step = self.config.yaw_rate * self.dt;
            self.yaw += (target - self.yaw).clamp(-step, step);
        }
        let mut speed = self.config.speed;
        if self.careful {
            let state = self.state.borrow();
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
        true
    }
}

/// Attach, carry and release objects; intent prediction and repulsion points (assisted).
pub struct Hooks {
    state: Rc<RefCell<GraspState>>,
    frame: FrameId,
    orient: TaskId,
    assisted: bool,
    /// Careful mode's orientation comes from the operator.
    operator_yaw: Rc<RefCell<f64>>,
    tolerance: ToleranceConfig,
    bin: BinConfig,
    dt: f64,
    robot_shapes: Vec<(FrameId, PlacedShape)>,
    repulsion_radius: f64,
    t_end: usize,
}

impl CycleHooks for Hooks {
    fn before_shaping(&mut self, _t: usize, problem: &mut EndPoseProblem, shaper: &mut dyn InputShaper, phi: &[f64]) {
        let p = Point3::new(phi[0], phi[1], phi[2]);
        let state = self.state.borrow();
        let yaw = if self.assisted {
            // Intent prediction: the closest object's grasp orientation (paper eq. 8).
            match (state.held, state.closest_object(&p)) {
                (None, Some(i)) if !state.objects[i].symmetric => {
                    nearest_grasp_yaw(yaw_of(&state.grasp_pose.rotation), state.objects[i].grasp_yaw)
                }
                _ => yaw_of(&state.grasp_pose.rotation),
            }
        } else {
            *self.operator_yaw.borrow()
        };
        let q = grasp_rotation(yaw);
        let quaternion = [q.i, q.j, q.k, q.w];
        // The orientation goal always fits EffOri; a refusal would be a scenario bug.
        let _ = problem.set_goal_of(self.orient, Goal::Values(&quaternion));
        if self.assisted {
            // Repulsion: the closest points of the obstacles within reach, as e_tau.
            shaper.reset(3);
            let target = if state.held.is_none() { state.closest_object(&p) } else { None };
            for (point, distance) in state.obstacle_points(&p, target) {
                if distance < self.repulsion_radius {
                    shaper.observe(point.coords.as_slice());
                }
            }
        }
    }

    fn after_solve(&mut self, t: usize, problem: &mut EndPoseProblem, reached: &[f64]) -> bool {
        let pose = *problem.kinematics().pose(self.frame);
        let mut state = self.state.borrow_mut();
        state.grasp_pose = pose;
        let p = Point3::new(reached[0], reached[1], reached[2]);
        match state.held {
            None => {
                if let Some(i) = state.closest_object(&p) {
                    let o = &state.objects[i];
                    let close = (o.grasp_point() - p).norm() < self.tolerance.position;
                    let aligned = yaw_error(yaw_of(&pose.rotation), o.grasp_yaw, o.symmetric) < self.tolerance.yaw;
                    if close && aligned {
                        let offset = pose.inv_mul(&o.pose);
                        state.held = Some(i);
                        state.held_offset = offset;
                        state.attach_times.push(t as f64 * self.dt);
                    }
                }
            }
            Some(i) => {
                let carried = pose * state.held_offset;
                state.objects[i].pose = carried;
                problem.scene_mut().set_pose(state.objects[i].id, carried);
                let over = (p.x - self.bin.centre[0]).abs() < self.bin.half_size[0]
                    && (p.y - self.bin.centre[1]).abs() < self.bin.half_size[1]
                    && p.z < self.bin.release_height;
                if over {
                    let id = state.objects[i].id;
                    state.objects[i].in_bin = true;
                    problem.scene_mut().set_collides(id, false);
                    problem
                        .scene_mut()
                        .set_pose(id, Isometry3::translation(self.bin.centre[0], self.bin.centre[1], 0.05));
                    state.held = None;
                    state.placed += 1;
                }
            }
        }
        // Clearance of the robot to the posts and the objects it does not hold.
        let kinematics = problem.kinematics();
        let mut clearance = f64::INFINITY;
        for (frame, shape) in &self.robot_shapes {
            let link = kinematics.pose(*frame);
            for (_, post, post_pose) in &state.posts {
                if let Some(s) = separation(shape, link, post, post_pose) {
                    clearance = clearance.min(s.distance);
                }
            }
            for (k, o) in state.objects.iter().enumerate() {
                if o.in_bin || Some(k) == state.held {
                    continue;
                }
                if let Some(s) = separation(shape, link, &o.shape, &o.pose) {
                    clearance = clearance.min(s.distance);
                }
            }
        }
        state.clearance.push(clearance);
        state.placed == state.objects.len() || t + 1 >= self.t_end
    }
}

/// One trial's results.
#[derive(Debug, Clone, Serialize)]
pub struct Trial {
    pub mode: String,
    pub seed: u64,
    pub completed: bool,
    /// Seconds to clear the table (the time limit if not completed).
    pub completion_time: f64,
    pub placed: usize,
    /// Cycles with the robot penetrating a post or an object.
    pub collision_cycles: usize,
    /// Times the robot went from clear to touching.
    pub contact_events: usize,
    pub min_clearance: f64,
    /// When each object was picked up, s.
    pub attach_times: Vec<f64>,
    pub median_cycle_time_us: f64,
    pub max_cycle_time_us: f64,
    /// End-effector path (x, y), for the figure.
    #[serde(skip)]
    pub path: Vec<[f64; 2]>,
    /// The operator's commands, `vx,vy,vz,yaw` per cycle (for `--record`).
    #[serde(skip)]
    pub commands: Vec<[f64; 4]>,
}

/// Per-mode summary over the trials.
#[derive(Debug, Clone, Serialize)]
pub struct ModeSummary {
    pub mode: String,
    pub trials: usize,
    pub completed: usize,
    pub completion_time_mean: f64,
    pub completion_time_sd: f64,
    pub collision_cycles_mean: f64,
    pub contact_events_mean: f64,
    pub min_clearance: f64,
    pub max_cycle_time_us: f64,
}

pub struct GraspScenario {
    pub file: PathBuf,
    pub config: GraspConfig,
    pub problem_file: PathBuf,
    pub problem: Config,
}

impl GraspScenario {
    pub fn load(file: &Path) -> Result<Self> {
        crate::link_plugins();
        let config = GraspConfig::from_file(file)?;
        let folder = file.parent().unwrap_or(Path::new("."));
        let problem_file = folder.join(&config.problem);
        let mut problem = Config::from_file(&problem_file)?;
        if !(config.rate.is_finite() && config.rate > 0.0) {
            bail!("{}: rate: must be a positive frequency in Hz", file.display());
        }
        problem.problem.dt = 1.0 / config.rate;
        for name in config.order.iter().chain(config.posts.iter()) {
            if !problem.scene.iter().any(|o| &o.name == name) {
                bail!("{}: '{name}' is not a scene object of '{}'", file.display(), problem_file.display());
            }
        }
        Ok(GraspScenario { file: file.to_path_buf(), config, problem_file, problem })
    }

    /// The objects and posts as the scene of `problem` has them, nothing held or placed.
    fn build_state(&self, problem: &EndPoseProblem) -> Result<GraspState> {
        let c = &self.config;
        let scene = problem.scene();
        let find = |name: &str| scene.lookup(name).map_err(|e| anyhow::anyhow!("{}: {e}", self.file.display()));
        let mut objects = Vec::new();
        for o in &c.objects {
            let id = find(&o.name)?;
            let object = scene.object(id);
            let shape = object.shape().cloned().with_context(|| format!("object '{}' has no shape", o.name))?;
            objects.push(TrackedObject {
                name: o.name.clone(),
                id,
                colour: o.colour,
                grasp_yaw: o.grasp_yaw,
                symmetric: o.symmetric,
                pose: *object.pose(),
                shape,
                in_bin: false,
            });
        }
        let mut posts = Vec::new();
        for name in &c.posts {
            let id = find(name)?;
            let object = scene.object(id);
            posts.push((id, object.shape().cloned().context("posts need a shape")?, *object.pose()));
        }
        Ok(GraspState {
            objects,
            held: None,
            held_offset: Isometry3::identity(),
            placed: 0,
            grasp_pose: Isometry3::identity(),
            posts,
            probe: placed_shape(&crate::model::Geometry::Sphere { radius: 1e-6 }, &Isometry3::identity())
                .expect("a sphere has a shape"),
            clearance: Vec::new(),
            attach_times: Vec::new(),
        })
    }

    /// The state a trial starts from (for inspection and tests).
    pub fn initial_state(&self) -> Result<GraspState> {
        let composed = crate::problems::compose(self.problem.clone(), &self.problem_file)?;
        self.build_state(&composed.problem)
    }

    /// One trial of one mode with the operator's noise seeded by `seed`.
    pub fn trial(&self, mode: &GraspModeConfig, seed: u64) -> Result<(Trial, Vec<Cycle>)> {
        self.trial_with(mode, seed, None)
    }

    /// A trial driven live: `live(t)` gives cycle `t`'s `[vx, vy, vz, yaw]` (a gamepad, paced
    /// by the caller), `None` to stop.
    pub fn trial_with(
        &self,
        mode: &GraspModeConfig,
        seed: u64,
        live: Option<&mut dyn FnMut(usize) -> Option<[f64; 4]>>,
    ) -> Result<(Trial, Vec<Cycle>)> {
        let c = &self.config;
        let mut problem_config = self.problem.clone();
        problem_config.problem.cost.extend(mode.extra_costs.iter().cloned());
        let composed = crate::problems::compose(problem_config, &self.problem_file)?;
        let mut problem = composed.problem;
        let dt = 1.0 / c.rate;
        let state = self.build_state(&problem)?;
        let order = c
            .order
            .iter()
            .map(|n| {
                state
                    .objects
                    .iter()
                    .position(|o| &o.name == n)
                    .with_context(|| format!("order: '{n}' is not an object"))
            })
            .collect::<Result<Vec<_>>>()?;
        let frame = problem.kinematics_mut().add_frame(FrameRequest::link(&c.grasp_frame))?;
        let robot = problem.kinematics().robot().clone();
        let mut robot_shapes = Vec::new();
        for link in ["lwr_link_5", "lwr_link_6", "lwr_link_7", "lwr_gripper"] {
            let index = robot.model().link_index(link).context("the LWR's links")?;
            let id = problem.kinematics_mut().add_frame(FrameRequest::link(link))?;
            for collision in robot.model().links()[index].collisions() {
                if let Some(shape) = placed_shape(&collision.geometry, &collision.origin) {
                    robot_shapes.push((id, shape));
                }
            }
        }
        let state = Rc::new(RefCell::new(state));
        let orient = problem.task_id(&c.orient_task)?;
        let plugin = oxotica_core::input_shaper::input_shaper_plugin(&mode.shaper.kind)?;
        let shaper = (plugin.build)(&mode.shaper.params).map_err(|e| anyhow::anyhow!("mode '{}': {e}", mode.name))?;
        let start = problem.start().to_vec();
        let space = GraspPoint { frame_name: c.grasp_frame.clone(), frame: None };
        let mut policy =
            PolicyLoop::new(problem, composed.solver, shaper, space, std::slice::from_ref(&c.reach_task), 0)?;
        policy.log_history = false;
        policy.problem.evaluate(&start, false)?;
        let start_pose = *policy.problem.kinematics().pose(frame);
        state.borrow_mut().grasp_pose = start_pose;
        let operator_yaw = Rc::new(RefCell::new(yaw_of(&start_pose.rotation)));
        let mut operator = Operator {
            state: state.clone(),
            config: c.operator.clone(),
            order,
            careful: !mode.assisted,
            dt,
            delay: (c.operator.reaction_delay / dt).round() as usize,
            seen: Vec::new(),
            rng: StdRng::seed_from_u64(seed),
            yaw: yaw_of(&start_pose.rotation),
            bin: c.bin.clone(),
        };
        let cycles_max = (c.time_limit / dt).ceil() as usize;
        let mut hooks = Hooks {
            state: state.clone(),
            frame,
            orient,
            assisted: mode.assisted,
            operator_yaw: operator_yaw.clone(),
            tolerance: c.tolerance.clone(),
            bin: c.bin.clone(),
            dt,
            robot_shapes,
            repulsion_radius: mode.repulsion_radius,
            t_end: cycles_max,
        };
        let replay = match &mode.input {
            Some(file) => Some(read_commands(&self.file.parent().unwrap_or(Path::new(".")).join(file))?),
            None => None,
        };
        // The operator's (or the recording's) yaw reaches the hooks through the shared cell;
        // every command is kept for `--record`.
        struct Linked<'a, 'b> {
            operator: &'a mut Operator,
            replay: Option<Vec<[f64; 4]>>,
            live: Option<&'b mut dyn FnMut(usize) -> Option<[f64; 4]>>,
            yaw: Rc<RefCell<f64>>,
            dt: f64,
            commands: Vec<[f64; 4]>,
        }
        impl InputSource for Linked<'_, '_> {
            fn next(&mut self, t: usize, phi: &[f64], h: &mut [f64]) -> bool {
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
                    None => self.operator.next(t, phi, h),
                };
                *self.yaw.borrow_mut() = self.operator.yaw;
                let v: [f64; 3] = std::array::from_fn(|k| (h[k] - phi[k]) / self.dt);
                self.commands.push([v[0], v[1], v[2], self.operator.yaw]);
                more
            }
        }
        let mut input = Linked { operator: &mut operator, replay, live, yaw: operator_yaw, dt, commands: Vec::new() };
        let cycles = policy.run_with(&mut input, &mut hooks, &start, cycles_max, &mut |_| {})?;
        let state = state.borrow();
        let collision_cycles = state.clearance.iter().filter(|&&d| d < 0.0).count();
        let contact_events = state.clearance.windows(2).filter(|w| w[0] >= 0.0 && w[1] < 0.0).count()
            + usize::from(state.clearance.first().is_some_and(|&d| d < 0.0));
        let mut times: Vec<f64> = cycles.iter().map(|c| (c.setup_time + c.solve_time) * 1e6).collect();
        let completed = state.placed == state.objects.len();
        let trial = Trial {
            mode: mode.name.clone(),
            seed,
            completed,
            completion_time: cycles.len() as f64 * dt,
            placed: state.placed,
            collision_cycles,
            contact_events,
            min_clearance: state.clearance.iter().copied().fold(f64::INFINITY, f64::min),
            attach_times: state.attach_times.clone(),
            max_cycle_time_us: times.iter().copied().fold(0.0, f64::max),
            median_cycle_time_us: crate::commands::solve::median(&mut times),
            path: cycles.iter().map(|c| [c.reached[0], c.reached[1]]).collect(),
            commands: input.commands,
        };
        Ok((trial, cycles))
    }
}

/// Runs `trials` trials of every mode (seeds `seed`, `seed + 1`, ...).
pub fn run(file: &Path, trials: usize, seed: u64) -> Result<(GraspScenario, Vec<Trial>, Vec<ModeSummary>)> {
    let scenario = GraspScenario::load(file)?;
    let mut all = Vec::new();
    let mut summaries = Vec::new();
    for mode in &scenario.config.modes {
        let mut runs = Vec::new();
        for k in 0..trials.max(1) {
            runs.push(scenario.trial(mode, seed + k as u64)?.0);
        }
        let times: Vec<f64> = runs.iter().map(|r| r.completion_time).collect();
        let (mean, sd) = mean_sd(&times);
        summaries.push(ModeSummary {
            mode: mode.name.clone(),
            trials: runs.len(),
            completed: runs.iter().filter(|r| r.completed).count(),
            completion_time_mean: mean,
            completion_time_sd: sd,
            collision_cycles_mean: mean_sd(&runs.iter().map(|r| r.collision_cycles as f64).collect::<Vec<_>>()).0,
            contact_events_mean: mean_sd(&runs.iter().map(|r| r.contact_events as f64).collect::<Vec<_>>()).0,
            min_clearance: runs.iter().map(|r| r.min_clearance).fold(f64::INFINITY, f64::min),
            max_cycle_time_us: runs.iter().map(|r| r.max_cycle_time_us).fold(0.0, f64::max),
        });
        all.extend(runs);
    }
    Ok((scenario, all, summaries))
}

pub fn table(summaries: &[ModeSummary]) -> String {
    let mut out = format!(
        "{:<12} {:>7} {:>10} {:>18} {:>12} {:>10} {:>14} {:>14}\n",
        "mode", "trials", "completed", "completion s", "coll. cycles", "contacts", "min clear. mm", "max cycle us"
    );
    for s in summaries {
        out += &format!(
            "{:<12} {:>7} {:>10} {:>11.1} ± {:<4.1} {:>12.1} {:>10.1} {:>14.1} {:>14.0}\n",
            s.mode,
            s.trials,
            s.completed,
            s.completion_time_mean,
            s.completion_time_sd,
            s.collision_cycles_mean,
            s.contact_events_mean,
            1e3 * s.min_clearance,
            s.max_cycle_time_us
        );
    }
    out.trim_end().to_string()
}
