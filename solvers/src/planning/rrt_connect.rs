//! RRT-Connect (Kuffner and LaValle, 2000): two trees, one from the start and one from the
//! goals, grown towards random states in turn; after each step of one, the other is pulled
//! straight towards the new state until it reaches it (a path) or meets an obstacle.
//!
//! Each iteration samples `q` uniformly within the bounds, extends tree A from its nearest
//! state by at most `range` towards `q` (when that motion is valid), then connects tree B to
//! the new state by repeated extensions, and swaps the trees. The goals are all roots of the
//! goal tree. Deterministic for a seed: the same space, start, goals and settings give the
//! same path. Nearest neighbours by a linear scan (trees here hold hundreds to a few thousand
//! states; a k-d tree is the next step when they grow). The found path is then simplified
//! ([`super::simplify`]).

use std::time::Instant;

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};
use serde::{Deserialize, Serialize};

use super::nearest::KdTree;
use super::{
    MotionScratch, Plan, PlanStatus, Planner, PlannerPlugin, StateSpace, distance, motion_valid, simplify, steer,
};
use crate::solver::deadline_after;

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RrtConnectSettings {
    /// The random seed.
    pub seed: u64,
    /// The longest extension, joint-space distance (rad for revolute joints).
    pub range: f64,
    /// Iterations (a sample and its extension each) before `Timeout`.
    pub max_iterations: usize,
    /// Seconds before `Timeout`.
    pub time_budget: f64,
    /// Shortcut attempts on the found path (0: the raw path).
    pub shortcut_attempts: usize,
}

impl Default for RrtConnectSettings {
    fn default() -> Self {
        RrtConnectSettings { seed: 0, range: 0.5, max_iterations: 100_000, time_budget: 10.0, shortcut_attempts: 100 }
    }
}

impl oxotica_core::FromParams for RrtConnect {
    type Params = RrtConnectSettings;
    fn from_params(settings: RrtConnectSettings) -> Result<Self, oxotica_core::ParamError> {
        use oxotica_core::ParamError;
        if !(settings.range.is_finite() && settings.range > 0.0) {
            return Err(ParamError::at("range", format!("must be positive and finite, got {}", settings.range)));
        }
        if settings.max_iterations == 0 || settings.max_iterations > 100_000_000 {
            return Err(ParamError::at("max_iterations", "must be in 1..=100000000"));
        }
        if !(settings.time_budget.is_finite() && settings.time_budget > 0.0 && settings.time_budget <= 3600.0) {
            return Err(ParamError::at("time_budget", "must be a positive number of seconds, at most 3600"));
        }
        if settings.shortcut_attempts > 1_000_000 {
            return Err(ParamError::at("shortcut_attempts", "at most 1000000"));
        }
        Ok(RrtConnect { settings })
    }
}

pub struct RrtConnect {
    pub settings: RrtConnectSettings,
}

inventory::submit! { PlannerPlugin::with_defaults::<RrtConnect>("RRTConnect", "Bidirectional RRT with greedy connection (Kuffner and LaValle 2000), then shortcut simplification.") }

/// A search tree: states in one flat buffer, each with its parent (`usize::MAX` for a root).
struct Tree {
    states: Vec<f64>,
    parents: Vec<usize>,
    n: usize,
    index: KdTree,
}

const ROOT: usize = usize::MAX;

impl Tree {
    fn new(n: usize) -> Self {
        Tree { states: Vec::new(), parents: Vec::new(), n, index: KdTree::new(n) }
    }
    fn add(&mut self, x: &[f64], parent: usize) -> usize {
        self.states.extend_from_slice(x);
        self.parents.push(parent);
        let added = self.parents.len() - 1;
        self.index.add(&self.states, added);
        added
    }
    fn state(&self, i: usize) -> &[f64] {
        &self.states[i * self.n..(i + 1) * self.n]
    }
    fn len(&self) -> usize {
        self.parents.len()
    }
    /// The state nearest `x` (the first added among equally near ones).
    fn nearest(&mut self, x: &[f64]) -> usize {
        self.index.nearest(&self.states, x).map_or(0, |(i, _)| i)
    }
    /// From node `i` back to its root.
    fn to_root(&self, mut i: usize) -> Vec<Vec<f64>> {
        let mut path = Vec::new();
        while i != ROOT {
            path.push(self.state(i).to_vec());
            i = self.parents[i];
        }
        path
    }
}

