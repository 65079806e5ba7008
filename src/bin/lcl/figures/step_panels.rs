//! The panels of one step over time (Figs. 4, 6, 8, 11, 15): the control
//! torques, and the energy in three panels, each on an axis of its own
//! magnitude: V and E (~10 J), T (≤ 0.12 J) and E − E₀ (mJ), so T's swing
//! and the few mJ a policy puts in (the energy bound above E₀) can be read.

use limit_cycle_lab::sim::Sample;

use super::field::{NO_TORQUE, ROUND_OFF_TORQUE};
use super::palette;
use super::plot::{Kind, Panel, Series};

/// The torque axis of a round-off trace, N·m (the fitted torques reach ~0.07).
const ROUND_OFF_RANGE: (f64, f64) = (-0.01, 0.01);

/// |E − E₀| below this, mJ (1e-9 J), is integration error: no work is done.
const CONSERVED_MJ: f64 = 1e-6;
/// What an E − E₀ panel without work says.
const NO_WORK: &str = "no work: |E − E₀| < 1e-9 J";
/// Its axis, mJ: the range of the fitted policies' ~12 mJ a step.
const CONSERVED_RANGE_MJ: (f64, f64) = (-2.0, 14.0);

fn largest(values: impl Iterator<Item = f64>) -> f64 {
    values.map(f64::abs).fold(0.0, f64::max)
}

/// τ_θ and τ_φ over a step; a round-off trace on a fixed range, said so.
pub fn torques(samples: &[Sample]) -> Panel {
    let trace = |k: usize, name: &str| {
        let max = largest(samples.iter().map(|s| s.torque[k]));
        Series::new(
            format!("{name}, max |τ| {max:.2e} N·m"),
            Kind::Line,
            samples.iter().map(|s| (s.t, s.torque[k])).collect(),
        )
    };
    let series = vec![trace(0, "τ_θ (ankle)"), trace(1, "τ_φ (hip)")];
    let max = largest(samples.iter().flat_map(|s| s.torque));
    let mut panel = Panel::new("torque (N·m)", series);
    if max < ROUND_OFF_TORQUE {
        panel.note = Some(NO_TORQUE.into());
        panel.y_range = Some(ROUND_OFF_RANGE);
    }
    panel
}

/// V, T and E = V + T over a step (Fig. 4's three curves): V and E on one
/// axis, T on its own (on theirs it would span a few pixels), and below them
/// E − E₀ in mJ (E₀ at the step's start): the work the controller has done so far.
pub fn energy(samples: &[Sample]) -> Vec<Panel> {
    let pick = |f: fn(&Sample) -> f64| samples.iter().map(|s| (s.t, f(s))).collect();
    let top = Panel::new(
        "V, E (J)",
        vec![
            Series::new("V (potential)", Kind::Line, pick(|s| s.potential))
                .with_look(palette::nth(0)),
            Series::new("E = V + T", Kind::Line, pick(|s| s.potential + s.kinetic))
                .with_look(palette::nth(2)),
        ],
    );
    let kinetic = Panel::new(
        "T (J)",
        vec![
            Series::new("T (kinetic)", Kind::Line, pick(|s| s.kinetic)).with_look(palette::nth(1)),
        ],
    );
    let e0 = samples
        .first()
        .map_or(f64::NAN, |s| s.potential + s.kinetic);
    let rise: Vec<(f64, f64)> = samples
        .iter()
        .map(|s| (s.t, 1e3 * (s.potential + s.kinetic - e0)))
        .collect();
    let (lo, hi) = rise
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.1), hi.max(p.1))
        });
    let label = format!(
        "E − E₀, max {} mJ, min {} mJ (E₀ = {e0:.4} J)",
        millijoules(hi),
        millijoules(lo)
    );
    let mut bottom = Panel::new("E − E₀ (mJ)", vec![Series::new(label, Kind::Line, rise)]);
    if lo.abs().max(hi.abs()) < CONSERVED_MJ {
        bottom.note = Some(NO_WORK.into());
        bottom.y_range = Some(CONSERVED_RANGE_MJ);
    }
    vec![top, kinetic, bottom]
}

/// A number of mJ for the legend: two decimals, or two digits below 0.01.
fn millijoules(x: f64) -> String {
    if x == 0.0 || x.abs() >= 0.01 {
        format!("{x:.2}")
    } else {
        format!("{x:.1e}")
    }
}
