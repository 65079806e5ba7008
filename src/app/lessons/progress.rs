//! The lessons' tasks, checked by the page itself from what the walker did:
//! each frame the lab hands an [`Observation`] to [`TaskProgress::observe`],
//! which keeps the evidence so far and says when the task is done. The same
//! evidence reveals the answer to the lesson's question (`reveal.rs`) and
//! gives the cues of what is still missing (`cues.rs`).

use super::step_work::StepWorkLog;
use crate::control::PolicyForm;
use crate::model::State;
use crate::synthesis::training::{BasinOutcome, BasinPoint, ScanGrid};

/// Steps the passive walker must take on one slope (lesson 1).
pub const WALK_STEPS: usize = 20;
/// Strides of shrinking steps that show the walker running down (lessons 1 and 5).
const RUN_DOWN_STRIDES: usize = 5;
/// Steps the fitted walker must take on flat ground (lesson 5).
pub const FITTED_STEPS: usize = 10;
/// Strides after a push before recovery counts (lesson 2).
const RECOVERY_STRIDES: usize = 3;
/// Heel-strike distance to the fixed point that counts as "on the cycle": θ (rad), θ̇ (rad/s).
pub const ON_CYCLE: [f64; 2] = [2e-3, 1e-2];
/// Steps from a chosen start before convergence is judged (Fig. 2's test, lesson 4).
const BASIN_STEPS: usize = 10;
/// Steps a chosen start is watched for convergence at most (lesson 4).
pub const WATCH_STEPS: usize = 40;
/// Logged steps of the potential field that show its bound (lesson 6).
pub const WORK_STEPS: usize = 3;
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
    /// Why it fell (the core's reason code), once the fall has been played.
    pub fall_reason: Option<&'static str>,
    /// The start states of the strides since the last reset (heel strikes).
    pub heel_strikes: &'a [State],
    /// The stride index at which the last push was applied, if any.
    pub last_push_stride: Option<usize>,
    /// The period-one fixed point of the current model and controller.
    pub fixed_point: Option<State>,
    /// Whether that fixed point is stable (all |λ| < 1).
    pub fixed_point_stable: Option<bool>,
    /// The period of the attractor at the current model (`None`: none found).
    pub attractor_period: Option<usize>,
    /// The learning run's initial and best noise-free returns.
    pub returns: Option<(f64, f64)>,
    /// Learning iterations done in the current run.
    pub iterations: usize,
}

impl Observation<'_> {
    /// No torque acts: neither a policy nor virtual gravity.
    pub fn is_passive(&self) -> bool {
        self.form.is_none() && !self.virtual_gravity
    }
}

/// A start chosen in lesson 4 (a click in the basin map or `start_from`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChosenStart {
    /// The state the walker started from.
    pub state: State,
    /// The scanned cell it is, if it is one.
    pub cell: Option<BasinPoint>,
}

/// The evidence for the open lesson's task.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TaskProgress {
    model: Option<(u64, u64)>,
    steps_at_change: usize,
    /// A slope on which the passive walker took [`WALK_STEPS`] steps.
    pub walked_on: Option<f64>,
    /// A slope on which it fell or ran down.
    pub stopped_on: Option<f64>,
    /// A slope steeper than the reference on which the passive walker's foot lifted off.
    pub lifted_off_on: Option<f64>,
    /// The passive walker ran down on flat ground.
    pub ran_down_flat: bool,
    /// The stride of the push being watched.
    pub pushed_at: Option<usize>,
    /// The walker came back to the cycle after a push.
    pub recovered: bool,
    /// The slope where the page's analysis showed the gait no longer period-one.
    pub doubling_at: Option<f64>,
    /// Near a stable cycle, θ's error at heel strike grew in some stride of
    /// a walk and was smaller at its last heel strike than at its first.
    pub error_grew_and_shrank: bool,
    /// The last chosen start (lesson 4).
    pub chosen: Option<ChosenStart>,
    /// The chosen start is being watched.
    pub start_pending: bool,
    /// A chosen start fell.
    pub start_fell: bool,
    /// A chosen start converged to the cycle.
    pub start_converged: bool,
    /// A start from a yellow (not converged within 10 steps) cell reached the cycle.
    pub yellow_converged: bool,
    /// The fitted walker took [`FITTED_STEPS`] steps on flat ground.
    pub fitted_walked: bool,
    /// The potential field's work in each stance phase (lesson 6).
    pub work_log: StepWorkLog,
    /// The best gain in return over the initial policy.
    pub gain: Option<f64>,
    /// Learning iterations seen.
    pub iterations: usize,
}

