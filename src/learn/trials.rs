//! Several seeded learning trials and their mean ± std learning curve.

/// Mean and (population) standard deviation per index over curves of equal length.
/// The curves may be borrowed (`&[f64]`) or owned (`Vec<f64>`).
pub fn mean_std<C: AsRef<[f64]>>(curves: &[C]) -> (Vec<f64>, Vec<f64>) {
    let len = curves.iter().map(|c| c.as_ref().len()).min().unwrap_or(0);
    let n = curves.len().max(1) as f64;
    let mean: Vec<f64> = (0..len)
        .map(|i| curves.iter().map(|c| c.as_ref()[i]).sum::<f64>() / n)
        .collect();
    let std = (0..len)
        .map(|i| {
            let var = curves
                .iter()
                .map(|c| (c.as_ref()[i] - mean[i]).powi(2))
                .sum::<f64>();
            (var / n).sqrt()
        })
        .collect();
    (mean, std)
}
