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

    /// Moves on as `count` calls of [`sample`](Self::sample) would, without
    /// computing them: each Box–Muller pair takes two `u64`, four of ChaCha's
    /// 32-bit words, so whole pairs are a jump of the stream's word position.
    pub fn skip(&mut self, count: u64) {
        let mut left = count;
        if left > 0 && self.spare.take().is_some() {
            left -= 1;
        }
        let pairs = u128::from(left / 2);
        self.rng.set_word_pos(self.rng.get_word_pos() + 4 * pairs);
        if left % 2 == 1 {
            self.sample();
        }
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

    #[test]
    fn skipping_equals_sampling() {
        // Odd and even counts, a spare held or not, and jumps across ChaCha's blocks.
        for (before, count) in [(0, 0), (0, 1), (1, 1), (1, 2), (0, 7), (3, 64), (5, 1001)] {
            let (mut drawn, mut skipped) = (Gaussian::new(3), Gaussian::new(3));
            for _ in 0..before {
                drawn.sample();
                skipped.sample();
            }
            for _ in 0..count {
                drawn.sample();
            }
            skipped.skip(count);
            for k in 0..5 {
                let (a, b) = (drawn.sample(), skipped.sample());
                assert_eq!(a.to_bits(), b.to_bits(), "{before}+{count}, sample {k}");
            }
        }
    }
}
