//! A slider's value as a screen reader should say it, with its unit
//! ("0.0040 rad", "1.0×"), and how fine a step it takes.
//!
//! egui gives a slider a bare number; the number field beside it (a
//! `SpinButton`) shows it as the page does (its decimals, a suffix such as
//! "×"), and the slider's label ends with the unit in parentheses, as in
//! "slope γ (rad)".

/// The unit at the end of a label in parentheses: "slope γ (rad)" → "rad".
pub fn unit_of(label: &str) -> Option<&str> {
    let inner = label.trim_end().strip_suffix(')')?;
    let open = inner.rfind('(')?;
    let unit = inner[open + 1..].trim();
    (!unit.is_empty() && unit.chars().count() <= 12).then_some(unit)
}

/// `number` (the field's text, or `value` written out) with the unit of
/// `label` after it, unless the text already ends with that unit or its
/// first word ("1.0×" for "(× real time)").
pub fn value_text(number: Option<&str>, value: f64, label: Option<&str>) -> String {
    let number = match number {
        Some(t) if !t.trim().is_empty() => t.trim().to_owned(),
        _ => short_number(value),
    };
    let has_unit = |unit: &str| {
        number.ends_with(unit)
            || unit
                .split_whitespace()
                .next()
                .is_some_and(|w| number.ends_with(w))
    };
    match label.and_then(unit_of) {
        Some(unit) if !has_unit(unit) => format!("{number} {unit}"),
        _ => number,
    }
}

/// `value` in at most four significant digits, without trailing zeros:
/// 0.004 → "0.004", 1.25 → "1.25", 1e-8 → "1e-8".
pub fn short_number(value: f64) -> String {
    if !value.is_finite() {
        return format!("{value}");
    }
    if value == 0.0 {
        return "0".to_owned();
    }
    let magnitude = value.abs().log10().floor();
    if !(-4.0..6.0).contains(&magnitude) {
        let text = format!("{value:.3e}");
        let (mantissa, exponent) = text.split_once('e').unwrap_or((text.as_str(), "0"));
        return format!("{}e{exponent}", trim_zeros(mantissa));
    }
    let decimals = (3.0 - magnitude).max(0.0) as usize;
    trim_zeros(&format!("{value:.decimals$}")).to_owned()
}

fn trim_zeros(text: &str) -> &str {
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        text
    }
}

/// The smallest change the field's text shows: 10^-d for d decimals
/// ("0.0040" → 1e-4); none for a text in exponent form or without a number.
/// egui rounds a slider's value to the decimals it shows, so a finer step
/// would be lost.
pub fn shown_resolution(number: &str) -> Option<f64> {
    let digits: String = number
        .chars()
        .skip_while(|c| !c.is_ascii_digit() && *c != '.')
        .take_while(|c| c.is_ascii_digit() || *c == '.')
        .collect();
    if digits.is_empty() || number.contains(['e', 'E']) {
        return None;
    }
    let decimals = digits.split_once('.').map_or(0, |(_, d)| d.len());
    Some(1.0 / 10f64.powi(decimals as i32))
}

/// The fine step (Shift with an arrow key): a tenth of `step`, the value an
/// arrow key moves, but never below `resolution`.
pub fn fine_step(step: f64, resolution: Option<f64>) -> f64 {
    let tenth = step / 10.0;
    resolution.map_or(tenth, |r| tenth.max(r))
}
