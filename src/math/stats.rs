//! Order statistics of timing samples and other measurements, shared by the
//! CLI's benchmarks, the app's frame statistics and the benchmark tests.
//! Values are ordered by `f64::total_cmp` (a NaN sorts after +∞).

/// The median: the middle value, or the mean of the two middle values of an
/// even count; `None` for no values.
///
/// ```
/// use limit_cycle_lab::math::stats::median;
/// assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
/// assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
/// assert_eq!(median(&[]), None);
/// ```
pub fn median(values: &[f64]) -> Option<f64> {
    let v = sorted(values);
    let n = v.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => Some(v[n / 2]),
        _ => Some(0.5 * (v[n / 2 - 1] + v[n / 2])),
    }
}

/// The `p`-quantile by the nearest-rank method: the smallest value with at
/// least a fraction `p` (clamped to [0, 1]) of the values at or below it,
/// i.e. the ⌈p·n⌉-th smallest (the smallest for p = 0); `None` for no values.
pub fn nearest_rank(values: &[f64], p: f64) -> Option<f64> {
    let v = sorted(values);
    if v.is_empty() {
        return None;
    }
    let p = if p.is_nan() { 1.0 } else { p.clamp(0.0, 1.0) };
    let rank = (p * v.len() as f64).ceil() as usize;
    v.get(rank.clamp(1, v.len()) - 1).copied()
}

/// The 95th percentile by the nearest-rank method.
///
/// ```
/// use limit_cycle_lab::math::stats::p95;
/// let ms: Vec<f64> = (1..=100).map(f64::from).collect();
/// assert_eq!(p95(&ms), Some(95.0));
/// assert_eq!(p95(&[7.0]), Some(7.0));
/// ```
pub fn p95(values: &[f64]) -> Option<f64> {
    nearest_rank(values, 0.95)
}

fn sorted(values: &[f64]) -> Vec<f64> {
    let mut v = values.to_vec();
    v.sort_by(f64::total_cmp);
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank_picks_the_ceiling_rank() {
        let v = [5.0, 1.0, 4.0, 2.0, 3.0];
        assert_eq!(nearest_rank(&v, 0.0), Some(1.0));
        assert_eq!(nearest_rank(&v, 0.2), Some(1.0));
        assert_eq!(nearest_rank(&v, 0.21), Some(2.0));
        assert_eq!(nearest_rank(&v, 0.95), Some(5.0));
        assert_eq!(nearest_rank(&v, 2.0), Some(5.0));
        assert_eq!(nearest_rank(&[], 0.5), None);
        // 20 values: the 95th percentile is the 19th smallest.
        let twenty: Vec<f64> = (1..=20).rev().map(f64::from).collect();
        assert_eq!(p95(&twenty), Some(19.0));
        assert_eq!(median(&twenty), Some(10.5));
    }
}
