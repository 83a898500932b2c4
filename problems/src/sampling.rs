//! A robot among a scene's objects as the state space of a sampling-based planner (EXOTica's
//! SamplingProblem; `problem.type: Sampling`).
//!
//! A state is **valid** when it is within the joint limits, every collision shape of the robot
//! is at least `margin` from every colliding scene object, and no two shapes of the robot whose
//! pair is checked (`RobotModel::collisions_checked`: not on one rigid body or adjacent bodies,
//! not disabled by the SRDF) overlap. (The margin is the environment's: a wrist link and the
//! gripper two joints on sit millimetres apart by design.) Each pair goes through the cheapest
//! tests first, each of which only ever clears a pair that is clear: the shapes' bounding
//! spheres, their bounds, their sphere covers (`collision::sphere_cover`); only then GJK's
//! distance of the convex shapes (`collision::gap_up_to`, stopped once the pair is proven far
//! enough). Pairs the state cannot move relative to each other are decided once, when the
//! problem is made; the pair that decided the last check goes first in the next.
//!
//! A **motion** is proven clear along its whole length, not state by state (see
//! `oxotica_solvers::planning::motion_valid`). Whatever the state, a point of a robot shape
//! moves at most `sum_j reach_j |dq_j|` for a change `dq` of the joints ([`body_levers`]: its
//! lever arm about each joint above it, bounded down the chain), and two shapes of the robot
//! relative to each other by the levers of the joints between them ([`pair_levers`]). A shape
//! `d` from the scene stays clear by the margin for a move along `dq` of `(d - margin) /
//! sweep`: the free step of the state ([`StateSpace::free_step`]), the smallest over every
//! pair. A piece of a motion is clear when its ends' free steps cover it, so a motion cannot
//! pass through an obstacle however thin; pieces are halved down to `resolution` (the largest
//! joint step), below which a piece not proven is refused.

use std::sync::Arc;

use nalgebra::Vector3;
use nalgebra::{Isometry3, Point3};
use oxotica_core::collision::{
    FixedShape, PlacedBound, PlacedShape, Sphere, bound_at_least, gap_up_to, placed_shape, separation, sphere_cover,
};
use oxotica_core::{FrameId, FrameRequest, JointKind, Kinematics, Robot, Scene};
use oxotica_solvers::StateSpace;
use oxotica_solvers::planning::timing::{TimedPath, trapezoidal};

/// The default resolution: pieces of a motion this short (the largest joint step, rad, m for
/// prismatic joints) are not halved further.
pub const DEFAULT_RESOLUTION: f64 = 0.002;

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
    /// What moves its points ([`body_levers`]).
    levers: Vec<Lever>,
    /// How far its points move per unit of the largest joint step, m/rad: its levers' sum.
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
}

