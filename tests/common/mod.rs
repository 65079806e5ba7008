//! Helpers shared by the integration tests (each `tests/*.rs` is its own
//! crate, so not every helper is used by every test).
#![allow(dead_code)]

use limit_cycle_lab::control::centers::{BasisSettings, select_centers};
use limit_cycle_lab::control::rbf::RbfBasis;
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::model::State;
use limit_cycle_lab::sim::{HeelStrike, Sample, Walk};

/// FNV-1a, 64 bit, over little-endian bytes. Simple, portable and with no
/// dependency, so the same digest comes out on every target.
#[derive(Clone, Copy, Debug)]
pub struct Fnv1a64(u64);

impl Default for Fnv1a64 {
    fn default() -> Self {
        Self::new()
    }
}

impl Fnv1a64 {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;

    pub fn new() -> Self {
        Self(Self::OFFSET)
    }

    pub fn bytes(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(Self::PRIME);
        }
    }

    pub fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }

    /// Hashes the exact bit pattern (so -0.0 ≠ 0.0 and NaN payloads count).
    pub fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }

    pub fn state(&mut self, s: &State) {
        for v in s.to_array() {
            self.f64(v);
        }
    }

    /// t, θ, φ, θ̇, φ̇, τ_θ, τ_φ, V, T.
    pub fn sample(&mut self, s: &Sample) {
        self.f64(s.t);
        self.state(&s.state);
        self.f64(s.torque[0]);
        self.f64(s.torque[1]);
        self.f64(s.potential);
        self.f64(s.kinetic);
    }

    /// Every summary field of a step, in declaration order: start, end, next,
    /// step_time, energy_start, energy_max, energy_min, impact_loss, work,
    /// torque_sq_integral, then the integrator stats (rhs_evals, accepted,
    /// rejected) as u64. The trajectory is not included (see [`Self::samples`]).
    pub fn step_summary(&mut self, h: &HeelStrike) {
        self.state(&h.start);
        self.state(&h.end);
        self.state(&h.next);
        self.f64(h.step_time);
        self.f64(h.energy_start);
        self.f64(h.energy_max);
        self.f64(h.energy_min);
        self.f64(h.impact_loss);
        self.f64(h.work);
        self.f64(h.torque_sq_integral[0]);
        self.f64(h.torque_sq_integral[1]);
        self.u64(h.stats.rhs_evals as u64);
        self.u64(h.stats.accepted as u64);
        self.u64(h.stats.rejected as u64);
    }

    /// The number of samples (u64::MAX for "no trajectory"), then each sample.
    pub fn samples(&mut self, traj: Option<&[Sample]>) {
        match traj {
            None => self.u64(u64::MAX),
            Some(t) => {
                self.u64(t.len() as u64);
                for s in t {
                    self.sample(s);
                }
            }
        }
    }

    /// The number of steps, a fall flag, then per step its summary and (if
    /// `with_samples`) its trajectory.
    pub fn walk(&mut self, w: &Walk, with_samples: bool) {
        self.u64(w.steps.len() as u64);
        self.u64(u64::from(w.fall.is_some()));
        for h in &w.steps {
            self.step_summary(h);
            if with_samples {
                self.samples(h.trajectory.as_deref());
            }
        }
    }

    pub fn finish(&self) -> u64 {
        self.0
    }
}

/// Digest of a walk (see [`Fnv1a64::walk`]).
pub fn walk_hash(w: &Walk, with_samples: bool) -> u64 {
    let mut h = Fnv1a64::new();
    h.walk(w, with_samples);
    h.finish()
}

/// Prints a line to the test output on both targets (stdout natively, the
/// console on wasm32, where `println!` goes nowhere).
#[macro_export]
macro_rules! out {
    ($($t:tt)*) => {{
        #[cfg(target_arch = "wasm32")]
        wasm_bindgen_test::console_log!($($t)*);
        #[cfg(not(target_arch = "wasm32"))]
        println!($($t)*);
    }};
}

/// SplitMix64: a seeded stream of u64 with no dependency, the same on every target.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The JSON of a PF policy file with `n` centres drawn uniformly over a
/// square of `side` rad around (0.15, 0.3), support radius 10°, weights of
/// order 1, on the slope-modified model.
pub fn random_policy_json(n: usize, side: f64, seed: u64) -> String {
    let mut rng = SplitMix64::new(seed);
    let centers: Vec<[f64; 2]> = (0..n)
        .map(|_| {
            [
                0.15 + side * (rng.unit() - 0.5),
                0.3 + side * (rng.unit() - 0.5),
            ]
        })
        .collect();
    let weights: Vec<f64> = (0..n).map(|_| rng.unit() - 0.5).collect();
    serde_json::json!({
        "format": "limit-cycle-lab/policy",
        "version": 1,
        "param": "pf",
        "model": {"slope": 0.0, "foot_mass": 0.001, "leg_length": 1.0, "hip_mass": 1.0, "gravity": 10.0},
        "centers": centers,
        "radius_scale": 1.0 / 0.174_532_925_199_432_95,
        "weights": weights,
        "provenance": {"case": "slope-modified"},
    })
    .to_string()
}

/// A basis like the thesis' and smooth pseudo-random weights.
pub fn sample_policy(param: PolicyForm) -> Policy {
    let path: Vec<[f64; 2]> = (0..=40)
        .map(|i| {
            let t = i as f64 / 40.0;
            [0.15 - 0.3 * t, 0.3 - 0.9 * t + 0.6 * t * t]
        })
        .collect();
    let basis =
        RbfBasis::new(select_centers(&path, 50), BasisSettings::default().scale()).expect("basis");
    let n = param.n_weights(basis.len());
    let weights = (0..n)
        .map(|i| ((i as f64 * 1.7).sin() + 0.3 * (i as f64 * 0.37).cos()) * 0.05)
        .collect();
    Policy::new(param, basis, weights).expect("policy")
}