/// What one extension did.
enum Extended {
    /// Blocked: the motion towards the target is invalid.
    Trapped,
    /// A new state, short of the target.
    Advanced(usize),
    /// The new state is the target.
    Reached(usize),
}

struct Search<'a> {
    space: &'a mut dyn StateSpace,
    range: f64,
    scratch: MotionScratch,
    step: Vec<f64>,
}

impl Search<'_> {
    fn extend(&mut self, tree: &mut Tree, target: &[f64]) -> Extended {
        let near = tree.nearest(target);
        self.extend_from(tree, near, target)
    }

    /// A step from node `near` towards `target`.
    fn extend_from(&mut self, tree: &mut Tree, near: usize, target: &[f64]) -> Extended {
        steer(tree.state(near), target, self.range, &mut self.step);
        if !motion_valid(self.space, tree.state(near), &self.step, &mut self.scratch) {
            return Extended::Trapped;
        }
        let reached = distance(&self.step, target) == 0.0;
        let new = tree.add(&self.step, near);
        if reached { Extended::Reached(new) } else { Extended::Advanced(new) }
    }

    fn connect(&mut self, tree: &mut Tree, target: &[f64]) -> Option<usize> {
        let mut step = self.extend(tree, target);
        loop {
            match step {
                Extended::Trapped => return None,
                // The new state is nearer the target than the one it grew from, which was the
                // nearest of the tree: it is the nearest now, no search needed.
                Extended::Advanced(new) => step = self.extend_from(tree, new, target),
                Extended::Reached(i) => return Some(i),
            }
        }
    }
}

