//! The nearest state of a growing set: an insert-only k-d tree over the states of a search
//! tree (Bentley 1975), so that a planner's nearest-neighbour query costs about the depth of
//! the tree instead of a scan of every state.
//!
//! States arrive as uniform samples steer them, so the tree stays shallow without rebalancing
//! (the split axis cycles with the depth). The answer is the scan's: the least squared
//! Euclidean distance, summed in the same order, and among equal distances the first state
//! added; a subtree is skipped only when its splitting plane is strictly farther than the best
//! so far.

/// A k-d tree node: the state it holds, the axis it splits, its two subtrees.
#[derive(Debug, Clone, Copy)]
struct Node {
    state: usize,
    axis: usize,
    below: usize,
    above: usize,
}

const NONE: usize = usize::MAX;

/// The k-d tree of states `0..len` of a flat buffer of `dim` values each.
#[derive(Debug, Clone, Default)]
pub struct KdTree {
    dim: usize,
    nodes: Vec<Node>,
    /// The subtrees still to search (kept between queries: a query allocates nothing once warm).
    pending: Vec<(usize, f64)>,
}

impl KdTree {
    pub fn new(dim: usize) -> Self {
        KdTree { dim, nodes: Vec::new(), pending: Vec::new() }
    }

    /// Adds state `index` (the next one: states are added in order), whose values are
    /// `states[index * dim..]`.
    pub fn add(&mut self, states: &[f64], index: usize) {
        let x = &states[index * self.dim..(index + 1) * self.dim];
        let node = self.nodes.len();
        let mut axis = 0;
        if node > 0 {
            let mut at = 0;
            loop {
                let Node { state, axis: split, below, above } = self.nodes[at];
                let goes_below = x[split] < states[state * self.dim + split];
                let side = if goes_below { below } else { above };
                if side == NONE {
                    let slot = &mut self.nodes[at];
                    *(if goes_below { &mut slot.below } else { &mut slot.above }) = node;
                    axis = (split + 1) % self.dim;
                    break;
                }
                at = side;
            }
        }
        self.nodes.push(Node { state: index, axis, below: NONE, above: NONE });
    }

    /// The state nearest `x` among those added, and its squared distance (`None` when empty).
    pub fn nearest(&mut self, states: &[f64], x: &[f64]) -> Option<(usize, f64)> {
        if self.nodes.is_empty() {
            return None;
        }
        let dim = self.dim;
        let mut best = (usize::MAX, f64::INFINITY);
        self.pending.clear();
        self.pending.push((0, 0.0));
        while let Some((at, plane)) = self.pending.pop() {
            // Strictly farther than the best: nothing in it can be nearer, or as near and first.
            if plane > best.1 {
                continue;
            }
            let Node { state, axis, below, above } = self.nodes[at];
            let s = &states[state * dim..(state + 1) * dim];
            let d = s.iter().zip(x).map(|(a, b)| (a - b) * (a - b)).sum::<f64>();
            if d < best.1 || (d == best.1 && state < best.0) {
                best = (state, d);
            }
            let offset = x[axis] - s[axis];
            let (near, far) = if offset < 0.0 { (below, above) } else { (above, below) };
            // The far side after the near one (a stack: pushed first).
            if far != NONE {
                self.pending.push((far, offset * offset));
            }
            if near != NONE {
                self.pending.push((near, 0.0));
            }
        }
        Some(best)
    }
}

#[cfg(test)]
mod tests {
    use rand::{RngExt, SeedableRng};

    use super::*;

    #[test]
    fn the_nearest_state_is_the_scans_ties_included() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        for dim in [1, 2, 7] {
            let mut states = Vec::new();
            let mut tree = KdTree::new(dim);
            for i in 0..3000 {
                // A coarse grid as well as random values, so that equal distances occur.
                states.extend((0..dim).map(|_| if i % 3 == 0 { rng.random_range(0..4) as f64 } else { rng.random() }));
                tree.add(&states, i);
                let x: Vec<f64> = (0..dim).map(|_| rng.random_range(0..8) as f64 * 0.5).collect();
                let scan = (0..=i)
                    .map(|j| (j, states[j * dim..(j + 1) * dim].iter().zip(&x).map(|(a, b)| (a - b) * (a - b)).sum()))
                    .min_by(|a: &(usize, f64), b| a.1.total_cmp(&b.1))
                    .unwrap();
                assert_eq!(tree.nearest(&states, &x), Some(scan), "dim {dim}, {} states", i + 1);
            }
        }
        assert_eq!(KdTree::new(3).nearest(&[], &[0.0; 3]), None);
    }
}
