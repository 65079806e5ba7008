//! The sentences of the controller's plots: the (θ, φ) plane with the
//! policy's field, the stride's energies and torques, the learning curve and
//! the field's work per step.

use super::{count, num};
use crate::app::jobs::{LearnJob, Overlay, PfBudget};
use crate::app::lessons::step_work::StepWorkLog;
use crate::app::walker::WalkerSim;
use crate::sim::Sample;

/// The current stride's samples (none before the first).
fn samples(sim: &WalkerSim) -> &[Sample] {
    sim.stride().map_or(&[], |s| s.samples.as_slice())
}

/// The least and largest of `xs` ("–" for none).
fn range_words(xs: impl Iterator<Item = f64>, decimals: usize) -> (String, String) {
    let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
        (lo.min(x), hi.max(x))
    });
    (num(lo, decimals), num(hi, decimals))
}

/// The (θ, φ) plane: the walker's strides, and the policy's `overlay` if any.
pub fn field(sim: &WalkerSim, overlay: Option<&Overlay>) -> String {
    let strides = sim.phase_history().filter(|s| !s.is_empty()).count();
    let policy = match (sim.policy(), overlay) {
        (None, _) => "no policy, so no torque field".to_owned(),
        (Some(_), None) => "the policy's field is being computed".to_owned(),
        (Some(p), Some(o)) => format!(
            "the {} policy's torque arrows τ(q), up to {:.1e} N·m{}",
            p.form().as_str(),
            o.max_torque,
            if o.contours.is_empty() {
                ""
            } else {
                ", with contours of its potential ψ"
            }
        ),
    };
    format!(
        "Phase plane (θ, φ): the walker's last {} beside the passive reference; {policy}.",
        count(strides, "stride", "strides")
    )
}

/// The PF budget in words.
fn budget_words(budget: PfBudget) -> String {
    match budget {
        PfBudget::None => String::new(),
        PfBudget::Scanning(f) => format!(
            "; the potential field's budget max ψ − min ψ is being computed ({:.0} %)",
            100.0 * f
        ),
        PfBudget::Done(b) => format!(
            "; the potential field's budget max ψ − min ψ is {} J",
            num(b, 4)
        ),
        PfBudget::Earlier(b) => format!(
            "; the potential field's budget max ψ − min ψ of the current policy is not known \
             yet; an earlier policy's was {} J",
            num(b, 4)
        ),
    }
}

/// The current stride's energies, its work and the PF `budget`.
pub fn energy(sim: &WalkerSim, budget: PfBudget) -> String {
    let (Some(stride), Some(first), Some(last)) =
        (sim.stride(), samples(sim).first(), samples(sim).last())
    else {
        return "Energy: no stride yet.".to_owned();
    };
    let e0 = first.potential + first.kinetic;
    let (lo, hi) = range_words(samples(sim).iter().map(|p| p.potential + p.kinetic - e0), 4);
    format!(
        "Energy over the current stride: E₀ = {} J at its start; E − E₀ runs from {lo} to {hi} J \
         and ends at {} J; the actuators did {} J of work{}.",
        num(e0, 4),
        num(last.potential + last.kinetic - e0, 4),
        num(stride.work, 4),
        budget_words(budget)
    )
}

/// The current stride's joint torques.
pub fn torques(sim: &WalkerSim) -> String {
    let s = samples(sim);
    if s.is_empty() {
        return "Torques: no stride yet.".to_owned();
    }
    if s.iter().all(|p| p.torque == [0.0, 0.0]) {
        return "Torques over the current stride: both zero, the walker is passive.".to_owned();
    }
    let (a_lo, a_hi) = range_words(s.iter().map(|p| p.torque[0]), 3);
    let (h_lo, h_hi) = range_words(s.iter().map(|p| p.torque[1]), 3);
    format!(
        "Torques over the current stride: ankle τ_θ from {a_lo} to {a_hi} N·m, hip τ_φ from \
         {h_lo} to {h_hi} N·m."
    )
}

/// The learning curve of `job`, with `earlier` runs kept.
pub fn learning(job: Option<&LearnJob>, earlier: usize) -> String {
    let runs = if earlier == 0 {
        String::new()
    } else {
        format!(
            "; {} shown too",
            count(earlier, "earlier run", "earlier runs")
        )
    };
    let Some(job) = job else {
        return format!("Learning curve: no learning run yet{runs}.");
    };
    let (done, total) = job.iteration();
    let state = if job.is_finished() {
        "finished"
    } else if job.is_running() {
        "running"
    } else {
        "paused"
    };
    let start = job.curve().first().map(|c| c.noise_free_return);
    let (now, best) = job.returns();
    let trials = match job.trial_count() {
        0 | 1 => String::new(),
        n => format!("; {n} trials, their mean ± std as a band"),
    };
    format!(
        "Learning curve: {done} of {total} iterations, {state}; the noise-free return J went \
         from {} to {}, best {}{trials}{runs}.",
        num(start.unwrap_or(f64::NAN), 3),
        num(now, 3),
        num(best, 3)
    )
}

/// The field's work in each stance phase against its bound, and the running total.
pub fn step_work(log: &StepWorkLog) -> String {
    if log.count() == 0 {
        return "Work per step: no step logged yet.".to_owned();
    }
    let most = log
        .steps()
        .map(|s| s.work)
        .fold(f64::NEG_INFINITY, f64::max);
    let bounds = if log.steps().any(|s| s.bound.is_none()) {
        "its bounds ψ(q₀) − min ψ are being computed"
    } else if log.all_within_bounds() {
        "every step within its bound ψ(q₀) − min ψ"
    } else {
        "some step above its bound ψ(q₀) − min ψ"
    };
    let budget = log.budget().map_or(String::new(), |b| {
        format!(" against max ψ − min ψ = {} J", num(b, 4))
    });
    format!(
        "Work per step: {}; the field did at most {} J in one step, {bounds}; in total {} J{budget}.",
        count(log.count(), "step", "steps"),
        num(most, 4),
        num(log.total(), 4)
    )
}
