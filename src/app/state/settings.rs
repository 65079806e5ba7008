//! Every setting's range and check, in one place. The panel's sliders, the
//! page URL, stored settings and `lcl_command` all reach the state through
//! `Lab::apply`, which checks each value here; a value outside its range is
//! refused with a message naming the range, never clamped. Physical
//! parameters pass the core's one range table (`model::limits`, shared with
//! the CLI and policy files) first, then the slider's narrower range.

use std::ops::RangeInclusive;

use crate::control::PolicyForm;
use crate::model::Case;
use crate::model::limits;
use crate::sim::DisturbanceKind;

/// Slope slider range, rad.
pub const SLOPE_RANGE: RangeInclusive<f64> = -0.01..=0.02;
/// Foot-mass slider range, kg.
pub const FOOT_MASS_RANGE: RangeInclusive<f64> = 1e-4..=0.2;
/// Push range, a fraction of θ̇ or φ̇ (θ̇ ← θ̇(1 − mag)).
pub const PUSH_RANGE: RangeInclusive<f64> = -0.3..=0.3;
/// The virtual-gravity slider's range γ_v, rad (inside the core's
/// [`crate::control::virtual_gravity::VIRTUAL_SLOPE`]).
pub const VIRTUAL_SLOPE_RANGE: RangeInclusive<f64> = -0.01..=0.03;
/// γ_v at first: the reference slope, so on flat ground the walker walks
/// the reference passive gait.
pub const VIRTUAL_SLOPE_DEFAULT: f64 = 0.004;
/// Playback speed range, × real time.
pub const SPEED_RANGE: RangeInclusive<f64> = 0.1..=4.0;
/// Exploration-variance slider range σ².
pub const VARIANCE_RANGE: RangeInclusive<f64> = 1e-13..=1e-3;
/// σ²_end = σ²_start / this (1e-5 of it; dividing keeps round values: 1e-8 → 1e-13).
pub const VARIANCE_DROP: f64 = 1e5;
/// Smallest σ²_end (σ²_start × 1e-5 at the slider's smallest σ²).
pub const VARIANCE_END_MIN: f64 = 1e-18;
/// Largest batch.
pub const BATCH_MAX: usize = 1000;
/// Most iterations of a run.
pub const ITERATIONS_MAX: usize = 500;
/// Longest horizon, steps.
pub const HORIZON_MAX: usize = 100;
/// Largest seed (a drag field holds it exactly).
pub const SEED_MAX: u64 = u32::MAX as u64;
/// Largest reward weight.
pub const WEIGHT_MAX: f64 = 1000.0;
/// The default seed of the exploration noise (a run is reproducible).
pub const DEFAULT_SEED: u64 = 1;
/// Most trials of one run in the page.
pub const MAX_TRIALS: usize = 10;
/// Most web workers the page starts.
pub const MAX_WORKERS: usize = crate::app::jobs::MAX_WORKERS;
/// Longest notice shown, characters: a long query is summed up, not echoed.
pub const MAX_NOTICE_CHARS: usize = 600;

/// `x` for a message: plain for ordinary magnitudes, else scientific (1e-13).
pub fn readable(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-3..1e4).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

fn in_range(name: &str, unit: &str, v: f64, range: &RangeInclusive<f64>) -> Result<f64, String> {
    if v.is_finite() && range.contains(&v) {
        Ok(v)
    } else {
        Err(format!(
            "{name} {} is outside {}…{}{unit}",
            readable(v),
            readable(*range.start()),
            readable(*range.end())
        ))
    }
}

/// Slope γ in rad: a physical slope (the core's range table, as for the
/// CLI and policy files), inside the slider range.
pub fn slope(v: f64) -> Result<f64, String> {
    limits::SLOPE.check(v).map_err(|e| e.to_string())?;
    in_range("slope", " rad", v, &SLOPE_RANGE)
}

/// Foot mass in kg: a physical mass (the core's range table), inside the slider range.
pub fn foot_mass(v: f64) -> Result<f64, String> {
    limits::FOOT_MASS.check(v).map_err(|e| e.to_string())?;
    in_range("foot_mass", " kg", v, &FOOT_MASS_RANGE)
}

/// Push magnitude, a fraction of θ̇.
pub fn push(v: f64) -> Result<f64, String> {
    in_range("push", "", v, &PUSH_RANGE)
}

