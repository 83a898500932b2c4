//! A robot among a scene's objects as the state space of a sampling-based planner (EXOTica's
//! SamplingProblem; `problem.type: Sampling`).
//!
//! A state is **valid** when it is within the joint limits, every collision shape of the robot
//! is at least `margin` from every colliding scene object, and no two shapes of the robot whose
//! pair is checked (`RobotModel::collisions_checked`: not on one rigid body or adjacent bodies,
//! not disabled by the SRDF) overlap. (The margin is the environment's: a wrist link and the
//! gripper two joints on sit millimetres apart by design.) Each pair goes through the cheapest
//! tests first, each of which only ever clears a pair that is clear: the shapes' bounding
//! spheres, their bounds, their sphere covers (`collision::sphere_cover`), GJK stopped at the
//! first direction proving the gap (`collision::certainly_apart`); only then the exact distance
//! of the convex shapes (GJK/EPA, as CollisionDistance computes it). Pairs the state cannot
//! move relative to each other are decided once, when the problem is made.
//!
//! A **motion** is checked at `resolution`: the largest joint step between the states checked
//! along it (see `oxotica_solvers::planning::motion_valid`). Whatever the state, a point of a
//! robot shape moves at most the shape's sweep ([`body_sweep`]: its lever arms about the
//! joints above it, bounded down the chain) times the largest joint step; each checked state
//! must keep every shape clear of the scene by half a step's sweep of that shape beyond the
//! margin, so no shape reaches an obstacle between checked states: a motion cannot pass through
//! an obstacle however thin. Two shapes of the robot keep their share too: what the joints
//! between them can move them relative to each other ([`pair_sweep`]).

use std::sync::Arc;

use nalgebra::Vector3;
use nalgebra::{Isometry3, Point3};
use oxotica_core::collision::{
    FixedShape, PlacedBound, PlacedShape, Sphere, bound_at_least, certainly_apart, placed_shape, separation,
    sphere_cover,
};
use oxotica_core::{FrameId, FrameRequest, JointKind, Kinematics, Robot, Scene};
use oxotica_solvers::StateSpace;
use oxotica_solvers::planning::timing::{TimedPath, trapezoidal};

/// The default largest joint step between checked states, rad (m for prismatic joints).
pub const DEFAULT_RESOLUTION: f64 = 0.01;

/// Why a sampling problem cannot be made: the config key at fault and why.
#[derive(Debug, Clone, PartialEq)]
pub struct SamplingError {
    pub key: String,
    pub why: String,
}

fn refuse(key: impl Into<String>, why: impl Into<String>) -> SamplingError {
    SamplingError { key: key.into(), why: why.into() }
}

/// One collision shape of the robot, on its link's frame.
struct Body {
    link: String,
    frame: FrameId,
    shape: PlacedShape,
    /// A sphere holding the (inflated) shape, link frame.
    sphere: Sphere,
    /// Spheres whose union holds the shape (`sphere_cover`), link frame: a pair they prove
    /// apart needs no GJK. Empty for a shape they do not cover.
    cover: Vec<Sphere>,
    /// Where its spheres sit in the placed covers.
    covers_at: std::ops::Range<usize>,
    /// How far its points move per unit of the largest joint step, m/rad ([`body_sweep`]).
    sweep: f64,
}

/// A colliding scene object, fixed where the scene put it.
struct Obstacle {
    name: String,
    pose: Isometry3<f64>,
    shape: PlacedShape,
    /// The same, for telling spheres clear of it.
    fixed: FixedShape,
    bound: PlacedBound,
    /// A sphere holding it, world frame (an infinite radius for a half-space).
    sphere: Sphere,
}

/// A sphere holding `shape` (inflated), in its owner's frame: the cheapest test of a pair,
/// tried before the bounds and the exact distance.
fn bounding_sphere(shape: &PlacedShape) -> Sphere {
    if shape.shape.as_halfspace().is_some() {
        return Sphere { centre: Point3::origin(), radius: f64::INFINITY };
    }
    let sphere = shape.shape.compute_local_bounding_sphere();
    let centre = shape.local * Point3::new(sphere.center.x, sphere.center.y, sphere.center.z);
    Sphere { centre, radius: sphere.radius + shape.radius }
}

