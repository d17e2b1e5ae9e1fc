//! The one accumulation pass that every interaction (contacts, bonds,
//! walls) goes through, on one thread or on the rayon pool.
//!
//! Each item (a candidate pair, a bond, a particle's wall contact) is
//! evaluated on its own by [`Interaction::eval`]. On [`Par::Seq`] each
//! result is added to its particles at once ([`Sums::add`]), in item order.
//! On [`Par::Rayon`] each item writes its own output slot, then
//! [`Sums::gather`] adds the slots in the same order: every particle's
//! contributions in item order (for pairs, the per-particle gather of
//! [`super::gather`], which visits a particle's pairs in list order). The
//! sums are therefore bit-identical for any number of threads.

use super::params::Par;
use rayon::prelude::*;

/// Smallest number of items per rayon task.
const MIN_ITEMS_PER_TASK: usize = 512;

/// The items of a pass: one or more arrays walked in step, serially or in
/// parallel.
pub trait Items: Sized {
    type Item: Send;
    type Seq: Iterator<Item = Self::Item>;
    type Par: IndexedParallelIterator<Item = Self::Item>;
    fn seq(self) -> Self::Seq;
    fn par(self) -> Self::Par;
}

impl<'a, A: Send> Items for &'a mut [A] {
    type Item = &'a mut A;
    type Seq = std::slice::IterMut<'a, A>;
    type Par = rayon::slice::IterMut<'a, A>;
    fn seq(self) -> Self::Seq {
        self.iter_mut()
    }
    fn par(self) -> Self::Par {
        self.par_iter_mut()
    }
}

impl<'a, A: Send, B: Send> Items for (&'a mut [A], &'a mut [B]) {
    type Item = (&'a mut A, &'a mut B);
    type Seq = std::iter::Zip<std::slice::IterMut<'a, A>, std::slice::IterMut<'a, B>>;
    type Par = rayon::iter::Zip<rayon::slice::IterMut<'a, A>, rayon::slice::IterMut<'a, B>>;
    fn seq(self) -> Self::Seq {
        self.0.iter_mut().zip(self.1.iter_mut())
    }
    fn par(self) -> Self::Par {
        self.0.par_iter_mut().zip(self.1.par_iter_mut())
    }
}

impl<'a, A: Send, B: Sync, C: Send> Items for (&'a mut [A], &'a [B], &'a mut [C]) {
    type Item = ((&'a mut A, &'a B), &'a mut C);
    type Seq = std::iter::Zip<
        std::iter::Zip<std::slice::IterMut<'a, A>, std::slice::Iter<'a, B>>,
        std::slice::IterMut<'a, C>,
    >;
    type Par = rayon::iter::Zip<
        rayon::iter::Zip<rayon::slice::IterMut<'a, A>, rayon::slice::Iter<'a, B>>,
        rayon::slice::IterMut<'a, C>,
    >;
    fn seq(self) -> Self::Seq {
        self.0.iter_mut().zip(self.1.iter()).zip(self.2.iter_mut())
    }
    fn par(self) -> Self::Par {
        self.0
            .par_iter_mut()
            .zip(self.1.par_iter())
            .zip(self.2.par_iter_mut())
    }
}

/// An output slot of the parallel pass.
pub trait Slot: Copy + Send + Sync {
    /// Mark the slot empty (the item added nothing this step).
    fn clear(&mut self);
}

/// One kind of interaction: evaluates one item.
pub trait Interaction<I>: Sync {
    /// Where the result goes (a pair's particles, a particle).
    type Target: Copy;
    type Output: Slot;
    /// The result of item `k`, `None` if it adds nothing this step.
    fn eval(&self, k: usize, item: I) -> Option<(Self::Target, Self::Output)>;
}

/// Where the results of a pass are summed.
pub trait Sums<T, O> {
    /// Add one result at once (serial pass, item order).
    fn add(&mut self, target: T, o: &O);
    /// Add every filled slot, in the order `add` would have seen them.
    fn gather(&mut self, slots: &[O]);
}

/// Evaluate every item of `items` under `law` and sum the results into
/// `sums`; `slots` (one per item) hold the outputs of a parallel pass.
#[inline]
pub fn accumulate<I, K, S>(par: Par, law: &K, items: I, slots: &mut [K::Output], sums: &mut S)
where
    I: Items,
    K: Interaction<I::Item>,
    S: Sums<K::Target, K::Output>,
{
    match par {
        Par::Seq => {
            for (k, item) in items.seq().enumerate() {
                if let Some((target, o)) = law.eval(k, item) {
                    sums.add(target, &o);
                }
            }
        }
        Par::Rayon(_) => {
            let items = items.par();
            assert!(slots.len() >= items.len(), "one output slot per item");
            items
                .zip(slots.par_iter_mut())
                .enumerate()
                .with_min_len(MIN_ITEMS_PER_TASK)
                .for_each(|(k, (item, slot))| match law.eval(k, item) {
                    Some((_, o)) => *slot = o,
                    // Most candidates do not touch: clear only the flag.
                    None => slot.clear(),
                });
            sums.gather(slots);
        }
    }
}
