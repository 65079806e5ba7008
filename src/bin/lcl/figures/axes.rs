//! The axes of `lcl figures`: data ranges, tick labels that tell their ticks
//! apart (no "0.0" on every tick, no "−0.0"), and equal scales.

/// The data's range on one axis, padded by 5 % (a unit range around a
/// constant); non-finite values (line breaks) are skipped.
pub fn range(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1e-9)
    };
    Some((lo - pad, hi + pad))
}

/// The label of tick `v` on an axis over `(lo, hi)`, with as many decimals as
/// ticks about a tenth of the span apart need; in scientific notation where
/// the axis' values are all below 1e-3 or reach 1e5; exactly "0" at zero.
pub fn tick(v: f64, (lo, hi): (f64, f64)) -> String {
    let step = (hi - lo).abs() / 10.0;
    if !(step > 0.0 && v.is_finite()) {
        return format!("{v}");
    }
    if v.abs() < step * 1e-6 {
        return "0".into();
    }
    let big = lo.abs().max(hi.abs());
    let decimals = |x: f64| (-x.log10()).ceil().clamp(0.0, 12.0) as usize;
    if !(1e-3..1e5).contains(&big) {
        let e = big.log10().floor() as i32;
        let unit = 10f64.powi(e);
        let d = decimals(step / unit).min(4);
        format!("{:.d$}e{e}", v / unit)
    } else {
        let d = decimals(step);
        format!("{v:.d$}")
    }
}

/// The ranges widened about their centres so that one unit spans as many
/// pixels along x as along y in a plotting area of `px` = (width, height).
pub fn equal_scale(x: (f64, f64), y: (f64, f64), px: (f64, f64)) -> ((f64, f64), (f64, f64)) {
    let per_px = ((x.1 - x.0) / px.0).max((y.1 - y.0) / px.1);
    let around = |r: (f64, f64), n: f64| {
        let c = 0.5 * (r.0 + r.1);
        (c - 0.5 * per_px * n, c + 0.5 * per_px * n)
    };
    (around(x, px.0), around(y, px.1))
}