impl Obstacle {
    /// `shape` at `pose`, and a sphere holding it (world frame).
    fn new(name: &str, pose: Isometry3<f64>, shape: PlacedShape) -> (Self, Sphere) {
        let Sphere { centre, radius } = bounding_sphere(&shape);
        let obstacle = Obstacle {
            name: name.to_string(),
            pose,
            fixed: FixedShape::new(&shape, &pose),
            bound: shape.bound.placed(&pose),
            shape,
        };
        (obstacle, Sphere { centre: pose * centre, radius })
    }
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

/// The pair a check found too close: a body and an obstacle, or two bodies.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pair {
    /// The kinematics could not place the robot at the state.
    Kinematics,
    /// A body and a scene obstacle.
    Obstacle(usize, usize),
    /// A self pair, by its index.
    Bodies(usize),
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
    /// The largest sweep of the bodies.
    sweep: f64,
    /// What moves each self pair's bodies relative to each other ([`pair_levers`]).
    self_levers: Vec<Vec<Lever>>,
    /// Each body's sweep along the motion being proven (scratch of [`StateSpace::free_step`]).
    body_sweeps: Vec<f64>,
    /// Pairs the state cannot move, found apart at set-up and not checked again.
    decided_pairs: Vec<(usize, usize)>,
    /// The obstacles' bounding spheres, apart from the rest for the pass that culls most pairs.
    obstacle_spheres: Vec<Sphere>,
    /// The bodies' bounding spheres (world) at the state being checked.
    spheres: Vec<Sphere>,
    /// The bodies' bounds and cover spheres (world), placed when a pair first needs them: at
    /// the state being checked when their `*_placed_at` is `state_number`.
    placed: Vec<PlacedBound>,
    placed_covers: Vec<Sphere>,
    bound_placed_at: Vec<u64>,
    cover_placed_at: Vec<u64>,
    /// Counts the states the bodies were placed at.
    state_number: u64,
    /// Each pair's last direction proving it apart (body-major for the obstacles, then the
    /// self pairs): where the next check of the pair starts.
    obstacle_directions: Vec<Vector3<f64>>,
    self_directions: Vec<Vector3<f64>>,
    /// The pair that decided the last check (its step, or its contact).
    deciding: Option<Pair>,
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
                levers: Vec::new(),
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
        // Each with a sphere holding it, world frame (an infinite radius for a half-space).
        let (obstacles, obstacle_spheres): (Vec<Obstacle>, Vec<Sphere>) = scene
            .objects()
            .filter(|(_, o)| o.collides())
            .filter_map(|(_, o)| Some(Obstacle::new(o.name(), *o.pose(), o.shape()?.clone())))
            .unzip();
        let mut covers = 0;
        for body in &mut bodies {
            body.covers_at = covers..covers + body.cover.len();
            covers += body.cover.len();
        }
        let placed_covers = vec![Sphere { centre: Point3::origin(), radius: 0.0 }; covers];
        let placed = vec![PlacedBound::default(); bodies.len()];
        for body in &mut bodies {
            body.levers = body_levers(&robot, body);
            body.sweep = body.levers.iter().map(|l| l.reach).sum();
        }
        let sweep = bodies.iter().map(|b| b.sweep).fold(0.0, f64::max);
        let self_levers: Vec<Vec<Lever>> =
            self_pairs.iter().map(|&(a, b)| pair_levers(&bodies[a].levers, &bodies[b].levers)).collect();
        let body_sweeps = vec![0.0; bodies.len()];
        let obstacle_directions = vec![Vector3::zeros(); bodies.len() * obstacles.len()];
        let self_directions = vec![Vector3::zeros(); self_pairs.len()];
        let spheres = vec![Sphere { centre: Point3::origin(), radius: 0.0 }; bodies.len()];
        let (bound_placed_at, cover_placed_at) = (vec![0; bodies.len()], vec![0; bodies.len()]);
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
            self_levers,
            body_sweeps,
            self_pairs,
            decided_pairs,
            obstacle_spheres,
            spheres,
            placed,
            placed_covers,
            bound_placed_at,
            cover_placed_at,
            state_number: 0,
            obstacle_directions,
            self_directions,
            deciding: None,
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
        // The kinematics stay at `x` for the pair's distance.
        let (a, b, d) = match self.free_step_or_contact(x, &[], 0.0).err()? {
            Pair::Kinematics => {
                return Some(Contact { a: "the kinematics".into(), b: "the state".into(), distance: f64::NAN });
            }
            Pair::Obstacle(i, o) => {
                let (body, obstacle) = (&self.bodies[i], &self.obstacles[o]);
                let d = separation(&body.shape, self.kinematics.pose(body.frame), &obstacle.shape, &obstacle.pose);
                (&body.link, &obstacle.name, d)
            }
            Pair::Bodies(k) => {
                let (i, j) = self.self_pairs[k];
                let (ba, bb) = (&self.bodies[i], &self.bodies[j]);
                let d =
                    separation(&ba.shape, self.kinematics.pose(ba.frame), &bb.shape, self.kinematics.pose(bb.frame));
                (&ba.link, &bb.link, d)
            }
        };
        Some(Contact { a: a.clone(), b: b.clone(), distance: d.map_or(f64::NAN, |s| s.distance) })
    }

    /// At a valid state `x`, how far the motion along `direction` (a change of the joints) can
    /// go either way and stay clear, as a multiple of `direction`, capped at `want`: a robot
    /// shape `d` from the scene (`d` at least the margin) whose levers sweep it `s` along the
    /// direction stays clear for `(d - margin) / s`; two shapes of the robot, for their distance
    /// over what moves them apart. The smallest of these over every pair, found by the cheapest
    /// tests that decide it: a pair whose bounding spheres, bounds or sphere covers are already
    /// farther apart than the answer so far needs is not looked at more closely; only the
    /// others get GJK's distance. With `want = 0`, validity alone. The pair too close (`Err`)
    /// when `x` is invalid.
    fn free_step_or_contact(&mut self, x: &[f64], direction: &[f64], want: f64) -> Result<f64, Pair> {
        if self.kinematics.update(x).is_err() {
            return Err(Pair::Kinematics);
        }
        // Only the bounding spheres are placed for every body: they cull most pairs, and the
        // bounds and covers are placed for the few left ([`SamplingProblem::place_bound`]).
        self.state_number += 1;
        for (i, body) in self.bodies.iter().enumerate() {
            let pose = self.kinematics.pose(body.frame);
            self.spheres[i] = Sphere { centre: pose * body.sphere.centre, radius: body.sphere.radius };
            self.body_sweeps[i] = if want > 0.0 { swept(&body.levers, direction) } else { 0.0 };
        }
        // The pair that decided the last check goes first: nearby states are decided by the
        // same pair, and the smaller the step so far, the sooner the others are culled.
        let first = self.deciding;
        let mut step = want;
        if let Some(pair) = first {
            let sweep = match pair {
                Pair::Bodies(k) => self.self_sweep(k, step, direction),
                _ => 0.0,
            };
            self.take(pair, &mut step, sweep)?;
        }
        // A pair whose bounding spheres are farther apart than the step needs leaves it as it is
        // (the first test of `pair_step`, done here in a tight loop over the spheres alone).
        for i in 0..self.bodies.len() {
            let (sphere, sweep) = (self.spheres[i], self.body_sweeps[i]);
            for o in 0..self.obstacle_spheres.len() {
                if sphere.apart(&self.obstacle_spheres[o], self.margin + step * sweep) {
                    continue;
                }
                let pair = Pair::Obstacle(i, o);
                if Some(pair) != first {
                    self.take(pair, &mut step, 0.0)?;
                }
            }
        }
        for k in 0..self.self_pairs.len() {
            let (a, b) = self.self_pairs[k];
            let sweep = self.self_sweep(k, step, direction);
            if self.spheres[a].apart(&self.spheres[b], step * sweep) {
                continue;
            }
            let pair = Pair::Bodies(k);
            if Some(pair) != first {
                self.take(pair, &mut step, sweep)?;
            }
        }
        Ok(step.max(0.0))
    }

    /// How far self pair `k`'s bodies move apart along `direction` per unit of step (0 when no
    /// step is asked).
    fn self_sweep(&self, k: usize, step: f64, direction: &[f64]) -> f64 {
        if step > 0.0 { swept(&self.self_levers[k], direction) } else { 0.0 }
    }

    /// Takes `pair`'s step ([`SamplingProblem::pair_step`]) when it is shorter than `step`,
    /// and the pair as the deciding one; `Err` when the pair is too close.
    fn take(&mut self, pair: Pair, step: &mut f64, self_sweep: f64) -> Result<(), Pair> {
        let allowed = self.pair_step(pair, *step, self_sweep).inspect_err(|_| self.deciding = Some(pair))?;
        if allowed < *step {
            (*step, self.deciding) = (allowed, Some(pair));
        }
        Ok(())
    }

    /// Body `i`'s bound at the state being checked, placed on first use.
    fn place_bound(&mut self, i: usize) {
        if self.bound_placed_at[i] != self.state_number {
            let body = &self.bodies[i];
            self.placed[i] = body.shape.bound.placed(self.kinematics.pose(body.frame));
            self.bound_placed_at[i] = self.state_number;
        }
    }

    /// Body `i`'s cover spheres at the state being checked, placed on first use.
    fn place_cover(&mut self, i: usize) {
        let body = &self.bodies[i];
        if self.cover_placed_at[i] != self.state_number {
            let pose = self.kinematics.pose(body.frame);
            for (placed, s) in self.placed_covers[body.covers_at.clone()].iter_mut().zip(&body.cover) {
                *placed = Sphere { centre: pose * s.centre, radius: s.radius };
            }
            self.cover_placed_at[i] = self.state_number;
        }
    }

    /// The step one pair allows, at most `step` (see [`SamplingProblem::free_step_or_contact`]);
    /// `Err` when it is too close. `self_sweep`: a self pair's [`SamplingProblem::self_sweep`].
    fn pair_step(&mut self, pair: Pair, step: f64, self_sweep: f64) -> Result<f64, Pair> {
        // The step a pair `gap` apart allows, for shapes moving `sweep` apart per unit of step.
        let allows =
            |gap: f64, margin: f64, sweep: f64| if sweep > 0.0 { (gap - margin) / sweep } else { f64::INFINITY };
        match pair {
            Pair::Kinematics => Ok(step),
            Pair::Obstacle(i, o) => {
                let (sweep, margin) = (self.body_sweeps[i], self.margin);
                // Farther than this, the pair leaves the step as it is.
                let needed = margin + step * sweep;
                if self.spheres[i].apart(&self.obstacle_spheres[o], needed) {
                    return Ok(step);
                }
                self.place_bound(i);
                if bound_at_least(&self.placed[i], &self.obstacles[o].bound, needed) {
                    return Ok(step);
                }
                // A cheap bound that keeps at least half the step is taken as it is.
                let enough = margin + 0.5 * step * sweep;
                if !self.bodies[i].cover.is_empty() {
                    self.place_cover(i);
                    let (cover, obstacle) = (&self.placed_covers[self.bodies[i].covers_at.clone()], &self.obstacles[o]);
                    let mut gap = f64::INFINITY;
                    for s in cover {
                        gap = gap.min(obstacle.fixed.gap(s));
                        if gap < enough {
                            break;
                        }
                    }
                    if gap >= enough {
                        return Ok(step.min(allows(gap, margin, sweep)));
                    }
                }
                let (body, obstacle) = (&self.bodies[i], &self.obstacles[o]);
                let pose = self.kinematics.pose(body.frame);
                let warm = &mut self.obstacle_directions[i * self.obstacles.len() + o];
                let gap = gap_up_to(&body.shape, pose, &obstacle.shape, &obstacle.pose, needed, warm);
                if gap.is_nan() || gap < margin {
                    return Err(pair);
                }
                Ok(step.min(allows(gap, margin, sweep)))
            }
            Pair::Bodies(k) => {
                let (a, b) = self.self_pairs[k];
                let sweep = self_sweep;
                let needed = step * sweep;
                if self.spheres[a].apart(&self.spheres[b], needed) {
                    return Ok(step);
                }
                self.place_bound(a);
                self.place_bound(b);
                if bound_at_least(&self.placed[a], &self.placed[b], needed) {
                    return Ok(step);
                }
                // The covers' nearest spheres, taken as they are when they keep half the step.
                if !self.bodies[a].cover.is_empty() && !self.bodies[b].cover.is_empty() {
                    self.place_cover(a);
                    self.place_cover(b);
                    let (ba, bb) = (&self.bodies[a], &self.bodies[b]);
                    let (ca, cb) =
                        (&self.placed_covers[ba.covers_at.clone()], &self.placed_covers[bb.covers_at.clone()]);
                    let enough = 0.5 * needed;
                    let mut gap = f64::INFINITY;
                    'pairs: for s in ca {
                        for t in cb {
                            if !s.apart(t, gap.min(needed)) {
                                gap = gap.min((s.centre - t.centre).norm() - s.radius - t.radius);
                                if gap < enough {
                                    break 'pairs;
                                }
                            }
                        }
                    }
                    if gap >= enough {
                        return Ok(step.min(allows(gap, 0.0, sweep)));
                    }
                }
                let (ba, bb) = (&self.bodies[a], &self.bodies[b]);
                let (pa, pb) = (self.kinematics.pose(ba.frame), self.kinematics.pose(bb.frame));
                let gap = gap_up_to(&ba.shape, pa, &bb.shape, pb, needed, &mut self.self_directions[k]);
                // Two shapes of the robot may touch (the margin is the environment's).
                if gap.is_nan() || gap < 0.0 {
                    return Err(pair);
                }
                Ok(step.min(allows(gap, 0.0, sweep)))
            }
        }
    }

    /// Whether `path`'s states and the motions between them are valid when checked at a joint
    /// step of `resolution`, state by state only (no sweep bound): an independent re-check of
    /// a planner's answer, finer than it planned at.
    pub fn path_valid_at(&mut self, path: &[Vec<f64>], resolution: f64) -> bool {
        let mut fine = AtResolution { problem: self, resolution };
        let mut scratch = oxotica_solvers::planning::MotionScratch::default();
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

/// One joint's share of how far a body's points can move: the state column that drives the
/// joint and the most a point moves per unit of that column, in any state.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Lever {
    joint: usize,
    column: usize,
    reach: f64,
}

