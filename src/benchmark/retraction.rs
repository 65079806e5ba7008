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

use serde::Serialize;

use crate::model::State;

/// The swing leg's motion just before heel strike.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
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
}

impl Retraction {
    /// The retraction figures of `pre_impact`, the state just before heel strike.
    pub fn at_heel_strike(pre_impact: &State) -> Self {
        let swing_leg_rate = pre_impact.theta_dot - pre_impact.phi_dot;
        Self {
            phi: pre_impact.phi,
            phi_dot: pre_impact.phi_dot,
            swing_leg_rate,
            inter_leg_closing: pre_impact.phi * pre_impact.phi_dot < 0.0,
            swing_leg_backward: swing_leg_rate < 0.0,
        }
    }
}
