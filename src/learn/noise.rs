//! Seeded Gaussian noise, bit-identical on every target: ChaCha8 uniforms from
//! `rand`, turned into normals by Box–Muller with the core's `libm` functions
//! (rand_distr's ziggurat calls std's `ln`/`exp` in its tails).

use rand::rngs::ChaCha8Rng;
use rand::{Rng, SeedableRng};

use crate::math;

/// A stream of N(0, 1) samples from one seed.
#[derive(Debug)]
pub struct Gaussian {
    rng: ChaCha8Rng,
    spare: Option<f64>,
}

impl Gaussian {
    /// The stream for `seed`.
    pub fn new(seed: u64) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
            spare: None,
        }
    }

    /// A uniform in (0, 1): 53 random bits, never 0.
    fn uniform(&mut self) -> f64 {
        ((self.rng.next_u64() >> 11) as f64 + 0.5) * (1.0 / (1u64 << 53) as f64)
    }

    /// The next standard normal.
    pub fn sample(&mut self) -> f64 {
        if let Some(z) = self.spare.take() {
            return z;
        }
        let (u1, u2) = (self.uniform(), self.uniform());
        let radius = math::sqrt(-2.0 * math::ln(u1));
        let (s, c) = math::sin_cos(std::f64::consts::TAU * u2);
        self.spare = Some(radius * s);
        radius * c
    }
}

#[cfg(test)]
mod tests {
    use super::Gaussian;

    #[test]
    fn moments_and_determinism() {
        let mut g = Gaussian::new(7);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|_| g.sample()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(
            mean.abs() < 0.01 && (var - 1.0).abs() < 0.01,
            "{mean} {var}"
        );
        let mut again = Gaussian::new(7);
        assert!(
            xs[..100]
                .iter()
                .all(|&x| x.to_bits() == again.sample().to_bits())
        );
        assert_ne!(Gaussian::new(8).sample(), xs[0]);
    }
}
