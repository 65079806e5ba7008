//! Earlier learning runs: a run that is replaced (by a new fit, a model
//! change, or going passive) or imported is kept here with its curve and best
//! policy, overlaid on the learning plot and exportable. Nothing the user
//! learned is dropped silently.

use crate::learn::CurveFile;
use crate::synthesis::policy_file::PolicyFile;

/// Most runs kept; the oldest goes first, and the panel says so.
pub const MAX_RUNS: usize = 12;

/// One earlier run.
#[derive(Clone, Debug)]
pub struct Run {
    /// Shown in the plot legend and the list.
    pub label: String,
    /// Its learning curve(s).
    pub curve: CurveFile,
    /// The best policy of its primary trial (absent for an imported curve).
    pub best: Option<PolicyFile>,
}

/// The kept runs, oldest first.
#[derive(Debug, Default)]
pub struct Runs {
    list: Vec<Run>,
    /// Runs dropped because the list was full.
    pub dropped: usize,
}

impl Runs {
    /// Keeps `run`, dropping the oldest if the list is full.
    pub fn push(&mut self, run: Run) {
        if self.list.len() == MAX_RUNS {
            self.list.remove(0);
            self.dropped += 1;
        }
        self.list.push(run);
    }

    /// The runs, oldest first.
    pub fn list(&self) -> &[Run] {
        &self.list
    }

    /// The run at `i`, if any.
    pub fn get(&self, i: usize) -> Option<&Run> {
        self.list.get(i)
    }

    /// Removes the run at `i` (the user asked).
    pub fn remove(&mut self, i: usize) {
        if i < self.list.len() {
            self.list.remove(i);
        }
    }
}

/// A short label: form, case, seeds and the final mean return.
pub fn label(curve: &CurveFile, origin: &str) -> String {
    let seeds = match curve.trials.as_slice() {
        [one] => format!("seed {}", one.seed),
        many => format!("{} trials", many.len()),
    };
    let last = curve.mean.last().copied().unwrap_or(0.0);
    format!(
        "{origin}{} {} {seeds}, {} it., J {last:.3}",
        curve.param.as_str(),
        curve.case,
        curve.mean.len().saturating_sub(1)
    )
}
