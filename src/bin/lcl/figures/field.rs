//! A policy's torque field over the (θ, φ) plane (Figs. 5, 7, 10, 12, 14):
//! arrows of length ∝ |τ| with heads, the PF's ψ contours, and the step's
//! path; a field of round-off torques is said in words instead.

use limit_cycle_lab::control::Policy;
use limit_cycle_lab::math::contour::{Grid, levels, marching_squares};
use limit_cycle_lab::sim::{Controller, Sample};

use super::palette::{self, Look, Marker};
use super::plot::{Kind, Panel, Series};

/// Torques below this, N·m, are round-off: a fit that needs no torque.
pub const ROUND_OFF_TORQUE: f64 = 1e-9;
/// What a figure shows where every torque is round-off.
pub const NO_TORQUE: &str = "no torque (|τ| < 1e-9 N·m)";

/// The (θ, φ) window of the arrows and contours, rad (about the steps'
/// reach; beyond it the fits extrapolate), in square cells of `CELL` rad.
const WINDOW: ([f64; 2], [f64; 2]) = ([-0.24, -0.4], [0.24, 0.4]);
const CELLS: [usize; 2] = [12, 20];
const CELL: f64 = 0.04;
/// The longest arrow as a fraction of a cell.
const LONGEST: f64 = 0.9;
/// Contour levels of ψ.
const LEVELS: usize = 12;

fn look(color: plotters::style::RGBColor) -> Look {
    Look {
        color,
        marker: Marker::Circle,
        size: 2,
    }
}

/// The policy's field, the PF's contours and the step's (θ, φ) path.
pub fn field(policy: &Policy, samples: &[Sample]) -> Panel {
    let lo = WINDOW.0;
    let node = |i: usize, j: usize| [lo[0] + i as f64 * CELL, lo[1] + j as f64 * CELL];
    let at: Vec<([f64; 2], [f64; 2])> = (0..=CELLS[0])
        .flat_map(|i| (0..=CELLS[1]).map(move |j| node(i, j)))
        .map(|q| (q, policy.torque(q)))
        .collect();
    let size = |t: &[f64; 2]| t[0].hypot(t[1]);
    let big = at.iter().map(|(_, t)| size(t)).fold(0.0, f64::max);
    let mut series = Vec::new();
    let mut note = None;
    if big < ROUND_OFF_TORQUE {
        note = Some(NO_TORQUE.to_string());
    } else {
        let scale = LONGEST * CELL / big;
        let arrows = at
            .iter()
            .filter(|(_, t)| size(t) >= ROUND_OFF_TORQUE)
            .flat_map(|(q, t)| [(q[0], q[1]), (q[0] + scale * t[0], q[1] + scale * t[1])])
            .collect();
        let label = format!("torque (τ_θ, τ_φ), length ∝ |τ|: longest {big:.2e} N·m");
        series.push(Series::new(label, Kind::Arrows, arrows).with_look(look(palette::ARROW_GREY)));
        series.extend(contours(policy));
    }
    let path = samples
        .iter()
        .map(|s| (s.state.theta, s.state.phi))
        .collect();
    series.push(Series::new("step (θ, φ)", Kind::Line, path).with_look(look(palette::VERMILLION)));
    Panel {
        note,
        ..Panel::new("φ (rad)", series)
    }
}

/// The PF's contour lines of ψ in the window (`None` for the unconstrained form).
fn contours(p: &Policy) -> Option<Series> {
    let (lo, hi) = WINDOW;
    let grid = Grid::sample(lo, hi, 81, 81, |q| p.potential(q));
    let (a, b) = grid.range()?;
    let segs = levels(a, b, LEVELS)
        .into_iter()
        .flat_map(|l| marching_squares(&grid, l))
        .flat_map(|[p0, p1]| [(p0[0], p0[1]), (p1[0], p1[1])])
        .collect();
    let label = format!("contours of ψ ({LEVELS} levels; −∇ψ crosses them at right angles)");
    Some(Series::new(label, Kind::Segments, segs).with_look(look(palette::BLUISH_GREEN)))
}
