//! Checks of settings that arrive from outside the panel (`lcl_command`, the
//! page URL): a value outside its slider range is refused with a message,
//! never clamped.

use std::ops::RangeInclusive;

use super::controls::{FOOT_MASS_RANGE, SLOPE_RANGE};
use super::learn_settings::VARIANCE_RANGE;
use crate::control::PolicyForm;
use crate::model::Case;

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

/// Slope γ in rad, inside the slider range.
pub fn slope(v: f64) -> Result<f64, String> {
    in_range("slope", " rad", v, &SLOPE_RANGE)
}

/// Foot mass in kg, inside the slider range.
pub fn foot_mass(v: f64) -> Result<f64, String> {
    in_range("foot_mass", " kg", v, &FOOT_MASS_RANGE)
}

/// Exploration variance σ², inside the slider range.
pub fn variance(v: f64) -> Result<f64, String> {
    in_range("variance", "", v, &VARIANCE_RANGE)
}

/// "pf" or "unconstrained".
pub fn param(s: &str) -> Result<PolicyForm, String> {
    match s {
        "pf" => Ok(PolicyForm::Pf),
        "unconstrained" => Ok(PolicyForm::Unconstrained),
        other => Err(format!("param {other:?}: expected pf or unconstrained")),
    }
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
        .map_err(|_| format!("{name} {s:?} is not a number"))
        .and_then(check)
}
