//! The simulation driver: one walker on one model, stepped one stride at a time
//! by the core, with the sampled trajectory kept for playback and plots.
//!
//! The driver holds no physics of its own: strides come from
//! [`crate::sim::step`], pushes from [`crate::sim::apply_disturbance`], foot
//! positions from [`crate::model::kinematics::positions`].

use std::collections::VecDeque;

use super::stride::{SAMPLE_DT, Stride};
use crate::control::Policy;
use crate::model::kinematics::{self, SWING_FOOT};
use crate::model::{State, Swm, SwmParams};
use crate::sim::{self, Controller, Passive};
/// Strides kept for the phase plot.
pub const PHASE_HISTORY: usize = 6;
/// Footprints kept for drawing.
pub const MAX_FOOTPRINTS: usize = 64;

/// The walker and its playback position.
#[derive(Debug)]
pub struct WalkerSim {
    model: Swm,
    policy: Option<Policy>,
    start: State,
    /// Start state of the next stride to simulate.
    next: State,
    push: Option<f64>,
    stride: Option<Stride>,
    /// Playback time inside the current stride, s.
    clock: f64,
    /// Simulated time at the start of the current stride, s.
    stride_start_time: f64,
    steps: usize,
    footprints: VecDeque<f64>,
    phase: VecDeque<Vec<[f64; 2]>>,
    error: Option<String>,
}

impl WalkerSim {
    /// A walker on `model` starting from `start`, passive until a policy is set.
    pub fn new(model: Swm, start: State) -> Self {
        let mut sim = Self {
            model,
            policy: None,
            start,
            next: start,
            push: None,
            stride: None,
            clock: 0.0,
            stride_start_time: 0.0,
            steps: 0,
            footprints: VecDeque::new(),
            phase: VecDeque::new(),
            error: None,
        };
        sim.reset();
        sim
    }

    /// Back to the start state, step 0, time 0, first stride simulated.
    pub fn reset(&mut self) {
        self.next = self.start;
        self.push = None;
        self.stride = None;
        self.clock = 0.0;
        self.stride_start_time = 0.0;
        self.steps = 0;
        self.footprints.clear();
        self.footprints.push_back(0.0);
        self.phase.clear();
        self.error = None;
        self.simulate_next(0.0);
    }

    /// Replaces the model (validated by the core); applies from the next stride.
    pub fn set_params(&mut self, params: SwmParams) -> Result<(), String> {
        let model = Swm::new(params).map_err(|e| e.to_string())?;
        self.model = model;
        Ok(())
    }

    /// The start state the walker resets to.
    pub fn start(&self) -> State {
        self.start
    }

    /// The model's parameters.
    pub fn params(&self) -> &SwmParams {
        self.model.params()
    }

    /// The model.
    pub fn model(&self) -> &Swm {
        &self.model
    }

    /// Sets (or clears) the controller; applies from the next stride.
    pub fn set_policy(&mut self, policy: Option<Policy>) {
        self.policy = policy;
    }

    /// The controller in use, `None` for the passive walker.
    pub fn policy(&self) -> Option<&Policy> {
        self.policy.as_ref()
    }

    /// Disturbs the next stride's start: θ̇ ← θ̇(1 − mag).
    pub fn push(&mut self, mag: f64) {
        if mag.is_finite() {
            self.push = Some(mag);
        }
    }

    /// True when a push waits for the next stride.
    pub fn push_pending(&self) -> bool {
        self.push.is_some()
    }

    /// Advances the playback clock by `dt` seconds of simulated time. Simulates
    /// at most one new stride per call, so a frame's work stays one stride.
    pub fn advance(&mut self, dt: f64) {
        if !(dt.is_finite() && dt > 0.0) || self.is_fallen() || self.error.is_some() {
            return;
        }
        self.clock += dt;
        let (duration, falls) = self
            .stride
            .as_ref()
            .map_or((0.0, false), |s| (s.duration, s.fall.is_some()));
        if falls {
            // Play the fall to its end and stay there.
            self.clock = self.clock.min(duration);
        } else if self.clock >= duration {
            let carry = (self.clock - duration).min(SAMPLE_DT);
            self.finish_stride();
            self.simulate_next(carry);
        }
    }

