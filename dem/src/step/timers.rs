//! Per-stage wall times of the step, compiled in with the cargo feature
//! `stage-timers` (otherwise every call is empty and the step reads no clock).

/// The stages of a step, as timed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    Neighbours,
    Contacts,
    Bonds,
    Walls,
    Integration,
}

/// Accumulated wall time per stage (s); zero without `stage-timers`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageTimes {
    pub neighbours: f64,
    pub contacts: f64,
    pub bonds: f64,
    pub walls: f64,
    pub integration: f64,
}

/// A running stage clock.
#[derive(Debug, Clone, Copy)]
pub struct Clock {
    #[cfg(feature = "stage-timers")]
    start: std::time::Instant,
}

impl Clock {
    #[inline(always)]
    pub fn start() -> Self {
        Self {
            #[cfg(feature = "stage-timers")]
            start: std::time::Instant::now(),
        }
    }
}

impl StageTimes {
    /// Add the time since `clock` started to `stage`, and restart it.
    #[inline(always)]
    pub fn lap(&mut self, _stage: Stage, _clock: &mut Clock) {
        #[cfg(feature = "stage-timers")]
        {
            let now = std::time::Instant::now();
            let s = (now - _clock.start).as_secs_f64();
            _clock.start = now;
            *match _stage {
                Stage::Neighbours => &mut self.neighbours,
                Stage::Contacts => &mut self.contacts,
                Stage::Bonds => &mut self.bonds,
                Stage::Walls => &mut self.walls,
                Stage::Integration => &mut self.integration,
            } += s;
        }
    }
}
