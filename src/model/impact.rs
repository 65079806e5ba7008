//! Heel strike: the fully inelastic impact of eq. B-18 (e = 0) with the full
//! 4×4 mass matrix and the new contact's constraint Jacobian C_q, followed by
//! the leg swap of docs/conventions.md (θ′ = θ − φ, φ′ = −φ, θ̇′ = θ̇⁺ − φ̇⁺, φ̇′ = −φ̇⁺).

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
///
/// B-18 is solved on the null space of the new contact's constraint: with
/// C_q = [I₂ | J_s], every q̇⁺ with C_q q̇⁺ = 0 is q̇⁺ = N u, N = [−J_s; I₂],
/// u = (θ̇⁺, φ̇⁺), so the 6×6 system reduces exactly to (Nᵀ M̄ N) u = Nᵀ M̄ q̇⁻,
/// and the impulse is ρ = (M̄ (q̇⁻ − q̇⁺))₀..₂ (the rows where C_qᵀ = I₂).
pub fn heel_strike(model: &Swm, pre: State) -> Option<Impact> {
    let p = model.params();
    let jac = kinematics::jacobians(p, pre.theta, pre.phi);
    let mass = kinematics::mass_matrix_from_jacobians(p, &jac);
    let c_q = jac[kinematics::SWING_FOOT];
    // N (4×2): rows 0–1 are −J_s (columns θ, φ of C_q), rows 2–3 the identity.
    let n = [
        [-c_q[0][2], -c_q[0][3]],
        [-c_q[1][2], -c_q[1][3]],
        [1.0, 0.0],
        [0.0, 1.0],
    ];
    let rates_before = [0.0, 0.0, pre.theta_dot, pre.phi_dot];
    let momentum = linalg::mat_vec(&mass, &rates_before);
    let mn: [[f64; 2]; 4] = std::array::from_fn(|i| {
        std::array::from_fn(|c| (0..4).map(|k| mass[i][k] * n[k][c]).sum())
    });
    let reduced: [[f64; 2]; 2] =
        std::array::from_fn(|a| std::array::from_fn(|b| (0..4).map(|k| n[k][a] * mn[k][b]).sum()));
    let rhs: [f64; 2] = std::array::from_fn(|a| (0..4).map(|k| n[k][a] * momentum[k]).sum());
    let u = linalg::solve(reduced, rhs)?;
    let rates_after: [f64; 4] = std::array::from_fn(|i| n[i][0] * u[0] + n[i][1] * u[1]);
    let after_momentum = linalg::mat_vec(&mass, &rates_after);
    let impulse = [
        momentum[0] - after_momentum[0],
        momentum[1] - after_momentum[1],
    ];
    let next = State {
        theta: pre.theta - pre.phi,
        phi: -pre.phi,
        theta_dot: rates_after[2] - rates_after[3],
        phi_dot: -rates_after[3],
    };
    Some(Impact {
        rates_after,
        impulse,
        next,
        kinetic_before: 0.5 * dot(&rates_before, &momentum),
        kinetic_after: 0.5 * dot(&rates_after, &after_momentum),
    })
}

fn dot(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a.iter().zip(b.iter()).map(|(x, y)| x * y).sum()
}