/// What a state collides with: the pair and their signed distance (negative: overlap).
#[derive(Debug, Clone, PartialEq)]
pub struct Contact {
    pub a: String,
    pub b: String,
    pub distance: f64,
}

pub struct SamplingProblem {
    kinematics: Kinematics,
    scene: Scene,
    start: Vec<f64>,
    goals: Vec<Vec<f64>>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    margin: f64,
    resolution: f64,
    /// The timing's limits: the URDF's velocities and the config's accelerations.
    velocity_limits: Vec<f64>,
    acceleration_limits: Vec<f64>,
    bodies: Vec<Body>,
    obstacles: Vec<Obstacle>,
    /// Body pairs checked against each other.
    self_pairs: Vec<(usize, usize)>,
    /// The largest [`body_sweep`] of the bodies.
    sweep: f64,
    /// Each self pair's [`pair_sweep`].
    self_sweeps: Vec<f64>,
    /// Pairs the state cannot move, found apart at set-up and not checked again.
    decided_pairs: Vec<(usize, usize)>,
    /// The bodies' bounds and bounding spheres (world) at the last state checked.
    placed: Vec<PlacedBound>,
    spheres: Vec<Sphere>,
    /// Every body's cover spheres (world) at the last state checked.
    placed_covers: Vec<Sphere>,
    /// Each pair's last direction proving it apart (body-major for the obstacles, then the
    /// self pairs): where the next check of the pair starts.
    obstacle_directions: Vec<Vector3<f64>>,
    self_directions: Vec<Vector3<f64>>,
    checks: usize,
}

