//! What the lab's controls and the lessons show of a running fit or learning
//! run: one progress bar each, and the run's figures refreshed at a readable
//! rate ([`Shown`]). One `Shown` serves both, as only one of them is on screen.

use egui::Ui;

use crate::app::jobs::{FitJob, LearnJob};
use crate::app::shown::Shown;
use crate::app::views::{figure_label_ui, figure_progress_ui};

/// A learning run's figures as shown.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LearnFigures {
    /// (done, of).
    pub iteration: (usize, usize),
    /// Trial 0's first noise-free return.
    pub first: f64,
    /// Trial 0's noise-free return and its best.
    pub returns: (f64, f64),
    /// This iteration's exploration variance σ².
    pub variance: f64,
    /// Where learning runs and how fast.
    pub pace: String,
}

/// The figures of `job` to show now (`now_ms`: the lab's clock); asks for a
/// repaint when newer ones are due.
pub fn learn_figures(
    ui: &Ui,
    job: &LearnJob,
    shown: &mut Shown<LearnFigures>,
    now_ms: f64,
) -> LearnFigures {
    let (now, _) = job.returns();
    let latest = LearnFigures {
        iteration: job.iteration(),
        first: job.curve().first().map_or(now, |c| c.noise_free_return),
        returns: job.returns(),
        variance: job.variance(),
        pace: job.pace(),
    };
    // A run that stopped (paused or finished) shows where it stopped at once.
    if !job.is_running() {
        return shown.take(latest, now_ms);
    }
    let (figures, due_in_ms) = shown.refresh(latest, now_ms);
    if let Some(ms) = due_in_ms {
        ui.ctx()
            .request_repaint_after(std::time::Duration::from_secs_f64(ms.max(0.0) / 1e3));
    }
    figures
}

/// The run's progress bar, "iteration i of n" as shown in `figures`.
pub fn learn_progress_ui(ui: &mut Ui, job: &LearnJob, figures: &LearnFigures) {
    let (i, n) = figures.iteration;
    // With workers the bar counts iterations: the shown ones, as its text does.
    let fill = if job.workers() > 0 {
        i as f32 / n.max(1) as f32
    } else {
        job.iteration_progress()
    };
    figure_progress_ui(ui, fill, &format!("iteration {i} of {n}"));
}

/// The run's returns, σ² and pace.
pub fn learn_lines_ui(ui: &mut Ui, figures: &LearnFigures) {
    let (now, best) = figures.returns;
    let body = egui::TextStyle::Body;
    figure_label_ui(
        ui,
        &format!("return {now:.4}   best {best:.4}"),
        body.clone(),
    );
    figure_label_ui(ui, &format!("σ² = {:.1e}", figures.variance), body);
    figure_label_ui(ui, &figures.pace, egui::TextStyle::Small);
}

/// The fit's progress bar: its stage and how far it is.
pub fn fit_progress_ui(ui: &mut Ui, job: &FitJob) {
    let (done, total) = job.progress();
    let f = done as f32 / total.max(1) as f32;
    figure_progress_ui(ui, f, &format!("{}, {:.0} %", job.stage(), 100.0 * f));
}
