//! How long a job that works a stride at a time may run in one call: until a
//! millisecond clock passes a deadline, or without limit (tests, the CLI).
//! At least one stride runs per call, so every job moves on.

/// A deadline on a millisecond clock, or none.
#[derive(Clone, Copy)]
pub struct WorkBudget {
    clock: Option<fn() -> f64>,
    deadline_ms: f64,
}

impl WorkBudget {
    /// No limit: a job runs to its end in one call.
    pub const UNLIMITED: Self = Self {
        clock: None,
        deadline_ms: f64::INFINITY,
    };

    /// `ms` milliseconds from now on `clock`.
    pub fn from_now(clock: fn() -> f64, ms: f64) -> Self {
        Self {
            clock: Some(clock),
            deadline_ms: clock() + ms,
        }
    }

    /// True while there is time left for another stride.
    pub fn has_time(&self) -> bool {
        self.clock.is_none_or(|now| now() < self.deadline_ms)
    }
}