impl SamplingProblem {
    /// The space of `robot` among `scene`'s colliding objects; `goals` are joint states,
    /// `acceleration_limits` one per joint (for [`SamplingProblem::timed`]). Unbounded joints
    /// (continuous) are sampled within `start +- pi`.
    pub fn new(
        robot: Arc<Robot>,
        scene: Scene,
        start: Vec<f64>,
        goals: Vec<Vec<f64>>,
        margin: f64,
        resolution: f64,
        acceleration_limits: Vec<f64>,
    ) -> Result<Self, SamplingError> {
        let n = robot.dof();
        if acceleration_limits.len() != n {
            let why = format!("{} limits for {n} joints", acceleration_limits.len());
            return Err(refuse("problem.acceleration_limits", why));
        }
        if let Some(a) = acceleration_limits.iter().find(|a| !(a.is_finite() && **a > 0.0)) {
            return Err(refuse("problem.acceleration_limits", format!("must be positive and finite, got {a}")));
        }
        if start.len() != n {
            return Err(refuse("robot.start", format!("{} values for {n} joints", start.len())));
        }
        if goals.is_empty() {
            return Err(refuse("problem.goal", "give a goal state (goal: [..]) or several (goals: [[..], ..])"));
        }
        for (i, goal) in goals.iter().enumerate() {
            if goal.len() != n {
                return Err(refuse(format!("problem.goals[{i}]"), format!("{} values for {n} joints", goal.len())));
            }
            if let Some(v) = goal.iter().find(|v| !v.is_finite()) {
                return Err(refuse(format!("problem.goals[{i}]"), format!("must be finite, got {v}")));
            }
        }
        if !(0.0..=1.0).contains(&margin) {
            return Err(refuse("problem.margin", format!("must be 0 to 1 m, got {margin}")));
        }
        if !(1e-6..=1.0).contains(&resolution) {
            return Err(refuse("problem.resolution", format!("must be 1e-6 to 1 (rad), got {resolution}")));
        }
        let (mut lower, mut upper) = robot.position_limits();
        for j in 0..n {
            if !lower[j].is_finite() {
                lower[j] = start[j] - std::f64::consts::PI;
            }
            if !upper[j].is_finite() {
                upper[j] = start[j] + std::f64::consts::PI;
            }
        }
        let mut kinematics = Kinematics::new(robot.clone());
        let model = robot.model();
        let mut bodies = Vec::new();
        for link in model.links() {
            let shapes: Vec<PlacedShape> =
                link.collisions().iter().filter_map(|c| placed_shape(&c.geometry, &c.origin)).collect();
            if shapes.is_empty() {
                continue;
            }
            let frame =
                kinematics.add_frame(FrameRequest::link(link.name())).map_err(|e| refuse("robot", e.to_string()))?;
            bodies.extend(shapes.into_iter().map(|shape| Body {
                link: link.name().to_string(),
                frame,
                sphere: bounding_sphere(&shape),
                cover: sphere_cover(&shape).unwrap_or_default(),
                covers_at: 0..0,
                sweep: 0.0,
                shape,
            }));
        }
        let link_index = |b: &Body| model.link_index(&b.link).expect("a body's link is the model's");
        // Pairs the state cannot move relative to each other (a gripper held open, say) are
        // decided once, here: apart, they are never checked again; overlapping, they stay (every
        // state is invalid, and the start's check names them).
        let _ = kinematics.update(&start);
        let overlap = |a: &Body, b: &Body| {
            let (pa, pb) = (kinematics.pose(a.frame), kinematics.pose(b.frame));
            separation(&a.shape, pa, &b.shape, pb).is_none_or(|s| s.distance < 0.0)
        };
        let (mut self_pairs, mut decided_pairs) = (Vec::new(), Vec::new());
        for a in 0..bodies.len() {
            for b in a + 1..bodies.len() {
                let (la, lb) = (link_index(&bodies[a]), link_index(&bodies[b]));
                if !model.collisions_checked(la, lb) {
                    continue;
                }
                if robot.moves_relative(la, lb) || overlap(&bodies[a], &bodies[b]) {
                    self_pairs.push((a, b));
                } else {
                    decided_pairs.push((a, b));
                }
            }
        }
        let obstacles: Vec<Obstacle> = scene
            .objects()
            .filter(|(_, o)| o.collides())
            .filter_map(|(_, o)| {
                let shape = o.shape()?.clone();
                let Sphere { centre, radius } = bounding_sphere(&shape);
                Some(Obstacle {
                    name: o.name().to_string(),
                    pose: *o.pose(),
                    fixed: FixedShape::new(&shape, o.pose()),
                    bound: shape.bound.placed(o.pose()),
                    sphere: Sphere { centre: o.pose() * centre, radius },
                    shape,
                })
            })
            .collect();
        let mut covers = 0;
        for body in &mut bodies {
            body.covers_at = covers..covers + body.cover.len();
            covers += body.cover.len();
        }
        let placed_covers = vec![Sphere { centre: Point3::origin(), radius: 0.0 }; covers];
        let placed = vec![PlacedBound::default(); bodies.len()];
        let per_joint: Vec<Vec<(usize, f64)>> = bodies.iter().map(|b| body_sweep(&robot, b)).collect();
        for (body, terms) in bodies.iter_mut().zip(&per_joint) {
            body.sweep = terms.iter().map(|(_, s)| s).sum();
        }
        let sweep = bodies.iter().map(|b| b.sweep).fold(0.0, f64::max);
        let self_sweeps: Vec<f64> = self_pairs.iter().map(|&(a, b)| pair_sweep(&per_joint[a], &per_joint[b])).collect();
        let obstacle_directions = vec![Vector3::zeros(); bodies.len() * obstacles.len()];
        let self_directions = vec![Vector3::zeros(); self_pairs.len()];
        let spheres = vec![Sphere { centre: Point3::origin(), radius: 0.0 }; bodies.len()];
        let problem = SamplingProblem {
            kinematics,
            scene,
            start,
            goals,
            lower,
            upper,
            margin,
            resolution,
            velocity_limits: robot.velocity_limits(),
            acceleration_limits,
            bodies,
            obstacles,
            sweep,
            self_sweeps,
            self_pairs,
            decided_pairs,
            placed,
            spheres,
            placed_covers,
            obstacle_directions,
            self_directions,
            checks: 0,
        };
        if let Some(why) = problem.out_of_limits(&problem.start.clone()) {
            return Err(refuse("robot.start", why));
        }
        for (i, goal) in problem.goals.clone().iter().enumerate() {
            if let Some(why) = problem.out_of_limits(goal) {
                return Err(refuse(format!("problem.goals[{i}]"), why));
            }
        }
        Ok(problem)
    }

