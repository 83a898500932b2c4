//! Sampling-based motion planning over an abstract state space: the [`StateSpace`] a planner
//! searches (bounds, which states are valid, the resolution motions are checked at), the
//! [`Planner`] plugin kind, what a plan reports, and the checks every planner shares.
//!
//! A planner knows nothing of robots: `oxotica_problems::SamplingProblem` is the space of a
//! robot among a scene's objects (valid: within the limits and clear of every object and of
//! itself by a margin). A motion between two states is valid when every state along the
//! straight joint-space segment at spacing `resolution` (the largest joint step) is, checked in
//! bisection order so that a collision in the middle is found first ([`motion_valid`]).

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
    /// state (m/rad), when the space knows: [`motion_valid`] then asks each state it checks to
    /// be clear by half a step's sweep. `None` (the default): valid is enough.
    fn sweep_per_step(&self) -> Option<f64> {
        None
    }
    /// Whether `x` is valid and `spare` farther from every obstacle than validity asks (a
    /// space may share it out: a part of the robot that moves less needs less).
    fn is_clear_by(&mut self, x: &[f64], spare: f64) -> bool {
        let _ = spare;
        self.is_valid(x)
    }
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

/// Whether the straight motion from `a` to `b` is valid: `b` first, then the states between at
/// a joint step of at most the space's resolution (a power of two of equal segments), in
/// bisection order (the middle first, then the quarters, ...), so a collision anywhere is met
/// after few checks. `a` is taken as valid. `scratch` holds the states being checked.
///
/// When the space bounds its sweep ([`StateSpace::sweep_per_step`]), each checked state (`a`
/// and `b` too) is asked to be clear by half a step's sweep: then nothing of the robot reaches
/// an obstacle within half a step of it, and the checked states' halves cover the motion. A
/// state clear by a half (a quarter) of that, with the states a half (a quarter) step apart
/// out to half a step either side clear by as much, covers its half steps too; any other
/// valid state nearer has the half steps around it checked at a tenth of the step.
pub fn motion_valid(space: &mut dyn StateSpace, a: &[f64], b: &[f64], scratch: &mut Vec<f64>) -> bool {
    let largest = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    // A power of two of segments, so each round halves the last one's intervals. (NaN or zero
    // resolutions were refused when the space was made; past 2^20 segments, a motion is
    // checked at 2^20: a segment of 1e6 resolutions is far longer than any planner extends.)
    let segments = ((largest / space.resolution()).ceil() as usize).clamp(1, 1 << 20).next_power_of_two();
    let spare = space.sweep_per_step().map(|sweep| sweep * largest / segments as f64 / 2.0);
    let n = a.len();
    scratch.resize(n, 0.0);
    // The state at `k` segments (fractional near a close state) along the motion.
    let at = |k: f64, out: &mut Vec<f64>| {
        let f = k / segments as f64;
        for ((s, x), y) in out.iter_mut().zip(a).zip(b) {
            *s = x + f * (y - x);
        }
    };
    // Whether the state at `k` is valid and the half steps around it are clear.
    let check = |space: &mut dyn StateSpace, k: usize, scratch: &mut Vec<f64>, known_valid: bool| -> bool {
        at(k as f64, scratch);
        let Some(spare) = spare else { return known_valid || space.is_valid(scratch) };
        if space.is_clear_by(scratch, spare) {
            return true;
        }
        // Clear by a share q of that: nothing comes near within q/2 of a step of it, and the
        // states q apart out to half a step either side, clear by as much, cover the rest (for
        // q = 1/2: 4 checks where the tenths below take 12). Whatever these accept, the
        // tenths would have: the answer is the same, found sooner.
        let mut clear = false;
        for q in [0.5, 0.25] {
            clear = clear || space.is_clear_by(scratch, q * spare);
            if !clear {
                continue;
            }
            let count = (0.5 / q).round() as i32;
            let covered = (1..=count).flat_map(|i| [-i, i]).all(|i| {
                let k = k as f64 + i as f64 * q;
                if !(0.0..=segments as f64).contains(&k) {
                    return true;
                }
                at(k, scratch);
                space.is_clear_by(scratch, q * spare)
            });
            if covered {
                return true;
            }
            at(k as f64, scratch);
        }
        if !clear && !known_valid && !space.is_valid(scratch) {
            return false;
        }
        // Close to something: the half steps either side at a tenth of the step.
        (1..=5).flat_map(|j| [-(j as f64), j as f64]).all(|j| {
            let k = k as f64 + j / 10.0;
            if !(0.0..=segments as f64).contains(&k) {
                return true;
            }
            at(k, scratch);
            space.is_valid(scratch)
        })
    };
    if !check(space, segments, scratch, false) {
        return false;
    }
    if spare.is_some() && !check(space, 0, scratch, true) {
        return false;
    }
    // Every k in 1..segments is `stride * odd` for exactly one power-of-two stride.
    let mut stride = segments / 2;
    while stride >= 1 {
        let mut k = stride;
        while k < segments {
            if !check(space, k, scratch, false) {
                return false;
            }
            k += 2 * stride;
        }
        stride /= 2;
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
        let mut scratch = Vec::new();
        let ok = space.is_valid(&path[0]) && path.windows(2).all(|w| motion_valid(space, &w[0], &w[1], &mut scratch));
        space.resolution = coarse;
        ok
    }

    #[test]
    fn a_motion_through_a_disc_is_invalid_and_the_middle_is_checked_first() {
        let mut space = Discs::new(vec![([0.5, 0.5], 0.1)]);
        let mut scratch = Vec::new();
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
    /// largest joint step) and clearances, as a robot's space has them.
    struct SweptDiscs(Discs);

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
        fn is_clear_by(&mut self, x: &[f64], spare: f64) -> bool {
            self.0.checks += 1;
            self.0.is_valid(x) && self.0.discs.iter().all(|(c, r)| (x[0] - c[0]).hypot(x[1] - c[1]) - r > spare)
        }
    }

    /// `motion_valid` as it was before near states covered their half steps by halves and
    /// quarters: every near state's half steps checked at tenths.
    fn motion_valid_by_tenths(space: &mut SweptDiscs, a: &[f64], b: &[f64]) -> bool {
        let largest = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
        let segments = ((largest / space.resolution()).ceil() as usize).max(1).next_power_of_two();
        let spare = std::f64::consts::SQRT_2 * largest / segments as f64 / 2.0;
        let at = |k: f64| -> Vec<f64> { a.iter().zip(b).map(|(x, y)| x + k / segments as f64 * (y - x)).collect() };
        (0..=segments).all(|k| {
            let x = at(k as f64);
            if space.is_clear_by(&x, spare) {
                return true;
            }
            (k == 0 || space.is_valid(&x))
                && (1..=5).flat_map(|j| [-(j as f64), j as f64]).all(|j| {
                    let k = k as f64 + j / 10.0;
                    !(0.0..=segments as f64).contains(&k) || space.is_valid(&at(k))
                })
        })
    }

    #[test]
    fn covering_near_states_by_halves_and_quarters_gives_the_tenths_answer_with_fewer_checks() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let discs = (0..25).map(|_| ([rng.random::<f64>(), rng.random::<f64>()], 0.02 + 0.08 * rng.random::<f64>()));
        let mut space = SweptDiscs(Discs::new(discs.collect()));
        space.0.resolution = 0.02;
        let (mut scratch, mut agreed, mut valid) = (Vec::new(), 0, 0);
        let (mut now, mut before) = (0, 0);
        while agreed < 2000 {
            let a = [rng.random::<f64>(), rng.random::<f64>()];
            let b = [a[0] + 0.6 * (rng.random::<f64>() - 0.5), a[1] + 0.6 * (rng.random::<f64>() - 0.5)];
            if !space.is_valid(&a) || !space.is_valid(&b) {
                continue;
            }
            let start = space.checks();
            let fast = motion_valid(&mut space, &a, &b, &mut scratch);
            now += space.checks() - start;
            let start = space.checks();
            let reference = motion_valid_by_tenths(&mut space, &a, &b);
            before += space.checks() - start;
            assert_eq!(fast, reference, "{a:?} -> {b:?}");
            agreed += 1;
            valid += usize::from(fast);
        }
        // Both kinds of motion among them, and the cheaper check cheaper.
        assert!(valid > 200 && valid < 1800, "{valid} valid of 2000");
        assert!(now < before, "{now} checks against {before}");
    }
}
