//! What the walker remembers for the teaching plots: the last strides' sampled
//! states with their heel strikes (pre-impact `end` and post-impact `next`,
//! both from the core's [`crate::sim::HeelStrike`]), the start states on the
//! Poincaré section φ = 2θ for the return map, and where pushes were applied.

use std::collections::VecDeque;

use crate::model::State;
use crate::sim::Sample;

/// Strides kept with their full samples (the current one included).
pub const HISTORY_STRIDES: usize = 8;
/// Section points (stride start states) kept for the return map.
pub const MAX_HEEL_STRIKES: usize = 64;
/// Strides kept as (θ, φ) for the phase plot.
pub const PHASE_HISTORY: usize = 6;

/// One stride as the core simulated it.
#[derive(Clone, Debug, PartialEq)]
pub struct StrideRecord {
    /// The sampled states, every [`super::SAMPLE_DT`] s from the stride start,
    /// closed by the exact end state (pre-impact, or where the fall was detected).
    pub samples: Vec<Sample>,
    /// The state just before the heel strike (the core's `HeelStrike::end`);
    /// `None` while the stride plays or when it ended in a fall.
    pub end: Option<State>,
    /// The next stride's start after impact B-18 and the leg swap (the core's
    /// `HeelStrike::next`); `None` while the stride plays or for a fall.
    pub next: Option<State>,
    /// True when a push θ̇ ← θ̇(1 − mag) changed this stride's start.
    pub pushed: bool,
    /// The stride's number since the last reset, 0 for the first.
    pub index: usize,
}

/// The strides, heel strikes and pushes since the last reset.
#[derive(Clone, Debug, Default)]
pub struct History {
    records: VecDeque<StrideRecord>,
    /// (θ, φ) of the last [`PHASE_HISTORY`] strides.
    phase: VecDeque<Vec<[f64; 2]>>,
    /// The current stride's (end, next), known to the core, shown once played.
    pending: Option<(State, State)>,
    heel_strikes: Vec<State>,
    /// Index of `heel_strikes[0]`.
    first_index: usize,
    last_push: Option<usize>,
}

impl History {
    /// Forgets everything (a reset).
    pub fn clear(&mut self) {
        *self = Self::default();
    }

    /// Records the start of stride `index` from `start` (after any push);
    /// `strike` is its (end, next) if it ends in a heel strike.
    pub fn begin(
        &mut self,
        index: usize,
        start: State,
        pushed: bool,
        samples: Vec<Sample>,
        strike: Option<(State, State)>,
    ) {
        if self.heel_strikes.is_empty() {
            self.first_index = index;
        }
        self.heel_strikes.push(start);
        if self.heel_strikes.len() > MAX_HEEL_STRIKES {
            self.heel_strikes.remove(0);
            self.first_index += 1;
        }
        if pushed {
            self.last_push = Some(index);
        }
        self.pending = strike;
        let phase = samples.iter().map(|s| [s.state.theta, s.state.phi]);
        self.phase.push_back(phase.collect());
        while self.phase.len() > PHASE_HISTORY {
            self.phase.pop_front();
        }
        self.records.push_back(StrideRecord {
            samples,
            end: None,
            next: None,
            pushed,
            index,
        });
        while self.records.len() > HISTORY_STRIDES {
            self.records.pop_front();
        }
    }

    /// The current stride has been played to its heel strike: its jump is shown.
    pub fn finish(&mut self) {
        if let (Some((end, next)), Some(r)) = (self.pending.take(), self.records.back_mut()) {
            r.end = Some(end);
            r.next = Some(next);
        }
    }

    /// The kept strides, oldest first, the current one last.
    pub fn records(&self) -> impl Iterator<Item = &StrideRecord> + '_ {
        self.records.iter()
    }

    /// (θ, φ) of the last strides, oldest first.
    pub fn phase(&self) -> impl Iterator<Item = &[[f64; 2]]> + '_ {
        self.phase.iter().map(Vec::as_slice)
    }

    /// The start states of the strides so far (the last [`MAX_HEEL_STRIKES`]).
    pub fn heel_strikes(&self) -> &[State] {
        &self.heel_strikes
    }

    /// The stride index of `heel_strikes()[0]`.
    pub fn first_index(&self) -> usize {
        self.first_index
    }

    /// The stride whose start the last push changed.
    pub fn last_push(&self) -> Option<usize> {
        self.last_push
    }
}
