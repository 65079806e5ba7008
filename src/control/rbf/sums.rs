//! The controllers' fast path through an RBF basis: the sums of eq. 4/8/C-18
//! at q over the centres near q, in SIMD blocks of 4 lanes (2 for the PF form).
//!
//! The centres are sorted along their principal axis (the thesis' centres
//! follow the reference step, a curve in (θ, φ)), so each lookup cell's
//! candidates lie in one short run of consecutive centres (which may also hold
//! centres that contribute nothing there), and the centres and the weights are
//! read contiguously, with no gather by centre index.

use wide::{f64x2, f64x4};

use super::index::CellIndex;

/// Run lengths are multiples of this (the widest block of the sums).
const LANES: usize = 4;
/// Position of padding centres (in units of the support radius): outside every support.
const FAR: f64 = 1e9;
/// The largest s·|c| a basis may have (`RbfBasis::new` checks it), so that
/// padding stays more than a support radius away from every q in the index.
pub(super) const MAX_SCALED: f64 = 1e8;

/// Sums over the centres at q, from `RbfBasis::sums`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sums {
    /// Σ f_j.
    pub f: f64,
    /// Σ w_j f_j for the two weight lanes.
    pub wf: [f64; 2],
    /// Σ (1 − r_j)³ s δ_j (δ_j = q − c_j).
    pub c: [f64; 2],
    /// Σ w_j (1 − r_j)³ s δ_j for weight lane 0.
    pub d: [f64; 2],
}

/// Weights in the basis' evaluation order, from `RbfBasis::pack_weights`.
#[derive(Clone, Debug, PartialEq)]
pub struct PackedWeights {
    /// Lane 0 (ψ or τ_θ weights), zero-padded.
    w0: Vec<f64>,
    /// Lane 1 (τ_φ weights or zeros), zero-padded.
    w1: Vec<f64>,
}

/// The lookup cells as runs of centres in principal-axis order.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct SortedRuns {
    /// Centre indices in evaluation order.
    order: Vec<u16>,
    /// The centres in that order times s (dimensionless), padded with LANES − 1 far-away dummies.
    x: Vec<f64>,
    y: Vec<f64>,
    /// Per cell, the run (start, length, a multiple of LANES) that covers its candidates.
    run: Vec<(u32, u32)>,
}

impl SortedRuns {
    /// Runs for the cells of `index`: each cell's run spans the positions of
    /// the centres whose support meets it, found centre by centre.
    pub(super) fn new(centers: &[[f64; 2]], scale: f64, index: &CellIndex) -> Self {
        let order = principal_order(centers);
        let mut position = vec![0u32; centers.len()];
        for (k, &j) in order.iter().enumerate() {
            position[j as usize] = k as u32;
        }
        let scaled = |k: usize| -> Vec<f64> {
            order
                .iter()
                .map(|&j| scale * centers[j as usize][k])
                .chain(std::iter::repeat_n(FAR, LANES - 1))
                .collect()
        };
        // Per cell, the least and the greatest position among its candidates.
        let mut bounds = vec![(u32::MAX, 0u32); index.len()];
        for (c, &k) in centers.iter().zip(&position) {
            index.for_each_cell_near(*c, |cell| {
                let b = &mut bounds[cell];
                *b = (b.0.min(k), b.1.max(k));
            });
        }
        // In place: (start, length rounded up to whole blocks), (0, 0) when empty.
        let mut run = bounds;
        for r in &mut run {
            let (lo, hi) = *r;
            *r = if lo > hi {
                (0, 0)
            } else {
                (lo, (hi - lo + 1).div_ceil(LANES as u32) * LANES as u32)
            };
        }
        Self {
            x: scaled(0),
            y: scaled(1),
            order,
            run,
        }
    }
}

impl SortedRuns {
    /// The weights laid out for [`sums`](Self::sums): `lane(j)` gives the two
    /// weight lanes of centre j.
    pub(super) fn pack_weights(&self, lane: impl Fn(usize) -> [f64; 2]) -> PackedWeights {
        let lanes = |k: usize| {
            self.order
                .iter()
                .map(|&j| lane(j as usize)[k])
                .chain(std::iter::repeat_n(0.0, LANES - 1))
                .collect()
        };
        PackedWeights {
            w0: lanes(0),
            w1: lanes(1),
        }
    }

    /// The sums of eq. 4/8/C-18 over the run of lookup cell `cell`, at the
    /// scaled point `qs` = s·q. With `GRADIENT = false` the gradient sums `c`
    /// and `d` are left at zero (the unconstrained form and ψ need only Σf and
    /// Σwf); with it, `wf[1]` is.
    #[inline(always)]
    pub(super) fn sums<const GRADIENT: bool>(
        &self,
        cell: usize,
        qs: [f64; 2],
        packed: &PackedWeights,
    ) -> Sums {
        let Some(&(start, len)) = self.run.get(cell) else {
            return Sums::default();
        };
        let range = start as usize..(start + len) as usize;
        let (Some(xs), Some(ys), Some(w0), Some(w1)) = (
            self.x.get(range.clone()),
            self.y.get(range.clone()),
            packed.w0.get(range.clone()),
            packed.w1.get(range),
        ) else {
            return Sums::default();
        };
        if GRADIENT {
            // Six live sums: two-wide vectors keep every accumulator in a register.
            lane_sums::<GRADIENT, f64x2>(qs, xs, ys, w0, w1)
        } else {
            lane_sums::<GRADIENT, f64x4>(qs, xs, ys, w0, w1)
        }
    }
}

