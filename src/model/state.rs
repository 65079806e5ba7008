//! The stance-phase state x = (θ, φ, θ̇, φ̇) of the reduced model (stance foot pinned).

use serde::{Deserialize, Serialize};

/// Stance-phase state: angles in rad, rates in rad/s.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct State {
    /// Stance-leg angle θ from the slope normal (rad).
    pub theta: f64,
    /// Inter-leg (hip) angle φ (rad).
    pub phi: f64,
    /// θ̇ (rad/s).
    pub theta_dot: f64,
    /// φ̇ (rad/s).
    pub phi_dot: f64,
}

impl State {
    /// The thesis' start state x0 (main script, line 27).
    pub const THESIS_X0: State = State {
        theta: 0.1534,
        phi: 0.3068,
        theta_dot: -0.4942,
        phi_dot: -0.0231,
    };

    /// Step time of the thesis' reference limit cycle from x0 (`par.t_SWM`), in s.
    pub const THESIS_STEP_TIME: f64 = 1.2180;

    /// Builds a state from `[θ, φ, θ̇, φ̇]`.
    pub fn from_array(a: [f64; 4]) -> Self {
        Self {
            theta: a[0],
            phi: a[1],
            theta_dot: a[2],
            phi_dot: a[3],
        }
    }

    /// `[θ, φ, θ̇, φ̇]`.
    pub fn to_array(self) -> [f64; 4] {
        [self.theta, self.phi, self.theta_dot, self.phi_dot]
    }

    /// True when every component is finite.
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }

    /// A double-support start state on the section φ = 2θ.
    pub fn on_section(theta: f64, theta_dot: f64, phi_dot: f64) -> Self {
        Self {
            theta,
            phi: 2.0 * theta,
            theta_dot,
            phi_dot,
        }
    }

    /// The heel-strike guard θ − φ/2 (docs/conventions.md: zero at double support).
    pub fn heel_strike_guard(&self) -> f64 {
        self.theta - 0.5 * self.phi
    }
}
