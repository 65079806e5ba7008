//! The teaching plots' axes: ticks on 1-2-5 steps, spaced for their labels
//! at the plot's size in pixels (egui_plot's powers of ten can leave a
//! 250 px plot with one label or none), decimals as the step needs them or
//! scientific notation for tiny and huge values, and no label at the very
//! ends of an axis, where it would be cut off by the plot's edge; and the
//! fixed-size plot they build on.

use std::ops::RangeInclusive;

use egui_plot::{AxisHints, GridInput, GridMark, Plot, uniform_grid_spacer};

use super::plot_key::tick_label;

/// Width of a digit or letter of a tick label, px (egui's body text, with room).
const LABEL_DIGIT_PX: f64 = 7.5;
/// Width of a sign or decimal point of a tick label, px.
const LABEL_MARK_PX: f64 = 4.5;
/// Space between two x-axis tick labels, px.
const X_LABEL_GAP_PX: f64 = 10.0;
/// Tick spacing below which egui_plot hides an x label, and above which it
/// shows it in full (not faded), px; labelled ticks are at least the end apart.
const X_LABEL_FADE_PX: std::ops::RangeInclusive<f32> = 30.0..=32.0;
/// Least distance between labelled ticks on the y axis, px (a line of small
/// text, 12.5 px in the lessons, and a gap).
const Y_LABEL_PX: f64 = 20.0;
/// Tick spacing below which egui_plot hides a y label, and above which it
/// shows it in full, px; labelled ticks are at least the end apart.
const Y_LABEL_FADE_PX: std::ops::RangeInclusive<f32> = 18.0..=20.0;
/// Most labelled ticks an axis gets (the first step tried is the span over this).
const MOST_TICKS: f64 = 6.0;
/// egui_plot's `base_step_size` is this many px in data units (its grid spacing's minimum).
const BASE_STEP_PX: f64 = 8.0;
/// Share of an axis at each end where no tick is labelled (a label there is half outside).
const END_SHARE: [f64; 2] = [0.07, 0.06];

/// A fixed-size plot without legend, zoom or drag; ticks via [`tick_label`].
pub fn small_plot(id: &str, height: f32) -> Plot<'static> {
    Plot::new(id.to_owned())
        .height(height.max(40.0))
        .allow_scroll(false)
        .allow_zoom(false)
        .allow_drag(false)
        .allow_boxed_zoom(false)
        .x_axis_formatter(tick_label)
        .y_axis_formatter(tick_label)
}

/// A [`small_plot`] with readable ticks on both axes, titled `x` and `y` (with units).
pub fn teaching_plot(id: &str, height: f32, x: &str, y: &str) -> Plot<'static> {
    let grid = |axis: usize| {
        uniform_grid_spacer(move |input: GridInput| {
            let per_px = input.base_step_size / BASE_STEP_PX;
            let step = tick_step(input.bounds, per_px, |step| match axis {
                0 => x_label_px(input.bounds, step),
                _ => Y_LABEL_PX,
            });
            // Minor lines a fifth of a step: too close to be labelled.
            [0.2 * step, step, 10.0 * step]
        })
    };
    small_plot(id, height)
        .custom_x_axes(vec![
            AxisHints::new_x()
                .label(x.to_owned())
                .formatter(|m, r| end_trimmed(m, r, END_SHARE[0]))
                .label_spacing(X_LABEL_FADE_PX),
        ])
        .custom_y_axes(vec![
            AxisHints::new_y()
                .label(y.to_owned())
                .formatter(|m, r| end_trimmed(m, r, END_SHARE[1]))
                .label_spacing(Y_LABEL_FADE_PX),
        ])
        .x_grid_spacer(grid(0))
        .y_grid_spacer(grid(1))
}

/// The least 1-2-5 step on `bounds` (data units, `per_px` of them a pixel)
/// that gives at most [`MOST_TICKS`] ticks and leaves `label_px(step)` px
/// between two of them.
fn tick_step(bounds: (f64, f64), per_px: f64, label_px: impl Fn(f64) -> f64) -> f64 {
    let mut step = nice_step((bounds.1 - bounds.0).abs() / MOST_TICKS);
    // 1-2-5 steps grow by at least twice: 60 tries span 18 decades.
    for _ in 0..60 {
        if per_px.is_nan() || per_px <= 0.0 || step >= label_px(step) * per_px {
            break;
        }
        step = nice_step(step * 1.5);
    }
    step
}

/// Room an x-axis label at `step` needs, px: the widest of the labels at the
/// axis' ends and a gap, and no less than egui_plot shows unfaded.
fn x_label_px(bounds: (f64, f64), step: f64) -> f64 {
    let width = |v: f64| {
        let value = (v / step).round() * step;
        let label = step_label(GridMark {
            value,
            step_size: step,
        });
        let px = |c: char| match c {
            '-' | '.' | '+' => LABEL_MARK_PX,
            _ => LABEL_DIGIT_PX,
        };
        label.chars().map(px).sum::<f64>()
    };
    let room = width(bounds.0).max(width(bounds.1)) + X_LABEL_GAP_PX;
    room.max(f64::from(*X_LABEL_FADE_PX.end()))
}

/// The 1, 2 or 5 × 10ᵏ at or above `raw` (1 for a degenerate input).
pub fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let power = 10f64.powf(raw.log10().floor());
    let m = raw / power;
    let k = [1.0, 2.0, 5.0]
        .into_iter()
        .find(|k| m <= k + 1e-9)
        .unwrap_or(10.0);
    k * power
}

/// [`step_label`], but empty within `share` of either end of `range`.
fn end_trimmed(mark: GridMark, range: &RangeInclusive<f64>, share: f64) -> String {
    let (lo, hi) = (*range.start(), *range.end());
    let margin = share * (hi - lo).abs();
    if mark.value < lo.min(hi) + margin || mark.value > lo.max(hi) - margin {
        return String::new();
    }
    step_label(mark)
}

