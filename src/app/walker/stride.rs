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
    /// Why the walker fell during this stride, if it did.
    pub fall: Option<&'static str>,
    /// Actuator work ∫τ·q̇ dt over the stride (eq. 18), J.
    pub work: f64,
    /// `energy_max`: the largest total energy E = V + T during the stride, J.
    pub energy_max: f64,
}

impl Stride {
    /// Simulates one stride from `start` with the stance foot at `stance_x`;
    /// also returns the next stride's start state after a heel strike.
    pub fn simulate(
        model: &Swm,
        controller: &dyn Controller,
        start: State,
        stance_x: f64,
    ) -> Result<(Self, Option<State>), SimError> {
        let options = StepOptions {
            sample_dt: Some(SAMPLE_DT),
            ..Default::default()
        };
        Ok(match sim::step(model, controller, start, &options)? {
            StepOutcome::HeelStrike(hs) => {
                let samples = hs.trajectory.unwrap_or_default();
                let stride = Self {
                    samples,
                    duration: hs.step_time,
                    stance_x,
                    fall: None,
                    work: hs.work,
                    energy_max: hs.energy_max,
                };
                (stride, Some(hs.next))
            }
            StepOutcome::Fall(f) => {
                let samples = f.trajectory.unwrap_or_default();
                let stride = Self {
                    samples,
                    duration: f.time,
                    stance_x,
                    fall: Some(f.reason.as_str()),
                    work: f.work,
                    energy_max: f.energy_max,
                };
                (stride, None)
            }
        })
    }
}
