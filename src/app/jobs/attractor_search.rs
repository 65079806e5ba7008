//! The walk that finds an attractor, a stride at a time
//! ([`AttractorSearch`]): rounds of [`BIFURCATION_TRANSIENT`] +
//! [`BIFURCATION_RECORDED`] strides until the recorded θ show a period, the
//! walker falls, or [`MAX_TRANSIENT`] strides came before the record.

use super::attractor::{Attractor, MAX_TRANSIENT, PERIOD_TOLERANCE, period_of};
use super::control::{Control, ControlRef};
use super::gait_job::{BIFURCATION_RECORDED, BIFURCATION_TRANSIENT};
use super::period_one::period_one;
use crate::integrate::Tolerances;
use crate::job::{Budget, Job, Progress, step_units};
use crate::model::{State, Swm};
use crate::sim::{self, Controller, StepOptions};

/// Relative θ̇ change of the passive start, as the bifurcation diagram.
const START_PERTURBATION: f64 = 1e-3;

/// One walk of rounds from a start, at one set of tolerances.
#[derive(Clone, Debug)]
struct SettleWalk {
    options: StepOptions,
    start: State,
    from: State,
    walked: usize,
    /// θ after each heel strike of the current round.
    round: Vec<f64>,
}

impl SettleWalk {
    fn new(start: State, options: StepOptions) -> Self {
        Self {
            options,
            start,
            from: start,
            walked: 0,
            round: Vec::with_capacity(BIFURCATION_TRANSIENT + BIFURCATION_RECORDED),
        }
    }

    /// One stride: `None` while the walk goes on, then the attractor.
    fn next_stride<C: Controller + ?Sized>(
        &mut self,
        model: &Swm,
        controller: &C,
    ) -> Option<Result<Attractor, String>> {
        let w = match sim::walk(
            model,
            controller,
            sim::WalkSpec::new(self.from, 1),
            &self.options,
        ) {
            Ok(w) => w,
            Err(e) => return Some(Err(e.to_string())),
        };
        if let Some(hs) = w.steps.first() {
            self.round.push(hs.next.theta);
            self.from = hs.next;
        }
        let fall = w.fall.as_ref().map(|f| f.reason.as_str());
        if fall.is_none() && self.round.len() < BIFURCATION_TRANSIENT + BIFURCATION_RECORDED {
            return None;
        }
        self.walked += self.round.len();
        let tail = self.round.len().saturating_sub(BIFURCATION_RECORDED);
        let thetas = self.round[tail..].to_vec();
        let transient = self.walked - thetas.len();
        let period = fall
            .is_none()
            .then(|| period_of(&thetas, PERIOD_TOLERANCE))
            .flatten();
        let settled = period.is_some() || fall.is_some();
        if !settled && transient < MAX_TRANSIENT && !self.round.is_empty() {
            self.round.clear();
            return None;
        }
        Some(Ok(Attractor {
            thetas,
            period,
            fall,
            transient,
            start: self.start,
            tight: self.options.tolerances == Tolerances::TIGHT,
        }))
    }
}

/// Where the walker settles at one model and policy, walked a stride at a
/// time (see [`Attractor::compute_with`] for the rules).
#[derive(Clone, Debug)]
pub struct AttractorSearch {
    model: Swm,
    control: Control,
    allow_tight: bool,
    walk: Option<SettleWalk>,
}

impl AttractorSearch {
    /// A search at `model` under `control`.
    pub fn new<'a>(model: &Swm, control: impl Into<ControlRef<'a>>, allow_tight: bool) -> Self {
        Self {
            model: *model,
            control: control.into().to_owned(),
            allow_tight,
            walk: None,
        }
    }

    /// The controller walked under.
    pub fn control(&self) -> ControlRef<'_> {
        self.control.as_ref()
    }

    fn next_stride(&mut self) -> Option<Result<Attractor, String>> {
        let thesis = StepOptions::default();
        let control = self.control.as_ref();
        let walk = self.walk.get_or_insert_with(|| {
            let start = if control.is_passive() {
                match period_one(&self.model, ControlRef::Passive, false) {
                    Ok((fp, _)) => State {
                        theta_dot: fp.state.theta_dot * (1.0 - START_PERTURBATION),
                        ..fp.state
                    },
                    Err(_) => State::THESIS_X0,
                }
            } else {
                State::THESIS_X0
            };
            SettleWalk::new(start, thesis)
        });
        if control.is_passive() {
            return walk.next_stride(&self.model, control.controller());
        }
        let quick = walk.next_stride(&self.model, control.controller())?;
        let tight = walk.options.tolerances == Tolerances::TIGHT;
        match quick {
            Ok(a) if tight || a.period == Some(1) || a.fall.is_some() => Some(Ok(a)),
            Ok(_) if !self.allow_tight => Some(Err(
                "not settled at the thesis tolerances: the tight check is due".to_owned(),
            )),
            Ok(_) => {
                let options = StepOptions::with_tolerances(Tolerances::TIGHT);
                self.walk = Some(SettleWalk::new(State::THESIS_X0, options));
                None
            }
            Err(e) => Some(Err(e)),
        }
    }
}

impl Attractor {
    /// Walks `model` under `policy` and records its heel strikes, with the
    /// tight-tolerance check under a policy (see [`Self::compute_with`]).
    pub fn compute<'a>(model: &Swm, policy: impl Into<ControlRef<'a>>) -> Result<Self, String> {
        Self::compute_with(model, policy, true)
    }

    /// As [`Self::compute`]. Under a policy the thesis-tolerance walk is
    /// trusted when it settles to period one; otherwise a walk at tight
    /// tolerances decides (a PF's heel strikes can carry ~10⁻³ rad of
    /// integrator jitter at the thesis', which even looks periodic: period 4
    /// for the slope-modified PF). Without `allow_tight` that case is an error.
    pub fn compute_with<'a>(
        model: &Swm,
        policy: impl Into<ControlRef<'a>>,
        allow_tight: bool,
    ) -> Result<Self, String> {
        AttractorSearch::new(model, policy, allow_tight).run(())
    }
}

impl Job for AttractorSearch {
    type Input<'a> = ();
    /// The attractor, or why there is none.
    type Output = Result<Attractor, String>;

    /// Strides until `budget` runs out (at least one).
    fn step(&mut self, (): (), budget: &Budget) -> Progress<Self::Output> {
        step_units(budget, || self.next_stride())
    }
}
