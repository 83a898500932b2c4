//! Sampling-based motion planning over an abstract state space: the [`StateSpace`] a planner
//! searches (bounds, which states are valid, the resolution motions are checked at), the
//! [`Planner`] plugin kind, what a plan reports, and the checks every planner shares.
//!
//! A planner knows nothing of robots: `oxotica_problems::SamplingProblem` is the space of a
//! robot among a scene's objects (valid: within the limits and clear of every object and of
//! itself by a margin). A motion between two states is valid when the straight joint-space
//! segment between them is proven clear from the free steps of states along it (a space that
//! bounds how far the robot sweeps), or when every state along it at spacing `resolution` (the
//! largest joint step) is valid; checked in bisection order so that a collision in the middle
//! is found first ([`motion_valid`]).

pub mod nearest;
pub mod rrt_connect;
pub mod simplify;
pub mod timing;

use std::time::Duration;

/// What a planner searches.
pub trait StateSpace {
    /// The number of joints.
    fn dof(&self) -> usize;
    /// Where states are sampled: finite lower and upper bounds per joint.
    fn bounds(&self) -> (&[f64], &[f64]);
    /// Whether the state is valid (within the bounds, free of collision).
    fn is_valid(&mut self, x: &[f64]) -> bool;
    /// Why a state is invalid, for the user (`None` when it is valid).
    fn why_invalid(&mut self, x: &[f64]) -> Option<String>;
    /// The largest joint step between the states checked along a motion.
    fn resolution(&self) -> f64;
    /// How many states were checked so far (each [`StateSpace::is_valid`] call).
    fn checks(&self) -> usize;
    /// How far any point of the robot can move per unit of the largest joint step, for any
    /// state (m/rad), when the space knows: [`motion_valid`] then proves motions clear along
    /// their whole length from [`StateSpace::free_step`]. `None` (the default): motions are
    /// checked state by state at the resolution.
    fn sweep_per_step(&self) -> Option<f64> {
        None
    }
    /// At a valid state, how far the motion along `direction` (a change of the joints) can go
    /// either way with every state on it valid, as a multiple of `direction`, at most `want`
    /// (a space may stop looking once it knows that much); `None` when `x` is invalid. The
    /// default knows only validity: 0.
    fn free_step(&mut self, x: &[f64], direction: &[f64], want: f64) -> Option<f64> {
        let _ = (direction, want);
        self.is_valid(x).then_some(0.0)
    }
    /// Forgets what earlier checks left behind to speed up later ones (which pair to look at
    /// first, where each pair's search starts), so that what a plan finds does not depend on
    /// what was checked before it. Planners call it when they start.
    fn forget(&mut self) {}
}

/// How a plan ended.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub enum PlanStatus {
    /// A valid path from the start to one of the goals.
    Solved,
    /// The time or iteration budget ran out first.
    Timeout,
    /// The start is invalid (the reason says why).
    InvalidStart(String),
    /// Every goal is invalid (the reason says why, of the first).
    InvalidGoal(String),
}

/// A planner's answer.
#[derive(Debug, Clone)]
pub struct Plan {
    pub status: PlanStatus,
    /// The states from the start to the goal reached (empty unless solved); each motion between
    /// consecutive states is valid.
    pub path: Vec<Vec<f64>>,
    /// The path as the search found it, before simplification.
    pub raw_path: Vec<Vec<f64>>,
    pub iterations: usize,
    /// States in the search trees at the end.
    pub nodes: usize,
    pub planning_time: Duration,
    pub simplification_time: Duration,
    /// States checked for validity, search and simplification.
    pub checks: usize,
}

impl Plan {
    /// Joint-space length of the path (sum of the segments' Euclidean lengths).
    pub fn length(&self) -> f64 {
        path_length(&self.path)
    }
}

/// Joint-space length of a path (sum of the segments' Euclidean lengths).
pub fn path_length(path: &[Vec<f64>]) -> f64 {
    path.windows(2).map(|w| distance(&w[0], &w[1])).sum()
}

pub(crate) fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>().sqrt()
}

/// A sampling-based planner.
pub trait Planner: Send {
    fn name(&self) -> &'static str;
    /// A path from `start` to any of `goals` through valid states of `space`.
    fn plan(&mut self, space: &mut dyn StateSpace, start: &[f64], goals: &[Vec<f64>]) -> Plan;
}

oxotica_core::plugin_kind! {
    /// A registered planner plugin (its example parameters are its settings' defaults).
    pub struct PlannerPlugin for dyn Planner, kind "planner"
}

/// What [`motion_valid`] works in, kept between calls so that a check allocates nothing once
/// warm.
#[derive(Debug, Default, Clone)]
pub struct MotionScratch {
    state: Vec<f64>,
    direction: Vec<f64>,
    pieces: Vec<Piece>,
}

/// A piece of a motion still to prove: its ends as fractions of the motion, the free step
/// known at each end (a fraction of the motion too), and how many halvings made it.
#[derive(Debug, Clone, Copy)]
struct Piece {
    from: f64,
    to: f64,
    free_from: f64,
    free_to: f64,
    depth: u32,
}

