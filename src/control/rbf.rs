//! Normalized, compactly supported radial basis functions over q = (θ, φ)
//! (thesis Section 2.1, Appendix C-2): Wendland's C2 function
//! f(r) = (1 − r)⁴ (4r + 1) for r ≤ 1 (eq. C-10), with r_j = s ‖q − c_j‖ (eq. 5),
//! normalized as g_j = f_j / Σ f (eq. 4/8).
//!
//! Evaluation visits only the centres near q, through a precomputed cell
//! index. The controllers' fast path ([`RbfBasis::sums`]) accumulates
//! in one pass the sums that give both the normalized weights and the PF
//! gradient of eq. C-18: −∇ψ = 20 s² (Σ w(1−r)³δ / Σf − (Σ(1−r)³δ)(Σ w f) / (Σf)²).

mod index;
mod sums;

use std::sync::OnceLock;

pub use index::MAX_CELLS;
use index::{Candidates, CellIndex};
use sums::SortedRuns;
pub use sums::{PackedWeights, Sums};

/// Most centres a basis may have. 4096 holds the thesis' centre grid
/// (0.05 × 0.1 rad, Section 5.1) over the whole configuration space a step
/// can reach (|θ| < π/2, |φ| < π: 63 × 63 = 3969 points), 80 times the 50
/// centres of the thesis' fits; a basis this size builds in milliseconds.
pub const MAX_CENTERS: usize = 4096;

/// Why a set of centres and a scale make no basis.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BasisError {
    /// Too few or too many centres (the count).
    #[error("need 1 to {MAX_CENTERS} centres, got {0}")]
    CenterCount(usize),
    /// The scale s is not a positive finite number.
    #[error("radius scale must be positive and finite, got {0:e}")]
    Scale(f64),
    /// A centre coordinate is NaN or infinite.
    #[error("centres must be finite")]
    NonFiniteCenter,
    /// Some s·|c| is beyond the fast sums' padding (the largest s·|c|).
    #[error(
        "the centres lie up to {0:.3e} support radii from the origin (at most {max:e})",
        max = sums::MAX_SCALED
    )]
    FarOut(f64),
    /// The centres' extent in support radii (θ, φ) needs more than [`MAX_CELLS`] cells.
    #[error(
        "the centres span {:.3e} × {:.3e} support radii: too wide for the lookup index (at most {MAX_CELLS} cells)",
        .0[0], .0[1]
    )]
    TooWide([f64; 2]),
}

impl BasisError {
    /// The policy-file field at fault: "radius_scale" or "centers".
    pub fn field(&self) -> &'static str {
        match self {
            Self::Scale(_) => "radius_scale",
            _ => "centers",
        }
    }
}

/// A set of RBF centres with a common scale s and a cell index for lookups.
/// Two bases are equal when their centres and scale are.
#[derive(Clone, Debug)]
pub struct RbfBasis {
    centers: Vec<[f64; 2]>,
    scale: f64,
    index: CellIndex,
    /// The cells as runs of centres in principal-axis order, for [`sums`].
    runs: SortedRuns,
    /// The cells' candidate lists, laid out at the first [`RbfBasis::for_each_active`].
    candidates: OnceLock<Candidates>,
}

impl PartialEq for RbfBasis {
    fn eq(&self, other: &Self) -> bool {
        // The index, the runs and the lists are functions of these two.
        self.centers == other.centers && self.scale == other.scale
    }
}

/// One basis function's contribution at q.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Active {
    /// Centre index.
    pub index: usize,
    /// f_j(r_j).
    pub f: f64,
    /// (1 − r_j)³ δ_j, the part of −∂f_j/∂q / (20 s²).
    pub grad_part: [f64; 2],
}

impl RbfBasis {
    /// Builds the basis of `centers` (θ, φ) in rad with scale `scale` = s in
    /// 1/rad (support radius 1/s), in O(S log S) for S centres.
    ///
    /// ```
    /// use limit_cycle_lab::control::rbf::RbfBasis;
    ///
    /// let basis = RbfBasis::new(vec![[0.15, 0.3], [0.1, 0.2]], 1.0 / 0.17453)?;
    /// // Normalized: the values at q sum to 1 (eq. 4).
    /// let g = basis.normalized([0.12, 0.25]);
    /// assert!((g.iter().map(|(_, v)| v).sum::<f64>() - 1.0).abs() < 1e-15);
    /// assert!(RbfBasis::new(vec![], 1.0).is_err());
    /// # Ok::<(), limit_cycle_lab::control::rbf::BasisError>(())
    /// ```
    pub fn new(centers: Vec<[f64; 2]>, scale: f64) -> Result<Self, BasisError> {
        let index = Self::index_for(&centers, scale)?;
        let runs = SortedRuns::new(&centers, scale, &index);
        Ok(Self {
            centers,
            scale,
            index,
            runs,
            candidates: OnceLock::new(),
        })
    }

    /// Checks that [`new`](Self::new) would accept `centers` and `scale`, in
    /// O(S) and without building the index (a file reader's validation).
    pub fn check(centers: &[[f64; 2]], scale: f64) -> Result<(), BasisError> {
        Self::index_for(centers, scale).map(|_| ())
    }

