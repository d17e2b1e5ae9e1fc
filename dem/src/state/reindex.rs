//! One re-indexing protocol for every per-particle store: particles,
//! contact pairs, wall contacts, bonds. Sorting and removing particles are
//! a loop over the stores ([`crate::step::World`]); a new store implements
//! this trait and cannot be forgotten by either.

/// A re-ordering of the particles: place `k` of the new order holds old
/// particle `old_of_new[k]`, and old particle `k` goes to `new_of_old[k]`.
#[derive(Debug, Clone)]
pub struct Permutation {
    pub old_of_new: Vec<usize>,
    pub new_of_old: Vec<usize>,
}

impl Permutation {
    /// From the new order (`old_of_new`).
    pub fn from_order(old_of_new: Vec<usize>) -> Self {
        let mut new_of_old = vec![0usize; old_of_new.len()];
        for (new, &old) in old_of_new.iter().enumerate() {
            new_of_old[old] = new;
        }
        Self {
            old_of_new,
            new_of_old,
        }
    }
}

/// The new index of every kept particle (`u32::MAX` for a removed one).
pub fn kept_index(keep: &[bool]) -> Vec<u32> {
    let mut k = 0u32;
    keep.iter()
        .map(|&kept| {
            if kept {
                k += 1;
                k - 1
            } else {
                u32::MAX
            }
        })
        .collect()
}

/// A store indexed by particle.
pub trait Reindex {
    /// Follow a re-ordering of the particles.
    fn permute(&mut self, p: &Permutation);
    /// Keep only what belongs to particles with `keep[i]` (in their order).
    fn retain(&mut self, keep: &[bool]);
}

/// Re-order a per-particle array.
pub(crate) fn permute_vec<T: Clone>(v: &mut Vec<T>, p: &Permutation) {
    let old = std::mem::take(v);
    v.extend(p.old_of_new.iter().map(|&k| old[k].clone()));
}

/// Keep the entries of a per-particle array with `keep[i]`.
pub(crate) fn retain_vec<T>(v: &mut Vec<T>, keep: &[bool]) {
    let mut i = 0;
    v.retain(|_| {
        i += 1;
        keep[i - 1]
    });
}
