//! One shape for work done in slices, after argmin's `Solver::next_iter`: a
//! [`Job`] is a resumable computation that the caller [`Job::step`]s with
//! what it reads (its `Input`, e.g. the model and the controller; argmin's
//! "problem") until a [`Budget`] of wall time runs out, and that says where it
//! stands ([`Progress`]). The caller owns the clock: the core never reads one
//! itself, it only asks the budget whether the caller's deadline has passed.
//! A job's result never depends on how its work was sliced.
//!
//! Implemented by the basin scan and the least-squares fit
//! (`synthesis`), the fixed-point search (`gait`), the PF budget scan
//! (`control`) and a PoWER run, an iteration at a time (`learn`); the app's
//! jobs (the cycle, the attractor, the overlay, the bifurcation diagram, the
//! fit and learning runs) build on them with the same trait.

/// How long a [`Job::step`] may run: until a caller's millisecond clock
/// passes a deadline, or without limit. A step always does at least one unit
/// of work (a stride, a sample, an episode), so every job moves on.
#[derive(Clone, Copy)]
pub struct Budget {
    clock: Option<fn() -> f64>,
    deadline_ms: f64,
}

impl std::fmt::Debug for Budget {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.clock {
            None => f.write_str("Budget::UNLIMITED"),
            Some(_) => write!(f, "Budget {{ deadline_ms: {} }}", self.deadline_ms),
        }
    }
}

impl Budget {
    /// No limit: a job runs to its end in one step.
    pub const UNLIMITED: Self = Self {
        clock: None,
        deadline_ms: f64::INFINITY,
    };

    /// Until `clock` (ms) reads `deadline_ms`.
    pub fn until(clock: fn() -> f64, deadline_ms: f64) -> Self {
        Self {
            clock: Some(clock),
            deadline_ms,
        }
    }

    /// `ms` milliseconds from now on `clock`.
    pub fn from_now(clock: fn() -> f64, ms: f64) -> Self {
        Self::until(clock, clock() + ms)
    }

    /// The earlier of this budget and `ms` milliseconds from now on its clock.
    pub fn capped(&self, ms: f64) -> Self {
        match self.clock {
            None => *self,
            Some(clock) => Self::until(clock, self.deadline_ms.min(clock() + ms)),
        }
    }

    /// True while there is time left for another unit of work.
    pub fn has_time(&self) -> bool {
        self.clock.is_none_or(|now| now() < self.deadline_ms)
    }

    /// Milliseconds left (infinite without a clock, 0 once past).
    pub fn left_ms(&self) -> f64 {
        self.clock
            .map_or(f64::INFINITY, |now| (self.deadline_ms - now()).max(0.0))
    }
}

/// Where a job stands after a step.
#[derive(Clone, Debug, PartialEq)]
pub enum Progress<T> {
    /// More to do; step again.
    Working,
    /// Finished, with its result.
    Done(T),
}

impl<T> Progress<T> {
    /// The result, if done.
    pub fn done(self) -> Option<T> {
        match self {
            Self::Working => None,
            Self::Done(t) => Some(t),
        }
    }

    /// True while there is more to do.
    pub fn is_working(&self) -> bool {
        matches!(self, Self::Working)
    }
}

/// Runs `unit` (one unit of work: a stride, a sample, an episode; `Some`
/// with the result once the job is done) until done or `budget` runs out,
/// at least once: the body of most [`Job::step`]s.
pub fn step_units<T>(budget: &Budget, mut unit: impl FnMut() -> Option<T>) -> Progress<T> {
    loop {
        if let Some(done) = unit() {
            return Progress::Done(done);
        }
        if !budget.has_time() {
            return Progress::Working;
        }
    }
}

/// A computation run in slices.
pub trait Job {
    /// What each step reads but the job does not own (argmin's "problem"):
    /// the same value every step.
    type Input<'a>;
    /// The result.
    type Output;

    /// Works until `budget` runs out (at least one unit of work), then says
    /// where the job stands.
    fn step(&mut self, input: Self::Input<'_>, budget: &Budget) -> Progress<Self::Output>;

    /// Steps without limit until done.
    fn run(&mut self, input: Self::Input<'_>) -> Self::Output
    where
        for<'a> Self::Input<'a>: Copy,
    {
        loop {
            if let Progress::Done(out) = self.step(input, &Budget::UNLIMITED) {
                return out;
            }
        }
    }
}
