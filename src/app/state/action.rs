//! Everything a user (or a script, a link, a stored setting) can ask of the
//! app, as one [`Action`] enum: buttons, sliders, keys, `lcl_command`, the page
//! URL, files and the model-change notice all become actions, and
//! `Lab::apply` is the one place that changes the state. What only the
//! browser can do (save a download, open the file dialog, copy to the
//! clipboard) comes back as an [`Effect`] for the web glue.

use super::learn_settings::LearnSettings;
use super::view::{PhaseLayers, Theme, WalkerView};
use crate::app::lessons::{Mode, Plot};
use crate::control::PolicyForm;
use crate::model::{Case, State};
use crate::sim::DisturbanceKind;

/// What a picked file is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FilePurpose {
    /// A policy file (`limit-cycle-lab/policy`).
    Policy,
    /// A learning-curve file (`limit-cycle-lab/learning-curve`).
    Curve,
}

/// One request to change the app's state.
#[derive(Clone, Debug, PartialEq)]
pub enum Action {
    /// New slope γ (rad) and/or foot mass (kg); checked, applies from the next stride.
    SetModel {
        /// Slope γ, rad.
        slope: Option<f64>,
        /// Foot mass m_f, kg.
        foot_mass: Option<f64>,
    },
    /// A thesis case (Section 5.2): its model, walker reset.
    Preset(Case),
    /// Play or pause the animation.
    TogglePlay,
    /// Playback speed, × real time.
    SetSpeed(f64),
    /// Skip to the next stride.
    OneStride,
    /// Walker back to x0.
    ResetWalker,
    /// Push the next stride by the push setting.
    Push,
    /// The push magnitude, a fraction of θ̇ (or φ̇).
    SetPush(f64),
    /// Which velocity a push scales.
    SetPushKind(DisturbanceKind),
    /// Virtual gravity at the virtual-slope setting as the controller.
    VirtualGravity,
    /// The virtual slope γ_v, rad (applied at once when virtual gravity is in use).
    SetVirtualSlope(f64),
    /// The form of the next fit.
    SetForm(PolicyForm),
    /// Fit the initial policy of the selected form (Section 2, 4.2).
    Fit,
    /// Drop the controller: the passive walker.
    Passive,
    /// Back to the policy of the last fit or import (a learning run is kept).
    ResetPolicy,
    /// Start learning (fitting first without a policy); nothing if it runs.
    Learn,
    /// Pause learning.
    Pause,
    /// Start or pause learning (the button, key L).
    ToggleLearn,
    /// Finish one PoWER iteration now.
    OneIteration,
    /// σ²_start of the next run (σ²_end follows at σ² × 1e-5).
    SetVariance(f64),
    /// Every setting of the next learning run (the "advanced" section).
    SetLearnSettings(LearnSettings),
    /// "Learn fast, draw less".
    SetFast(bool),
    /// The seed of the next run's exploration noise.
    SetSeed(u64),
    /// After a model change: fit a new policy for the new model.
    Refit,
    /// After a model change: learn on the new model from the current policy.
    LearnHere,
    /// Close the model-change notice.
    DismissModelChange,
    /// Close the notice about ignored link settings.
    DismissNotice,
    /// Save the walker's policy as a download.
    ExportPolicy,
    /// Save the current learning curve (JSON, or CSV if `csv`).
    ExportCurve {
        /// CSV instead of JSON.
        csv: bool,
    },
    /// Open the file dialog for a file of this purpose.
    Import(FilePurpose),
    /// A file the user picked: its name and bytes (or why it could not be read).
    FileOpened {
        /// What the file is for.
        purpose: FilePurpose,
        /// The file name.
        name: String,
        /// Its content.
        bytes: Result<Vec<u8>, String>,
    },
    /// Save earlier run `run`'s curve (JSON, or CSV if `csv`).
    ExportRunCurve {
        /// Index in the earlier runs.
        run: usize,
        /// CSV instead of JSON.
        csv: bool,
    },
    /// Save earlier run i's best policy.
    ExportRunPolicy(usize),
    /// Put earlier run i's best policy on the walker.
    UseRunPolicy(usize),
    /// Forget earlier run i.
    RemoveRun(usize),
    /// Copy the share link of the current settings (and show it).
    CopyShareLink,
    /// Analyse the passive gait on the current model.
    AnalyseGait,
    /// Compute the bifurcation diagram over the slope.
    StartBifurcation,
    /// Measure Table 1's criteria of the walker's policy.
    MeasureTable,
    /// The phase plot's optional layers.
    SetLayers(PhaseLayers),
    /// Everything back to a fresh page's state.
    ResetAll,
    /// Lessons or the lab.
    SetMode(Mode),
    /// Open lesson i (0-based); an index out of range is refused.
    SetLesson(usize),
    /// The next lesson; on the last one, the Lab.
    LessonNext,
    /// The previous lesson.
    LessonPrev,
    /// Start the walker from this state exactly (`lcl_command`'s `start_from`).
    StartFrom(State),
    /// Start the walker from the scanned cell of the basin map nearest to
    /// this state (a click in the map), or from the state itself off the scan.
    StartFromBasin(State),
    /// Answer the open lesson's question with choice i (0-based); refused
    /// out of range, in the lab, and once the run has shown the answer.
    Predict(usize),
    /// Scan the basin of attraction (Fig. 2).
    ScanBasin,
    /// How the walker is drawn.
    SetWalkerView(WalkerView),
    /// The phase portrait of the swing leg (φ, φ̇) instead of the stance leg (θ, θ̇).
    SetPortraitSwing(bool),
    /// The plots now on screen (the page's layout says so when it changes).
    PlotsShown(Vec<Plot>),
    /// A note about a file: what the browser could not do with it.
    FileNote(String),
    /// Dark or light (the top bar's toggle, `{"set":{"theme":…}}`, stored
    /// settings, the browser's `prefers-color-scheme` on a first visit).
    SetTheme(Theme),
    /// The browser's `prefers-reduced-motion`: with it the walker stops and
    /// starts only on Play.
    SetReducedMotion(bool),
    /// Save the data a plot draws as a CSV table (its text alternative's
    /// table; the learning curve's is [`Action::ExportCurve`]).
    ExportPlotData(Plot),
}

/// What `Lab::apply` asks the browser to do.
#[derive(Clone, Debug, PartialEq)]
pub enum Effect {
    /// Offer `text` as a download.
    Download {
        /// File name.
        file_name: String,
        /// MIME type.
        mime: &'static str,
        /// Content.
        text: String,
    },
    /// Open the file dialog; the file comes back as [`Action::FileOpened`].
    PickFile(FilePurpose),
    /// Put `text` on the clipboard.
    CopyText(String),
}
