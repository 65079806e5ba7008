//! The period-one fixed point of the walker's model under its controller, a
//! stride at a time ([`PeriodOneSearch`]) so that a frame of the page can
//! stop at its budget. Passive: the long-period gait by continuation
//! ([`passive_gait`], docs/conventions.md "Which gait"). With a policy (or virtual
//! gravity): as `lcl reproduce` finds the cycle
//! ([`crate::benchmark::limit_cycle_from_x0`]), so that the page and the CLI
//! give the same verdict: walk 10 steps from x0 at the thesis tolerances (as
//! the walker on screen), then Newton ([`FixedPointSearch`]) at tight ones. At
//! the thesis' tolerances a PF on flat ground jitters by ~10⁻³ rad per stride,
//! too rough for Newton's finite differences: its eigenvalues there can read
//! |λ| ≈ 1 for a cycle whose |λ| is 0.51. The tight search is slow (tens of
//! ms), so it waits until the controller stopped changing.

use super::control::{Control, ControlRef};
use crate::benchmark::limit_cycle::tight_options;
use crate::gait::{FixedPoint, FixedPointSearch, passive_gait};
use crate::job::{Budget, Job, Progress, step_units};
use crate::model::{State, Swm};
use crate::sim::{self, StepOptions};

/// Steps walked from x0 under a policy before Newton starts.
const SETTLE_STEPS: usize = 10;
/// Why a search under a changing controller gives no cycle.
pub const UNSETTLED: &str = "the controller is changing: its cycle waits until it settles";

/// Where the search is.
#[derive(Clone, Debug)]
enum Phase {
    /// The passive gait, found in one go (continuation is cheap).
    Passive,
    /// Walking from x0; `last` is the start state after the last heel strike.
    Settle { walked: usize, last: Option<State> },
    /// Newton with `options` (the tight ones).
    Newton {
        search: Box<FixedPointSearch>,
        options: StepOptions,
    },
}

/// The period-one gait of one model and policy, searched a stride at a time.
#[derive(Clone, Debug)]
pub struct PeriodOneSearch {
    model: Swm,
    control: Control,
    settled: bool,
    phase: Phase,
}

impl PeriodOneSearch {
    /// A search for `model` under `control`. Under a controller it runs only
    /// when `settled` (the controller stopped changing); otherwise it ends at
    /// once without a result.
    pub fn new<'a>(model: &Swm, control: impl Into<ControlRef<'a>>, settled: bool) -> Self {
        let control = control.into();
        Self {
            model: *model,
            control: control.to_owned(),
            settled,
            phase: if control.is_passive() {
                Phase::Passive
            } else {
                Phase::Settle {
                    walked: 0,
                    last: None,
                }
            },
        }
    }

    /// The controller searched under.
    pub fn control(&self) -> ControlRef<'_> {
        self.control.as_ref()
    }

    /// The model searched on.
    pub fn model(&self) -> &Swm {
        &self.model
    }

    fn next_stride(&mut self) -> Option<Result<(FixedPoint, StepOptions), String>> {
        let thesis = StepOptions::default();
        if let Phase::Passive = self.phase {
            let fp = passive_gait(*self.model.params(), thesis).map_err(|e| e.to_string());
            return Some(fp.map(|fp| (fp, thesis)));
        }
        if !self.settled {
            return Some(Err(UNSETTLED.to_owned()));
        }
        let policy = self.control.as_ref().controller();
        match &mut self.phase {
            Phase::Passive => None,
            Phase::Settle { walked, last } => {
                let from = last.unwrap_or(State::THESIS_X0);
                let w = match sim::walk(&self.model, policy, sim::WalkSpec::new(from, 1), &thesis) {
                    Ok(w) => w,
                    Err(e) => return Some(Err(e.to_string())),
                };
                *walked += 1;
                let fell = w.fall.is_some();
                *last = w.final_state().or(*last);
                if fell || *walked == SETTLE_STEPS {
                    let guess = last.unwrap_or(State::THESIS_X0);
                    let tight = tight_options(&thesis);
                    self.phase = Phase::Newton {
                        search: Box::new(FixedPointSearch::new(&self.model, guess, &tight)),
                        options: tight,
                    };
                }
                None
            }
            Phase::Newton { search, options } => {
                let found = search.next_stride(&self.model, policy, options)?;
                Some(found.map(|fp| (fp, *options)).map_err(|e| e.to_string()))
            }
        }
    }
}

/// The period-one fixed point of `model` under `policy` (or any
/// [`ControlRef`]) and the step options
/// it was found with, in one go (see the module doc).
pub fn period_one<'a>(
    model: &Swm,
    policy: impl Into<ControlRef<'a>>,
    settled: bool,
) -> Result<(FixedPoint, StepOptions), String> {
    PeriodOneSearch::new(model, policy, settled).run(())
}

impl Job for PeriodOneSearch {
    type Input<'a> = ();
    /// The fixed point and the step options it was found with, or why there
    /// is none (Newton fails, or the walker falls).
    type Output = Result<(FixedPoint, StepOptions), String>;

    /// Strides until `budget` runs out (at least one).
    fn step(&mut self, (): (), budget: &Budget) -> Progress<Self::Output> {
        step_units(budget, || self.next_stride())
    }
}