/// How far the points of `body` can move, joint by joint. A joint the state drives above the
/// body moves a point at distance `r` from it by `r` per radian (a prismatic one: 1 per metre),
/// times the joint's multiplier; `r` is at most the joint origins' offsets down the chain,
/// plus the travel of prismatic joints between, plus the body's own bounding sphere. A motion
/// that changes the columns by `d` moves the body's points at most `sum reach |d[column]|`.
fn body_levers(robot: &Robot, body: &Body) -> Vec<Lever> {
    let model = robot.model();
    let drives = robot.drives();
    let mut reach = body.sphere.centre.coords.norm() + body.sphere.radius;
    let mut levers = Vec::new();
    let mut link = model.link_index(&body.link).expect("a body's link is the model's");
    while let Some(j) = model.links()[link].parent_joint() {
        let joint = &model.joints()[j];
        let (lower, upper) = joint.position_limits();
        let travel = if joint.kind() == JointKind::Prismatic { lower.abs().max(upper.abs()) } else { 0.0 };
        if let Some(column) = drives[j].column {
            let per_unit = if joint.kind() == JointKind::Prismatic { 1.0 } else { reach };
            levers.push(Lever { joint: j, column, reach: drives[j].multiplier.abs() * per_unit });
        }
        // An unbounded prismatic joint leaves no bound: the sweep is infinite.
        reach += travel + joint.origin().translation.vector.norm();
        link = joint.parent_link();
    }
    levers
}

