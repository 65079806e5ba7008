//! The lessons' tasks, checked by the page itself from what the walker did:
//! each frame the lab hands an [`Observation`] to [`TaskProgress::observe`],
//! which keeps the evidence so far and says when the task is done, with a
//! short cue of what is still missing (feedback, not instructions).

use crate::control::PolicyForm;
use crate::model::State;

/// Steps the passive walker must take on one slope (lesson 1).
pub const WALK_STEPS: usize = 20;
/// Strides of shrinking steps that show the walker running down (lesson 1).
const RUN_DOWN_STRIDES: usize = 5;
/// Steps the fitted walker must take on flat ground (lesson 5).
pub const FITTED_STEPS: usize = 10;
/// Strides after a push before recovery counts (lesson 2).
const RECOVERY_STRIDES: usize = 3;
/// Heel-strike distance to the fixed point that counts as "on the cycle": θ (rad), θ̇ (rad/s).
const ON_CYCLE: [f64; 2] = [2e-3, 1e-2];
/// The slopes where losing period one counts as found (rad): Garcia's period
/// doubling starts at γ ≈ 0.0149 for m_f = 0.001 kg.
const DOUBLING_SLOPES: std::ops::RangeInclusive<f64> = 0.0145..=0.0160;
/// Steps from a chosen start that count as converging (Fig. 2's test).
const BASIN_STEPS: usize = 10;
/// The least gain in return that counts as learning (lesson 7).
const LEARNED_GAIN: f64 = 0.01;

/// What the walker shows this frame, for the task checks.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Observation<'a> {
    /// Slope γ, rad.
    pub slope: f64,
    /// Foot mass, kg.
    pub foot_mass: f64,
    /// The walker's policy form (`None`: no policy).
    pub form: Option<PolicyForm>,
    /// Virtual gravity drives the walker (then it is not passive either).
    pub virtual_gravity: bool,
    /// Completed strides since the walker's last reset.
    pub steps: usize,
    /// The walker fell.
    pub fallen: bool,
    /// The start states of the strides since the last reset (heel strikes).
    pub heel_strikes: &'a [State],
    /// The stride index at which the last push was applied, if any.
    pub last_push_stride: Option<usize>,
    /// The period-one fixed point of the current model and controller.
    pub fixed_point: Option<State>,
    /// The period of the attractor at the current model (`None`: none found).
    pub attractor_period: Option<usize>,
    /// The highest energy of the last completed stride, J.
    pub energy_max: Option<f64>,
    /// The learning run's initial and best noise-free returns.
    pub returns: Option<(f64, f64)>,
}

impl Observation<'_> {
    /// No torque acts: neither a policy nor virtual gravity.
    pub fn is_passive(&self) -> bool {
        self.form.is_none() && !self.virtual_gravity
    }
}

/// The evidence for the open lesson's task.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TaskProgress {
    model: Option<(u64, u64)>,
    steps_at_change: usize,
    /// A slope on which the passive walker took [`WALK_STEPS`] steps.
    pub walked_on: Option<f64>,
    /// A slope on which it fell.
    pub stopped_on: Option<f64>,
    /// The stride of the push being watched.
    pub pushed_at: Option<usize>,
    /// The walker came back to the cycle after a push.
    pub recovered: bool,
    /// The slope where the attractor stopped being period-one.
    pub doubling_at: Option<f64>,
    /// A chosen start (`StartFrom`) is being watched.
    pub start_pending: bool,
    /// A chosen start fell.
    pub start_fell: bool,
    /// A chosen start converged to the cycle.
    pub start_converged: bool,
    /// The fitted walker took [`FITTED_STEPS`] steps on flat ground.
    pub fitted_walked: bool,
    /// energy_max seen with each form: [PF, unconstrained], J.
    pub energy_max: [Option<f64>; 2],
    /// The best gain in return over the initial policy.
    pub gain: Option<f64>,
}

fn near(a: State, b: State) -> bool {
    (a.theta - b.theta).abs() <= ON_CYCLE[0] && (a.theta_dot - b.theta_dot).abs() <= ON_CYCLE[1]
}

impl TaskProgress {
    /// Notes that the walker was started from a chosen state (lesson 4).
    pub fn started_from(&mut self) {
        self.start_pending = true;
    }

