//! Slope or foot mass changed while the walker has a policy (thesis Section
//! 6: a policy fitted for one model may not walk on another). Learning
//! pauses (the run so far is kept among the earlier runs), the walker re-runs
//! from x0, and the panel says whether the policy still walks on the new
//! model and offers a re-fit.

use egui::{RichText, Ui};

use crate::control::Policy;
use crate::model::{State, Swm};
use crate::sim::{StepOptions, walk};

/// Steps the policy must walk from x0 to count as walking (Table 1's test).
pub const CHECK_STEPS: usize = 10;

/// Whether the policy walks on the new model.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Not checked yet (it is, on the next frame).
    Pending,
    /// Walks [`CHECK_STEPS`] steps.
    Walks,
    /// Falls after this many steps, for this reason.
    Falls(usize, String),
    /// The simulation refused (the message says why).
    Error(String),
}

impl Verdict {
    /// "pending", "walks", "falls" or "error" (for `lcl_status()`).
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Pending => "pending",
            Self::Walks => "walks",
            Self::Falls(..) => "falls",
            Self::Error(_) => "error",
        }
    }
}

/// The notice after a model change.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelChange {
    /// The verdict on the current model.
    pub verdict: Verdict,
    /// Whether a learning run was ended and kept among the earlier runs.
    pub kept_run: bool,
    /// Whether learning was running (it stops with the change).
    pub stopped_learning: bool,
}

/// What the user chose in the notice.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Choice {
    /// Fit a new policy for this model.
    Refit,
    /// Learn on this model from the current policy.
    LearnHere,
    /// Close the notice.
    Dismiss,
}

/// Walks the policy [`CHECK_STEPS`] steps from x0 on `model`.
pub fn check(model: &Swm, policy: &Policy) -> Verdict {
    match walk(
        model,
        policy,
        State::THESIS_X0,
        CHECK_STEPS,
        0.0,
        &StepOptions::default(),
    ) {
        Ok(w) if w.walked() => Verdict::Walks,
        Ok(w) => Verdict::Falls(
            w.steps.len(),
            w.fall
                .map_or_else(|| "fell".to_owned(), |f| f.reason.as_str().to_owned()),
        ),
        Err(e) => Verdict::Error(e.to_string()),
    }
}

/// The notice; returns the user's choice.
pub fn model_change_ui(ui: &mut Ui, change: &ModelChange) -> Option<Choice> {
    let mut choice = None;
    ui.label(RichText::new("Model changed").strong());
    if change.kept_run {
        ui.label("Learning paused; the run so far is kept under \"earlier runs\".");
    } else if change.stopped_learning {
        ui.label("Learning stopped before its first iteration finished.");
    }
    let (text, walks) = match &change.verdict {
        Verdict::Pending => ("checking the policy on the new model…".to_owned(), None),
        Verdict::Walks => (
            format!("The current policy still walks {CHECK_STEPS} steps from x0."),
            Some(true),
        ),
        Verdict::Falls(n, why) => (
            format!(
                "The current policy falls on this model after {n} steps: {}.",
                super::walker_view::fall_words(why).trim_start_matches("fell: ")
            ),
            Some(false),
        ),
        Verdict::Error(e) => (format!("The walk could not be simulated: {e}"), Some(false)),
    };
    let color = match walks {
        Some(true) => egui::Color32::from_rgb(120, 200, 120),
        Some(false) => egui::Color32::from_rgb(230, 140, 90),
        None => ui.visuals().text_color(),
    };
    ui.label(RichText::new(text).color(color));
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("re-fit for this model")
            .on_hover_text(
                "Fits a new policy by inverse dynamics on this slope and foot mass from the same \
                 reference training data (thesis Section 4).",
            )
            .clicked()
        {
            choice = Some(Choice::Refit);
        }
        if ui
            .button("learn here")
            .on_hover_text("Starts a new learning run on this model from the current policy.")
            .clicked()
        {
            choice = Some(Choice::LearnHere);
        }
        if ui
            .button("dismiss")
            .on_hover_text("Hide this notice; the walker keeps its policy on the new model.")
            .clicked()
        {
            choice = Some(Choice::Dismiss);
        }
    });
    choice
}

impl super::App {
    /// A slope or foot-mass change asked for by the user (slider, preset,
    /// `lcl_command`). With a policy: pause and keep learning, re-run the
    /// walker, and check the policy on the new model.
    pub(super) fn change_model(&mut self, p: crate::model::SwmParams) {
        if p == *self.sim.params() {
            return;
        }
        let was_learning = self.learn.as_ref().is_some_and(super::LearnJob::is_running);
        let had_policy = self.sim.policy().is_some() || self.learn.is_some();
        // Retire first: the kept run is labelled with the model it learned on.
        let kept = self.retire_learning();
        self.set_params(p);
        if self.fit.is_some() {
            // A fit in progress was for the old model: fit for the new one.
            self.start_fit(self.settings.param);
        }
        if had_policy && self.sim.policy().is_some() {
            let before = self.model_change.take();
            self.sim.reset();
            self.model_change = Some(ModelChange {
                verdict: Verdict::Pending,
                kept_run: kept || before.as_ref().is_some_and(|c| c.kept_run),
                stopped_learning: was_learning
                    || before.as_ref().is_some_and(|c| c.stopped_learning),
            });
        }
    }

    /// Checks a pending verdict (once per change, on the frame after it).
    pub(super) fn check_model_change(&mut self) {
        if let Some(change) = &mut self.model_change
            && change.verdict == Verdict::Pending
        {
            change.verdict = match self.sim.policy() {
                Some(policy) => check(self.sim.model(), policy),
                None => Verdict::Error("no policy".into()),
            };
        }
    }

    /// Acts on the user's choice in the notice.
    pub(super) fn choose_after_model_change(&mut self, choice: Choice) {
        self.model_change = None;
        match choice {
            Choice::Refit => self.start_fit(self.settings.param),
            Choice::LearnHere => self.start_learning(),
            Choice::Dismiss => {}
        }
    }
}
