//! Transcendental functions for the core, routed through the `libm` crate.
//!
//! std's `sin`/`cos` call the platform's libm natively (glibc) but a different
//! port on wasm32, and the two can differ in the last bit. Every trigonometric
//! call in the core goes through here so that native and wasm trajectories are
//! bit-identical (see the golden tests). Basic arithmetic and `sqrt` are
//! correctly rounded by IEEE 754 on both targets and need no wrapper.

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

/// `(sin x, cos x)` in one call.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// `x` raised to a real power, bit-identical on every target.
#[inline(always)]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// Two-argument arctangent (radians).
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// Square root (correctly rounded on every target).
#[inline(always)]
pub fn sqrt(x: f64) -> f64 {
    x.sqrt()
}