    /// Takes this frame's evidence for lesson `index`; true once its task is done.
    pub fn observe(&mut self, index: usize, o: &Observation<'_>) -> bool {
        let key = (o.slope.to_bits(), o.foot_mass.to_bits());
        if self.model != Some(key) {
            // The lesson opened with a reset walker; a later change counts from now.
            self.steps_at_change = if self.model.is_none() { 0 } else { o.steps };
            self.model = Some(key);
        }
        if o.steps < self.steps_at_change {
            // The walker was reset on the same model.
            self.steps_at_change = 0;
        }
        match index {
            0 => self.passive_walker(o),
            1 => self.limit_cycle(o),
            2 => self.stability(o),
            3 => self.basin(o),
            4 => self.controller(o),
            5 => self.potential_field(o),
            _ => self.learning(o),
        }
    }

    fn passive_walker(&mut self, o: &Observation<'_>) -> bool {
        if o.is_passive() {
            if !o.fallen && o.steps.saturating_sub(self.steps_at_change) >= WALK_STEPS {
                self.walked_on.get_or_insert(o.slope);
            }
            if o.fallen || self.runs_down(o) {
                self.stopped_on.get_or_insert(o.slope);
            }
        }
        self.walked_on.is_some() && self.stopped_on.is_some()
    }

    /// Without a slope to pay for the collisions the walker runs down: on
    /// level or uphill ground its steps shrink, stride after stride.
    fn runs_down(&self, o: &Observation<'_>) -> bool {
        let since = o.steps.saturating_sub(self.steps_at_change);
        let n = o.heel_strikes.len();
        o.slope <= 0.0
            && since >= RUN_DOWN_STRIDES
            && n > RUN_DOWN_STRIDES
            && o.heel_strikes[n - RUN_DOWN_STRIDES - 1..]
                .windows(2)
                .all(|w| w[1].theta < w[0].theta)
    }

    fn limit_cycle(&mut self, o: &Observation<'_>) -> bool {
        if let Some(k) = o.last_push_stride
            && self.pushed_at.is_none_or(|p| k > p)
        {
            self.pushed_at = Some(k);
        }
        if let (Some(k), Some(x), Some(last)) =
            (self.pushed_at, o.fixed_point, o.heel_strikes.last())
            && !o.fallen
            && o.steps >= k + RECOVERY_STRIDES
            && near(*last, x)
        {
            self.recovered = true;
        }
        self.recovered
    }

    fn stability(&mut self, o: &Observation<'_>) -> bool {
        if o.is_passive()
            && DOUBLING_SLOPES.contains(&o.slope)
            && o.attractor_period.is_some_and(|p| p >= 2)
        {
            self.doubling_at.get_or_insert(o.slope);
        }
        self.doubling_at.is_some()
    }

    fn basin(&mut self, o: &Observation<'_>) -> bool {
        if self.start_pending {
            if o.fallen {
                self.start_fell = true;
                self.start_pending = false;
            } else if o.steps >= BASIN_STEPS
                && let (Some(x), Some(last)) = (o.fixed_point, o.heel_strikes.last())
            {
                if near(*last, x) {
                    self.start_converged = true;
                }
                self.start_pending = false;
            }
        }
        self.start_fell && self.start_converged
    }

    fn controller(&mut self, o: &Observation<'_>) -> bool {
        if o.form.is_some() && o.slope == 0.0 && !o.fallen && o.steps >= FITTED_STEPS {
            self.fitted_walked = true;
        }
        self.fitted_walked
    }

    fn potential_field(&mut self, o: &Observation<'_>) -> bool {
        if let (Some(form), Some(e)) = (o.form, o.energy_max)
            && o.steps >= 1
            && !o.fallen
        {
            let slot = match form {
                PolicyForm::Pf => 0,
                PolicyForm::Unconstrained => 1,
            };
            self.energy_max[slot] = Some(e);
        }
        self.energy_max.iter().all(Option::is_some)
    }

    fn learning(&mut self, o: &Observation<'_>) -> bool {
        if let Some((initial, best)) = o.returns {
            let gain = best - initial;
            self.gain = Some(self.gain.map_or(gain, |g| g.max(gain)));
        }
        self.gain.is_some_and(|g| g >= LEARNED_GAIN)
    }
}
