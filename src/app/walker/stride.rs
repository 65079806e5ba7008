//! One stride for playback: the core's step with its sampled trajectory,
//! which the core closes with the exact end state (heel strike or fall).

use crate::model::{State, Swm};
use crate::sim::{self, Controller, Sample, SimError, StepOptions, StepOutcome};

/// Sample interval of the drawn trajectory, s (one sample per 60 Hz frame at 1×).
pub const SAMPLE_DT: f64 = 1.0 / 60.0;

/// One simulated stride, ready to play back.
#[derive(Clone, Debug)]
pub struct Stride {
    /// Samples from the stride start; the last one is the end state.
    pub samples: Vec<Sample>,
    /// Stride duration (step time, or time to the fall), s.
    pub duration: f64,
    /// Stance-foot position along the slope during this stride, m.
    pub stance_x: f64,
    /// The slope γ it was simulated on, rad (a later change applies from the next stride).
    pub slope: f64,
    /// Why the walker fell during this stride, if it did.
    pub fall: Option<&'static str>,
    /// Actuator work ∫τ·q̇ dt over the stride (eq. 18), J.
    pub work: f64,
    /// `energy_max`: the largest total energy E = V + T during the stride, J.
    pub energy_max: f64,
    /// The pre-impact state (the core's `HeelStrike::end`), `None` for a fall.
    pub end: Option<State>,
    /// The next stride's start after impact and leg swap (`HeelStrike::next`).
    pub next: Option<State>,
}

impl Stride {
    /// Simulates one stride from `start` with the stance foot at `stance_x`.
    pub fn simulate(
        model: &Swm,
        controller: &dyn Controller,
        start: State,
        stance_x: f64,
    ) -> Result<Self, SimError> {
        let options = StepOptions {
            sample_dt: Some(SAMPLE_DT),
            ..Default::default()
        };
        let slope = model.params().slope;
        Ok(match sim::step(model, controller, start, &options)? {
            StepOutcome::HeelStrike(hs) => Self {
                samples: hs.trajectory.unwrap_or_default(),
                duration: hs.step_time,
                stance_x,
                slope,
                fall: None,
                work: hs.work,
                energy_max: hs.energy_max,
                end: Some(hs.end),
                next: Some(hs.next),
            },
            StepOutcome::Fall(f) => Self {
                samples: f.trajectory.unwrap_or_default(),
                duration: f.time,
                stance_x,
                slope,
                fall: Some(f.reason.as_str()),
                work: f.work,
                energy_max: f.energy_max,
                end: None,
                next: None,
            },
        })
    }

    /// The state at playback time `t` s: linear interpolation between samples
    /// (drawing only), `None` without samples.
    pub fn state_at(&self, t: f64) -> Option<State> {
        let s = &self.samples;
        let i = s.partition_point(|p| p.t <= t);
        match (i.checked_sub(1).and_then(|k| s.get(k)), s.get(i)) {
            (Some(a), Some(b)) if b.t > a.t => {
                let f = ((t - a.t) / (b.t - a.t)).clamp(0.0, 1.0);
                let lerp = |x: f64, y: f64| x + (y - x) * f;
                Some(State {
                    theta: lerp(a.state.theta, b.state.theta),
                    phi: lerp(a.state.phi, b.state.phi),
                    theta_dot: lerp(a.state.theta_dot, b.state.theta_dot),
                    phi_dot: lerp(a.state.phi_dot, b.state.phi_dot),
                })
            }
            (Some(a), _) => Some(a.state),
            (None, Some(b)) => Some(b.state),
            (None, None) => None,
        }
    }
}
