//! The simulation driver: one walker on one model, stepped one stride at a time
//! by the core, with the sampled trajectory kept for playback and plots.
//!
//! The driver holds no physics of its own: strides come from
//! [`crate::sim::step`], pushes from [`crate::sim::apply_disturbance_to`], foot
//! positions from [`crate::model::kinematics::positions`]. The last strides
//! and heel strikes are kept in a [`History`] for the teaching plots. How it
//! steps is in `stepping.rs`.

use super::footprints::Footprints;
use super::history::{History, StrideRecord};
use super::stride::Stride;
use crate::app::jobs::{Control, ControlRef};
use crate::control::{Policy, VirtualGravity};
use crate::model::{State, Swm, SwmParams};
use crate::sim::DisturbanceKind;

/// The walker and its playback position.
#[derive(Debug)]
pub struct WalkerSim {
    pub(super) model: Swm,
    pub(super) control: Control,
    pub(super) start: State,
    /// Start state of the next stride to simulate.
    pub(super) next: State,
    pub(super) push: Option<(DisturbanceKind, f64)>,
    pub(super) stride: Option<Stride>,
    /// Playback time inside the current stride, s.
    pub(super) clock: f64,
    /// Simulated time at the start of the current stride, s.
    pub(super) stride_start_time: f64,
    pub(super) steps: usize,
    pub(super) footprints: Footprints,
    pub(super) history: History,
    pub(super) error: Option<String>,
}

impl WalkerSim {
    /// A walker on `model` starting from `start`, passive until a policy is set.
    pub fn new(model: Swm, start: State) -> Self {
        let mut sim = Self {
            model,
            control: Control::Passive,
            start,
            next: start,
            push: None,
            stride: None,
            clock: 0.0,
            stride_start_time: 0.0,
            steps: 0,
            footprints: Footprints::default(),
            history: History::default(),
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
        self.footprints.reset();
        self.history.clear();
        self.error = None;
        self.simulate_next(0.0);
    }

    /// A new start state, then [`Self::reset`]. Refuses a non-finite state or
    /// |θ| ≥ π/2 (the walker would lie on the ground: a fall by angle).
    pub fn start_from(&mut self, start: State) -> Result<(), String> {
        if !start.is_finite() {
            return Err(
                "the start state must be four finite numbers (θ, φ, dθ/dt, dφ/dt)".to_owned(),
            );
        }
        if start.theta.abs() >= std::f64::consts::FRAC_PI_2 {
            return Err(format!(
                "the start angle θ = {} rad must be less than π/2 in size: the stance leg would lie on the ground",
                start.theta
            ));
        }
        self.start = start;
        self.reset();
        Ok(())
    }

    /// The start state of a reset.
    pub fn start(&self) -> State {
        self.start
    }

    /// Replaces the model (validated by the core); applies from the next stride.
    pub fn set_params(&mut self, params: SwmParams) -> Result<(), String> {
        let model = Swm::new(params).map_err(|e| e.to_string())?;
        if let Control::VirtualGravity(v) = &self.control {
            let v = VirtualGravity::new(&model, v.virtual_slope()).map_err(|e| e.to_string())?;
            self.control = Control::VirtualGravity(v);
        }
        self.model = model;
        Ok(())
    }

    /// The model's parameters.
    pub fn params(&self) -> &SwmParams {
        self.model.params()
    }

    /// The model.
    pub fn model(&self) -> &Swm {
        &self.model
    }

    /// Sets a policy as the controller (`None`: passive); applies from the next stride.
    pub fn set_policy(&mut self, policy: Option<Policy>) {
        self.control = policy.map_or(Control::Passive, Control::Policy);
    }

    /// Virtual gravity of slope `gamma_v` (rad) as the controller, or an
    /// error naming the range; applies from the next stride.
    pub fn set_virtual_gravity(&mut self, gamma_v: f64) -> Result<(), String> {
        let v = VirtualGravity::new(&self.model, gamma_v).map_err(|e| e.to_string())?;
        self.control = Control::VirtualGravity(v);
        Ok(())
    }

    /// The policy in use, `None` for the passive walker and virtual gravity.
    pub fn policy(&self) -> Option<&Policy> {
        self.control.as_ref().policy()
    }

    /// The controller in use.
    pub fn control(&self) -> ControlRef<'_> {
        self.control.as_ref()
    }

    /// Disturbs the next stride's start: θ̇ (or φ̇) ← itself × (1 − mag).
    pub fn push(&mut self, kind: DisturbanceKind, mag: f64) {
        if mag.is_finite() {
            self.push = Some((kind, mag));
        }
    }

    /// True when a push waits for the next stride.
    pub fn push_pending(&self) -> bool {
        self.push.is_some()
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
        self.stride
            .as_ref()
            .and_then(|s| s.state_at(self.clock))
            .unwrap_or(self.next)
    }

    /// Stance-foot position along the slope now, m.
    pub fn stance_x(&self) -> f64 {
        self.stride.as_ref().map_or(0.0, |s| s.stance_x)
    }

    /// Completed strides (heel strikes played) since the last reset; also
    /// the index of the stride now playing.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// Playback seconds since the last heel strike (the start of the current
    /// stride); `None` in the first stride after a reset, which starts from
    /// the start state, not from a heel strike.
    pub fn time_since_heel_strike(&self) -> Option<f64> {
        (self.steps > 0 && self.stride.is_some()).then_some(self.clock)
    }

    /// The last strides, oldest first, the current one last (at most
    /// [`super::HISTORY_STRIDES`]); a stride's jump (`end`, `next`) appears
    /// once its heel strike has been played.
    pub fn history(&self) -> impl Iterator<Item = &StrideRecord> + '_ {
        self.history.records()
    }

    /// The start states of the strides since the last reset, on the section
    /// φ = 2θ (the last [`super::MAX_HEEL_STRIKES`]), oldest first, the
    /// current stride's last: a push shows in its θ̇.
    pub fn heel_strikes(&self) -> &[State] {
        self.history.heel_strikes()
    }

    /// The stride index of `heel_strikes()[0]` (0 until more than
    /// [`super::MAX_HEEL_STRIKES`] strides were walked).
    pub fn first_heel_strike_index(&self) -> usize {
        self.history.first_index()
    }

    /// The index of the stride whose start the last push changed, since the
    /// last reset (`steps() - i` strides ago).
    pub fn last_push_stride(&self) -> Option<usize> {
        self.history.last_push()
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
        self.footprints.iter()
    }

    /// (θ, φ) of the last strides, oldest first.
    pub fn phase_history(&self) -> impl Iterator<Item = &[[f64; 2]]> + '_ {
        self.history.phase()
    }
}
