//! Stance-phase dynamics of the SWM: the reduced EOM eq. 12/14 (B-9 to B-11)
//! with the stance foot pinned, inverse dynamics eq. 15, and the stance normal
//! force Q_yc from the 4-DOF equations.
//!
//! With x_c = y_c = 0 the EOM in (θ, φ) is M(φ) q̈ = h(q, q̇) + τ, with
//! M = L²·[[m_h + 2m_f(1 − cos φ), m_f(cos φ − 1)], [m_f(cos φ − 1), m_f]],
//! the lower-right block of F_qᵀ M F_q (checked against it in the tests).

use glam::DVec2;

use crate::math;
use crate::model::Swm;

/// Model constants and trigonometry shared by the terms of one evaluation.
#[derive(Clone, Copy, Debug)]
pub struct StanceTerms {
    /// Reduced mass matrix M (2×2, symmetric), kg·m².
    pub mass: [[f64; 2]; 2],
    /// Bias h = −∂V/∂q − Ṁ q̇ + ∂T/∂q, N·m: everything in eq. 14 except τ.
    pub bias: [f64; 2],
    sin_theta: f64,
    cos_theta: f64,
    sin_psi: f64,
    cos_psi: f64,
    /// cos(θ − γ) and cos(ψ + γ), for the potential energy.
    cos_theta_minus_gamma: f64,
    cos_psi_plus_gamma: f64,
}

/// The two sine/cosine pairs of [`stance_terms`] at (θ, φ).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Trig {
    /// θ and φ, rad.
    pub at: [f64; 2],
    sin_cos_theta: (f64, f64),
    sin_cos_phi: (f64, f64),
}

impl Trig {
    /// sin and cos of θ and φ.
    #[inline(always)]
    pub fn of(theta: f64, phi: f64) -> Self {
        Self {
            at: [theta, phi],
            sin_cos_theta: math::sin_cos(theta),
            sin_cos_phi: math::sin_cos(phi),
        }
    }
}

/// Evaluates M and h at (θ, φ, θ̇, φ̇) with two sine/cosine pairs.
#[inline(always)]
pub fn stance_terms(model: &Swm, x: [f64; 4]) -> StanceTerms {
    stance_terms_with(model, x, Trig::of(x[0], x[1]))
}

/// [`stance_terms`] from trigonometry already computed at x's (θ, φ).
#[inline(always)]
pub fn stance_terms_with(model: &Swm, x: [f64; 4], trig: Trig) -> StanceTerms {
    debug_assert!(
        trig.at[0].to_bits() == x[0].to_bits() && trig.at[1].to_bits() == x[1].to_bits(),
        "trigonometry of another state"
    );
    let [_, _, theta_dot, phi_dot] = x;
    let k = model.consts();
    let (sg, cg) = (model.sin_slope(), model.cos_slope());
    let (s1, c1) = trig.sin_cos_theta;
    let (sp, cp) = trig.sin_cos_phi;
    // ψ = φ − θ, the swing-leg angle.
    let s2 = sp * c1 - cp * s1;
    let c2 = cp * c1 + sp * s1;
    let sin_theta_minus_gamma = s1 * cg - c1 * sg;
    let sin_psi_plus_gamma = s2 * cg + c2 * sg;
    let m11 = k.hip_l2 + 2.0 * k.foot_l2 * (1.0 - cp);
    let m12 = k.foot_l2 * (cp - 1.0);
    let m22 = k.foot_l2;
    let h_theta = k.gl_hip_foot * sin_theta_minus_gamma + k.gl_foot * sin_psi_plus_gamma
        - k.foot_l2 * sp * phi_dot * (2.0 * theta_dot - phi_dot);
    let h_phi = -k.gl_foot * sin_psi_plus_gamma + k.foot_l2 * sp * theta_dot * theta_dot;
    StanceTerms {
        mass: [[m11, m12], [m12, m22]],
        bias: [h_theta, h_phi],
        sin_theta: s1,
        cos_theta: c1,
        sin_psi: s2,
        cos_psi: c2,
        cos_theta_minus_gamma: c1 * cg + s1 * sg,
        cos_psi_plus_gamma: c2 * cg - s2 * sg,
    }
}

impl StanceTerms {
    /// Potential energy V in J, zero at the stance foot (Appendix B-3, derived from B-5):
    /// V = g L [(m_h + m_f) cos(θ − γ) − m_f cos(φ − θ + γ)].
    #[inline]
    pub fn potential(&self, model: &Swm) -> f64 {
        let p = model.params();
        p.gravity
            * p.leg_length
            * ((p.hip_mass + p.foot_mass) * self.cos_theta_minus_gamma
                - p.foot_mass * self.cos_psi_plus_gamma)
    }

    /// Kinetic energy T = ½ q̇ᵀ M q̇ in J (B-23), stance foot at rest.
    #[inline]
    pub fn kinetic(&self, x: [f64; 4]) -> f64 {
        let [[m11, m12], [_, m22]] = self.mass;
        let (td, pd) = (x[2], x[3]);
        0.5 * (m11 * td * td + 2.0 * m12 * td * pd + m22 * pd * pd)
    }

    /// Forward dynamics, eq. 14: q̈ = M⁻¹ (h + τ), in rad/s².
    #[inline(always)]
    pub fn accelerations(&self, tau: [f64; 2]) -> [f64; 2] {
        let [[m11, m12], [_, m22]] = self.mass;
        let r0 = self.bias[0] + tau[0];
        let r1 = self.bias[1] + tau[1];
        let inv_det = 1.0 / (m11 * m22 - m12 * m12);
        [
            (m22 * r0 - m12 * r1) * inv_det,
            (m11 * r1 - m12 * r0) * inv_det,
        ]
    }

    /// Inverse dynamics, eq. 15: the torques τ = M q̈ − h (N·m) that produce q̈.
    pub fn inverse_dynamics(&self, qdd: [f64; 2]) -> [f64; 2] {
        let [[m11, m12], [_, m22]] = self.mass;
        [
            m11 * qdd[0] + m12 * qdd[1] - self.bias[0],
            m12 * qdd[0] + m22 * qdd[1] - self.bias[1],
        ]
    }

    /// Contact force (Q_xc, Q_yc) in N on the stance foot, slope frame, from
    /// the x_c and y_c rows of the 4-DOF equations (B-9): Σ m_k p̈_k − Σ m_k g_vec.
    /// Q_yc is the normal force; ≤ 0 means the stance foot lifts off.
    pub fn contact_force(&self, model: &Swm, x: [f64; 4], qdd: [f64; 2]) -> DVec2 {
        let p = model.params();
        let l = p.leg_length;
        let (s1, c1, s2, c2) = (self.sin_theta, self.cos_theta, self.sin_psi, self.cos_psi);
        let (td, tdd) = (x[2], qdd[0]);
        let psid = x[3] - x[2];
        let psidd = qdd[1] - qdd[0];
        // p̈ of the hip and the swing foot (B-5 differentiated twice).
        let hip_acc = DVec2::new(
            l * (s1 * td * td - c1 * tdd),
            -l * (c1 * td * td + s1 * tdd),
        );
        let swing_acc = hip_acc
            + DVec2::new(
                l * (s2 * psid * psid - c2 * psidd),
                l * (c2 * psid * psid + s2 * psidd),
            );
        // Gravity g(sin γ, −cos γ) in the slope frame (B-4), times the total mass.
        let (sg, cg) = (model.sin_slope(), model.cos_slope());
        let weight = p.total_mass() * p.gravity;
        p.hip_mass * hip_acc + p.foot_mass * swing_acc + weight * DVec2::new(-sg, cg)
    }
}
