//! The convergence plot's data (lesson 3): the distance |x_k − x*| of each
//! heel strike from the period-one fixed point, on a log scale against the
//! stride k. Near a stable fixed point it falls on average by |λ|max per
//! stride, so the points follow a line of slope log10 |λ|max (with complex
//! eigenvalues, a line with a wobble).

use crate::model::State;

/// |a − b| over (θ, φ, dθ/dt, dφ/dt), in rad and rad/s taken as one unit.
pub fn distance(a: State, b: State) -> f64 {
    let (a, b) = (a.to_array(), b.to_array());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// (k, log10 |x_k − x*|) for heel strikes `xs` whose first is stride
/// `first`, against the fixed point `fixed`; a zero or non-finite distance
/// is left out.
pub fn convergence_points(xs: &[State], first: usize, fixed: State) -> Vec<[f64; 2]> {
    xs.iter()
        .enumerate()
        .filter_map(|(i, x)| {
            let d = distance(*x, fixed);
            (d > 0.0 && d.is_finite()).then(|| [(first + i) as f64, d.log10()])
        })
        .collect()
}

/// The mean factor per stride: 10 to the least-squares slope of `points`
/// (from [`convergence_points`]); `None` for fewer than two strides.
pub fn mean_factor(points: &[[f64; 2]]) -> Option<f64> {
    let n = points.len() as f64;
    if points.len() < 2 {
        return None;
    }
    let (mx, my) = points
        .iter()
        .fold((0.0, 0.0), |(sx, sy), p| (sx + p[0] / n, sy + p[1] / n));
    let (sxy, sxx) = points.iter().fold((0.0, 0.0), |(sxy, sxx), p| {
        let dx = p[0] - mx;
        (sxy + dx * (p[1] - my), sxx + dx * dx)
    });
    (sxx > 0.0).then(|| 10f64.powf(sxy / sxx))
}

/// θ_k − θ* at each heel strike of `xs`, rad.
pub fn theta_errors(xs: &[State], fixed: State) -> Vec<f64> {
    xs.iter().map(|x| x.theta - fixed.theta).collect()
}