    pub fn start(&self) -> &[f64] {
        &self.start
    }
    pub fn goals(&self) -> &[Vec<f64>] {
        &self.goals
    }
    pub fn margin(&self) -> f64 {
        self.margin
    }
    pub fn kinematics(&self) -> &Kinematics {
        &self.kinematics
    }
    pub fn scene(&self) -> &Scene {
        &self.scene
    }
    /// How many robot shapes, scene obstacles and self pairs each check covers.
    pub fn sizes(&self) -> (usize, usize, usize) {
        (self.bodies.len(), self.obstacles.len(), self.self_pairs.len())
    }

    /// `path` in time, rest to rest at each waypoint, within the URDF's velocity limits and the
    /// config's acceleration limits, sampled every `dt` s (see
    /// `oxotica_solvers::planning::timing`).
    pub fn timed(&self, path: &[Vec<f64>], dt: f64) -> Result<TimedPath, String> {
        let names = self.kinematics.robot().controlled_joint_names();
        if let Some(j) = self.velocity_limits.iter().position(|v| !v.is_finite()) {
            return Err(format!("joint '{}' has no <limit velocity> in the URDF: the path cannot be timed", names[j]));
        }
        trapezoidal(path, &self.velocity_limits, &self.acceleration_limits, dt).map_err(|e| e.to_string())
    }

    /// The joint outside its limits, if one is.
    fn out_of_limits(&self, x: &[f64]) -> Option<String> {
        let names = self.kinematics.robot().controlled_joint_names();
        (0..x.len()).find(|&j| !(x[j] >= self.lower[j] && x[j] <= self.upper[j])).map(|j| {
            format!("joint '{}' at {} is outside its limits [{}, {}]", names[j], x[j], self.lower[j], self.upper[j])
        })
    }

    /// The first pair closer than the margin at state `x` (the robot's frames placed at `x`).
    pub fn first_contact(&mut self, x: &[f64]) -> Option<Contact> {
        self.first_contact_within(x, 0.0)
    }

