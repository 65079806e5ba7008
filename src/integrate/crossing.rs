//! The first downward zero crossing (from > 0 to ≤ 0) of a quartic on [0, 1]
//! given by its Bernstein coefficients, as a scalar of one step's dense
//! output is. The polynomial lies in the convex hull of its coefficients and
//! has no more zeros on an interval than they have sign changes (Descartes'
//! rule for the Bernstein basis), so halving the interval (de Casteljau)
//! isolates the crossing or rules it out. Comparing signs at the step's ends
//! alone misses two crossings inside one step.

/// Halvings before a crossing still not isolated is taken at the interval
/// it is in (width 2⁻⁴⁰ of the step), or, if no sign change brackets it, as
/// a touch of zero and skipped.
const MAX_DEPTH: u32 = 40;

/// Intervals examined at most: rounding noise on a polynomial that stays
/// within it of zero cannot make the search branch without end.
const MAX_INTERVALS: u32 = 256;

/// An interval [s_lo, s_hi] of [0, 1] that holds the first downward crossing
/// of the polynomial with Bernstein coefficients `b` and no other zero:
/// p(s_lo) > 0 ≥ p(s_hi), and p > 0 on [0, s_lo] or p has no downward
/// crossing there. `None` when there is none.
pub fn first_downward(b: [f64; 5]) -> Option<(f64, f64)> {
    let mut budget = MAX_INTERVALS;
    search(b, [0.0, 1.0], 0, &mut budget)
}

/// [`first_downward`] on `[lo, hi]`, where `c` are the coefficients.
fn search(c: [f64; 5], [lo, hi]: [f64; 2], depth: u32, budget: &mut u32) -> Option<(f64, f64)> {
    *budget = budget.checked_sub(1)?;
    let above = c[0] > 0.0;
    let changes = c
        .windows(2)
        .filter(|w| (w[0] > 0.0) != (w[1] > 0.0))
        .count();
    match (above, changes) {
        // No zero, or a single upward one.
        (_, 0) | (false, 1) => return None,
        // A single downward zero.
        (true, 1) => return Some((lo, hi)),
        _ => {}
    }
    if depth == MAX_DEPTH {
        return (above && c[4] <= 0.0).then_some((lo, hi));
    }
    let (left, right) = halves(c);
    let mid = 0.5 * (lo + hi);
    search(left, [lo, mid], depth + 1, budget)
        .or_else(|| search(right, [mid, hi], depth + 1, budget))
}

/// The coefficients of the two halves of the interval (de Casteljau at ½);
/// the left's last and the right's first are the same midpoint value.
fn halves(c: [f64; 5]) -> ([f64; 5], [f64; 5]) {
    let (mut left, mut right, mut row) = ([0.0; 5], [0.0; 5], c);
    for k in 0..5 {
        left[k] = row[0];
        right[4 - k] = row[4 - k];
        for j in 0..4 - k {
            row[j] = 0.5 * (row[j] + row[j + 1]);
        }
    }
    (left, right)
}

#[cfg(test)]
mod tests {
    use super::{first_downward, halves};

    /// Bernstein coefficients on [0, 1] of a0 + a1 s + … + a4 s⁴.
    fn bernstein(a: [f64; 5]) -> [f64; 5] {
        let binom =
            |n: u32, r: u32| (0..r).fold(1.0, |acc, i| acc * f64::from(n - i) / f64::from(i + 1));
        [0, 1, 2, 3, 4].map(|k| {
            (0..=k)
                .map(|i| binom(k, i) / binom(4, i) * a[i as usize])
                .sum()
        })
    }

    /// (s − r1)(s − r2).
    fn roots(r1: f64, r2: f64) -> [f64; 5] {
        bernstein([r1 * r2, -(r1 + r2), 1.0, 0.0, 0.0])
    }

    #[test]
    fn coefficients_match_the_power_form() {
        let mut c = roots(0.3, 0.7);
        for _ in 0..2 {
            c = halves(c).1;
        }
        // The right quarter [0.75, 1]: its ends are p(0.75) and p(1).
        assert!((c[0] - 0.45 * 0.05).abs() < 1e-15 && (c[4] - 0.7 * 0.3).abs() < 1e-15);
    }

    #[test]
    fn finds_a_dip_between_positive_ends() {
        let (lo, hi) = first_downward(roots(0.3, 0.35)).expect("a dip");
        assert!(lo <= 0.3 && (0.3..0.35).contains(&hi), "[{lo}, {hi}]");
    }

    #[test]
    fn finds_the_fall_of_a_bump_between_negative_ends() {
        let bump = roots(0.6, 0.62).map(|c| -c);
        let (lo, hi) = first_downward(bump).expect("a bump");
        assert!(0.6 < lo && lo <= 0.62 && 0.62 <= hi, "[{lo}, {hi}]");
    }

    #[test]
    fn finds_the_first_of_two_dips() {
        // (s² − 0.5 s + 0.06)(s² − 1.5 s + 0.56): zeros 0.2, 0.3, 0.7, 0.8.
        let (p, q) = ([0.06, -0.5, 1.0], [0.56, -1.5, 1.0]);
        let product = [0, 1, 2, 3, 4].map(|k: usize| {
            (0..=k.min(2))
                .filter(|i| k - i <= 2)
                .map(|i| p[i] * q[k - i])
                .sum()
        });
        let (lo, hi) = first_downward(bernstein(product)).expect("two dips");
        assert!(lo <= 0.2 && (0.2..0.3).contains(&hi), "[{lo}, {hi}]");
    }

    #[test]
    fn no_crossing_in_a_positive_or_upward_curve() {
        assert_eq!(first_downward(roots(1.2, 1.5)), None);
        // A minimum of 1e-12 at s = 0.5.
        assert_eq!(
            first_downward(bernstein([0.25 + 1e-12, -1.0, 1.0, 0.0, 0.0])),
            None
        );
        assert_eq!(first_downward([-1.0, -0.5, 0.0, 0.5, 1.0]), None);
        assert_eq!(first_downward([0.0; 5]), None);
    }

    #[test]
    fn halves_share_the_midpoint() {
        let (l, r) = halves([1.0, -2.0, 3.0, 0.5, -1.0]);
        assert_eq!(l[4], r[0]);
        assert_eq!((l[0], r[4]), (1.0, -1.0));
    }
}