/// A tick label with as many decimals as its step needs (0.005 → 3), or in
/// scientific notation when the step is below 10⁻³ or the value 10⁵ or more.
pub fn step_label(mark: GridMark) -> String {
    let step = mark.step_size.abs();
    let v = mark.value;
    if !(step.is_finite() && step > 0.0) || v.abs() < 0.5 * step {
        return "0".to_owned();
    }
    if step < 1e-3 || v.abs() >= 1e5 {
        let digits = (v.abs().log10().floor() - step.log10().floor()).clamp(0.0, 6.0) as usize;
        return format!("{v:.digits$e}");
    }
    let decimals = (-step.log10() - 1e-9).ceil().clamp(0.0, 12.0) as usize;
    fixed_label(v, decimals)
}

/// `format!("{v:.decimals$}")` for a tick value, a whole number of
/// 10⁻ᵈᵉᶜⁱᵐᵃˡˢ give or take round-off, through integer formatting, which
/// is cheaper than std's exact float formatting: egui_plot formats every
/// grid line's value, minor ones too, several times a drawing.
fn fixed_label(v: f64, decimals: usize) -> String {
    let scaled = (v * 10f64.powi(decimals as i32)).round();
    if !scaled.is_finite() || scaled.abs() >= 1e15 {
        return format!("{v:.decimals$}");
    }
    let digits = (scaled.abs() as u64).to_string();
    let sign = if scaled < 0.0 { "-" } else { "" };
    if decimals == 0 {
        return format!("{sign}{digits}");
    }
    let digits = format!("{digits:0>width$}", width = decimals + 1);
    let (whole, fraction) = digits.split_at(digits.len() - decimals);
    format!("{sign}{whole}.{fraction}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mark(value: f64, step_size: f64) -> GridMark {
        GridMark { value, step_size }
    }

    /// The integer path writes what std's float formatting writes, for the
    /// values a 1-2-5 grid puts its lines at, steps 10⁻³ to 10⁴.
    #[test]
    fn fixed_labels_match_std_on_grid_values() {
        for power in -3..=4 {
            for m in [1.0, 2.0, 5.0] {
                let step = m * 10f64.powi(power);
                let decimals = (-step.log10() - 1e-9).ceil().clamp(0.0, 12.0) as usize;
                for k in -300i32..=300 {
                    let v = f64::from(k) * step;
                    assert_eq!(
                        fixed_label(v, decimals),
                        format!("{v:.decimals$}"),
                        "{v} at {step}"
                    );
                }
            }
        }
        assert_eq!(fixed_label(-0.35, 2), "-0.35");
        assert_eq!(fixed_label(0.05, 3), "0.050");
        assert_eq!(fixed_label(1e300, 2), format!("{:.2}", 1e300));
    }

    #[test]
    fn labels_have_the_steps_decimals_and_tiny_steps_go_scientific() {
        assert_eq!(step_label(mark(0.155, 0.005)), "0.155");
        assert_eq!(step_label(mark(4.8, 0.2)), "4.8");
        assert_eq!(step_label(mark(-0.4, 0.1)), "-0.4");
        assert_eq!(step_label(mark(1e-9, 0.1)), "0");
        assert_eq!(step_label(mark(2e-5, 1e-5)), "2e-5");
        assert_eq!(step_label(mark(1.5e-4, 5e-5)), "1.5e-4");
        assert_eq!(nice_step(0.15), 0.2);
        assert_eq!(nice_step(0.00085), 0.001);
        assert_eq!(nice_step(3.0), 5.0);
    }

    /// The (θ, φ) plane with equal axis scales: θ over −0.6..0.6 rad on
    /// 230 px. A step of span / 4 rounded up (0.5) labelled only 0.
    #[test]
    fn an_equal_aspect_phase_plane_gets_several_labels() {
        let bounds = (-0.6, 0.6);
        let per_px = 1.2 / 230.0;
        let x = tick_step(bounds, per_px, |s| x_label_px(bounds, s));
        assert_eq!(x, 0.2);
        let y = tick_step((-0.5, 0.5), 1.0 / 200.0, |_| Y_LABEL_PX);
        // The phone's field: 1.03 rad on 115 px still gets 0.2 (22 px apart).
        assert_eq!(
            tick_step((-0.515, 0.515), 1.03 / 115.0, |_| Y_LABEL_PX),
            0.2
        );
        assert!(x / per_px >= f64::from(*X_LABEL_FADE_PX.end()));
        assert_eq!(y, 0.2);
        let inside = |step: f64| {
            let r = bounds.0..=bounds.1;
            (-10..=10)
                .map(|k| f64::from(k) * step)
                .filter(|&v| !end_trimmed(mark(v, step), &r, END_SHARE[0]).is_empty())
                .count()
        };
        assert!(inside(x) >= 3, "{} labels", inside(x));
        // A label of "0.1535" width needs a coarser step on a narrow plot.
        let narrow = tick_step((0.1505, 0.1565), 0.006 / 120.0, |s| {
            x_label_px((0.1505, 0.1565), s)
        });
        assert!(narrow / (0.006 / 120.0) >= x_label_px((0.1505, 0.1565), narrow));
    }

    #[test]
    fn no_label_at_the_ends_of_an_axis() {
        let r = 0.1..=0.2;
        assert_eq!(end_trimmed(mark(0.1, 0.02), &r, 0.07), "");
        assert_eq!(end_trimmed(mark(0.2, 0.02), &r, 0.07), "");
        assert_eq!(end_trimmed(mark(0.12, 0.02), &r, 0.07), "0.12");
    }
}
