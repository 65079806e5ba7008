//! Gait analysis on demand (thesis Section 5.3; Garcia et al. 1998): the
//! passive stride map's fixed point, its eigenvalues and the max velocity
//! disturbance, and a bifurcation diagram over the slope computed in slices.

use crate::gait::{FixedPoint, GaitTracker, robustness};
use crate::job::{Budget, Job, Progress, step_units};
use crate::model::{State, Swm, SwmParams};
use crate::sim::WalkSpec;
use crate::sim::{Passive, StepOptions, walk};

/// Slopes of the bifurcation diagram, rad.
const SLOPE_RANGE: (f64, f64, f64) = (0.001, 0.0195, 0.00025);
/// Strides walked before heel strikes are recorded.
pub const BIFURCATION_TRANSIENT: usize = 100;
/// Heel strikes recorded per slope.
pub const BIFURCATION_RECORDED: usize = 16;

/// The fixed point and robustness at one model.
#[derive(Debug)]
pub struct GaitAnalysis {
    /// The model analysed.
    pub params: SwmParams,
    /// The passive gait and its max velocity disturbance, or why there is none.
    pub result: Result<(FixedPoint, Option<f64>), String>,
}

/// The bifurcation diagram in progress.
#[derive(Debug)]
pub struct Bifurcation {
    /// Continuation of the gait in slope (or why it could not start).
    pub tracker: Result<GaitTracker, String>,
    /// The next slope's index.
    pub next: usize,
    /// (γ, θ at heel strike) so far.
    pub points: Vec<[f64; 2]>,
}

impl Bifurcation {
    /// Starts the diagram for the foot mass etc. of `params` (from γ = 0.004).
    pub fn start(params: SwmParams) -> Self {
        let p = SwmParams {
            slope: 0.004,
            ..params
        };
        Self {
            tracker: GaitTracker::new(p, StepOptions::default()).map_err(|e| e.to_string()),
            next: 0,
            points: Vec::new(),
        }
    }

    /// True until every slope is done (false if the tracker failed).
    pub fn is_running(&self) -> bool {
        self.tracker.is_ok() && self.next < slope_count()
    }
}

/// The passive gait analysis and the bifurcation diagram.
#[derive(Debug, Default)]
pub struct GaitJob {
    /// The last analysis.
    pub analysis: Option<GaitAnalysis>,
    /// The diagram, once started.
    pub bifurcation: Option<Bifurcation>,
}

impl GaitJob {
    /// Starts the bifurcation diagram over the slope on `params`.
    pub fn start_bifurcation(&mut self, params: SwmParams) {
        self.bifurcation = Some(Bifurcation::start(params));
    }

    /// Analyses the passive gait on `params` now.
    pub fn analyse(&mut self, params: SwmParams) {
        self.analysis = Some(analyse(params));
    }
}

impl Bifurcation {
    /// The next slope: its fixed point by continuation, then the heel
    /// strikes after a transient; `Some` once every slope is done.
    fn next_slope(&mut self) -> Option<()> {
        let tracker = self.tracker.as_mut().ok()?;
        if self.next >= slope_count() {
            return Some(());
        }
        let slope = SLOPE_RANGE.0 + self.next as f64 * SLOPE_RANGE.2;
        self.next += 1;
        let p = SwmParams {
            slope,
            ..*tracker.params()
        };
        if let (Ok(fp), Ok(model)) = (tracker.solve(slope), Swm::new(p)) {
            let start = State {
                theta_dot: fp.state.theta_dot * (1.0 - 1e-3),
                ..fp.state
            };
            let steps = BIFURCATION_TRANSIENT + BIFURCATION_RECORDED;
            let options = StepOptions::default();
            if let Ok(w) = walk(&model, &Passive, WalkSpec::new(start, steps), &options) {
                let tail = w.steps.len().saturating_sub(BIFURCATION_RECORDED);
                (self.points).extend(w.steps[tail..].iter().map(|s| [slope, s.next.theta]));
            }
        }
        (self.next >= slope_count()).then_some(())
    }
}

impl Job for Bifurcation {
    type Input<'a> = ();
    /// The diagram's points are read from [`Bifurcation::points`].
    type Output = ();

    /// Slopes until `budget` runs out (at least one); done at once if the
    /// continuation could not start.
    fn step(&mut self, (): (), budget: &Budget) -> Progress<()> {
        if self.tracker.is_err() {
            return Progress::Done(());
        }
        step_units(budget, || self.next_slope())
    }
}

/// Slopes of the diagram.
pub fn slope_count() -> usize {
    ((SLOPE_RANGE.1 - SLOPE_RANGE.0) / SLOPE_RANGE.2).floor() as usize + 1
}

fn analyse(params: SwmParams) -> GaitAnalysis {
    let options = StepOptions::default();
    let result = GaitTracker::new(params, options)
        .and_then(|mut t| t.solve(params.slope))
        .map_err(|e| e.to_string())
        .map(|fp| {
            let rob = Swm::new(params)
                .ok()
                .and_then(|m| robustness(&m, &Passive, State::THESIS_X0, 10, &options).ok())
                .map(|r| r.negative);
            (fp, rob)
        });
    GaitAnalysis { params, result }
}