fn near(a: State, b: State, tolerance: [f64; 2]) -> bool {
    (a.theta - b.theta).abs() <= tolerance[0] && (a.theta_dot - b.theta_dot).abs() <= tolerance[1]
}

impl TaskProgress {
    /// Notes that the walker was started from `start` (lesson 4).
    pub fn started_from(&mut self, start: ChosenStart) {
        self.chosen = Some(start);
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
            5 => self.potential_field(),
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
            if o.fall_reason == Some("liftoff") && o.slope > 0.004 {
                self.lifted_off_on.get_or_insert(o.slope);
            }
        }
        self.walked_on.is_some() && self.stopped_on.is_some()
    }

    /// Without a slope to pay for the collisions the walker runs down: on
    /// level or uphill ground its steps shrink, stride after stride.
    fn runs_down(&mut self, o: &Observation<'_>) -> bool {
        let since = o.steps.saturating_sub(self.steps_at_change);
        let n = o.heel_strikes.len();
        let shrinking = o.slope <= 0.0
            && since >= RUN_DOWN_STRIDES
            && n > RUN_DOWN_STRIDES
            && o.heel_strikes[n - RUN_DOWN_STRIDES - 1..]
                .windows(2)
                .all(|w| w[1].theta < w[0].theta);
        if shrinking && o.slope == 0.0 && !o.fallen {
            self.ran_down_flat = true;
        }
        shrinking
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
            && near(*last, x, ON_CYCLE)
        {
            self.recovered = true;
        }
        self.recovered
    }

    /// Ticks where the page's own analysis shows the gait is no longer
    /// period-one: the fixed point is unstable, or there is none and the
    /// walker settles with period two or more.
    fn stability(&mut self, o: &Observation<'_>) -> bool {
        let not_period_one = match o.fixed_point_stable {
            Some(stable) => !stable,
            None => o.attractor_period.is_some_and(|p| p >= 2),
        };
        if o.is_passive() && not_period_one {
            self.doubling_at.get_or_insert(o.slope);
        }
        if o.is_passive()
            && o.fixed_point_stable == Some(true)
            && let Some(x) = o.fixed_point
            && o.heel_strikes.len() > RUN_DOWN_STRIDES
        {
            let e: Vec<f64> = o
                .heel_strikes
                .iter()
                .map(|s| (s.theta - x.theta).abs())
                .collect();
            self.error_grew_and_shrank |= e.windows(2).any(|w| w[1] > w[0]) && e.last() < e.first();
        }
        self.doubling_at.is_some()
    }

    fn basin(&mut self, o: &Observation<'_>) -> bool {
        let tolerance = ScanGrid::default().tolerance;
        if self.start_pending {
            let converged = o.steps >= BASIN_STEPS
                && matches!((o.fixed_point, o.heel_strikes.last()),
                    (Some(x), Some(last)) if near(*last, x, tolerance));
            if o.fallen {
                self.start_fell = true;
                self.start_pending = false;
            } else if converged {
                self.start_converged = true;
                let cell = self.chosen.and_then(|c| c.cell);
                self.yellow_converged |= cell.is_some_and(|c| c.outcome == BasinOutcome::Walked);
                self.start_pending = false;
            } else if o.steps >= WATCH_STEPS {
                self.start_pending = false;
            }
        }
        self.start_fell && self.start_converged
    }

    fn controller(&mut self, o: &Observation<'_>) -> bool {
        if o.is_passive() {
            self.runs_down(o);
        }
        if o.form.is_some() && o.slope == 0.0 && !o.fallen && o.steps >= FITTED_STEPS {
            self.fitted_walked = true;
        }
        self.fitted_walked
    }

    fn potential_field(&self) -> bool {
        let log = &self.work_log;
        log.budget().is_some_and(|budget| {
            log.count() >= WORK_STEPS && log.all_within_bounds() && log.total() > budget
        })
    }

    fn learning(&mut self, o: &Observation<'_>) -> bool {
        if let Some((initial, best)) = o.returns {
            let gain = best - initial;
            self.gain = Some(self.gain.map_or(gain, |g| g.max(gain)));
        }
        self.iterations = self.iterations.max(o.iterations);
        self.gain.is_some_and(|g| g >= LEARNED_GAIN)
    }
}
