//! "reset policy" and "reset all": back to the fitted (or imported) policy,
//! or back to a fresh page. Neither touches the kept training data (a cache).

use super::{App, controls, gait_panel, learn_settings, phase_plot, playback, runs, table_panel};
use crate::control::Policy;
use crate::model::{State, Swm};

impl App {
    /// Remembers the walker's policy and provenance (just fitted or imported).
    pub(super) fn keep_base_policy(&mut self) {
        self.base_policy = self
            .sim
            .policy()
            .map(|p| (p.clone(), self.policy_provenance.clone()));
    }

    /// Whether "reset policy" has something to do.
    pub(super) fn can_reset_policy(&self) -> bool {
        // Runs every frame: compare form and weights, not the shared basis.
        let same = |p: &Policy, b: &Policy| p.form() == b.form() && p.weights() == b.weights();
        match (&self.base_policy, self.sim.policy()) {
            (None, _) => false,
            (Some((b, _)), Some(p)) => self.learn.is_some() || !same(p, b),
            (Some(_), None) => true,
        }
    }

    /// The walker goes back to the last fit's or import's policy; a learning
    /// run so far is kept among the earlier runs.
    pub(super) fn reset_policy(&mut self) {
        let Some((base, provenance)) = self.base_policy.clone() else {
            return;
        };
        self.autostart_learn = false;
        self.retire_learning();
        self.model_change = None;
        self.settings.param = base.form();
        self.sim.set_policy(Some(base));
        self.sim.reset();
        self.policy_provenance = provenance;
    }

    /// A fresh page's state: reference model, passive walker, default
    /// settings, no policy, runs, notices or analysis results.
    pub(super) fn reset_all(&mut self) {
        self.fit = None;
        self.learn = None;
        self.autostart_learn = false;
        self.sim = super::WalkerSim::new(Swm::reference(), State::THESIS_X0);
        self.playback = playback::Playback::default();
        self.settings = controls::PanelSettings::default();
        self.learn_settings = learn_settings::LearnSettings::default();
        self.base_policy = None;
        self.policy_provenance = serde_json::Map::new();
        self.fit_note = None;
        self.file_note = None;
        self.error = None;
        self.notice = None;
        self.share_link = None;
        self.model_change = None;
        self.runs = runs::Runs::default();
        self.layers = phase_plot::PhaseLayers::default();
        self.gait = gait_panel::GaitPanel::default();
        self.table = table_panel::TablePanel::default();
    }
}