impl Planner for RrtConnect {
    fn name(&self) -> &'static str {
        "RRTConnect"
    }

    fn plan(&mut self, space: &mut dyn StateSpace, start: &[f64], goals: &[Vec<f64>]) -> Plan {
        space.forget();
        let begun = Instant::now();
        let checks_before = space.checks();
        let n = space.dof();
        let mut plan = Plan {
            status: PlanStatus::Timeout,
            path: Vec::new(),
            raw_path: Vec::new(),
            iterations: 0,
            nodes: 0,
            planning_time: Default::default(),
            simplification_time: Default::default(),
            checks: 0,
        };
        let finish = |mut plan: Plan, space: &mut dyn StateSpace| {
            plan.checks = space.checks() - checks_before;
            plan
        };
        if let Some(why) = space.why_invalid(start) {
            plan.status = PlanStatus::InvalidStart(why);
            return finish(plan, space);
        }
        let (mut from_start, mut from_goals) = (Tree::new(n), Tree::new(n));
        from_start.add(start, ROOT);
        let mut first_invalid = None;
        for goal in goals {
            match space.why_invalid(goal) {
                None => {
                    from_goals.add(goal, ROOT);
                }
                Some(why) => {
                    first_invalid.get_or_insert(why);
                }
            }
        }
        if from_goals.len() == 0 {
            plan.status = PlanStatus::InvalidGoal(first_invalid.unwrap_or_else(|| "no goal given".into()));
            return finish(plan, space);
        }
        let deadline = deadline_after(begun, Some(self.settings.time_budget));
        let mut rng = StdRng::seed_from_u64(self.settings.seed);
        let (lower, upper) = {
            let (l, u) = space.bounds();
            (l.to_vec(), u.to_vec())
        };
        let mut search =
            Search { space, range: self.settings.range, scratch: MotionScratch::default(), step: Vec::new() };
        let mut sample = vec![0.0; n];
        // A motion straight from the start to a goal needs no tree.
        let direct = (0..from_goals.len())
            .find(|&g| motion_valid(search.space, start, from_goals.state(g), &mut search.scratch));
        let mut joined = direct.map(|g| (0, g));
        let mut start_is_a = true;
        while joined.is_none() && plan.iterations < self.settings.max_iterations {
            if deadline.is_some_and(|d| Instant::now() >= d) {
                break;
            }
            plan.iterations += 1;
            for (s, (lo, hi)) in sample.iter_mut().zip(lower.iter().zip(&upper)) {
                *s = lo + rng.random::<f64>() * (hi - lo);
            }
            let (a, b) =
                if start_is_a { (&mut from_start, &mut from_goals) } else { (&mut from_goals, &mut from_start) };
            let new = match search.extend(a, &sample) {
                Extended::Trapped => None,
                Extended::Advanced(i) | Extended::Reached(i) => Some(i),
            };
            if let Some(new) = new
                && let Some(met) = search.connect(b, a.state(new))
            {
                joined = Some(if start_is_a { (new, met) } else { (met, new) });
            }
            start_is_a = !start_is_a;
        }
        let space = search.space;
        plan.nodes = from_start.len() + from_goals.len();
        if let Some((in_start, in_goals)) = joined {
            let mut path = from_start.to_root(in_start);
            path.reverse();
            // The two trees meet at one state: it ends the start's half and begins the goals'.
            let goal_half = from_goals.to_root(in_goals);
            let skip = usize::from(path.last().is_some_and(|last| *last == goal_half[0]));
            path.extend(goal_half.into_iter().skip(skip));
            plan.status = PlanStatus::Solved;
            plan.planning_time = begun.elapsed();
            let simplifying = Instant::now();
            plan.raw_path = path.clone();
            plan.path = simplify::simplify(space, path, self.settings.shortcut_attempts, self.settings.seed);
            plan.simplification_time = simplifying.elapsed();
        } else {
            plan.planning_time = begun.elapsed();
        }
        finish(plan, space)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planning::tests::{Discs, path_is_valid};

    fn planner(seed: u64) -> RrtConnect {
        RrtConnect { settings: RrtConnectSettings { seed, ..RrtConnectSettings::default() } }
    }

    /// A wall across the square with one gap at the top: the path must go round.
    fn wall() -> Discs {
        let mut discs: Vec<([f64; 2], f64)> = (0..16).map(|k| ([0.5, k as f64 * 0.05], 0.04)).collect();
        discs.push(([0.2, 0.5], 0.1));
        let mut space = Discs::new(discs);
        space.resolution = 0.002;
        space
    }

    #[test]
    fn it_finds_a_valid_path_round_a_wall_for_every_seed_and_repeats_itself() {
        let (start, goal) = ([0.1, 0.1], vec![0.9, 0.1]);
        for seed in 0..20 {
            let mut space = wall();
            let plan = planner(seed).plan(&mut space, &start, std::slice::from_ref(&goal));
            assert_eq!(plan.status, PlanStatus::Solved, "seed {seed}");
            assert_eq!(plan.path.first().unwrap(), &start.to_vec());
            assert_eq!(plan.path.last().unwrap(), &goal);
            assert!(path_is_valid(&mut space, &plan.path), "seed {seed}: {:?}", plan.path);
            assert!(path_is_valid(&mut space, &plan.raw_path), "seed {seed}: the raw path");
            // Over the wall's top (y >= 0.79): at least twice |(0.1, 0.1) - (0.5, 0.79)| = 1.595.
            let (length, raw) = (plan.length(), super::super::path_length(&plan.raw_path));
            assert!(length > 1.59 && length <= raw + 1e-12, "seed {seed}: {length} (raw {raw})");
            let again = planner(seed).plan(&mut wall(), &start, std::slice::from_ref(&goal));
            assert_eq!(again.path, plan.path, "seed {seed}: deterministic");
        }
    }

    #[test]
    fn bad_starts_goals_and_budgets_are_statuses() {
        let mut space = wall();
        let plan = planner(0).plan(&mut space, &[0.2, 0.5], &[vec![0.9, 0.1]]);
        assert_eq!(plan.status, PlanStatus::InvalidStart("inside disc 16".into()));
        let plan = planner(0).plan(&mut space, &[0.1, 0.1], &[vec![0.5, 0.3], vec![0.21, 0.5]]);
        assert!(matches!(plan.status, PlanStatus::InvalidGoal(ref why) if why.contains("disc 6")), "{:?}", plan.status);
        // A goal walled in: the budget ends the search.
        let mut closed = Discs::new(
            (0..64)
                .map(|k| {
                    let a = k as f64 / 64.0 * std::f64::consts::TAU;
                    ([0.7 + 0.15 * a.cos(), 0.7 + 0.15 * a.sin()], 0.02)
                })
                .collect(),
        );
        let mut limited = planner(0);
        limited.settings.max_iterations = 300;
        let plan = limited.plan(&mut closed, &[0.1, 0.1], &[vec![0.7, 0.7]]);
        assert_eq!((plan.status, plan.iterations), (PlanStatus::Timeout, 300));
        assert!(plan.path.is_empty());
    }

    #[test]
    fn a_clear_straight_motion_is_taken_at_once() {
        let mut space = Discs::new(vec![([0.5, 0.9], 0.05)]);
        let plan = planner(0).plan(&mut space, &[0.1, 0.1], &[vec![0.9, 0.1]]);
        assert_eq!((plan.status, plan.iterations, plan.path.len()), (PlanStatus::Solved, 0, 2));
    }
}
