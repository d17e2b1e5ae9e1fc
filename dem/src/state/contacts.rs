//! The contact store: the Verlet list's candidate pairs, their histories and
//! the positions at the last build. It is state, and serialises itself: a
//! restored world goes on with the same list and the same histories. The
//! step's neighbour search ([`crate::step::neighbour`]) rebuilds it.
//!
//! Pairs are sorted by `(i, j)`, `i < j`. Histories live beside the pairs,
//! in their own array (`histories[k]` is pair `k`'s), so that the force loop
//! reads 12 bytes for a candidate that does not touch.

use super::history::ContactHistory;
use super::reindex::{kept_index, retain_vec, Permutation, Reindex};
use crate::math::Vec3;
use serde::{Deserialize, Serialize};

/// A candidate pair (its contact history is beside it in the store).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Pair {
    pub i: u32,
    pub j: u32,
    /// True while the surfaces overlap (history is live).
    pub touching: bool,
    /// True while a bond replaces the pair's contact law (set by the step's
    /// `BondSet` after every rebuild, never stored).
    #[serde(skip)]
    pub suppressed: bool,
}

/// Candidate pairs with their histories and the positions of the last build.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct ContactStore {
    /// Verlet skin (m): pairs within `r_i + r_j + skin` are candidates; a
    /// property of the list, stored with it.
    pub skin: f64,
    pub(crate) pairs: Vec<Pair>,
    pub(crate) histories: Vec<ContactHistory>,
    /// Positions at the last build (empty: the list must be built).
    pub(crate) reference: Vec<Vec3>,
    /// Number of builds so far.
    #[serde(skip)]
    pub(crate) builds: u64,
}

impl ContactStore {
    pub fn new(skin: f64) -> Self {
        Self {
            skin,
            ..Default::default()
        }
    }

    /// The candidate pairs, sorted by `(i, j)`.
    pub fn pairs(&self) -> &[Pair] {
        &self.pairs
    }

    /// The histories, in the order of [`ContactStore::pairs`].
    pub fn histories(&self) -> &[ContactHistory] {
        &self.histories
    }

    /// Number of touching pairs.
    pub fn touching(&self) -> usize {
        self.pairs.iter().filter(|p| p.touching).count()
    }

    /// Number of Verlet-list builds so far (in this process).
    pub fn builds(&self) -> u64 {
        self.builds
    }

    /// True if some particle has moved more than half the skin since the
    /// last build (or the list was never built for these particles).
    pub fn needs_rebuild(&self, pos: &[Vec3]) -> bool {
        if self.reference.len() != pos.len() {
            return true;
        }
        let limit = 0.25 * self.skin * self.skin;
        pos.iter()
            .zip(&self.reference)
            .any(|(p, r)| (p - r).norm_squared() > limit)
    }

    /// Forget every history, as if the contacts were new.
    pub fn clear_histories(&mut self) {
        self.histories
            .iter_mut()
            .for_each(|h| *h = Default::default());
    }
}

impl Reindex for ContactStore {
    /// Remap and re-sort, keeping histories; the next step rebuilds the list.
    fn permute(&mut self, p: &Permutation) {
        let new_of_old = &p.new_of_old;
        for (pair, h) in self.pairs.iter_mut().zip(self.histories.iter_mut()) {
            let (a, b) = (
                new_of_old[pair.i as usize] as u32,
                new_of_old[pair.j as usize] as u32,
            );
            if a < b {
                pair.i = a;
                pair.j = b;
            } else {
                // Swap roles: the history is stated for i, so flip it.
                pair.i = b;
                pair.j = a;
                h.flip();
            }
        }
        // Sort pairs and histories together (keys are unique: deterministic).
        let mut both: Vec<(Pair, ContactHistory)> =
            self.pairs.drain(..).zip(self.histories.drain(..)).collect();
        both.sort_unstable_by_key(|(p, _)| (p.i, p.j));
        (self.pairs, self.histories) = both.into_iter().unzip();
        self.reference.clear(); // forces a rebuild
    }

    /// Pairs of kept particles stay with their histories, and so do the
    /// reference positions: the list is the one a build there would give.
    fn retain(&mut self, keep: &[bool]) {
        let new_index = kept_index(keep);
        let mut k = 0;
        let live: Vec<bool> = self
            .pairs
            .iter()
            .map(|p| keep[p.i as usize] && keep[p.j as usize])
            .collect();
        self.pairs.retain(|_| {
            k += 1;
            live[k - 1]
        });
        retain_vec(&mut self.histories, &live);
        for p in &mut self.pairs {
            p.i = new_index[p.i as usize];
            p.j = new_index[p.j as usize];
        }
        if self.reference.len() == keep.len() {
            retain_vec(&mut self.reference, keep);
        } else {
            self.reference.clear();
        }
    }
}