    /// Skips the rest of the current stride and shows the start of the next.
    pub fn one_stride(&mut self) {
        if self.error.is_some() {
            return;
        }
        if let Some(s) = &self.stride
            && s.fall.is_some()
        {
            self.clock = s.duration;
            return;
        }
        self.finish_stride();
        self.simulate_next(0.0);
    }

    fn finish_stride(&mut self) {
        let Some(stride) = &self.stride else {
            return;
        };
        if stride.fall.is_some() {
            self.clock = stride.duration;
            return;
        }
        self.stride_start_time += stride.duration;
        self.steps += 1;
        let end = stride.samples.last().map_or(self.next, |s| s.state);
        let ahead = kinematics::positions(self.model.params(), end.theta, end.phi)[SWING_FOOT][0];
        let x = stride.stance_x + ahead;
        self.footprints.push_back(x);
        while self.footprints.len() > MAX_FOOTPRINTS {
            self.footprints.pop_front();
        }
    }

    fn simulate_next(&mut self, clock: f64) {
        let mut start = self.next;
        if let Some(mag) = self.push.take() {
            start = sim::apply_disturbance(start, mag);
        }
        let controller: &dyn Controller = match &self.policy {
            Some(p) => p,
            None => &Passive,
        };
        let stance_x = self.footprints.back().copied().unwrap_or(0.0);
        let (stride, next) = match Stride::simulate(&self.model, controller, start, stance_x) {
            Ok(s) => s,
            Err(e) => {
                self.error = Some(e.to_string());
                return;
            }
        };
        if let Some(next) = next {
            self.next = next;
        }
        self.phase.push_back(
            stride
                .samples
                .iter()
                .map(|s| [s.state.theta, s.state.phi])
                .collect(),
        );
        while self.phase.len() > PHASE_HISTORY {
            self.phase.pop_front();
        }
        self.clock = clock.min(stride.duration);
        self.stride = Some(stride);
    }

    /// The current stride, if one could be simulated.
    pub fn stride(&self) -> Option<&Stride> {
        self.stride.as_ref()
    }

    /// Playback time inside the current stride, s.
    pub fn clock(&self) -> f64 {
        self.clock
    }

    /// The state shown now: linear interpolation between samples.
    pub fn current_state(&self) -> State {
        let Some(stride) = &self.stride else {
            return self.next;
        };
        let s = &stride.samples;
        let i = s.partition_point(|p| p.t <= self.clock);
        match (i.checked_sub(1).and_then(|k| s.get(k)), s.get(i)) {
            (Some(a), Some(b)) if b.t > a.t => {
                let f = ((self.clock - a.t) / (b.t - a.t)).clamp(0.0, 1.0);
                let lerp = |x: f64, y: f64| x + (y - x) * f;
                State {
                    theta: lerp(a.state.theta, b.state.theta),
                    phi: lerp(a.state.phi, b.state.phi),
                    theta_dot: lerp(a.state.theta_dot, b.state.theta_dot),
                    phi_dot: lerp(a.state.phi_dot, b.state.phi_dot),
                }
            }
            (Some(a), _) => a.state,
            (None, Some(b)) => b.state,
            (None, None) => self.next,
        }
    }

    /// Stance-foot position along the slope now, m.
    pub fn stance_x(&self) -> f64 {
        self.stride.as_ref().map_or(0.0, |s| s.stance_x)
    }

    /// Completed strides.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Simulated time, s.
    pub fn time(&self) -> f64 {
        self.stride_start_time + self.clock
    }

    /// The fall reason once the fall has been played to its end.
    pub fn fallen(&self) -> Option<&'static str> {
        let stride = self.stride.as_ref()?;
        if self.clock >= stride.duration {
            stride.fall
        } else {
            None
        }
    }

    /// True once the walker has fallen (and the fall has been played).
    pub fn is_fallen(&self) -> bool {
        self.fallen().is_some()
    }

    /// A simulation error (invalid input), if any.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Stance-foot positions along the slope, m, oldest first.
    pub fn footprints(&self) -> impl Iterator<Item = f64> + '_ {
        self.footprints.iter().copied()
    }

    /// (θ, φ) of the last strides, oldest first.
    pub fn phase_history(&self) -> impl Iterator<Item = &[[f64; 2]]> + '_ {
        self.phase.iter().map(Vec::as_slice)
    }
}
