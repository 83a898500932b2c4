//! A task's schedule applied in O(entries + T): each step is set once, to the value of the
//! last entry that picks it (entries apply in order, so the last one wins).
//!
//! The entries are resolved from the last one backwards. A forest over the steps, `next[t]`
//! leading to the first step at or after `t` that no later entry has claimed, lets an entry
//! with a range `from..=to` visit only its unclaimed steps; with path halving each lookup is
//! close to constant, so a schedule of `E` ranges over `T` steps costs `O(E + T)` instead of
//! `O(E T)` (10 000 overlapping whole-trajectory entries at `T` = 10 000 were 10^8 writes).

/// The steps (`1..=T`) a schedule entry picks.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Picked {
    Range { from: usize, to: usize },
    List(Vec<usize>),
}

impl Picked {
    /// How many steps it picks (a listed step twice counts twice, as it is written).
    pub(crate) fn len(&self) -> usize {
        match self {
            Picked::Range { from, to } => to - from + 1,
            Picked::List(list) => list.len(),
        }
    }

    /// The first step it picks.
    pub(crate) fn first(&self) -> usize {
        match self {
            Picked::Range { from, .. } => *from,
            Picked::List(list) => list[0],
        }
    }
}

/// The steps no later entry has claimed: `next[t]` leads towards the first unclaimed step
/// `>= t` (`T + 1` when there is none).
struct Unclaimed {
    next: Vec<usize>,
}

impl Unclaimed {
    fn new(steps: usize) -> Self {
        Unclaimed { next: (0..=steps + 1).collect() }
    }

    fn find(&mut self, mut t: usize) -> usize {
        while self.next[t] != t {
            self.next[t] = self.next[self.next[t]];
            t = self.next[t];
        }
        t
    }

    fn claim(&mut self, t: usize) {
        self.next[t] = t + 1;
    }
}

/// Calls `set(entry, step, position)` once for every step any of `entries` picks, with the last
/// entry that picks it; `position` is the step's place among that entry's picks (what
/// `goal_to` interpolates by). Stops at the first error.
pub(crate) fn resolve<E>(
    steps: usize,
    entries: &[&Picked],
    mut set: impl FnMut(usize, usize, usize) -> Result<(), E>,
) -> Result<(), E> {
    let mut free = Unclaimed::new(steps);
    for (entry, picked) in entries.iter().enumerate().rev() {
        match picked {
            Picked::Range { from, to } => {
                let mut t = free.find(*from);
                while t <= *to {
                    set(entry, t, t - from)?;
                    free.claim(t);
                    t = free.find(t + 1);
                }
            }
            // Within a list too the last mention of a step wins.
            Picked::List(list) => {
                for (position, &t) in list.iter().enumerate().rev() {
                    if free.find(t) == t {
                        set(entry, t, position)?;
                        free.claim(t);
                    }
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::rngs::StdRng;
    use rand::{RngExt, SeedableRng};

    /// What applying the entries in order, step by step, leaves at each step.
    fn in_order(steps: usize, entries: &[Picked]) -> Vec<Option<(usize, usize)>> {
        let mut at = vec![None; steps + 1];
        for (entry, picked) in entries.iter().enumerate() {
            let list: Vec<usize> = match picked {
                Picked::Range { from, to } => (*from..=*to).collect(),
                Picked::List(list) => list.clone(),
            };
            for (position, t) in list.into_iter().enumerate() {
                at[t] = Some((entry, position));
            }
        }
        at
    }

    #[test]
    fn each_step_gets_the_last_entry_that_picks_it_once() {
        let mut rng = StdRng::seed_from_u64(3);
        for _ in 0..500 {
            let steps = rng.random_range(1..40);
            let entries: Vec<Picked> = (0..rng.random_range(0..12))
                .map(|_| {
                    if rng.random::<bool>() {
                        let from = rng.random_range(1..=steps);
                        Picked::Range { from, to: rng.random_range(from..=steps) }
                    } else {
                        Picked::List((0..rng.random_range(1..6)).map(|_| rng.random_range(1..=steps)).collect())
                    }
                })
                .collect();
            let mut got = vec![None; steps + 1];
            let refs: Vec<&Picked> = entries.iter().collect();
            resolve::<()>(steps, &refs, |entry, t, position| {
                assert!(got[t].is_none(), "step {t} set twice");
                got[t] = Some((entry, position));
                Ok(())
            })
            .unwrap();
            assert_eq!(got, in_order(steps, &entries), "{entries:?}");
        }
    }

    #[test]
    fn overlapping_whole_ranges_cost_one_write_a_step() {
        let (steps, count) = (10_000, 10_000);
        let entries: Vec<Picked> = (0..count).map(|_| Picked::Range { from: 1, to: steps }).collect();
        let refs: Vec<&Picked> = entries.iter().collect();
        let mut writes = 0usize;
        resolve::<()>(steps, &refs, |entry, _, _| {
            assert_eq!(entry, count - 1, "the last entry wins everywhere");
            writes += 1;
            Ok(())
        })
        .unwrap();
        assert_eq!(writes, steps);
    }
}
