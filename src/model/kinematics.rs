//! Point-mass kinematics p = F(q), eq. B-5, and its Jacobian F_q (B-7), in the
//! slope frame with the stance foot at (x_c, y_c).
//!
//! The 4-DOF coordinates are q = (x_c, y_c, θ, φ). ψ = φ − θ is the swing leg's
//! angle from the slope normal (positive: swing foot uphill of the hip).

use glam::DVec2;

use crate::math;
use crate::model::SwmParams;

/// Indices of the three point masses in [`positions`] and [`jacobians`].
pub const STANCE_FOOT: usize = 0;
/// Index of the hip mass.
pub const HIP: usize = 1;
/// Index of the swing foot.
pub const SWING_FOOT: usize = 2;

/// Masses of (stance foot, hip, swing foot), the diagonal of M in eq. B-3.
pub fn masses(p: &SwmParams) -> [f64; 3] {
    [p.foot_mass, p.hip_mass, p.foot_mass]
}

/// Positions (x, y) in m of stance foot, hip and swing foot, eq. B-5, with
/// the stance foot at the origin: the hip at L(−sin θ, cos θ), the swing foot
/// a leg below it at angle ψ = φ − θ.
pub fn positions(p: &SwmParams, theta: f64, phi: f64) -> [DVec2; 3] {
    let l = p.leg_length;
    let (s1, c1) = math::sin_cos(theta);
    let (s2, c2) = math::sin_cos(phi - theta);
    let hip = DVec2::new(-l * s1, l * c1);
    [DVec2::ZERO, hip, hip - DVec2::new(l * s2, l * c2)]
}

/// Jacobians ∂p_k/∂q (2×4, columns x_c, y_c, θ, φ) of the three masses, eq. B-7.
pub fn jacobians(p: &SwmParams, theta: f64, phi: f64) -> [[[f64; 4]; 2]; 3] {
    let l = p.leg_length;
    let (s1, c1) = math::sin_cos(theta);
    let (s2, c2) = math::sin_cos(phi - theta);
    [
        [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]],
        [[1.0, 0.0, -l * c1, 0.0], [0.0, 1.0, -l * s1, 0.0]],
        [
            [1.0, 0.0, -l * c1 + l * c2, -l * c2],
            [0.0, 1.0, -l * s1 - l * s2, l * s2],
        ],
    ]
}

/// Velocities (ẋ, ẏ) in m/s of the three masses for 4-DOF rates
/// q̇ = (ẋ_c, ẏ_c, θ̇, φ̇): ṗ_k = (∂p_k/∂q) q̇, eq. B-24 to B-27.
pub fn velocities(p: &SwmParams, theta: f64, phi: f64, qd: [f64; 4]) -> [DVec2; 3] {
    let row_times_rates =
        |row: &[f64; 4]| -> f64 { row.iter().zip(qd.iter()).map(|(a, b)| a * b).sum() };
    jacobians(p, theta, phi).map(|[x, y]| DVec2::new(row_times_rates(&x), row_times_rates(&y)))
}

/// The full reduced mass matrix M̄ = F_qᵀ M F_q (4×4), eq. B-10.
pub fn mass_matrix_4dof(p: &SwmParams, theta: f64, phi: f64) -> [[f64; 4]; 4] {
    mass_matrix_from_jacobians(p, &jacobians(p, theta, phi))
}

/// M̄ = Σ m_k J_kᵀ J_k from the mass Jacobians of [`jacobians`].
pub fn mass_matrix_from_jacobians(p: &SwmParams, j: &[[[f64; 4]; 2]; 3]) -> [[f64; 4]; 4] {
    let m = masses(p);
    let mut out = [[0.0; 4]; 4];
    for (jk, mk) in j.iter().zip(m) {
        for (a, row) in out.iter_mut().enumerate() {
            for (b, entry) in row.iter_mut().enumerate() {
                *entry += mk * (jk[0][a] * jk[0][b] + jk[1][a] * jk[1][b]);
            }
        }
    }
    out
}