/// A SIMD vector of f64 lanes.
trait Lanes:
    Copy
    + std::ops::Add<Output = Self>
    + std::ops::Sub<Output = Self>
    + std::ops::Mul<Output = Self>
    + std::ops::AddAssign
{
    const N: usize;
    fn splat(v: f64) -> Self;
    fn load(c: &[f64]) -> Self;
    fn sqrt(self) -> Self;
    fn max(self, o: Self) -> Self;
    /// The lanes summed in order.
    fn total(self) -> f64;
}

/// `Lanes` for a `wide` vector of `$n` f64 lanes.
macro_rules! impl_lanes {
    ($t:ty, $n:expr) => {
        impl Lanes for $t {
            const N: usize = $n;
            #[inline(always)]
            fn splat(v: f64) -> Self {
                <$t>::splat(v)
            }
            #[inline(always)]
            fn load(c: &[f64]) -> Self {
                <$t>::new(std::array::from_fn(|l| c[l]))
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                <$t>::sqrt(self)
            }
            #[inline(always)]
            fn max(self, o: Self) -> Self {
                self.fast_max(o)
            }
            #[inline(always)]
            fn total(self) -> f64 {
                self.to_array().iter().fold(0.0, |s, v| s + v)
            }
        }
    };
}

impl_lanes!(f64x4, 4);
impl_lanes!(f64x2, 2);

/// The sums of `RbfBasis::sums` over runs of scaled centres, in branch-free
/// blocks of V::N consecutive centres with one accumulator per lane: centres
/// outside the support and the padding contribute exact zeros.
///
/// Explicit SIMD (`wide`: SSE2/AVX natively, simd128 in wasm), because LLVM
/// leaves the six PF sums scalar. Lanes hold only IEEE add, mul, sqrt and
/// max, and are summed in a fixed order, so native and wasm give the same bits.
#[inline(always)]
fn lane_sums<const GRADIENT: bool, V: Lanes>(
    qs: [f64; 2],
    xs: &[f64],
    ys: &[f64],
    w0: &[f64],
    w1: &[f64],
) -> Sums {
    let (qx, qy) = (V::splat(qs[0]), V::splat(qs[1]));
    let (one, zero, four) = (V::splat(1.0), V::splat(0.0), V::splat(4.0));
    let mut acc = [zero; 7];
    for (((bx, by), bw0), bw1) in xs
        .chunks_exact(V::N)
        .zip(ys.chunks_exact(V::N))
        .zip(w0.chunks_exact(V::N))
        .zip(w1.chunks_exact(V::N))
    {
        // s δ_j, so r = ‖s δ_j‖.
        let (dx, dy) = (qx - V::load(bx), qy - V::load(by));
        let r = (dx * dx + dy * dy).sqrt();
        // u = 1 − r inside the support, 0 outside (r ≥ 1 gives 1 − r ≤ 0).
        let u = (one - r).max(zero);
        let u2 = u * u;
        let f = u2 * u2 * (four * r + one);
        let wa = V::load(bw0);
        acc[0] += f;
        acc[1] += wa * f;
        if GRADIENT {
            // The PF form: lane 1 holds no weights, the gradient sums instead.
            let u3 = u2 * u;
            let (gx, gy) = (u3 * dx, u3 * dy);
            acc[3] += gx;
            acc[4] += gy;
            acc[5] += wa * gx;
            acc[6] += wa * gy;
        } else {
            acc[2] += V::load(bw1) * f;
        }
    }
    Sums {
        f: acc[0].total(),
        wf: [acc[1].total(), acc[2].total()],
        c: [acc[3].total(), acc[4].total()],
        d: [acc[5].total(), acc[6].total()],
    }
}

/// Centre indices sorted by their projection on the centres' principal axis
/// (ties by index), so that the centres near any point sit close together.
fn principal_order(centers: &[[f64; 2]]) -> Vec<u16> {
    let n = centers.len() as f64;
    let mean = [0, 1].map(|k| centers.iter().map(|c| c[k]).sum::<f64>() / n);
    let cov = |a: usize, b: usize| {
        centers
            .iter()
            .map(|c| (c[a] - mean[a]) * (c[b] - mean[b]))
            .sum::<f64>()
    };
    let (sxx, sxy, syy) = (cov(0, 0), cov(0, 1), cov(1, 1));
    // Eigenvector of the larger eigenvalue of [[sxx, sxy], [sxy, syy]].
    let half = 0.5 * (sxx - syy);
    let lambda = 0.5 * (sxx + syy) + (half * half + sxy * sxy).sqrt();
    let axis = if sxx >= syy {
        [lambda - syy, sxy]
    } else {
        [sxy, lambda - sxx]
    };
    let key = |j: usize| axis[0] * centers[j][0] + axis[1] * centers[j][1];
    let mut order: Vec<usize> = (0..centers.len()).collect();
    order.sort_by(|&a, &b| key(a).total_cmp(&key(b)).then(a.cmp(&b)));
    order.into_iter().map(|j| j as u16).collect()
}