    /// The first pair of the robot and the scene nearer than the margin plus `spare` times the
    /// shape's share of the largest sweep (a shape that moves less needs less), or of the
    /// robot's own shapes overlapping, at `x`.
    fn first_contact_within(&mut self, x: &[f64], spare: f64) -> Option<Contact> {
        if self.kinematics.update(x).is_err() {
            return Some(Contact { a: "the kinematics".into(), b: "the state".into(), distance: f64::NAN });
        }
        for (i, body) in self.bodies.iter().enumerate() {
            let pose = self.kinematics.pose(body.frame);
            self.placed[i] = body.shape.bound.placed(pose);
            self.spheres[i] = Sphere { centre: pose * body.sphere.centre, radius: body.sphere.radius };
            for (placed, s) in self.placed_covers[body.covers_at.clone()].iter_mut().zip(&body.cover) {
                *placed = Sphere { centre: pose * s.centre, radius: s.radius };
            }
        }
        // Each pair: spheres, then the bounds, then GJK stopped at a proof of the gap, then the
        // exact distance; the first three only ever clear a pair that is clear.
        let n_obstacles = self.obstacles.len();
        for (i, body) in self.bodies.iter().enumerate() {
            let pose = self.kinematics.pose(body.frame);
            let margin = if spare > 0.0 { self.margin + spare * body.sweep / self.sweep } else { self.margin };
            let close = |d: Option<f64>| d.is_none_or(|d| d < margin);
            for (o, obstacle) in self.obstacles.iter().enumerate() {
                if self.spheres[i].apart(&obstacle.sphere, margin)
                    || bound_at_least(&self.placed[i], &obstacle.bound, margin)
                {
                    continue;
                }
                let cover = &self.placed_covers[body.covers_at.clone()];
                if !cover.is_empty() && cover.iter().all(|s| obstacle.fixed.clear_of(s, margin)) {
                    continue;
                }
                let direction = &mut self.obstacle_directions[i * n_obstacles + o];
                if certainly_apart(&body.shape, pose, &obstacle.shape, &obstacle.pose, margin, direction) {
                    continue;
                }
                let d = separation(&body.shape, pose, &obstacle.shape, &obstacle.pose).map(|s| s.distance);
                if close(d) {
                    let distance = d.unwrap_or(f64::NAN);
                    return Some(Contact { a: body.link.clone(), b: obstacle.name.clone(), distance });
                }
            }
        }
        for (k, &(a, b)) in self.self_pairs.iter().enumerate() {
            // Two shapes of the robot may touch; asked for spare, they keep their share of it.
            let margin = if spare > 0.0 { spare * self.self_sweeps[k] / self.sweep } else { 0.0 };
            if self.spheres[a].apart(&self.spheres[b], margin)
                || bound_at_least(&self.placed[a], &self.placed[b], margin)
            {
                continue;
            }
            let (ba, bb) = (&self.bodies[a], &self.bodies[b]);
            let (ca, cb) = (&self.placed_covers[ba.covers_at.clone()], &self.placed_covers[bb.covers_at.clone()]);
            if !ca.is_empty() && !cb.is_empty() && ca.iter().all(|s| cb.iter().all(|t| s.apart(t, margin))) {
                continue;
            }
            let (pa, pb) = (self.kinematics.pose(ba.frame), self.kinematics.pose(bb.frame));
            if certainly_apart(&ba.shape, pa, &bb.shape, pb, margin, &mut self.self_directions[k]) {
                continue;
            }
            let d = separation(&ba.shape, pa, &bb.shape, pb).map(|s| s.distance);
            if d.is_none_or(|d| d < margin) {
                return Some(Contact { a: ba.link.clone(), b: bb.link.clone(), distance: d.unwrap_or(f64::NAN) });
            }
        }
        None
    }

    /// Whether `path`'s states and the motions between them are valid when checked at a joint
    /// step of `resolution`, state by state only (no sweep bound): an independent re-check of
    /// a planner's answer, finer than it planned at.
    pub fn path_valid_at(&mut self, path: &[Vec<f64>], resolution: f64) -> bool {
        let mut fine = AtResolution { problem: self, resolution };
        let mut scratch = Vec::new();
        path.first().is_some_and(|start| fine.is_valid(start))
            && path.windows(2).all(|w| oxotica_solvers::planning::motion_valid(&mut fine, &w[0], &w[1], &mut scratch))
    }

    /// What [`SamplingProblem::first_contact`] answers, by every pair's exact distance with
    /// no broad phase and no proof of a gap: the reference the fast checks are tested against.
    pub fn exact_contact(&mut self, x: &[f64]) -> Option<Contact> {
        self.kinematics.update(x).ok()?;
        let distance = |a: &PlacedShape, pa: &Isometry3<f64>, b: &PlacedShape, pb: &Isometry3<f64>| {
            separation(a, pa, b, pb).map_or(f64::NAN, |s| s.distance)
        };
        for body in &self.bodies {
            let pose = self.kinematics.pose(body.frame);
            for o in &self.obstacles {
                let d = distance(&body.shape, pose, &o.shape, &o.pose);
                if d.is_nan() || d < self.margin {
                    return Some(Contact { a: body.link.clone(), b: o.name.clone(), distance: d });
                }
            }
        }
        // Every checked pair, those decided at set-up included.
        for &(a, b) in self.self_pairs.iter().chain(&self.decided_pairs) {
            let (a, b) = (&self.bodies[a], &self.bodies[b]);
            let d = distance(&a.shape, self.kinematics.pose(a.frame), &b.shape, self.kinematics.pose(b.frame));
            if d.is_nan() || d < 0.0 {
                return Some(Contact { a: a.link.clone(), b: b.link.clone(), distance: d });
            }
        }
        None
    }

