//! The PoWER update of the policy's weights from a batch (listing D-3-3).

/// The PoWER step Σ εᵢ Jᵢ / (Σ Jᵢ + 1e-10) over the `elite` highest returns
/// (ties broken by lower index), listing D-3-3.
pub fn power_update(perturbations: &[Vec<f64>], returns: &[f64], elite: usize) -> Vec<f64> {
    let n = perturbations.first().map_or(0, Vec::len);
    let mut order: Vec<usize> = (0..returns.len().min(perturbations.len())).collect();
    order.sort_by(|&a, &b| returns[b].total_cmp(&returns[a]).then(a.cmp(&b)));
    let mut num = vec![0.0; n];
    let mut den = 0.0;
    for &i in order.iter().take(elite) {
        for (acc, e) in num.iter_mut().zip(&perturbations[i]) {
            *acc += e * returns[i];
        }
        den += returns[i];
    }
    num.iter().map(|v| v / (den + 1e-10)).collect()
}