    /// Validates the input and lays out the index grid (no per-cell data yet).
    fn index_for(centers: &[[f64; 2]], scale: f64) -> Result<CellIndex, BasisError> {
        if centers.is_empty() || centers.len() > MAX_CENTERS {
            return Err(BasisError::CenterCount(centers.len()));
        }
        if !(scale.is_finite() && scale > 0.0) {
            return Err(BasisError::Scale(scale));
        }
        if centers.iter().flatten().any(|v| !v.is_finite()) {
            return Err(BasisError::NonFiniteCenter);
        }
        // The fast sums hold s·c and pad with centres far beyond it.
        let far = centers
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(scale * v.abs()));
        if far > sums::MAX_SCALED {
            return Err(BasisError::FarOut(far));
        }
        CellIndex::new(centers, 1.0 / scale).map_err(BasisError::TooWide)
    }

    /// Candidate centres of the cell containing q (empty outside the index).
    #[inline(always)]
    fn candidates(&self, q: [f64; 2]) -> &[u16] {
        let Some(c) = self.index.cell_of(q) else {
            return &[];
        };
        self.candidates
            .get_or_init(|| self.index.candidates_of(&self.centers))
            .of_cell(c)
    }

    /// The weights laid out for [`sums`](Self::sums): `lane(j)` gives the two
    /// weight lanes of centre j.
    pub fn pack_weights(&self, lane: impl Fn(usize) -> [f64; 2]) -> PackedWeights {
        self.runs.pack_weights(lane)
    }

    /// The sums of eq. 4/8/C-18 at q in one pass over q's run of centres.
    /// `packed` comes from [`pack_weights`](Self::pack_weights). With
    /// `GRADIENT = false` the gradient sums `c` and `d` are left at zero (the
    /// unconstrained form and ψ need only Σf and Σwf); with it, `wf[1]` is.
    #[inline(always)]
    pub fn sums<const GRADIENT: bool>(&self, q: [f64; 2], packed: &PackedWeights) -> Sums {
        let Some(c) = self.index.cell_of(q) else {
            return Sums::default();
        };
        let qs = [self.scale * q[0], self.scale * q[1]];
        self.runs.sums::<GRADIENT>(c, qs, packed)
    }

    /// The centres (θ, φ) in rad.
    pub fn centers(&self) -> &[[f64; 2]] {
        &self.centers
    }

    /// Number of basis functions N.
    pub fn len(&self) -> usize {
        self.centers.len()
    }

    /// Always false: a basis has at least one centre.
    pub fn is_empty(&self) -> bool {
        self.centers.is_empty()
    }

    /// The scale s in 1/rad.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Support radius 1/s in rad.
    pub fn radius(&self) -> f64 {
        1.0 / self.scale
    }

    /// Calls `visit` for every centre whose support contains q (r < 1), in
    /// increasing centre index. The first call lays out the cells' candidate
    /// lists (O(S·K), as building the basis).
    #[inline]
    pub fn for_each_active(&self, q: [f64; 2], mut visit: impl FnMut(Active)) {
        let s2 = self.scale * self.scale;
        for &j in self.candidates(q) {
            let c = self.centers[j as usize];
            let d = [q[0] - c[0], q[1] - c[1]];
            let r2 = s2 * (d[0] * d[0] + d[1] * d[1]);
            if r2 < 1.0 {
                let r = r2.sqrt();
                let u = 1.0 - r;
                let u3 = u * u * u;
                visit(Active {
                    index: j as usize,
                    f: u3 * u * (4.0 * r + 1.0),
                    grad_part: [u3 * d[0], u3 * d[1]],
                });
            }
        }
    }

    /// The normalized basis g(q) as (index, g_j) pairs; empty outside all supports.
    pub fn normalized(&self, q: [f64; 2]) -> Vec<(usize, f64)> {
        let mut act = Vec::new();
        self.for_each_active(q, |a| act.push(a));
        let sum: f64 = act.iter().map(|a| a.f).sum();
        if !sum.is_normal() {
            return Vec::new();
        }
        act.iter().map(|a| (a.index, a.f / sum)).collect()
    }

    /// G(q) = −∂g/∂q (eq. 9, C-18) as (index, [row θ, row φ]) pairs; empty outside all supports.
    pub fn neg_gradient(&self, q: [f64; 2]) -> Vec<(usize, [f64; 2])> {
        let mut act = Vec::new();
        self.for_each_active(q, |a| act.push(a));
        let sum: f64 = act.iter().map(|a| a.f).sum();
        if !sum.is_normal() {
            return Vec::new();
        }
        let c = [0, 1].map(|k| act.iter().map(|a| a.grad_part[k]).sum::<f64>() / sum);
        let k20 = 20.0 * self.scale * self.scale;
        act.iter()
            .map(|a| {
                let g = a.f / sum;
                (
                    a.index,
                    [0, 1].map(|k| k20 * (a.grad_part[k] / sum - g * c[k])),
                )
            })
            .collect()
    }
}

/// Wendland's C2 function f(r) = (1 − r)⁴ (4r + 1) for r ≤ 1, else 0 (eq. C-10).
pub fn wendland(r: f64) -> f64 {
    if (0.0..1.0).contains(&r) {
        let u = 1.0 - r;
        u * u * u * u * (4.0 * r + 1.0)
    } else {
        0.0
    }
}
