//! Normalized, compactly supported radial basis functions over q = (θ, φ)
//! (thesis Section 2.1, Appendix C-2): Wendland's C2 function
//! f(r) = (1 − r)⁴ (4r + 1) for r ≤ 1 (eq. C-10), with r_j = s ‖q − c_j‖ (eq. 5),
//! normalized as g_j = f_j / Σ f (eq. 4/8).
//!
//! Evaluation visits only the centres near q, through a precomputed cell
//! index. The controllers' fast path ([`RbfBasis::sums`]) accumulates
//! in one pass the sums that give both the normalized weights and the PF
//! gradient of eq. C-18: −∇ψ = 20 s² (Σ w(1−r)³δ / Σf − (Σ(1−r)³δ)(Σ w f) / (Σf)²).

mod sums;

use sums::SortedRuns;
pub use sums::{PackedWeights, Sums};

/// Cells of the lookup grid per support radius 1/s: the finer (shorter runs
/// of centres in [`sums`]) where the grid fits in [`MAX_CELLS`], else the coarser.
const CELLS_PER_RADIUS: [f64; 2] = [12.0, 6.0];
/// Most cells of the lookup grid (the thesis' basis needs a few thousand).
const MAX_CELLS: usize = 1 << 20;

/// A set of RBF centres with a common scale s and a cell index for lookups.
#[derive(Clone, Debug, PartialEq)]
pub struct RbfBasis {
    centers: Vec<[f64; 2]>,
    scale: f64,
    origin: [f64; 2],
    cell: f64,
    dims: [usize; 2],
    /// Per cell, the centres whose support intersects the cell, stored flat:
    /// cell c's are `cand_j[cell_start[c]..cell_start[c + 1]]`.
    cell_start: Vec<u32>,
    cand_j: Vec<u16>,
    /// The same cells as runs of centres in principal-axis order, for [`sums`].
    runs: SortedRuns,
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
    /// Builds the basis; `scale` is s in 1/rad (support radius 1/s).
    pub fn new(centers: Vec<[f64; 2]>, scale: f64) -> Result<Self, String> {
        // Centre indices are u16.
        if centers.is_empty() || centers.len() >= u16::MAX as usize {
            return Err(format!(
                "need 1 to {} centres, got {}",
                u16::MAX - 1,
                centers.len()
            ));
        }
        if !(scale.is_finite() && scale > 0.0) {
            return Err(format!(
                "radius scale must be positive and finite, got {scale:e}"
            ));
        }
        if centers.iter().flatten().any(|v| !v.is_finite()) {
            return Err("centres must be finite".into());
        }
        // The fast sums hold s·c and pad with centres at sums::FAR.
        let far = centers
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(scale * v.abs()));
        if far > sums::MAX_SCALED {
            return Err(format!(
                "the centres lie up to {far:.3e} support radii from the origin (at most {:e})",
                sums::MAX_SCALED
            ));
        }
        let radius = 1.0 / scale;
        let lo = |k: usize| centers.iter().map(|c| c[k]).fold(f64::INFINITY, f64::min) - radius;
        let hi = |k: usize| {
            centers
                .iter()
                .map(|c| c[k])
                .fold(f64::NEG_INFINITY, f64::max)
                + radius
        };
        let origin = [lo(0), lo(1)];
        let grid = |per_radius: f64| {
            let cell = radius / per_radius;
            let dims = [0, 1].map(|k| (((hi(k) - origin[k]) / cell).ceil() as usize).max(1));
            (cell, dims)
        };
        let fits = |dims: [usize; 2]| dims[0].saturating_mul(dims[1]) <= MAX_CELLS;
        let (cell, dims) = CELLS_PER_RADIUS
            .map(grid)
            .into_iter()
            .find(|&(_, dims)| fits(dims))
            .unwrap_or_else(|| grid(CELLS_PER_RADIUS[1]));
        // A file's centres far apart with a tiny radius would ask for a huge index.
        if !fits(dims) {
            return Err(format!(
                "the centres span {:.3e} × {:.3e} support radii: too wide for the lookup index (at most {MAX_CELLS} cells)",
                (hi(0) - origin[0]) / radius,
                (hi(1) - origin[1]) / radius
            ));
        }
        let mut cells: Vec<Vec<u16>> = vec![Vec::new(); dims[0] * dims[1]];
        for (j, c) in centers.iter().enumerate() {
            for ix in 0..dims[0] {
                for iy in 0..dims[1] {
                    // Distance from the centre to the cell rectangle.
                    let x0 = origin[0] + ix as f64 * cell;
                    let y0 = origin[1] + iy as f64 * cell;
                    let dx = (x0 - c[0]).max(c[0] - (x0 + cell)).max(0.0);
                    let dy = (y0 - c[1]).max(c[1] - (y0 + cell)).max(0.0);
                    if dx * dx + dy * dy < radius * radius {
                        cells[ix * dims[1] + iy].push(j as u16);
                    }
                }
            }
        }
        let mut cell_start = Vec::with_capacity(cells.len() + 1);
        let mut cand_j = Vec::new();
        for list in &cells {
            cell_start.push(cand_j.len() as u32);
            cand_j.extend_from_slice(list);
        }
        cell_start.push(cand_j.len() as u32);
        let runs = SortedRuns::new(&centers, scale, &cells);
        Ok(Self {
            centers,
            scale,
            origin,
            cell,
            dims,
            cell_start,
            cand_j,
            runs,
        })
    }

    /// The cell containing q, if q is inside the index.
    #[inline(always)]
    fn cell_of(&self, q: [f64; 2]) -> Option<usize> {
        let fx = (q[0] - self.origin[0]) / self.cell;
        let fy = (q[1] - self.origin[1]) / self.cell;
        if !(fx >= 0.0 && fy >= 0.0 && fx < self.dims[0] as f64 && fy < self.dims[1] as f64) {
            return None;
        }
        Some(fx as usize * self.dims[1] + fy as usize)
    }

    /// Candidate range of the cell containing q, if q is inside the index.
    #[inline(always)]
    fn cell_range(&self, q: [f64; 2]) -> Option<std::ops::Range<usize>> {
        let c = self.cell_of(q)?;
        Some(self.cell_start[c] as usize..self.cell_start[c + 1] as usize)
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
        let Some(c) = self.cell_of(q) else {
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

    /// Calls `visit` for every centre whose support contains q (r < 1).
    #[inline]
    pub fn for_each_active(&self, q: [f64; 2], mut visit: impl FnMut(Active)) {
        let Some(range) = self.cell_range(q) else {
            return;
        };
        let s2 = self.scale * self.scale;
        for k in range {
            let j = self.cand_j[k];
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
