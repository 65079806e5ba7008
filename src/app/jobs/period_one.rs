//! The period-one fixed point of the walker's model under its controller, a
//! stride at a time ([`PeriodOneSearch`]) so that a frame of the page can
//! stop at its budget. Passive: the long-period gait by continuation
//! ([`passive_gait`], docs/conventions.md "Which gait"). With a policy (or virtual
//! gravity): Newton
//! ([`FixedPointSearch`]) from the state after walking 10 steps from x0, as
//! the thesis does, at the thesis tolerances (as the walker on screen), and
//! again at tight ones where that fails (a PF on flat ground jitters by
//! ~10⁻³ rad per stride at the thesis', too rough for Newton; see `lcl bench`).

use super::control::{Control, ControlRef};
use crate::gait::{FixedPoint, FixedPointSearch, passive_gait};
use crate::integrate::Tolerances;
use crate::job::{Budget, Job, Progress, step_units};
use crate::model::{State, Swm};
use crate::sim::{self, StepOptions};

/// Steps walked from x0 under a policy before Newton starts.
const SETTLE_STEPS: usize = 10;

/// Where the search is.
#[derive(Clone, Debug)]
enum Phase {
    /// The passive gait, found in one go (continuation is cheap).
    Passive,
    /// Walking from x0; `last` is the start state after the last heel strike.
    Settle { walked: usize, last: Option<State> },
    /// Newton from `guess` with `options`.
    Newton {
        search: Box<FixedPointSearch>,
        options: StepOptions,
        guess: State,
    },
}

/// The period-one gait of one model and policy, searched a stride at a time.
#[derive(Clone, Debug)]
pub struct PeriodOneSearch {
    model: Swm,
    control: Control,
    retry_tight: bool,
    phase: Phase,
}

impl PeriodOneSearch {
    /// A search for `model` under `control`; under a controller,
    /// `retry_tight` retries at tight tolerances when Newton fails.
    pub fn new<'a>(model: &Swm, control: impl Into<ControlRef<'a>>, retry_tight: bool) -> Self {
        let control = control.into();
        Self {
            model: *model,
            control: control.to_owned(),
            retry_tight,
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
        let policy = self.control.as_ref().controller();
        match &mut self.phase {
            Phase::Passive => None,
            Phase::Settle { walked, last } => {
                let from = last.unwrap_or(State::THESIS_X0);
                let w = match sim::walk(&self.model, policy, from, 1, 0.0, &thesis) {
                    Ok(w) => w,
                    Err(e) => return Some(Err(e.to_string())),
                };
                *walked += 1;
                let fell = w.fall.is_some();
                *last = w.final_state().or(*last);
                if fell || *walked == SETTLE_STEPS {
                    let guess = last.unwrap_or(State::THESIS_X0);
                    self.phase = Phase::Newton {
                        search: Box::new(FixedPointSearch::new(&self.model, guess, &thesis)),
                        options: thesis,
                        guess,
                    };
                }
                None
            }
            Phase::Newton {
                search,
                options,
                guess,
            } => match search.next_stride(&self.model, policy, options)? {
                Ok(fp) => Some(Ok((fp, *options))),
                Err(e) if !self.retry_tight || options.tolerances == Tolerances::TIGHT => {
                    Some(Err(e.to_string()))
                }
                Err(_) => {
                    let tight = StepOptions::with_tolerances(Tolerances::TIGHT);
                    **search = FixedPointSearch::new(&self.model, *guess, &tight);
                    *options = tight;
                    None
                }
            },
        }
    }
}

/// The period-one fixed point of `model` under `policy` (or any
/// [`ControlRef`]) and the step options
/// it was found with, in one go (see the module doc).
pub fn period_one<'a>(
    model: &Swm,
    policy: impl Into<ControlRef<'a>>,
    retry_tight: bool,
) -> Result<(FixedPoint, StepOptions), String> {
    PeriodOneSearch::new(model, policy, retry_tight).run(())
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
