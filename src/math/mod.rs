//! Transcendental functions for the core, routed through the `libm` crate.
//!
//! std's `sin`/`cos` call the platform's libm natively (glibc) but a different
//! port on wasm32, and the two can differ in the last bit. Every trigonometric
//! call in the core goes through here so that native and wasm trajectories are
//! bit-identical (see the golden tests). Basic arithmetic and `sqrt` are
//! correctly rounded by IEEE 754 on both targets and need no wrapper.

pub mod contour;
pub mod stats;

/// Sine of `x` (radians), bit-identical on every target.
#[inline(always)]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// Cosine of `x` (radians), bit-identical on every target.
#[inline(always)]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// `(sin x, cos x)` in one call, bit-identical to `libm::sincos`.
///
/// The stance angles are nearly always below π/4, where `libm::sincos` is just
/// its two polynomial kernels; inlining those kernels here (same coefficients,
/// same operation order, checked bit for bit in the tests) saves the call and
/// lets the two evaluations per right-hand side interleave. Larger or tiny
/// arguments go to `libm` itself.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let high = ((x.to_bits() >> 32) as u32) & 0x7fff_ffff;
    if (0x3e46_a09e..=0x3fe9_21fb).contains(&high) {
        (kernel_sin(x), kernel_cos(x))
    } else {
        libm::sincos(x)
    }
}

/// musl/FreeBSD `__sin(x, 0, 0)` on [−π/4, π/4] (as in `libm` 0.2); the
/// constants are the kernel's own, digit for digit.
#[allow(clippy::excessive_precision)]
#[inline(always)]
fn kernel_sin(x: f64) -> f64 {
    const S1: f64 = -1.66666666666666324348e-01;
    const S2: f64 = 8.33333333332248946124e-03;
    const S3: f64 = -1.98412698298579493134e-04;
    const S4: f64 = 2.75573137070700676789e-06;
    const S5: f64 = -2.50507602534068634195e-08;
    const S6: f64 = 1.58969099521155010221e-10;
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x + v * (S1 + z * r)
}

#[allow(clippy::excessive_precision)]
/// musl/FreeBSD `__cos(x, 0)` on [−π/4, π/4] (as in `libm` 0.2).
#[inline(always)]
fn kernel_cos(x: f64) -> f64 {
    const C1: f64 = 4.16666666666666019037e-02;
    const C2: f64 = -1.38888888888741095749e-03;
    const C3: f64 = 2.48015872894767294178e-05;
    const C4: f64 = -2.75573143513906633035e-07;
    const C5: f64 = 2.08757232129817482790e-09;
    const C6: f64 = -1.13596475577881948265e-11;
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + z * r)
}

/// `x` raised to a real power, bit-identical on every target.
#[inline(always)]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// x^(1/5) for x ≥ 0, the step-size controller's exponent (`ode45`'s
/// (rtol/err)^(1/5)). Newton's method from a bit-level first guess and four
/// iterations: pure arithmetic, so deterministic on every target, and no call
/// to `pow` in every integrator step. Relative error below 1e-13.
#[inline]
pub fn fifth_root(x: f64) -> f64 {
    if x <= 0.0 || !x.is_finite() {
        return if x == 0.0 { 0.0 } else { libm::pow(x, 0.2) };
    }
    // Divide the biased exponent (and mantissa bits) by five for the guess.
    const BIAS: u64 = 1023 << 52;
    let bits = x.to_bits();
    let guess_bits = if bits >= BIAS {
        BIAS + (bits - BIAS) / 5
    } else {
        BIAS - (BIAS - bits) / 5
    };
    let mut y = f64::from_bits(guess_bits);
    for _ in 0..4 {
        let y2 = y * y;
        y = 0.8 * y + 0.2 * x / (y2 * y2);
    }
    y
}

/// Two-argument arctangent (radians).
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// Natural logarithm, bit-identical on every target.
#[inline(always)]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// √(x² + y²) without overflow, bit-identical on every target (std's `hypot`
/// calls the platform's libm).
#[inline(always)]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// Square root (correctly rounded on every target).
#[inline(always)]
pub fn sqrt(x: f64) -> f64 {
    x.sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sin_cos_is_bit_identical_to_libm() {
        // A deterministic sweep plus edge values around the fast-path bounds.
        let mut x = 0.0_f64;
        let check = |v: f64| {
            let (s, c) = sin_cos(v);
            let (ls, lc) = libm::sincos(v);
            assert_eq!(
                (s.to_bits(), c.to_bits()),
                (ls.to_bits(), lc.to_bits()),
                "x = {v:e}"
            );
        };
        for i in 0..200_000u64 {
            // Weyl sequence over (−2, 2) and its tiny-scale image.
            x = (x + 0.618_033_988_749_894_9) % 1.0;
            let v = 4.0 * x - 2.0;
            check(v);
            check(v * 1e-9);
            check(f64::from_bits(0x3fe9_21fb_0000_0000 + (i % 0x1_0000_0000)));
        }
        for v in [
            0.0,
            -0.0,
            f64::MIN_POSITIVE,
            1e-300,
            std::f64::consts::FRAC_PI_4,
            3.0,
            -1e6,
            f64::NAN,
            f64::INFINITY,
        ] {
            let (s, c) = sin_cos(v);
            let (ls, lc) = libm::sincos(v);
            assert!(s.to_bits() == ls.to_bits() || (s.is_nan() && ls.is_nan()));
            assert!(c.to_bits() == lc.to_bits() || (c.is_nan() && lc.is_nan()));
        }
    }

    #[test]
    fn fifth_root_matches_pow() {
        for &x in &[
            1e-300, 1e-20, 3.7e-9, 1e-3, 0.2, 1.0, 5.0, 123.456, 1e17, 1e300,
        ] {
            let expected = libm::pow(x, 0.2);
            assert!(
                ((fifth_root(x) - expected) / expected).abs() < 1e-13,
                "x = {x}"
            );
        }
        assert_eq!(fifth_root(0.0), 0.0);
        assert!(fifth_root(f64::INFINITY).is_infinite());
    }
}
