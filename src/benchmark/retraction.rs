//! Swing-leg retraction at heel strike (Section 7: "the swing leg retracts at
//! the end of a step until it hits the ground", seen in Figs. 10 and 14;
//! Hobbelen & Wisse 2008), read from the state just before impact.
//!
//! Two readings, both from x⁻ = (θ, φ, θ̇, φ̇) before impact:
//! - the inter-leg angle closes: φ φ̇ < 0, |φ| shrinking, so the swing leg
//!   moves back relative to the stance leg. This is what a (θ, φ) phase plot
//!   such as Figs. 10 and 14 shows: the path turns back before it meets φ = 2θ.
//! - the swing leg rotates backward in the slope frame (Hobbelen & Wisse's
//!   retraction): its forward angle from the slope normal is α = θ − φ
//!   (`kinematics::positions`: the swing foot sits L sin α ahead of the hip,
//!   forward being downhill, +x), so α̇ = θ̇ − φ̇ < 0.
//!
//! How much: the angle |φ| has closed from its peak on the step's second
//! half (where φ has the sign it has at impact) to impact, and for how long.

use serde::{Deserialize, Serialize};

use crate::model::State;
use crate::sim::Sample;

/// The swing leg's motion just before heel strike.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Retraction {
    /// φ just before impact, rad.
    pub phi: f64,
    /// φ̇ just before impact, rad/s.
    pub phi_dot: f64,
    /// α̇ = θ̇ − φ̇ just before impact: the swing leg's rotation rate in the
    /// slope frame, rad/s, positive forward (the swing foot moving downhill
    /// relative to the hip).
    pub swing_leg_rate: f64,
    /// φ φ̇ < 0: the inter-leg angle closes (retraction relative to the
    /// stance leg, as a (θ, φ) phase plot shows it).
    pub inter_leg_closing: bool,
    /// α̇ < 0: the swing leg rotates backward in the slope frame
    /// (retraction as Hobbelen & Wisse 2008 define it).
    pub swing_leg_backward: bool,
    /// Where the inter-leg angle closes: max |φ| over the step's samples
    /// where φ has its impact sign, minus |φ⁻|, rad (> 0); else 0.
    pub closing_angle: f64,
    /// Time from that peak to impact, s (0 when |φ| still grows at impact).
    pub closing_time: f64,
}

impl Retraction {
    /// The retraction figures of a step ending in `pre_impact` at
    /// `step_time` s, with the step's `samples` (none: no closing measured).
    pub fn at_heel_strike(pre_impact: &State, samples: &[Sample], step_time: f64) -> Self {
        let swing_leg_rate = pre_impact.theta_dot - pre_impact.phi_dot;
        let closing = pre_impact.phi * pre_impact.phi_dot < 0.0;
        let end = pre_impact.phi.abs();
        let (peak, at) = if closing {
            peak_abs_phi(pre_impact, samples, step_time)
        } else {
            (end, step_time)
        };
        Self {
            phi: pre_impact.phi,
            phi_dot: pre_impact.phi_dot,
            swing_leg_rate,
            inter_leg_closing: closing,
            swing_leg_backward: swing_leg_rate < 0.0,
            closing_angle: peak - end,
            closing_time: step_time - at,
        }
    }
}

/// The largest |φ| and its time over the samples (and the impact) where φ
/// has its impact sign; between two samples where φ̇ changes sign, the peak
/// of φ with φ̇ taken linear in t (error O(dt³)).
fn peak_abs_phi(pre_impact: &State, samples: &[Sample], step_time: f64) -> (f64, f64) {
    let points = samples
        .iter()
        .map(|s| (s.t, s.state.phi, s.state.phi_dot))
        .chain([(step_time, pre_impact.phi, pre_impact.phi_dot)])
        .filter(|p| p.1 * pre_impact.phi > 0.0);
    let mut best = (pre_impact.phi.abs(), step_time);
    let mut last: Option<(f64, f64, f64)> = None;
    for p in points {
        let mut candidates = vec![(p.1.abs(), p.0)];
        if let Some(a) = last.filter(|a| a.2 * p.2 < 0.0 && p.0 > a.0) {
            let t = a.0 + (p.0 - a.0) * a.2 / (a.2 - p.2);
            candidates.push(((a.1 + 0.5 * a.2 * (t - a.0)).abs(), t));
        }
        for c in candidates {
            if c.0 > best.0 {
                best = c;
            }
        }
        last = Some(p);
    }
    best
}
