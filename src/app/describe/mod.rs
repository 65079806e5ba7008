//! Each plot's text alternative (WCAG 1.1.1): a sentence made from the data
//! it draws, for its accessible name (the page refreshes it at most once a
//! second), and its data as a CSV table ([`tables`]). Plain Rust on the
//! lab's parts, tested natively; the sentences say what a sighted student
//! reads off the picture: where the orbit is, how many strides, what the
//! scan found, what learning has reached.

mod control;
mod gait;
pub mod tables;

pub use control::{energy, field, learning, step_work, torques};
pub use gait::{basin, bifurcation, convergence, eigenvalues, portrait, return_map};

use crate::app::lessons::{LessonState, Plot};
use crate::app::state::{AppState, Resources};

/// The sentence for `plot` from the lab's state, resources and lessons.
pub fn describe(plot: Plot, s: &AppState, res: &Resources, lessons: &LessonState) -> String {
    let sim = &s.walker;
    // A cycle or attractor of an earlier model would describe the wrong gait.
    let cycle = s.cycle.last().filter(|_| s.cycle.is_current());
    let attractor = s.attractor.last().filter(|_| s.attractor.is_current());
    match plot {
        Plot::Portrait => portrait(sim, cycle, s.portrait_swing),
        Plot::ReturnMap => return_map(sim, cycle, attractor),
        Plot::Convergence => convergence(sim, cycle),
        Plot::Eigenvalues => eigenvalues(cycle),
        Plot::Bifurcation => bifurcation(s.gait.bifurcation.as_ref(), sim.params().slope),
        Plot::Basin => {
            let scan = s.scan.as_ref();
            let points = scan.map(|j| j.scanned());
            let points = points.or(res.training.as_ref().map(|t| t.points.as_slice()));
            basin(
                points.unwrap_or(&[]),
                scan.map(|j| j.progress()),
                sim.start(),
            )
        }
        Plot::Field => field(sim, s.overlay.shown(sim.policy())),
        Plot::Energy => energy(sim, s.overlay.budget(sim.policy())),
        Plot::StepWork => step_work(&lessons.progress.work_log),
        Plot::Torque => torques(sim),
        Plot::Learning => learning(s.learning.job.as_ref(), s.learning.runs.list().len()),
    }
}

/// `x` with `decimals` decimals, "–" when not finite.
fn num(x: f64, decimals: usize) -> String {
    if x.is_finite() {
        format!("{x:.decimals$}")
    } else {
        "–".to_owned()
    }
}

/// "1 stride", "3 strides".
fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}
