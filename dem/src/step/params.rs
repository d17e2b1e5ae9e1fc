//! How a step runs, chosen by the caller: the time step, gravity, damping,
//! the curve-sort interval, orientation tracking and the parallelism.

use crate::math::Vec3;
use std::num::NonZeroUsize;

/// Standard gravity, pointing down the z axis (m/s^2).
pub const STANDARD_GRAVITY: Vec3 = Vec3::new(0.0, 0.0, -9.81);

/// Default of the particle count from which [`Par::auto`] takes the
/// parallel passes: on the development machine (docs/performance.md) two
/// threads lose against one at 1e3 particles and gain at 1e4.
pub const DEFAULT_PARALLEL_MIN_PARTICLES: usize = 5_000;

/// Where the step's passes run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Par {
    /// On the calling thread, each result added to its particles at once.
    Seq,
    /// On the current rayon pool (chosen for this many threads): per-item
    /// outputs, then a deterministic gather. Bit-identical to `Seq`.
    Rayon(NonZeroUsize),
}

impl Par {
    /// `Seq` on a one-thread pool or below `min_parallel` particles (threads
    /// cost more than they bring there), else `Rayon` on the current pool.
    /// Call it where the step will run (inside the pool's `install`).
    pub fn auto(n_particles: usize, min_parallel: usize) -> Self {
        let threads = rayon::current_num_threads();
        match NonZeroUsize::new(threads) {
            Some(t) if threads > 1 && n_particles >= min_parallel => Par::Rayon(t),
            _ => Par::Seq,
        }
    }
}

/// The settings of a time step that are not state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepParams {
    /// Time step (s).
    pub dt: f64,
    /// Gravity (m/s^2).
    pub gravity: Vec3,
    /// Cundall's local (non-viscous) damping factor alpha (-), 0 = off:
    /// each acceleration component is scaled by
    /// `1 - alpha sign(a (v + a dt/2))`, for rotations alike.
    pub local_damping: f64,
    /// Re-sort the particles along a space-filling curve every this many
    /// steps (and at step 0); 0 = never.
    pub sort_every: u64,
    /// Integrate orientations (off: they stay as they are; no force law
    /// reads them).
    pub track_orientation: bool,
    pub par: Par,
}

impl StepParams {
    /// Time step `dt`, standard gravity, no damping, no sorting, no
    /// orientations, on the calling thread.
    pub fn new(dt: f64) -> Self {
        Self {
            dt,
            gravity: STANDARD_GRAVITY,
            local_damping: 0.0,
            sort_every: 0,
            track_orientation: false,
            par: Par::Seq,
        }
    }
}
