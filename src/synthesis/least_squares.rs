//! Least-squares fit of the RBF weights to inverse-dynamics torques (Section 2,
//! Appendix C): min ‖G w − τ₀‖²_Q + λ‖w‖², the regularisation coming from the
//! listing's initialisation Π₀ = I/λ, ŵ₀ = 0 with λ = 0.1·min(q).
//!
//! Three solvers, which agree to round-off (tested):
//! - [`rls`]: recursive least squares over packets of samples, in information
//!   form (Π⁻¹ += GᵀQG, ŵ += Π G_pᵀQ(y_p − G_p ŵ)), the same recursion as C-2 to
//!   C-4 by the matrix-inversion lemma, at a cost that keeps the 1281-run fit fast
//!   (resumable packet by packet as [`Rls`]);
//! - [`rls_per_sample`]: C-2 to C-4 literally, one row at a time;
//! - [`batch`]: the normal equations solved once with nalgebra's Cholesky.

use serde::{Deserialize, Serialize};

/// Why a least-squares solve failed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum LeastSquaresError {
    /// A row names a column beyond the weights.
    #[error("row column {column} out of {n} weights")]
    ColumnOutOfRange {
        /// The column.
        column: usize,
        /// The number of weights.
        n: usize,
    },
    /// The packet RLS' information matrix Π⁻¹ lost positive definiteness.
    #[error("the information matrix is not positive definite")]
    InformationMatrix,
    /// The batch solve's normal equations are not positive definite.
    #[error("the normal equations are not positive definite")]
    NormalEquations,
}

/// One weighted row of the design matrix: sparse G-row, target, weight q.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// (column, value) pairs.
    pub entries: Vec<(usize, f64)>,
    /// Target τ.
    pub target: f64,
    /// Weight q (> 0).
    pub weight: f64,
}

/// The listing's optional weighting (`par.weightings = 1`, D-2-2 lines 33–47):
/// per sample block, per joint, and lower weight for larger torques,
/// q = λ_block λ_joint (1 − λ_w |τ| / max|τ|), λ_block = λ_p or λ_e.
///
/// The listing weighs a first block of `samples_p` samples by λ_p and the
/// next `samples_e` by λ_e without saying what the blocks are
/// (`RBF_parameters.m` is missing). Our reading: block p is the samples of
/// steps that start on the passive cycle (within the basin scan's convergence
/// tolerance of x*), block e the transients from the rest of the basin.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Weighting {
    /// Ankle (θ) row weight λ_a.
    pub ankle: f64,
    /// Hip (φ) row weight λ_h.
    pub hip: f64,
    /// Torque-magnitude factor λ_w in [0, 1).
    pub torque: f64,
    /// λ_p: weight of the samples on the passive cycle (block p).
    #[serde(default = "unit")]
    pub cycle_samples: f64,
    /// λ_e: weight of the other samples, the basin's transients (block e).
    #[serde(default = "unit")]
    pub transient_samples: f64,
}

fn unit() -> f64 {
    1.0
}

impl Default for Weighting {
    /// Our choice where `RBF_parameters.m` is missing: equal joints, λ_w =
    /// 0.5, equal sample blocks.
    fn default() -> Self {
        Self {
            ankle: 1.0,
            hip: 1.0,
            torque: 0.5,
            cycle_samples: 1.0,
            transient_samples: 1.0,
        }
    }
}

impl Weighting {
    /// Only the sample blocks weighed, λ_p and λ_e (unit joints, λ_w = 0).
    pub fn samples(cycle: f64, transient: f64) -> Self {
        Self {
            ankle: 1.0,
            hip: 1.0,
            torque: 0.0,
            cycle_samples: cycle,
            transient_samples: transient,
        }
    }
}

/// Regularisation λ₀ = 0.1·min(q) of Algorithm 1 (Appendix C).
pub fn initial_lambda(rows: &[Row]) -> f64 {
    0.1 * rows.iter().map(|r| r.weight).fold(1.0, f64::min)
}

/// Recursive least squares in packets of `packet` rows, information form.
pub fn rls(
    n: usize,
    rows: &[Row],
    lambda: f64,
    packet: usize,
) -> Result<Vec<f64>, LeastSquaresError> {
    let mut state = Rls::new(n, lambda);
    for chunk in rows.chunks(packet.max(1)) {
        state.packet(chunk)?;
    }
    Ok(state.into_weights())
}

/// The packet RLS as a resumable state: Π₀⁻¹ = λI, ŵ₀ = 0 (Algorithm 1,
/// Appendix C), then one [`Rls::packet`] per packet of rows, in order.
#[derive(Clone, Debug)]
pub struct Rls {
    info: Vec<Vec<f64>>,
    w: Vec<f64>,
}

