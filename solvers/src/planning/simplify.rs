//! Path simplification: a path from a sampling planner zigzags; most of its states can go.
//!
//! 1. **Node reduction** (greedy): from each kept state, jump to the farthest later state the
//!    straight motion reaches validly.
//! 2. **Shortcutting** (`attempts` times, seeded): two random points on the path, anywhere on
//!    its segments; when the straight motion between them is valid, the path between them is
//!    replaced by it. This cuts corners node reduction cannot (a shortcut need not start at a
//!    state).
//! 3. Node reduction again, then collinear states dropped.
//!
//! Every step only replaces part of the path by a motion checked valid, so the result is as
//! valid as the input, never longer, and has the same ends.

use rand::rngs::StdRng;
use rand::{RngExt, SeedableRng};

use super::{MotionScratch, StateSpace, distance, motion_valid, path_length};

/// The simplified `path` (see the [module](self)).
pub fn simplify(space: &mut dyn StateSpace, path: Vec<Vec<f64>>, attempts: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut scratch = MotionScratch::default();
    let mut path = reduce(space, path, &mut scratch);
    let mut rng = StdRng::seed_from_u64(seed ^ 0x5151_7f4a);
    for _ in 0..attempts {
        if path.len() < 3 {
            break;
        }
        let total = path_length(&path);
        let (s, t) = (rng.random::<f64>() * total, rng.random::<f64>() * total);
        let (s, t) = (s.min(t), s.max(t));
        let ((i, a), (j, b)) = (point_at(&path, s), point_at(&path, t));
        // Points on one segment, or adjacent ones: nothing to cut.
        if j <= i + 1 {
            continue;
        }
        // a and b lie on valid segments, so only the motion between them is new.
        if motion_valid(space, &a, &b, &mut scratch) {
            // path[..=i], a, b, path[j + 1..]: the states strictly between a and b go.
            let mut cut = path[..=i].to_vec();
            cut.push(a);
            cut.push(b);
            cut.extend_from_slice(&path[j + 1..]);
            if path_length(&cut) < total {
                path = cut;
            }
        }
    }
    let path = reduce(space, path, &mut scratch);
    drop_collinear(path)
}

/// The point at arc length `s` along `path`: the segment it is on (`path[i]` to `path[i + 1]`)
/// and the point.
fn point_at(path: &[Vec<f64>], mut s: f64) -> (usize, Vec<f64>) {
    for i in 0..path.len() - 1 {
        let d = distance(&path[i], &path[i + 1]);
        if s <= d || i == path.len() - 2 {
            let f = if d > 0.0 { (s / d).clamp(0.0, 1.0) } else { 0.0 };
            return (i, path[i].iter().zip(&path[i + 1]).map(|(a, b)| a + f * (b - a)).collect());
        }
        s -= d;
    }
    (0, path[0].clone())
}

/// From each kept state, the farthest later state reached by a valid straight motion.
fn reduce(space: &mut dyn StateSpace, path: Vec<Vec<f64>>, scratch: &mut MotionScratch) -> Vec<Vec<f64>> {
    if path.len() < 3 {
        return path;
    }
    let mut kept = vec![path[0].clone()];
    let mut i = 0;
    while i < path.len() - 1 {
        let mut j = path.len() - 1;
        while j > i + 1 && !motion_valid(space, &path[i], &path[j], scratch) {
            j -= 1;
        }
        kept.push(path[j].clone());
        i = j;
    }
    kept
}

/// Drops states on the straight line between their neighbours (they add nothing).
fn drop_collinear(path: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    if path.len() < 3 {
        return path;
    }
    let mut kept: Vec<Vec<f64>> = vec![path[0].clone()];
    for k in 1..path.len() - 1 {
        let (a, b, c) = (kept.last().expect("the start"), &path[k], &path[k + 1]);
        let detour = distance(a, b) + distance(b, c) - distance(a, c);
        if detour > 1e-9 * (1.0 + distance(a, c)) {
            kept.push(b.clone());
        }
    }
    kept.push(path.last().expect("the goal").clone());
    kept
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planning::tests::{Discs, path_is_valid};

    #[test]
    fn a_zigzag_becomes_short_and_stays_valid() {
        let mut space = Discs::new(vec![([0.5, 0.5], 0.2)]);
        // Round the disc's bottom in many small zigzags.
        let mut path = vec![vec![0.1, 0.5]];
        for k in 1..40 {
            let x = 0.1 + 0.8 * k as f64 / 40.0;
            path.push(vec![x, if k % 2 == 0 { 0.1 } else { 0.2 }]);
        }
        path.push(vec![0.9, 0.5]);
        assert!(path_is_valid(&mut space, &path));
        let before = path_length(&path);
        let simplified = simplify(&mut space, path.clone(), 200, 1);
        assert!(path_is_valid(&mut space, &simplified));
        assert_eq!((simplified.first(), simplified.last()), (path.first(), path.last()));
        // Round the disc: at least the straight line, far below the zigzag.
        let after = path_length(&simplified);
        assert!(after < 0.75 * before && after > 0.8, "{before} -> {after}: {simplified:?}");
        assert!(simplified.len() <= 6, "{} states", simplified.len());
        // Seeded.
        assert_eq!(simplify(&mut space, path, 200, 1), simplified);
    }

    #[test]
    fn collinear_states_go() {
        let line = vec![vec![0.0, 0.0], vec![0.25, 0.25], vec![0.5, 0.5], vec![1.0, 0.0]];
        assert_eq!(drop_collinear(line), vec![vec![0.0, 0.0], vec![0.5, 0.5], vec![1.0, 0.0]]);
    }
}
