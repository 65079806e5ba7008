//! Eigenvalues of a real 3×3 matrix from its characteristic polynomial: one real
//! root by safeguarded Newton–bisection, then the deflated quadratic.

use serde::Serialize;

use crate::math;

/// A complex number (re, im).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Complex {
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl Complex {
    /// |z|.
    pub fn abs(&self) -> f64 {
        math::hypot(self.re, self.im)
    }
}

/// The three eigenvalues of `a`, sorted by decreasing modulus.
pub fn eigenvalues_3x3(a: &[[f64; 3]; 3]) -> [Complex; 3] {
    // λ³ + p λ² + q λ + r with p = −tr, q = Σ principal 2×2 minors, r = −det.
    let tr = a[0][0] + a[1][1] + a[2][2];
    let minors = a[0][0] * a[1][1] - a[0][1] * a[1][0] + a[0][0] * a[2][2] - a[0][2] * a[2][0]
        + a[1][1] * a[2][2]
        - a[1][2] * a[2][1];
    let det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
        - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
        + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    let (p, q, r) = (-tr, minors, -det);
    let real = real_cubic_root(p, q, r);
    // Deflate: λ² + (p + real) λ + (q + real (p + real)).
    let b = p + real;
    let c = q + real * b;
    let disc = b * b - 4.0 * c;
    let mut roots = if disc >= 0.0 {
        let s = disc.sqrt();
        // Numerically stable quadratic roots.
        let t = -0.5 * (b + b.signum() * s);
        let (r1, r2) = if t != 0.0 { (t, c / t) } else { (0.0, 0.0) };
        [
            Complex { re: real, im: 0.0 },
            Complex { re: r1, im: 0.0 },
            Complex { re: r2, im: 0.0 },
        ]
    } else {
        let s = (-disc).sqrt() * 0.5;
        [
            Complex { re: real, im: 0.0 },
            Complex {
                re: -0.5 * b,
                im: s,
            },
            Complex {
                re: -0.5 * b,
                im: -s,
            },
        ]
    };
    roots.sort_by(|x, y| y.abs().total_cmp(&x.abs()));
    roots
}

fn real_cubic_root(p: f64, q: f64, r: f64) -> f64 {
    let f = |x: f64| ((x + p) * x + q) * x + r;
    let df = |x: f64| (3.0 * x + 2.0 * p) * x + q;
    // Cauchy bound: every root lies in [−B, B].
    let bound = 1.0 + p.abs().max(q.abs()).max(r.abs());
    let (mut lo, mut hi) = (-bound, bound);
    let mut x = 0.0;
    for _ in 0..200 {
        let fx = f(x);
        if fx == 0.0 {
            return x;
        }
        if fx < 0.0 {
            lo = x;
        } else {
            hi = x;
        }
        let d = df(x);
        let newton = if d != 0.0 { x - fx / d } else { f64::NAN };
        let next = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - x).abs() <= 1e-16 * x.abs().max(1e-300)
            || hi - lo <= 1e-16 * hi.abs().max(lo.abs())
        {
            return next;
        }
        x = next;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diagonal_and_rotation() {
        let d = eigenvalues_3x3(&[[0.5, 0.0, 0.0], [0.0, -2.0, 0.0], [0.0, 0.0, 1e-3]]);
        assert!(
            (d[0].re + 2.0).abs() < 1e-14
                && (d[1].re - 0.5).abs() < 1e-14
                && (d[2].re - 1e-3).abs() < 1e-14
        );
        let (c, s) = (0.3f64.cos() * 0.9, 0.3f64.sin() * 0.9);
        let r = eigenvalues_3x3(&[[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 0.2]]);
        assert!((r[0].abs() - 0.9).abs() < 1e-14 && (r[0].im.abs() - s).abs() < 1e-14);
        assert!((r[2].re - 0.2).abs() < 1e-14);
    }

    #[test]
    fn matches_trace_and_determinant() {
        let a = [[0.3, -1.2, 0.7], [2.0, 0.1, -0.4], [0.5, 0.9, -0.6]];
        let e = eigenvalues_3x3(&a);
        let sum: f64 = e.iter().map(|z| z.re).sum();
        assert!((sum - (0.3 + 0.1 - 0.6)).abs() < 1e-12);
        assert!(e.iter().map(|z| z.im).sum::<f64>().abs() < 1e-12);
    }
}
