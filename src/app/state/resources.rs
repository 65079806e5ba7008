//! What the app keeps across "reset all": the training data (a cache of the
//! basin scan), the reference cycle, the web workers, the clock, the frame
//! timings and the student's preferences (theme, reduced motion).

use std::rc::Rc;

use crate::app::frame_stats::FrameStats;
use crate::app::jobs::WorkerLink;
use crate::app::lessons::Plot;
use crate::synthesis::TrainingData;

use super::view::Theme;

/// What the student prefers, kept across "reset all".
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Preferences {
    /// Dark or light.
    pub theme: Theme,
    /// `prefers-reduced-motion: reduce`: the walker waits for Play instead
    /// of starting on its own (a page load, a lesson, "reset all").
    pub reduced_motion: bool,
}

/// The app's resources.
pub struct Resources {
    /// The scanned training data, once a fit has scanned it.
    pub training: Option<TrainingData>,
    /// The passive reference step in (θ, φ), for the phase plot.
    pub reference_path: Vec<[f64; 2]>,
    /// The web workers learning runs on (`None`: the page learns itself).
    pub workers: Option<Rc<dyn WorkerLink>>,
    /// A millisecond clock (`performance.now()` in the page).
    pub clock: fn() -> f64,
    /// The page URL without query, for the share link.
    pub base_url: String,
    /// Frame timings.
    pub frames: FrameStats,
    /// The plots on screen ([`crate::app::state::Action::PlotsShown`]): the
    /// analyses they draw are kept up to date.
    pub plots_shown: Vec<Plot>,
    /// The last frame's walker and fit/learning work, ms (for diagnostics).
    pub frame_ms: [f64; 2],
    /// Theme and motion.
    pub prefs: Preferences,
}

impl Resources {
    /// Resources with `clock`, no workers, and the reference cycle (an error
    /// if it could not be computed).
    pub fn new(clock: fn() -> f64) -> (Self, Option<String>) {
        let (reference_path, error) = match TrainingData::start() {
            Ok((_, path)) => (path, None),
            Err(e) => (Vec::new(), Some(format!("reference gait: {e}"))),
        };
        let res = Self {
            training: None,
            reference_path,
            workers: None,
            clock,
            base_url: String::new(),
            frames: FrameStats::default(),
            plots_shown: Vec::new(),
            frame_ms: [0.0; 2],
            prefs: Preferences::default(),
        };
        (res, error)
    }
}

impl std::fmt::Debug for Resources {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Resources")
            .field("training", &self.training.is_some())
            .field("workers", &self.workers.as_ref().map(|w| w.count()))
            .field("base_url", &self.base_url)
            .finish()
    }
}
