//! Neighbour search: a cell list builds a Verlet list of candidate pairs
//! within `r_i + r_j + skin`; it is rebuilt only when some particle has moved
//! more than half the skin since the last build. Cost grows linearly with
//! the number of particles; all buffers are reused, so once warmed up a
//! rebuild allocates nothing.
//!
//! The list is sorted by `(i, j)`, `i < j`. Contact histories live beside it,
//! in their own array (`histories[k]` is pair `k`'s), so that the force loop
//! reads 12 bytes for a candidate that does not touch; they are carried over
//! to the new list by a merge on `(i, j)`.

use crate::contact::ContactHistory;
use crate::particles::Vec3;

/// A candidate pair (its contact history is `NeighbourList::histories`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Pair {
    pub i: u32,
    pub j: u32,
    /// True while the surfaces overlap (history is live).
    pub touching: bool,
    /// True if the pair carries a bond that replaces the contact law
    /// (set by the world, see [`crate::bond::BondLaw::replaces_contact`]).
    pub bonded: bool,
}

/// The Verlet list and the cell grid that builds it.
#[derive(Debug, Clone, Default)]
pub struct NeighbourList {
    pub skin: f64,
    pub pairs: Vec<Pair>,
    /// Contact history of each pair, in the order of `pairs`.
    pub histories: Vec<ContactHistory>,
    /// Positions at the last build.
    pub reference: Vec<Vec3>,
    /// Number of builds so far.
    pub builds: u64,
    old_pairs: Vec<Pair>,
    old_histories: Vec<ContactHistory>,
    cell_start: Vec<u32>,
    cell_items: Vec<u32>,
    cell_of: Vec<u32>,
    partners: Vec<u32>,
}

impl NeighbourList {
    pub fn new(skin: f64) -> Self {
        Self {
            skin,
            ..Default::default()
        }
    }

    /// True if some particle has moved more than half the skin since the last build.
    pub fn needs_rebuild(&self, pos: &[Vec3]) -> bool {
        if self.reference.len() != pos.len() {
            return true;
        }
        let limit = 0.25 * self.skin * self.skin;
        pos.iter()
            .zip(&self.reference)
            .any(|(p, r)| (p - r).norm_squared() > limit)
    }

    /// Rebuild the list from `pos` and `radius`, carrying histories over.
    pub fn rebuild(&mut self, pos: &[Vec3], radius: &[f64]) {
        let n = pos.len();
        std::mem::swap(&mut self.pairs, &mut self.old_pairs);
        std::mem::swap(&mut self.histories, &mut self.old_histories);
        self.pairs.clear();
        self.histories.clear();
        self.reference.clear();
        self.reference.extend_from_slice(pos);
        self.builds += 1;
        if n == 0 {
            return;
        }
        let r_max = radius.iter().cloned().fold(0.0, f64::max);
        let cell = 2.0 * r_max + self.skin;
        let (mut lo, mut hi) = (pos[0], pos[0]);
        for p in pos {
            lo = lo.inf(p);
            hi = hi.sup(p);
        }
        let dims: [usize; 3] =
            std::array::from_fn(|k| (((hi[k] - lo[k]) / cell).floor() as usize + 1).min(1 << 20));
        let n_cells = dims[0] * dims[1] * dims[2];
        let index = |p: &Vec3| -> [usize; 3] {
            std::array::from_fn(|k| (((p[k] - lo[k]) / cell) as usize).min(dims[k] - 1))
        };
        let flat = |c: [usize; 3]| (c[2] * dims[1] + c[1]) * dims[0] + c[0];
        // Counting sort of particles into cells.
        self.cell_start.clear();
        self.cell_start.resize(n_cells + 1, 0);
        self.cell_of.clear();
        for p in pos {
            let c = flat(index(p)) as u32;
            self.cell_of.push(c);
            self.cell_start[c as usize + 1] += 1;
        }
        for c in 0..n_cells {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.cell_items.clear();
        self.cell_items.resize(n, 0);
        {
            // Fill using a running cursor per cell (reuse `partners` as scratch).
            self.partners.clear();
            self.partners.extend_from_slice(&self.cell_start[..n_cells]);
            for (i, &c) in self.cell_of.iter().enumerate() {
                let slot = &mut self.partners[c as usize];
                self.cell_items[*slot as usize] = i as u32;
                *slot += 1;
            }
        }
        // Pairs i < j within reach, i ascending, j ascending within i.
        for i in 0..n {
            let ci = index(&pos[i]);
            self.partners.clear();
            for dz in -1i64..=1 {
                for dy in -1i64..=1 {
                    for dx in -1i64..=1 {
                        let c = [ci[0] as i64 + dx, ci[1] as i64 + dy, ci[2] as i64 + dz];
                        if (0..3).any(|k| c[k] < 0 || c[k] >= dims[k] as i64) {
                            continue;
                        }
                        let f = flat([c[0] as usize, c[1] as usize, c[2] as usize]);
                        for &j in &self.cell_items
                            [self.cell_start[f] as usize..self.cell_start[f + 1] as usize]
                        {
                            let j_us = j as usize;
                            if j_us <= i {
                                continue;
                            }
                            let reach = radius[i] + radius[j_us] + self.skin;
                            if (pos[j_us] - pos[i]).norm_squared() < reach * reach {
                                self.partners.push(j);
                            }
                        }
                    }
                }
            }
            self.partners.sort_unstable();
            for &j in &self.partners {
                self.pairs.push(Pair {
                    i: i as u32,
                    j,
                    ..Default::default()
                });
            }
        }
        // Carry histories: both lists are sorted by (i, j).
        self.histories
            .resize(self.pairs.len(), ContactHistory::default());
        let mut k = 0;
        for (p, h) in self.pairs.iter_mut().zip(self.histories.iter_mut()) {
            while k < self.old_pairs.len()
                && (self.old_pairs[k].i, self.old_pairs[k].j) < (p.i, p.j)
            {
                k += 1;
            }
            if k < self.old_pairs.len() && (self.old_pairs[k].i, self.old_pairs[k].j) == (p.i, p.j)
            {
                p.touching = self.old_pairs[k].touching;
                *h = self.old_histories[k];
            }
        }
    }

    /// Remap particle indices after a permutation (`new_of_old[k]` is the
    /// new index of old particle `k`) and re-sort, keeping histories. The
    /// next step rebuilds the list.
    pub fn permute(&mut self, new_of_old: &[usize]) {
        for (p, h) in self.pairs.iter_mut().zip(self.histories.iter_mut()) {
            let (a, b) = (
                new_of_old[p.i as usize] as u32,
                new_of_old[p.j as usize] as u32,
            );
            if a < b {
                p.i = a;
                p.j = b;
            } else {
                // Swap roles: the history is stated for i, so flip it.
                p.i = b;
                p.j = a;
                h.tangential = -h.tangential;
                h.rolling = -h.rolling;
                h.normal = -h.normal;
            }
        }
        // Sort pairs and histories together (keys are unique: deterministic).
        let mut both: Vec<(Pair, ContactHistory)> =
            self.pairs.drain(..).zip(self.histories.drain(..)).collect();
        both.sort_unstable_by_key(|(p, _)| (p.i, p.j));
        (self.pairs, self.histories) = both.into_iter().unzip();
        self.reference.clear(); // forces a rebuild
    }
}