/// Past this many halvings (2^20 pieces) a motion is not cut further.
const DEEPEST: u32 = 20;

/// Whether the straight motion from `a` to `b` is valid. `b` is checked first, then the
/// motion is halved in bisection order (the middle first, then the quarters, ...), so a
/// collision anywhere is met after few checks. `a` is taken as valid.
///
/// When the space bounds its sweep ([`StateSpace::sweep_per_step`]), a piece is proven clear
/// when the free steps of its two ends ([`StateSpace::free_step`]) add up to its length: every
/// state of it is within its nearer end's free step. The proof holds along the whole motion,
/// not at sampled states: nothing passes through an obstacle however thin. A piece shorter
/// than the resolution that is not proven is refused: a motion that comes within about half a
/// resolution's sweep of an obstacle may be refused. Otherwise the motion is valid when every
/// state at a joint step of at most the resolution (a power of two of equal pieces) is.
pub fn motion_valid(space: &mut dyn StateSpace, a: &[f64], b: &[f64], scratch: &mut MotionScratch) -> bool {
    let largest = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let (swept, resolution) = (space.sweep_per_step().is_some(), space.resolution());
    let MotionScratch { state, direction, pieces } = scratch;
    direction.clear();
    direction.extend(a.iter().zip(b).map(|(x, y)| y - x));
    // The free step at a state as a fraction of the motion (0 where the space proves
    // nothing), `None` when the state is invalid.
    let free = |space: &mut dyn StateSpace, x: &[f64], direction: &[f64], want: f64| {
        if swept { space.free_step(x, direction, want) } else { space.is_valid(x).then_some(0.0) }
    };
    let Some(free_to) = free(space, b, direction, 1.0) else { return false };
    let free_from = if swept {
        match space.free_step(a, direction, 1.0) {
            Some(step) => step,
            None => return false,
        }
    } else {
        0.0
    };
    state.resize(a.len(), 0.0);
    pieces.clear();
    pieces.push(Piece { from: 0.0, to: 1.0, free_from, free_to, depth: 0 });
    // First in, first out: each round of halvings is checked before the next.
    let mut next = 0;
    while let Some(&piece) = pieces.get(next) {
        next += 1;
        let part = piece.to - piece.from;
        if piece.free_from + piece.free_to >= part {
            continue;
        }
        if part * largest <= resolution || piece.depth >= DEEPEST {
            // Sampled: both ends are valid states a resolution apart. Swept: not proven.
            if swept {
                return false;
            }
            continue;
        }
        let middle = 0.5 * (piece.from + piece.to);
        for ((s, x), d) in state.iter_mut().zip(a).zip(direction.iter()) {
            *s = x + middle * d;
        }
        let Some(free_middle) = free(space, state, direction, part / 2.0) else { return false };
        let depth = piece.depth + 1;
        pieces.push(Piece { to: middle, free_to: free_middle, depth, ..piece });
        pieces.push(Piece { from: middle, free_from: free_middle, depth, ..piece });
    }
    true
}

