//! The finite-difference Jacobian of [`FixedPointSearch`], a column per two
//! strides, and the map's rounding noise read from its second differences.
//! With tiny feet the impact's hip-mass part is rank one, so the stride map's
//! φ̇ carries rounding noise of order ε·m_h/m_f (1e-7 at m_f = 1e-9 kg): the
//! first Jacobian of a search measures it, grows the difference steps where
//! it dominates, and sets the floor a stalled search accepts.

use super::{FixedPointSearch, Noise, Phase, Step};

/// A Jacobian column whose second difference |P(x+h) + P(x−h) − 2P(x)| is
/// above this fraction of h is dominated by the map's rounding noise: the
/// difference steps grow (once per search) until the noise is about
/// [`NOISY_TARGET`] of h. Smooth maps stay far below (a few 1e-4 measured).
const NOISY: f64 = 1e-2;
/// The noise, as a fraction of h, that the grown steps aim at.
const NOISY_TARGET: f64 = 1e-3;
/// The most the difference steps grow.
const MAX_STEP_GROWTH: f64 = 1e4;
/// A stalled search has converged when its residual is within this many
/// times the map's noise (the largest second difference of its first Jacobian).
const NOISE_FACTOR: f64 = 4.0;

impl Phase {
    /// The first stride of a Jacobian (`last`: at x*, for the eigenvalues).
    pub(super) fn jacobian_start(last: bool) -> Phase {
        Phase::Jacobian {
            k: 0,
            plus: [0.0; 3],
            jac: [[0.0; 3]; 3],
            last,
            noise: Noise::default(),
        }
    }
}

impl FixedPointSearch {
    /// Takes stride `k` of a Jacobian, P(x ± h e_{k/2}) = `p`: what comes next.
    pub(super) fn take_jacobian(
        &mut self,
        p: [f64; 3],
        k: usize,
        plus: [f64; 3],
        mut jac: [[f64; 3]; 3],
        last: bool,
        mut noise: Noise,
    ) -> Result<Step, Box<crate::sim::Fall>> {
        let next = |plus, jac, noise| {
            Ok(Step::Stride(Phase::Jacobian {
                k: k + 1,
                plus,
                jac,
                last,
                noise,
            }))
        };
        if k.is_multiple_of(2) {
            return next(p, jac, noise);
        }
        let j = k / 2;
        let h = self.step(j);
        for i in 0..3 {
            jac[i][j] = (plus[i] - p[i]) / (2.0 * h);
            let second = (plus[i] + p[i] - 2.0 * self.px[i]).abs();
            noise.largest = noise.largest.max(second);
            noise.relative = noise.relative.max(second / h);
        }
        if k < 5 {
            return next(plus, jac, noise);
        }
        if self.grow_steps(noise) {
            return Ok(Step::Stride(Phase::jacobian_start(last)));
        }
        Ok(if last {
            Step::Stride(Phase::Final { jac })
        } else {
            Step::Solve(jac)
        })
    }

    /// The difference step of coordinate `j` at the iterate.
    pub(super) fn step(&self, j: usize) -> f64 {
        jacobian_step(self.x[j]) * self.step_growth.unwrap_or(1.0)
    }

    /// After the search's first Jacobian: records the map's noise and, where
    /// it dominates a column, grows the steps and asks for the Jacobian again.
    fn grow_steps(&mut self, noise: Noise) -> bool {
        if self.step_growth.is_some() {
            return false;
        }
        self.noise_floor = noise.largest;
        let noisy = noise.relative > NOISY;
        let growth = (noise.relative / NOISY_TARGET).clamp(1.0, MAX_STEP_GROWTH);
        self.step_growth = Some(if noisy { growth } else { 1.0 });
        noisy
    }

    /// The residual a stalled search accepts: 10 × tol, or the map's noise.
    pub(super) fn stalled_tolerance(&self) -> f64 {
        (10.0 * self.tol).max(NOISE_FACTOR * self.noise_floor)
    }
}

/// The central-difference step of `stride_map_jacobian`: 1e-6 relative, at least 1e-7.
fn jacobian_step(x: f64) -> f64 {
    (x.abs() * 1e-6).max(1e-7)
}