    /// The most any point of the robot's collision shapes can move per unit of the largest
    /// joint step, m/rad, in any state (see the module).
    pub fn sweep_per_step(&self) -> f64 {
        self.sweep
    }
}

/// The most any point of `body` moves per unit of the largest joint step, in any state, joint
/// by joint (the terms' sum is the body's sweep). A joint the state drives above the body moves
/// a point at distance `r` from it by `r` per radian (a prismatic one: 1 per metre); `r` is at
/// most the joint origins' offsets down the chain, plus the travel of prismatic joints between,
/// plus the body's own bounding sphere.
fn body_sweep(robot: &Robot, body: &Body) -> Vec<(usize, f64)> {
    let model = robot.model();
    let drives = robot.drives();
    let mut reach = body.sphere.centre.coords.norm() + body.sphere.radius;
    let mut per_joint = Vec::new();
    let mut link = model.link_index(&body.link).expect("a body's link is the model's");
    while let Some(j) = model.links()[link].parent_joint() {
        let joint = &model.joints()[j];
        let (lower, upper) = joint.position_limits();
        let travel = if joint.kind() == JointKind::Prismatic { lower.abs().max(upper.abs()) } else { 0.0 };
        if drives[j].column.is_some() {
            let per_unit = if joint.kind() == JointKind::Prismatic { 1.0 } else { reach };
            per_joint.push((j, drives[j].multiplier.abs() * per_unit));
        }
        // An unbounded prismatic joint leaves no bound: the sweep is infinite.
        reach += travel + joint.origin().translation.vector.norm();
        link = joint.parent_link();
    }
    per_joint
}

/// How much two bodies can move relative to each other per unit of the largest joint step: the
/// joints above both move them together, so only the others' terms count (each body's points
/// move that much in the frame of the link where their chains meet).
fn pair_sweep(a: &[(usize, f64)], b: &[(usize, f64)]) -> f64 {
    let own = |x: &[(usize, f64)], other: &[(usize, f64)]| -> f64 {
        x.iter().filter(|(j, _)| !other.iter().any(|(k, _)| k == j)).map(|(_, s)| s).sum()
    };
    own(a, b) + own(b, a)
}

impl StateSpace for SamplingProblem {
    fn dof(&self) -> usize {
        self.start.len()
    }
    fn bounds(&self) -> (&[f64], &[f64]) {
        (&self.lower, &self.upper)
    }
    fn is_valid(&mut self, x: &[f64]) -> bool {
        self.checks += 1;
        self.out_of_limits(x).is_none() && self.first_contact(x).is_none()
    }
    fn why_invalid(&mut self, x: &[f64]) -> Option<String> {
        if let Some(why) = self.out_of_limits(x) {
            return Some(why);
        }
        self.first_contact(x).map(|c| {
            if c.distance < 0.0 {
                format!("'{}' and '{}' overlap by {:.4} m", c.a, c.b, -c.distance)
            } else {
                format!("'{}' and '{}' are {:.4} m apart, inside the margin of {} m", c.a, c.b, c.distance, self.margin)
            }
        })
    }
    fn resolution(&self) -> f64 {
        self.resolution
    }
    fn sweep_per_step(&self) -> Option<f64> {
        self.sweep.is_finite().then_some(self.sweep)
    }
    fn is_clear_by(&mut self, x: &[f64], spare: f64) -> bool {
        self.checks += 1;
        self.out_of_limits(x).is_none() && self.first_contact_within(x, spare).is_none()
    }
    fn checks(&self) -> usize {
        self.checks
    }
}

/// The space checked state by state at another resolution.
struct AtResolution<'a> {
    problem: &'a mut SamplingProblem,
    resolution: f64,
}

