//! Deterministic gather of per-pair results into per-particle sums.
//!
//! Forces are first computed per pair (in parallel, each pair on its own),
//! then each particle sums its pairs' contributions in a fixed order: its
//! pairs in the order of the (sorted) pair list, which is ascending partner
//! index. The sum is therefore the same for any number of threads, and the
//! same whichever non-touching pairs the Verlet list holds.

use crate::law::PairOutput;
use crate::math::Vec3;
use rayon::prelude::*;

/// Compressed per-particle lists of pair indices. An entry is
/// `pair << 1 | role`, role 0 when the particle is the pair's `i`.
#[derive(Debug, Clone, Default)]
pub struct Adjacency {
    offsets: Vec<u32>,
    entries: Vec<u32>,
    cursor: Vec<u32>,
}

impl Adjacency {
    /// Build from the pairs' `(i, j)`, in list order.
    pub fn build(&mut self, n_particles: usize, pairs: impl Iterator<Item = (u32, u32)> + Clone) {
        self.offsets.clear();
        self.offsets.resize(n_particles + 1, 0);
        let mut count = 0usize;
        for (i, j) in pairs.clone() {
            self.offsets[i as usize + 1] += 1;
            self.offsets[j as usize + 1] += 1;
            count += 1;
        }
        for p in 0..n_particles {
            self.offsets[p + 1] += self.offsets[p];
        }
        self.entries.clear();
        self.entries.resize(2 * count, 0);
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.offsets[..n_particles]);
        for (k, (i, j)) in pairs.enumerate() {
            let ci = &mut self.cursor[i as usize];
            self.entries[*ci as usize] = (k as u32) << 1;
            *ci += 1;
            let cj = &mut self.cursor[j as usize];
            self.entries[*cj as usize] = ((k as u32) << 1) | 1;
            *cj += 1;
        }
    }

    /// Add the pairs' contributions to `force` and `torque`.
    pub fn gather(&self, outputs: &[PairOutput], force: &mut [Vec3], torque: &mut [Vec3]) {
        force
            .par_iter_mut()
            .zip(torque.par_iter_mut())
            .enumerate()
            .with_min_len(256)
            .for_each(|(p, (f, t))| {
                let (lo, hi) = (self.offsets[p] as usize, self.offsets[p + 1] as usize);
                for &e in &self.entries[lo..hi] {
                    let o = &outputs[(e >> 1) as usize];
                    if !o.active {
                        continue;
                    }
                    if e & 1 == 0 {
                        *f += o.force_i;
                        *t += o.torque_i;
                    } else {
                        *f -= o.force_i;
                        *t += o.torque_j;
                    }
                }
            });
    }
}
