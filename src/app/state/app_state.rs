//! What "reset all" clears: everything the user changed, learned or measured,
//! in one [`AppState`] (a fresh page is `AppState::default()`). What survives
//! a reset (the training-data cache, the web workers, the clock) is in
//! [`Resources`](super::Resources).

use serde_json::{Map, Value};

use super::learn_settings::LearnSettings;
use super::model_change::ModelChange;
use super::runs::Runs;
use super::table::TableRows;
use super::view::{PhaseLayers, WalkerView};
use crate::app::jobs::{
    AttractorCache, CycleCache, FitJob, GaitJob, LearnJob, OverlayCache, ScanJob,
};
use crate::app::walker::{Playback, WalkerSim};
use crate::control::{Policy, PolicyForm};
use crate::model::{Case, State, Swm};
use crate::sim::DisturbanceKind;

use super::settings;

/// Where a policy came from (written into exports).
pub type Provenance = Map<String, Value>;

/// The app's state.
#[derive(Debug)]
pub struct AppState {
    /// The walker on its model, with its controller.
    pub walker: WalkerSim,
    /// Play/pause and speed.
    pub playback: Playback,
    /// Push magnitude, a fraction of θ̇ (or φ̇).
    pub push: f64,
    /// Which velocity a push scales: the stance leg's θ̇ or the swing leg's φ̇.
    pub push_kind: DisturbanceKind,
    /// The virtual-gravity controller's slope γ_v, rad.
    pub virtual_slope: f64,
    /// Fitting and the walker's policy.
    pub policy: PolicyState,
    /// Learning runs.
    pub learning: LearningState,
    /// Messages on screen.
    pub notes: Notes,
    /// Gait analysis and the bifurcation diagram.
    pub gait: GaitJob,
    /// Table 1 rows measured so far.
    pub table: TableRows,
    /// The phase plot's optional layers.
    pub layers: PhaseLayers,
    /// How the walker is drawn.
    pub walker_view: WalkerView,
    /// The portrait shows the swing leg (φ, φ̇) instead of the stance leg.
    pub portrait_swing: bool,
    /// A basin scan in progress.
    pub scan: Option<ScanJob>,
    /// The period-one cycle of the walker's model and controller.
    pub cycle: CycleCache,
    /// The attractor at the walker's model and controller.
    pub attractor: AttractorCache,
    /// The policy's geometry for the plots (τ arrows, ψ contours) and its PF budget.
    pub overlay: OverlayCache,
}

impl AppState {
    /// Whether "reset policy" has something to do.
    pub fn can_reset_policy(&self) -> bool {
        // Asked every frame: compare form and weights, not the shared basis.
        let same = |p: &Policy, b: &Policy| p.form() == b.form() && p.weights() == b.weights();
        match (&self.policy.base, self.walker.policy()) {
            (None, _) => false,
            (Some((b, _)), Some(p)) => self.learning.job.is_some() || !same(p, b),
            (Some(_), None) => true,
        }
    }
}

impl Default for AppState {
    /// A fresh lab: the slope-modified case (flat ground, where the passive
    /// walker falls and a fitted, then learned, controller makes it walk),
    /// the passive walker, default settings.
    fn default() -> Self {
        let flat = Case::SlopeModified.params().and_then(|p| Swm::new(p).ok());
        Self {
            walker: WalkerSim::new(flat.unwrap_or_else(Swm::reference), State::THESIS_X0),
            playback: Playback::default(),
            push: -0.05,
            push_kind: DisturbanceKind::ThetaDot,
            virtual_slope: settings::VIRTUAL_SLOPE_DEFAULT,
            policy: PolicyState::default(),
            learning: LearningState::default(),
            notes: Notes::default(),
            gait: GaitJob::default(),
            table: TableRows::default(),
            layers: PhaseLayers::default(),
            walker_view: WalkerView::default(),
            portrait_swing: false,
            scan: None,
            cycle: CycleCache::default(),
            attractor: AttractorCache::default(),
            overlay: OverlayCache::default(),
        }
    }
}

/// Fitting, and where the walker's policy came from.
#[derive(Debug)]
pub struct PolicyState {
    /// Form of the next fit.
    pub form: PolicyForm,
    /// A fit in progress.
    pub fit: Option<FitJob>,
    /// The last fit's result line.
    pub fit_note: Option<String>,
    /// The policy of the last fit or import and its provenance, for "reset policy".
    pub base: Option<(Policy, Provenance)>,
    /// Where the walker's policy came from.
    pub provenance: Provenance,
}

impl Default for PolicyState {
    fn default() -> Self {
        Self {
            form: PolicyForm::Pf,
            fit: None,
            fit_note: None,
            base: None,
            provenance: Provenance::new(),
        }
    }
}

/// The learning run and the runs kept from before.
#[derive(Debug, Default)]
pub struct LearningState {
    /// Settings of the next run.
    pub settings: LearnSettings,
    /// The current run.
    pub job: Option<LearnJob>,
    /// Learn as soon as the fit in progress is done (a link, a command, a click).
    pub autostart: bool,
    /// Earlier runs, kept for the plot and export.
    pub runs: Runs,
}

/// Messages on screen.
#[derive(Debug, Default)]
pub struct Notes {
    /// The last error.
    pub error: Option<String>,
    /// Why some link settings were ignored, until dismissed.
    pub notice: Option<String>,
    /// The last export/import message.
    pub file_note: Option<String>,
    /// The notice after a slope or foot-mass change.
    pub model_change: Option<ModelChange>,
    /// The last share link copied, shown selectable.
    pub share_link: Option<String>,
}