/// The state `range` along the segment from `from` towards `to` (`to` itself when closer).
pub(crate) fn steer(from: &[f64], to: &[f64], range: f64, out: &mut Vec<f64>) {
    let d = distance(from, to);
    out.clear();
    if d <= range {
        out.extend_from_slice(to);
    } else {
        let f = range / d;
        out.extend(from.iter().zip(to).map(|(a, b)| a + f * (b - a)));
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The unit square with round obstacles (centre, radius), checked at `resolution`.
    pub struct Discs {
        pub discs: Vec<([f64; 2], f64)>,
        pub resolution: f64,
        pub lower: Vec<f64>,
        pub upper: Vec<f64>,
        pub checks: usize,
    }

    impl Discs {
        pub fn new(discs: Vec<([f64; 2], f64)>) -> Self {
            Discs { discs, resolution: 0.005, lower: vec![0.0, 0.0], upper: vec![1.0, 1.0], checks: 0 }
        }
        fn inside(&self, x: &[f64]) -> Option<usize> {
            self.discs.iter().position(|(c, r)| (x[0] - c[0]).hypot(x[1] - c[1]) < *r)
        }
    }

    impl StateSpace for Discs {
        fn dof(&self) -> usize {
            2
        }
        fn bounds(&self) -> (&[f64], &[f64]) {
            (&self.lower, &self.upper)
        }
        fn is_valid(&mut self, x: &[f64]) -> bool {
            self.checks += 1;
            x.iter().zip(&self.lower).zip(&self.upper).all(|((v, lo), hi)| v >= lo && v <= hi)
                && self.inside(x).is_none()
        }
        fn why_invalid(&mut self, x: &[f64]) -> Option<String> {
            self.inside(x).map(|i| format!("inside disc {i}"))
        }
        fn resolution(&self) -> f64 {
            self.resolution
        }
        fn checks(&self) -> usize {
            self.checks
        }
    }

    /// Re-checks every segment of a path at a hundredth of the space's resolution.
    pub fn path_is_valid(space: &mut Discs, path: &[Vec<f64>]) -> bool {
        let coarse = space.resolution;
        space.resolution = coarse / 100.0;
        let mut scratch = MotionScratch::default();
        let ok = space.is_valid(&path[0]) && path.windows(2).all(|w| motion_valid(space, &w[0], &w[1], &mut scratch));
        space.resolution = coarse;
        ok
    }

    #[test]
    fn a_motion_through_a_disc_is_invalid_and_the_middle_is_checked_first() {
        let mut space = Discs::new(vec![([0.5, 0.5], 0.1)]);
        let mut scratch = MotionScratch::default();
        assert!(!motion_valid(&mut space, &[0.1, 0.5], &[0.9, 0.5], &mut scratch));
        // The endpoint, then the middle: two checks find the disc.
        assert_eq!(space.checks, 2);
        assert!(motion_valid(&mut space, &[0.1, 0.1], &[0.9, 0.1], &mut scratch));
        // Every state between: 0.8 / 0.005 = 160 segments, rounded up to 256, 255 states between.
        assert_eq!(space.checks, 2 + 1 + 255);
        // A thin wall (thinner than the resolution's half) is still found at a fine resolution.
        let mut thin = Discs::new(vec![([0.5, 0.5], 0.004)]);
        thin.resolution = 0.001;
        assert!(!motion_valid(&mut thin, &[0.1, 0.5], &[0.9, 0.5], &mut scratch));
    }

    /// The disc world with a bound on the sweep (a point moves at most sqrt 2 times the
    /// largest joint step) and exact free steps, as a robot's space has them.
    struct SweptDiscs(Discs);

    impl SweptDiscs {
        /// The distance from `x` to the nearest disc (negative inside one).
        fn clearance(&self, x: &[f64]) -> f64 {
            self.0.discs.iter().map(|(c, r)| (x[0] - c[0]).hypot(x[1] - c[1]) - r).fold(f64::INFINITY, f64::min)
        }
    }

    impl StateSpace for SweptDiscs {
        fn dof(&self) -> usize {
            2
        }
        fn bounds(&self) -> (&[f64], &[f64]) {
            self.0.bounds()
        }
        fn is_valid(&mut self, x: &[f64]) -> bool {
            self.0.is_valid(x)
        }
        fn why_invalid(&mut self, x: &[f64]) -> Option<String> {
            self.0.why_invalid(x)
        }
        fn resolution(&self) -> f64 {
            self.0.resolution
        }
        fn checks(&self) -> usize {
            self.0.checks
        }
        fn sweep_per_step(&self) -> Option<f64> {
            Some(std::f64::consts::SQRT_2)
        }
        fn free_step(&mut self, x: &[f64], direction: &[f64], want: f64) -> Option<f64> {
            let length = direction[0].hypot(direction[1]);
            self.0.is_valid(x).then(|| if length > 0.0 { (self.clearance(x) / length).min(want) } else { want })
        }
    }

    #[test]
    fn a_proven_motion_is_clear_everywhere_and_a_refused_one_comes_within_half_a_resolution() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let discs = (0..25).map(|_| ([rng.random::<f64>(), rng.random::<f64>()], 0.02 + 0.08 * rng.random::<f64>()));
        let mut space = SweptDiscs(Discs::new(discs.collect()));
        space.0.resolution = 0.02;
        let near = std::f64::consts::SQRT_2 * space.0.resolution / 2.0;
        let (mut scratch, mut motions, mut valid, mut proven_checks, mut sampled_checks) =
            (MotionScratch::default(), 0, 0, 0, 0);
        while motions < 2000 {
            let a = [rng.random::<f64>(), rng.random::<f64>()];
            let b = [a[0] + 0.6 * (rng.random::<f64>() - 0.5), a[1] + 0.6 * (rng.random::<f64>() - 0.5)];
            if !space.is_valid(&a) || !space.is_valid(&b) {
                continue;
            }
            let start = space.checks();
            let proven = motion_valid(&mut space, &a, &b, &mut scratch);
            proven_checks += space.checks() - start;
            // The motion's nearest approach to a disc, from 10^4 states along it.
            let nearest = (0..=10_000)
                .map(|k| {
                    let f = k as f64 / 10_000.0;
                    space.clearance(&[a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])])
                })
                .fold(f64::INFINITY, f64::min);
            if proven {
                assert!(nearest >= 0.0, "{a:?} -> {b:?} proven, but it enters a disc by {}", -nearest);
            } else {
                assert!(nearest < near, "{a:?} -> {b:?} refused, yet {nearest} from every disc");
            }
            // What checking each state at the resolution costs.
            let start = space.checks();
            let mut sampled = Discs { discs: space.0.discs.clone(), checks: 0, ..Discs::new(vec![]) };
            sampled.resolution = space.0.resolution;
            motion_valid(&mut sampled, &a, &b, &mut scratch);
            sampled_checks += sampled.checks + space.checks() - start;
            motions += 1;
            valid += usize::from(proven);
        }
        // Both kinds of motion among them, and the proofs take fewer checks than the states.
        assert!(valid > 200 && valid < 1800, "{valid} valid of 2000");
        assert!(2 * proven_checks < sampled_checks, "{proven_checks} checks against {sampled_checks}");
    }
}