/// The virtual slope γ_v, rad: the core's limit first, then the slider's range.
pub fn virtual_slope(v: f64) -> Result<f64, String> {
    crate::control::virtual_gravity::VIRTUAL_SLOPE
        .check(v)
        .map_err(|e| e.to_string())?;
    in_range("virtual slope", "rad", v, &VIRTUAL_SLOPE_RANGE)
}

/// Playback speed, × real time.
pub fn speed(v: f64) -> Result<f64, String> {
    in_range("speed", "×", v, &SPEED_RANGE)
}

/// Exploration variance σ², inside the slider range.
pub fn variance(v: f64) -> Result<f64, String> {
    in_range("variance", "", v, &VARIANCE_RANGE)
}

/// A whole number in `lo..=hi`.
pub fn whole(name: &str, n: usize, lo: usize, hi: usize) -> Result<usize, String> {
    if (lo..=hi).contains(&n) {
        Ok(n)
    } else {
        Err(format!("{name} {n} is not a whole number in {lo}..={hi}"))
    }
}

/// A reward weight in 0..=[`WEIGHT_MAX`].
pub fn weight(name: &str, v: f64) -> Result<f64, String> {
    if v.is_finite() && (0.0..=WEIGHT_MAX).contains(&v) {
        Ok(v)
    } else {
        Err(format!(
            "{name} {} is not a number in 0..={WEIGHT_MAX}",
            readable(v)
        ))
    }
}

/// "pf" or "unconstrained".
pub fn form(s: &str) -> Result<PolicyForm, String> {
    match s {
        "pf" => Ok(PolicyForm::Pf),
        "unconstrained" => Ok(PolicyForm::Unconstrained),
        other => Err(format!("param {other:?}: expected pf or unconstrained")),
    }
}

/// Which velocity a push scales: "theta-dot" or "phi-dot".
pub fn push_kind(s: &str) -> Result<DisturbanceKind, String> {
    DisturbanceKind::parse(s)
        .map_err(|_| format!("push_kind {:?}: expected theta-dot or phi-dot", short(s)))
}

/// One of the three thesis cases.
pub fn case(s: &str) -> Result<Case, String> {
    match Case::parse(s) {
        Ok(c) if c != Case::Custom => Ok(c),
        _ => Err(format!(
            "case {s:?}: expected reference, slope-modified or mass-modified"
        )),
    }
}

/// A number as text (for the URL), then `check`.
pub fn number_text(
    name: &str,
    s: &str,
    check: fn(f64) -> Result<f64, String>,
) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .map_err(|_| format!("{name} {:?} is not a number", short(s)))
        .and_then(check)
}

/// A whole number as text (for the URL) in `lo..=hi`.
pub fn whole_text(name: &str, s: &str, lo: usize, hi: usize) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(n) => whole(name, n, lo, hi),
        Err(_) => Err(format!(
            "{name} {:?} is not a whole number in {lo}..={hi}",
            short(s)
        )),
    }
}

/// At most 40 characters of `s` for a message ("…" marks the cut).
pub fn short(s: &str) -> String {
    const MAX: usize = 40;
    if s.chars().count() <= MAX {
        s.to_owned()
    } else {
        s.chars().take(MAX).chain(std::iter::once('…')).collect()
    }
}

/// Joins notices into one line of at most [`MAX_NOTICE_CHARS`]: the first
/// ones in full, then how many more there were.
pub fn notice_line(notices: &[String]) -> Option<String> {
    let mut out = String::new();
    for (i, n) in notices.iter().enumerate() {
        let sep = if out.is_empty() { "" } else { "; " };
        if out.chars().count() + sep.len() + n.chars().count() > MAX_NOTICE_CHARS {
            if out.is_empty() {
                out = n
                    .chars()
                    .take(MAX_NOTICE_CHARS)
                    .chain(std::iter::once('…'))
                    .collect();
                if notices.len() > 1 {
                    out.push_str(&format!("; and {} more", notices.len() - 1));
                }
                return Some(out);
            }
            let more = notices.len() - i;
            out.push_str(&format!("{sep}and {more} more"));
            return Some(out);
        }
        out.push_str(sep);
        out.push_str(n);
    }
    (!out.is_empty()).then_some(out)
}