impl StateSpace for AtResolution<'_> {
    fn dof(&self) -> usize {
        self.problem.dof()
    }
    fn bounds(&self) -> (&[f64], &[f64]) {
        self.problem.bounds()
    }
    fn is_valid(&mut self, x: &[f64]) -> bool {
        self.problem.is_valid(x)
    }
    fn why_invalid(&mut self, x: &[f64]) -> Option<String> {
        self.problem.why_invalid(x)
    }
    fn resolution(&self) -> f64 {
        self.resolution
    }
    fn checks(&self) -> usize {
        self.problem.checks()
    }
}

#[cfg(test)]
mod tests {
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};

    use super::*;

    fn posts() -> SamplingProblem {
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/problems/lwr_posts_plan.yaml");
        crate::load(&file).and_then(crate::Composed::sampling).expect("the bundled planning config").problem
    }

    #[test]
    fn ten_thousand_obstacles_out_of_reach_change_nothing() {
        // The posts' problem with 10^4 small balls on a grid 2-3 m away: the same path, found
        // after the same checks, and no state checked against them beyond their spheres.
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/problems/lwr_posts_plan.yaml");
        let config = crate::Config::from_file(&file).unwrap();
        let plan = |config: crate::Config| {
            let mut composed = crate::compose(config, &file).and_then(crate::Composed::sampling).unwrap();
            let (start, goals) = (composed.problem.start().to_vec(), composed.problem.goals().to_vec());
            let plan = composed.planner.plan(&mut composed.problem, &start, &goals);
            (plan.path, plan.checks, composed.problem.sizes().1)
        };
        let mut crowded = config.clone();
        crowded.scene.extend((0..10_000).map(|k| crate::config::ObjectConfig {
            name: format!("ball_{k}"),
            shape: Some(crate::config::ShapeConfig::Sphere { radius: 0.002 }),
            pose: crate::config::PoseConfig {
                position: [2.0 + 0.01 * (k % 100) as f64, 0.01 * (k / 100) as f64 - 0.5, 0.5],
                ..Default::default()
            },
            collides: true,
        }));
        let (path, checks, obstacles) = plan(config);
        let (crowded_path, crowded_checks, crowded_obstacles) = plan(crowded);
        assert_eq!(crowded_obstacles, obstacles + 10_000);
        assert_eq!((crowded_path, crowded_checks), (path, checks));
    }

    #[test]
    fn validity_with_the_broad_phase_is_validity_by_every_exact_distance() {
        let mut problem = posts();
        let mut rng = StdRng::seed_from_u64(11);
        let (lower, upper) = (problem.lower.clone(), problem.upper.clone());
        let (mut invalid, mut valid) = (0, 0);
        for _ in 0..400 {
            let x: Vec<f64> = lower.iter().zip(&upper).map(|(lo, hi)| lo + rng.random::<f64>() * (hi - lo)).collect();
            let expected = problem.exact_contact(&x).is_none();
            assert_eq!(problem.is_valid(&x), expected, "{x:?}: {:?}", problem.first_contact(&x));
            if expected { valid += 1 } else { invalid += 1 }
        }
        // Both outcomes occur often enough for the comparison to mean something.
        assert!(valid > 40 && invalid > 40, "{valid} valid, {invalid} invalid");
    }

    #[test]
    fn the_sweep_bound_covers_what_the_robot_does_between_checked_states() {
        // Anywhere in the space, no point of the shapes (their bounding spheres' extreme
        // points, along each axis) moves farther than sweep_per_step times the largest joint
        // step, for small random steps.
        let mut problem = posts();
        let sweep = problem.sweep_per_step();
        let sweeps: Vec<f64> = problem.bodies.iter().flat_map(|b| [b.sweep; 6]).collect();
        let (lower, upper) = (problem.lower.clone(), problem.upper.clone());
        let mut rng = StdRng::seed_from_u64(5);
        let points = |p: &mut SamplingProblem, x: &[f64]| -> Vec<Point3<f64>> {
            p.kinematics.update(x).unwrap();
            p.bodies
                .iter()
                .flat_map(|b| {
                    let pose = *p.kinematics.pose(b.frame);
                    let Sphere { centre: c, radius: r } = b.sphere;
                    [Vector3::x(), Vector3::y(), Vector3::z(), -Vector3::x(), -Vector3::y(), -Vector3::z()]
                        .map(|d| pose * (c + d * r))
                })
                .collect()
        };
        let mut largest_ratio = 0.0f64;
        for _ in 0..200 {
            let x: Vec<f64> = lower.iter().zip(&upper).map(|(lo, hi)| lo + rng.random::<f64>() * (hi - lo)).collect();
            let step = 1e-3;
            let y: Vec<f64> = x.iter().map(|v| v + step * (2.0 * rng.random::<f64>() - 1.0)).collect();
            let largest = x.iter().zip(&y).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            let (before, after) = (points(&mut problem, &x), points(&mut problem, &y));
            for ((a, b), own) in before.iter().zip(&after).zip(&sweeps) {
                let ratio = (b - a).norm() / largest;
                assert!(ratio <= *own && *own <= sweep, "a point moved {ratio} m/rad > {own}");
                largest_ratio = largest_ratio.max(ratio);
            }
        }
        // And not absurdly loose (random steps seldom line every joint up the worst way).
        assert!(sweep < 5.0 * largest_ratio, "bound {sweep}, largest seen {largest_ratio}");
    }

    #[test]
    fn a_motion_past_a_thin_wall_between_checked_states_is_refused() {
        // A wall of 1 mm across the path of the LWR's tip, checked at a coarse resolution (half a
        // radian a step: the tip moves farther than the gripper is thick): at the resolution alone the
        // states checked fall either side of it; with the clearance they must keep, it is met.
        let mut problem = posts();
        problem.obstacles.clear();
        problem.margin = 0.0;
        problem.resolution = 0.5;
        let start = problem.start.clone();
        let mut other = start.clone();
        other[0] += 2.0;
        let mut scratch = Vec::new();
        assert!(oxotica_solvers::planning::motion_valid(&mut problem, &start, &other, &mut scratch));
        // The wall where the tip is an eighth of the way along, between two checked states.
        let tip_at = |p: &mut SamplingProblem, f: f64| {
            let x: Vec<f64> = start.iter().zip(&other).map(|(a, b)| a + f * (b - a)).collect();
            p.kinematics.update(&x).unwrap();
            p.kinematics.pose(p.bodies.last().unwrap().frame).translation.vector
        };
        let mid = tip_at(&mut problem, 0.125);
        let normal = (tip_at(&mut problem, 0.13) - tip_at(&mut problem, 0.12)).normalize();
        let wall = oxotica_core::Geometry::Box { size: Vector3::new(0.001, 0.1, 0.1) };
        let turn = nalgebra::UnitQuaternion::rotation_between(&Vector3::x(), &normal).unwrap();
        let pose = Isometry3::from_parts(nalgebra::Translation3::from(mid), turn);
        let shape = placed_shape(&wall, &Isometry3::identity()).unwrap();
        problem.obstacles.push(Obstacle {
            name: "wall".into(),
            pose,
            bound: shape.bound.placed(&pose),
            sphere: Sphere { centre: pose * bounding_sphere(&shape).centre, radius: bounding_sphere(&shape).radius },
            fixed: FixedShape::new(&shape, &pose),
            shape,
        });
        problem.obstacle_directions = vec![Vector3::zeros(); problem.bodies.len() * problem.obstacles.len()];
        assert!(problem.is_valid(&start) && problem.is_valid(&other));
        assert!(!oxotica_solvers::planning::motion_valid(&mut problem, &start, &other, &mut scratch));
        // Without the sweep bound, the checks at the resolution step over the wall.
        problem.sweep = f64::INFINITY;
        assert!(oxotica_solvers::planning::motion_valid(&mut problem, &start, &other, &mut scratch));
    }
}
