//! The phase progress bar and the interrupt of a long run (`uct`, `silo`):
//! one bar per phase on stderr (none with `--quiet`), and SIGINT's flag,
//! which cuts the phase under way at its next step.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::cell::Cell;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

/// The bar of the phase under way and the interrupt.
pub struct PhaseProgress {
    bar: Option<ProgressBar>,
    quiet: bool,
    /// Width of the phase's name before the bar.
    name_width: usize,
    /// The phase under way (what an interrupted run reports).
    pub phase: String,
    interrupt: Arc<AtomicBool>,
    /// Set when a phase was cut short by [`Self::stop`].
    cut: Cell<bool>,
}

impl PhaseProgress {
    /// No bar with `quiet`; phase names right-aligned in `name_width`.
    pub fn new(quiet: bool, name_width: usize) -> Self {
        Self {
            bar: None,
            quiet,
            name_width,
            phase: String::new(),
            interrupt: Arc::new(AtomicBool::new(false)),
            cut: Cell::new(false),
        }
    }

    /// Cut the phase under way once `flag` is set.
    pub fn stop_on(&mut self, flag: Arc<AtomicBool>) {
        self.interrupt = flag;
    }

    /// A new phase of at most `budget` steps (the previous bar cleared).
    pub fn start(&mut self, name: &str, budget: u64) {
        self.finish();
        self.phase = name.to_string();
        if self.quiet {
            return;
        }
        let bar = ProgressBar::with_draw_target(Some(budget), ProgressDrawTarget::stderr());
        let template = format!(
            "{{prefix:>{}}} [{{elapsed_precise}}] {{bar:30}} {{pos}}/{{len}} steps (limit) {{msg}}",
            self.name_width
        );
        bar.set_style(
            ProgressStyle::with_template(&template)
                .expect("template")
                .progress_chars("=> "),
        );
        bar.set_prefix(name.to_string());
        self.bar = Some(bar);
    }

    /// The phase has done `steps`; `status` after the bar.
    pub fn set(&self, steps: u64, status: &str) {
        if let Some(b) = &self.bar {
            b.set_position(steps);
            b.set_message(status.to_string());
        }
    }

    /// Clear the bar.
    pub fn finish(&mut self) {
        if let Some(b) = self.bar.take() {
            b.finish_and_clear();
        }
    }

    /// True once the interrupt is set (and from then on the phase counts
    /// as cut).
    pub fn stop(&self) -> bool {
        let stop = self.interrupt.load(Ordering::Relaxed);
        if stop {
            self.cut.set(true);
        }
        stop
    }

    /// True if a phase ended early because of [`Self::stop`].
    pub fn was_cut(&self) -> bool {
        self.cut.get()
    }
}

impl Drop for PhaseProgress {
    fn drop(&mut self) {
        self.finish();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_interrupt_cuts_the_phase_and_a_quiet_run_has_no_bar() {
        let mut p = PhaseProgress::new(true, 10);
        let flag = Arc::new(AtomicBool::new(false));
        p.stop_on(Arc::clone(&flag));
        p.start("fill", 100);
        assert!(p.bar.is_none());
        assert_eq!(p.phase, "fill");
        assert!(!p.stop() && !p.was_cut());
        flag.store(true, Ordering::Relaxed);
        assert!(p.stop() && p.was_cut());
    }
}
