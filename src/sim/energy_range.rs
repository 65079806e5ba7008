//! The range of the total energy E over a step. Between the points where E is
//! computed exactly (each accepted integrator step's end and the heel strike), E
//! is interpolated by the cubic Hermite polynomial that matches E and its rate
//! dE/dt = τ·q̇ (the actuator power, exact in the stance phase) at both ends, and
//! its extremes are found analytically. This is 4th-order accurate, like the
//! `ode45` `Refine` output the thesis read its energy bound from, without the
//! extra trigonometry of evaluating E at interpolated states.

/// Running max and min of E.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergyRange {
    /// Largest E so far, J.
    pub max: f64,
    /// Smallest E so far, J.
    pub min: f64,
    energy: f64,
    power: f64,
}

impl EnergyRange {
    /// Starts at energy `e0` (J) with rate `p0` (W).
    pub fn new(e0: f64, p0: f64) -> Self {
        Self {
            max: e0,
            min: e0,
            energy: e0,
            power: p0,
        }
    }

    /// Extends the range over the next `h` seconds, which end at energy `e1` with rate `p1`.
    pub fn extend(&mut self, h: f64, e1: f64, p1: f64) {
        // E(s) = a s³ + b s² + c s + d on s ∈ [0, 1].
        let (d, c) = (self.energy, h * self.power);
        let big_a = e1 - d - c;
        let big_b = h * p1 - c;
        let (a, b) = (big_b - 2.0 * big_a, 3.0 * big_a - big_b);
        let mut visit = |e: f64| {
            if e.is_finite() {
                self.max = self.max.max(e);
                self.min = self.min.min(e);
            }
        };
        visit(e1);
        if c == 0.0 && p1 == 0.0 {
            // No power at either end (a passive step): the cubic is monotone.
            self.energy = e1;
            self.power = p1;
            return;
        }
        // Interior extremes: roots of 3a s² + 2b s + c in (0, 1).
        let cubic = |s: f64| ((a * s + b) * s + c) * s + d;
        let (qa, qb, qc) = (3.0 * a, 2.0 * b, c);
        if qa.abs() > 1e-300 {
            let disc = qb * qb - 4.0 * qa * qc;
            if disc >= 0.0 {
                let r = disc.sqrt();
                for s in [(-qb + r) / (2.0 * qa), (-qb - r) / (2.0 * qa)] {
                    if s > 0.0 && s < 1.0 {
                        visit(cubic(s));
                    }
                }
            }
        } else if qb.abs() > 1e-300 {
            let s = -qc / qb;
            if s > 0.0 && s < 1.0 {
                visit(cubic(s));
            }
        }
        self.energy = e1;
        self.power = p1;
    }
}

#[cfg(test)]
mod tests {
    use super::EnergyRange;

    #[test]
    fn finds_the_peak_of_a_parabola_between_samples() {
        // E(t) = 1 − (t − 0.3)² on [0, 1]: peak 1 at t = 0.3; E' = −2(t − 0.3).
        let e = |t: f64| 1.0 - (t - 0.3) * (t - 0.3);
        let p = |t: f64| -2.0 * (t - 0.3);
        let mut r = EnergyRange::new(e(0.0), p(0.0));
        r.extend(1.0, e(1.0), p(1.0));
        assert!(
            (r.max - 1.0).abs() < 1e-15 && (r.min - e(1.0)).abs() < 1e-15,
            "{r:?}"
        );
    }

    #[test]
    fn constant_energy_stays_constant() {
        let mut r = EnergyRange::new(10.0, 0.0);
        r.extend(0.1, 10.0, 0.0);
        r.extend(0.2, 10.0, 0.0);
        assert_eq!((r.max, r.min), (10.0, 10.0));
    }
}