/// What moves two bodies relative to each other: the joints above both move them together, so
/// only the others' levers count (each body's points move that much in the frame of the link
/// where their chains meet).
fn pair_levers(a: &[Lever], b: &[Lever]) -> Vec<Lever> {
    let own = |x: &[Lever], other: &[Lever]| -> Vec<Lever> {
        x.iter().filter(|l| !other.iter().any(|k| k.joint == l.joint)).copied().collect()
    };
    [own(a, b), own(b, a)].concat()
}

/// How far a motion that changes the columns by `direction` moves points with these levers.
fn swept(levers: &[Lever], direction: &[f64]) -> f64 {
    levers.iter().map(|l| l.reach * direction[l.column].abs()).sum()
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
        self.out_of_limits(x).is_none() && self.free_step_or_contact(x, &[], 0.0).is_ok()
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
    fn free_step(&mut self, x: &[f64], direction: &[f64], want: f64) -> Option<f64> {
        self.checks += 1;
        if self.out_of_limits(x).is_some() {
            return None;
        }
        self.free_step_or_contact(x, direction, want).ok()
    }
    fn checks(&self) -> usize {
        self.checks
    }
    fn forget(&mut self) {
        self.deciding = None;
        self.obstacle_directions.fill(Vector3::zeros());
        self.self_directions.fill(Vector3::zeros());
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
    fn a_plan_does_not_depend_on_what_was_checked_before_it() {
        // Random goals in the clutter planned one after another on one problem (as `bench
        // planning` does) and each on a problem of its own: the same paths, after the same
        // checks. The checks of one plan leave traces (the deciding pair, the pairs' search
        // directions) that the next one forgets.
        let file = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/problems/lwr_clutter_plan.yaml");
        let fresh = || crate::load(&file).and_then(crate::Composed::sampling).unwrap();
        let composed = fresh();
        let (mut shared, mut planner) = (composed.problem, composed.planner);
        let start = shared.start().to_vec();
        let mut rng = StdRng::seed_from_u64(4);
        let (lower, upper) = (shared.lower.clone(), shared.upper.clone());
        let mut solved = 0;
        while solved < 12 {
            let goal: Vec<f64> =
                lower.iter().zip(&upper).map(|(lo, hi)| lo + rng.random::<f64>() * (hi - lo)).collect();
            if !shared.is_valid(&goal) {
                continue;
            }
            let after_others = planner.plan(&mut shared, &start, std::slice::from_ref(&goal));
            let mut alone = fresh().problem;
            let on_its_own = planner.plan(&mut alone, &start, std::slice::from_ref(&goal));
            assert_eq!(after_others.path, on_its_own.path, "goal {goal:?}");
            assert_eq!(after_others.checks, on_its_own.checks, "goal {goal:?}");
            solved += usize::from(on_its_own.status == oxotica_solvers::planning::PlanStatus::Solved);
        }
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
        // points, along each axis) moves farther than its levers allow for the joints' change
        // (which is itself at most the body's sweep times the largest joint step), for small
        // random steps.
        let mut problem = posts();
        let sweep = problem.sweep_per_step();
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
            let change: Vec<f64> = x.iter().zip(&y).map(|(a, b)| b - a).collect();
            let largest = change.iter().fold(0.0f64, |m, d| m.max(d.abs()));
            let own: Vec<f64> = problem.bodies.iter().flat_map(|b| [swept(&b.levers, &change); 6]).collect();
            let body_sweeps: Vec<f64> = problem.bodies.iter().flat_map(|b| [b.sweep; 6]).collect();
            let (before, after) = (points(&mut problem, &x), points(&mut problem, &y));
            for (((a, b), own), body) in before.iter().zip(&after).zip(&own).zip(&body_sweeps) {
                let moved = (b - a).norm();
                assert!(moved <= *own, "a point moved {moved} m, its levers allow {own}");
                assert!(*own <= body * largest && *body <= sweep, "levers {own}, sweep {body} x {largest}");
                largest_ratio = largest_ratio.max(moved / largest);
            }
        }
        // And not absurdly loose (random steps seldom line every joint up the worst way).
        assert!(sweep < 5.0 * largest_ratio, "bound {sweep}, largest seen {largest_ratio}");
    }

    #[test]
    fn every_state_within_a_free_step_is_valid_by_every_exact_distance() {
        // Random valid states of the posts and the clutter, random directions: any state
        // within the free step either way is valid by the exact distances of every pair, and
        // the free steps are not all vanishing.
        for file in ["lwr_posts_plan.yaml", "lwr_clutter_plan.yaml"] {
            let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../configs/problems").join(file);
            let mut problem = crate::load(&path).and_then(crate::Composed::sampling).unwrap().problem;
            let mut rng = StdRng::seed_from_u64(3);
            let (lower, upper) = (problem.lower.clone(), problem.upper.clone());
            let (mut states, mut tried, mut far) = (0, 0, 0);
            while states < 150 {
                let x: Vec<f64> =
                    lower.iter().zip(&upper).map(|(lo, hi)| lo + rng.random::<f64>() * (hi - lo)).collect();
                let direction: Vec<f64> = x.iter().map(|_| 0.6 * (rng.random::<f64>() - 0.5)).collect();
                let Some(free) = problem.free_step(&x, &direction, 1.0) else {
                    assert!(problem.exact_contact(&x).is_some(), "{file}: {x:?} refused, but nothing is close");
                    continue;
                };
                states += 1;
                far += usize::from(free > 0.05);
                for _ in 0..8 {
                    let u = free * (2.0 * rng.random::<f64>() - 1.0);
                    let y: Vec<f64> = x.iter().zip(&direction).map(|(x, d)| x + u * d).collect();
                    if problem.out_of_limits(&y).is_some() {
                        continue;
                    }
                    tried += 1;
                    let contact = problem.exact_contact(&y);
                    assert!(contact.is_none(), "{file}: {u} of {free} along {direction:?} from {x:?}: {contact:?}");
                }
            }
            assert!(tried > 600 && far > 30, "{file}: {tried} states tried, {far} of 150 free steps past 0.05");
        }
    }

    #[test]
    fn a_motion_past_a_thin_wall_between_checked_states_is_refused() {
        // A wall of 1 mm across the path of the LWR's tip. Checked state by state at a coarse
        // resolution (half a radian a step: the tip moves farther than the gripper is thick),
        // the states checked fall either side of it; proven from the free steps, the motion is
        // refused however coarse the resolution, and taken without the wall.
        let mut problem = posts();
        problem.obstacles.clear();
        problem.obstacle_spheres.clear();
        problem.margin = 0.0;
        let start = problem.start.clone();
        let mut other = start.clone();
        other[0] += 2.0;
        let mut scratch = oxotica_solvers::planning::MotionScratch::default();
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
        let (wall, sphere) = Obstacle::new("wall", pose, shape);
        problem.obstacles.push(wall);
        problem.obstacle_spheres.push(sphere);
        problem.obstacle_directions = vec![Vector3::zeros(); problem.bodies.len() * problem.obstacles.len()];
        problem.deciding = None;
        assert!(problem.is_valid(&start) && problem.is_valid(&other));
        for resolution in [0.01, 0.5] {
            problem.resolution = resolution;
            assert!(!oxotica_solvers::planning::motion_valid(&mut problem, &start, &other, &mut scratch));
        }
        // Without the sweep bound, the checks at the resolution step over the wall.
        problem.sweep = f64::INFINITY;
        assert!(oxotica_solvers::planning::motion_valid(&mut problem, &start, &other, &mut scratch));
    }
}
