//! What the page has seen for the open lesson's task, as short cues under
//! it (feedback, not instructions): (seen, what).

use super::progress::{self, ChosenStart, TaskProgress};
use crate::synthesis::training::BasinOutcome;

fn at(slope: Option<f64>) -> String {
    slope.map_or(String::new(), |g| format!(" (γ = {g:.4} rad)"))
}

/// Where a chosen start came from, in words.
pub fn chosen_words(c: &ChosenStart) -> String {
    let what = |outcome| match outcome {
        BasinOutcome::Converged => "green: converged within 10 steps in the scan",
        BasinOutcome::Walked => "yellow: walked, not converged within 10 steps",
        BasinOutcome::Fell => "red: fell in the scan",
    };
    match c.cell {
        Some(cell) => format!(
            "started from the scanned cell θ₀ = {:.3} rad, dθ₀/dt = {:.3} rad/s ({})",
            cell.theta,
            cell.theta_dot,
            what(cell.outcome)
        ),
        None => format!(
            "started from θ₀ = {:.4} rad, dθ₀/dt = {:.4} rad/s (not a scanned cell)",
            c.state.theta, c.state.theta_dot
        ),
    }
}

/// The cues of lesson `index`'s task.
pub fn cues(index: usize, p: &TaskProgress) -> Vec<(bool, String)> {
    match index {
        0 => vec![
            (
                p.walked_on.is_some(),
                format!(
                    "{} steps on one slope{}",
                    progress::WALK_STEPS,
                    at(p.walked_on)
                ),
            ),
            (
                p.stopped_on.is_some(),
                format!("a slope where it falls or runs down{}", at(p.stopped_on)),
            ),
        ],
        1 => vec![
            (p.pushed_at.is_some(), "a push".to_owned()),
            (p.recovered, "back on the cycle".to_owned()),
        ],
        2 => vec![(
            p.doubling_at.is_some(),
            format!("a gait that is no longer period one{}", at(p.doubling_at)),
        )],
        3 => basin_cues(p),
        4 => vec![(
            p.fitted_walked,
            format!(
                "{} steps on flat ground with the controller",
                progress::FITTED_STEPS
            ),
        )],
        5 => work_cues(p),
        _ => vec![(
            p.gain.is_some_and(|g| g > 0.0),
            p.gain.map_or("the return rises".to_owned(), |g| {
                format!("return gained {g:+.3}")
            }),
        )],
    }
}

fn basin_cues(p: &TaskProgress) -> Vec<(bool, String)> {
    let mut out = vec![
        (p.start_fell, "a start that falls".to_owned()),
        (p.start_converged, "a start that converges".to_owned()),
    ];
    if let Some(c) = &p.chosen {
        let watching = if p.start_pending { ", watching…" } else { "" };
        out.push((true, format!("{}{watching}", chosen_words(c))));
    }
    out
}

fn work_cues(p: &TaskProgress) -> Vec<(bool, String)> {
    let log = &p.work_log;
    let budget = log.budget();
    let within = log.count() >= progress::WORK_STEPS && log.all_within_bounds();
    let total = match budget {
        Some(b) => format!(
            "the running total {:.4} J passes max ψ − min ψ = {b:.4} J",
            log.total()
        ),
        None => "the running total passes max ψ − min ψ".to_owned(),
    };
    vec![
        (
            within,
            format!(
                "{} steps of the potential field, each under its bound ψ(q₀) − min ψ",
                log.count()
            ),
        ),
        (budget.is_some_and(|b| log.total() > b), total),
    ]
}
