//! Heel strike: the fully inelastic impact of eq. B-18 (e = 0) with the full
//! 4×4 mass matrix and the new contact's constraint Jacobian C_q, followed by
//! the leg swap of NOTES.md (θ′ = θ − φ, φ′ = −φ, θ̇′ = θ̇⁺ − φ̇⁺, φ̇′ = −φ̇⁺).

use crate::linalg;
use crate::model::{State, Swm, kinematics};

/// What happens at one heel strike.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Impact {
    /// 4-DOF rates (ẋ_c, ẏ_c, θ̇, φ̇) just after impact, in the old leg labels.
    pub rates_after: [f64; 4],
    /// Contact impulse ρ (N·s) at the new stance foot, slope frame.
    pub impulse: [f64; 2],
    /// Start state of the next step, legs swapped.
    pub next: State,
    /// Kinetic energy T⁻ before impact, J.
    pub kinetic_before: f64,
    /// Kinetic energy T⁺ after impact, J.
    pub kinetic_after: f64,
}

impl Impact {
    /// Impact loss T⁻ − T⁺ in J (≥ 0 for an inelastic impact).
    pub fn loss(&self) -> f64 {
        self.kinetic_before - self.kinetic_after
    }
}

/// Solves B-18 for the state `pre` at heel strike (stance foot at rest) and swaps legs.
/// Returns `None` if the impact system is singular (a degenerate configuration).
pub fn heel_strike(model: &Swm, pre: State) -> Option<Impact> {
    let p = model.params();
    let mass = kinematics::mass_matrix_4dof(p, pre.theta, pre.phi);
    let c_q = kinematics::jacobians(p, pre.theta, pre.phi)[kinematics::SWING_FOOT];
    let rates_before = [0.0, 0.0, pre.theta_dot, pre.phi_dot];
    let momentum = linalg::mat_vec(&mass, &rates_before);
    // [M̄ C_qᵀ; C_q 0] [q̇⁺; ρ] = [M̄ q̇⁻; −e C_q q̇⁻] with e = 0.
    let mut a = [[0.0; 6]; 6];
    let mut b = [0.0; 6];
    for i in 0..4 {
        a[i][..4].copy_from_slice(&mass[i]);
        a[i][4] = c_q[0][i];
        a[i][5] = c_q[1][i];
        a[4][i] = c_q[0][i];
        a[5][i] = c_q[1][i];
        b[i] = momentum[i];
    }
    let solution = linalg::solve(a, b)?;
    let rates_after = [solution[0], solution[1], solution[2], solution[3]];
    let kinetic = |qd: &[f64; 4]| 0.5 * dot(qd, &linalg::mat_vec(&mass, qd));
    let next = State {
        theta: pre.theta - pre.phi,
        phi: -pre.phi,
        theta_dot: rates_after[2] - rates_after[3],
        phi_dot: -rates_after[3],
    };
    Some(Impact {
        rates_after,
        impulse: [solution[4], solution[5]],
        next,
        kinetic_before: kinetic(&rates_before),
        kinetic_after: kinetic(&rates_after),
    })
}

fn dot(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a.iter().zip(b.iter()).map(|(x, y)| x * y).sum()
}
