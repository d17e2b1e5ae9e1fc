//! Where the threads of a run come from: one rayon pool per run (or per
//! sweep), chosen here for `uct`, the sweeps and the calibration.

use crate::error::CliError;
use rayon::prelude::*;

/// How the independent runs are spread over the cores.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Parallelism {
    /// One run after another (each run still uses the engine's own threads,
    /// `numerics.threads`).
    Serial,
    /// Runs in parallel on a rayon pool of this many threads (0: all cores).
    Threads(usize),
}

impl Parallelism {
    /// Threads of the pool the whole sweep runs in: the engine's own
    /// (`numerics.threads`, 0: all cores) for serial runs, else the runs'.
    pub fn pool_threads(self, engine_threads: usize) -> usize {
        match self {
            Parallelism::Serial => engine_threads,
            Parallelism::Threads(n) => n,
        }
    }
}

/// Run `f` inside a rayon pool of `threads` threads (0: all cores). The
/// time loop then runs on a worker of the pool, so that each parallel loop
/// of a step is a cheap fork-join rather than a hand-off from an outside
/// thread (which costs a wake-up per loop, 8 per step).
pub fn with_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    if rayon::current_thread_index().is_some()
        && (threads == 0 || threads == rayon::current_num_threads())
    {
        return f(); // already on a worker of a suitable pool
    }
    match rayon::ThreadPoolBuilder::new().num_threads(threads).build() {
        Ok(pool) => pool.install(f),
        Err(_) => f(),
    }
}

/// Map `f` over `jobs` serially or in parallel; results in job order.
pub fn map_jobs<T: Sync, R: Send>(
    jobs: &[T],
    serial: bool,
    f: impl Fn(&T) -> Result<R, CliError> + Sync + Send,
) -> Result<Vec<R>, CliError> {
    if serial {
        jobs.iter().map(f).collect()
    } else {
        jobs.par_iter().map(f).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn serial_sweeps_use_the_engine_threads_and_parallel_ones_their_own() {
        assert_eq!(Parallelism::Serial.pool_threads(3), 3);
        assert_eq!(Parallelism::Threads(2).pool_threads(3), 2);
        assert_eq!(Parallelism::Threads(0).pool_threads(3), 0);
    }

    #[test]
    fn with_threads_runs_on_a_pool_of_that_size() {
        assert_eq!(with_threads(2, rayon::current_num_threads), 2);
        // Nested with the same size: stays on the pool it is already on.
        let (outer, inner) = with_threads(2, || {
            let outer = rayon::current_thread_index().is_some();
            (outer, with_threads(2, rayon::current_num_threads))
        });
        assert!(outer);
        assert_eq!(inner, 2);
    }

    #[test]
    fn map_jobs_keeps_the_job_order_serially_and_in_parallel() {
        let jobs: Vec<u32> = (0..50).collect();
        for serial in [true, false] {
            let out = map_jobs(&jobs, serial, |&j| Ok(j * j)).unwrap();
            assert_eq!(out, jobs.iter().map(|j| j * j).collect::<Vec<_>>());
        }
        let err = map_jobs(&jobs, true, |&j| {
            if j == 7 {
                Err(CliError::new("job 7"))
            } else {
                Ok(j)
            }
        });
        assert!(err.is_err());
    }
}