impl Rls {
    /// The initial state for `n` weights and regularisation `lambda`.
    pub fn new(n: usize, lambda: f64) -> Self {
        let mut info = vec![vec![0.0; n]; n];
        for (i, row) in info.iter_mut().enumerate() {
            row[i] = lambda;
        }
        Self {
            info,
            w: vec![0.0; n],
        }
    }

    /// Folds in one packet: Π⁻¹ += G_pᵀQG_p, ŵ += Π G_pᵀQ(y_p − G_p ŵ).
    /// Columns must be below `n`.
    pub fn packet(&mut self, rows: &[Row]) -> Result<(), LeastSquaresError> {
        let n = self.w.len();
        if let Some(&(column, _)) = rows.iter().flat_map(|r| &r.entries).find(|e| e.0 >= n) {
            return Err(LeastSquaresError::ColumnOutOfRange { column, n });
        }
        let (info, w) = (&mut self.info, &mut self.w);
        let mut rhs = vec![0.0; n];
        for row in rows {
            let predicted: f64 = row.entries.iter().map(|&(j, v)| v * w[j]).sum();
            let residual = row.weight * (row.target - predicted);
            for &(a, va) in &row.entries {
                rhs[a] += va * residual;
                for &(b, vb) in &row.entries {
                    info[a][b] += row.weight * va * vb;
                }
            }
        }
        let delta = cholesky_solve(info, &rhs).ok_or(LeastSquaresError::InformationMatrix)?;
        for (wi, d) in w.iter_mut().zip(delta) {
            *wi += d;
        }
        Ok(())
    }

    /// The estimate ŵ, consuming the state.
    pub fn into_weights(self) -> Vec<f64> {
        self.w
    }
}

/// Appendix C, eq. C-2 to C-4, one row at a time: h = Π gᵀ/(g Π gᵀ + 1/q),
/// ŵ += h (τ − g ŵ), Π −= h g Π. O(n²) per row; for tests and small sets.
pub fn rls_per_sample(n: usize, rows: &[Row], lambda: f64) -> Vec<f64> {
    let mut pi = vec![vec![0.0; n]; n];
    for (i, row) in pi.iter_mut().enumerate() {
        row[i] = 1.0 / lambda;
    }
    let mut w = vec![0.0; n];
    for row in rows {
        // Π gᵀ (Π symmetric).
        let pg: Vec<f64> = (0..n)
            .map(|i| row.entries.iter().map(|&(j, v)| pi[i][j] * v).sum())
            .collect();
        let gpg: f64 = row.entries.iter().map(|&(j, v)| v * pg[j]).sum();
        let denom = gpg + 1.0 / row.weight;
        let predicted: f64 = row.entries.iter().map(|&(j, v)| v * w[j]).sum();
        let e = row.target - predicted;
        for i in 0..n {
            w[i] += pg[i] / denom * e;
        }
        for i in 0..n {
            for j in 0..n {
                pi[i][j] -= pg[i] * pg[j] / denom;
            }
        }
    }
    w
}

/// The same problem solved in one go: (GᵀQG + λI) w = GᵀQ τ, by nalgebra's Cholesky.
pub fn batch(n: usize, rows: &[Row], lambda: f64) -> Result<Vec<f64>, LeastSquaresError> {
    let mut a = nalgebra::DMatrix::<f64>::identity(n, n) * lambda;
    let mut b = nalgebra::DVector::<f64>::zeros(n);
    for row in rows {
        for &(i, vi) in &row.entries {
            b[i] += row.weight * vi * row.target;
            for &(j, vj) in &row.entries {
                a[(i, j)] += row.weight * vi * vj;
            }
        }
    }
    let chol = a.cholesky().ok_or(LeastSquaresError::NormalEquations)?;
    Ok(chol.solve(&b).iter().copied().collect())
}

/// Solves S x = b for symmetric positive definite S (dense Cholesky).
fn cholesky_solve(s: &[Vec<f64>], b: &[f64]) -> Option<Vec<f64>> {
    let n = b.len();
    let mut l = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..=i {
            let dot: f64 = (0..j).map(|k| l[i][k] * l[j][k]).sum();
            if i == j {
                let d = s[i][i] - dot;
                if d.is_nan() || d <= 0.0 {
                    return None;
                }
                l[i][i] = d.sqrt();
            } else {
                l[i][j] = (s[i][j] - dot) / l[j][j];
            }
        }
    }
    let mut y = vec![0.0; n];
    for i in 0..n {
        y[i] = (b[i] - (0..i).map(|k| l[i][k] * y[k]).sum::<f64>()) / l[i][i];
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        x[i] = (y[i] - (i + 1..n).map(|k| l[k][i] * x[k]).sum::<f64>()) / l[i][i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}
