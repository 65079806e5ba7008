//! Bracketing root finder for event location on the dense output: the
//! Illinois variant of regula falsi (Dowell & Jarratt 1971), superlinear and
//! never leaving its bracket, with a bisection step whenever three iterations
//! fail to halve the bracket (flat or multiple roots).

/// Finds t in [a, b] with f(t) = 0, given f(a) = fa and f(b) = fb of opposite
/// sign (or one of them zero). Stops when the bracket is narrower than
/// `t_tol` or after 100 iterations; returns the end of the final bracket on the
/// far side of the crossing (where f has changed sign), so that the located
/// state is past the event, never before it.
pub fn locate(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, fa: f64, fb: f64, t_tol: f64) -> f64 {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if fb == 0.0 {
        return b;
    }
    if fa == 0.0 {
        return a;
    }
    let mut side = 0i8;
    let mut widths = [f64::INFINITY; 3];
    for _ in 0..200 {
        let width = (b - a).abs();
        if width <= t_tol {
            break;
        }
        let stalled = width > 0.5 * widths[2];
        widths = [width, widths[0], widths[1]];
        let mut t = (a * fb - b * fa) / (fb - fa);
        if stalled || !(t > a.min(b) && t < a.max(b)) {
            t = 0.5 * (a + b);
        }
        let ft = f(t);
        if ft == 0.0 {
            return t;
        }
        if (ft > 0.0) == (fb > 0.0) {
            b = t;
            fb = ft;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = t;
            fa = ft;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::locate;

    #[test]
    fn finds_cosine_root() {
        let t = locate(f64::cos, 1.0, 2.0, 1f64.cos(), 2f64.cos(), 1e-15);
        assert!((t - std::f64::consts::FRAC_PI_2).abs() < 1e-14);
        assert!(t.cos() <= 0.0);
    }

    #[test]
    fn flat_ends_converge() {
        let f = |t: f64| (t - 0.3).powi(3);
        let t = locate(f, 0.0, 1.0, f(0.0), f(1.0), 1e-13);
        assert!((t - 0.3).abs() < 1e-9);
    }
}
