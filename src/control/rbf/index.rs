//! The cell index of an RBF basis: a uniform grid over the centres' supports,
//! and per cell the centres whose support (radius 1/s) intersects it (its
//! candidates), so an evaluation at q visits only the centres of q's cell.
//!
//! A centre's cells are found by visiting only the cells within a support
//! radius of it (at most (2·12 + 5)² of them), so every pass over the
//! candidates costs O(S·K + cells) for S centres and K cells per support,
//! never O(S · cells). The candidate lists themselves ([`Candidates`]) are laid out
//! only when a caller asks for the active centres one by one
//! (`RbfBasis::for_each_active`); the controllers' sums need only the runs of
//! [`SortedRuns`](super::sums::SortedRuns), which are built from the same cells.

/// Cells of the lookup grid per support radius 1/s: the finer (shorter runs
/// of centres in the sums) where the grid fits in [`MAX_CELLS`] and its cost
/// to build in [`MAX_FINE_VISITS`], else the coarser.
const CELLS_PER_RADIUS: [f64; 2] = [12.0, 6.0];
/// Most (centre, cell) visits of a fine index: a centre visits up to
/// (2·12 + 5)² cells of it, so bases of up to 1246 centres get the fine
/// index (the thesis' have 50) and larger ones the coarse, with a quarter of
/// the cells per support, which keeps the build of a basis of
/// [`MAX_CENTERS`](super::MAX_CENTERS) within a frame.
const MAX_FINE_VISITS: usize = 1 << 20;
/// Cells of a centre's bounding square at `per_radius` cells per radius
/// (2 radii, a cell of rounding and one of margin on each side).
fn visits_per_center(per_radius: f64) -> usize {
    let side = 2 * per_radius as usize + 5;
    side * side
}
/// Most cells of the lookup grid (the thesis' basis needs a few thousand).
pub const MAX_CELLS: usize = 1 << 20;

/// The grid over the supports of a set of centres.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct CellIndex {
    /// Lower corner of cell (0, 0), rad.
    origin: [f64; 2],
    /// Cell side, rad.
    cell: f64,
    /// Cells along θ and φ.
    dims: [usize; 2],
    /// The support radius 1/s, rad.
    radius: f64,
}

/// Per cell, its candidate centres, in increasing centre index.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Candidates {
    /// Cell c's candidates are `cand_j[cell_start[c]..cell_start[c + 1]]`.
    cell_start: Vec<u32>,
    cand_j: Vec<u16>,
}

impl CellIndex {
    /// The index of `centers` (finite, at least one) with support radius
    /// `radius` in rad; `Err` holds the centres' extent in support radii
    /// (θ, φ) when it would need more than [`MAX_CELLS`] cells.
    pub(super) fn new(centers: &[[f64; 2]], radius: f64) -> Result<Self, [f64; 2]> {
        let lo = |k: usize| centers.iter().map(|c| c[k]).fold(f64::INFINITY, f64::min) - radius;
        let hi = |k: usize| {
            centers
                .iter()
                .map(|c| c[k])
                .fold(f64::NEG_INFINITY, f64::max)
                + radius
        };
        let origin = [lo(0), lo(1)];
        let top = [hi(0), hi(1)];
        let grid = |per_radius: f64| {
            let cell = radius / per_radius;
            let dims = [0, 1].map(|k| (((top[k] - origin[k]) / cell).ceil() as usize).max(1));
            (cell, dims)
        };
        let fits = |dims: [usize; 2]| dims[0].saturating_mul(dims[1]) <= MAX_CELLS;
        let fine_is_cheap = centers
            .len()
            .saturating_mul(visits_per_center(CELLS_PER_RADIUS[0]))
            <= MAX_FINE_VISITS;
        let (fine, coarse) = (grid(CELLS_PER_RADIUS[0]), grid(CELLS_PER_RADIUS[1]));
        let (cell, dims) = if fine_is_cheap && fits(fine.1) {
            fine
        } else {
            coarse
        };
        // A file's centres far apart with a tiny radius would ask for a huge index.
        if !fits(dims) {
            return Err([(top[0] - origin[0]) / radius, (top[1] - origin[1]) / radius]);
        }
        Ok(Self {
            origin,
            cell,
            dims,
            radius,
        })
    }

    /// Lays out the candidate lists of `centers` (those the index was built
    /// for) in two passes over the centres (count, then place), so each
    /// cell's list is in increasing centre index.
    pub(super) fn candidates_of(&self, centers: &[[f64; 2]]) -> Candidates {
        let cells = self.len();
        let mut count = vec![0u32; cells + 1];
        for c in centers {
            self.for_each_cell_near(*c, |cell| count[cell + 1] += 1);
        }
        for c in 1..=cells {
            count[c] += count[c - 1];
        }
        let mut cand_j = vec![0u16; count[cells] as usize];
        let mut next = count.clone();
        for (j, c) in centers.iter().enumerate() {
            self.for_each_cell_near(*c, |cell| {
                cand_j[next[cell] as usize] = j as u16;
                next[cell] += 1;
            });
        }
        Candidates {
            cell_start: count,
            cand_j,
        }
    }

    /// Calls `visit` for every cell whose rectangle lies nearer than the
    /// support radius to `c`: the cells of c's bounding square (one cell of
    /// margin against rounding), tested exactly, column by column.
    #[inline]
    pub(super) fn for_each_cell_near(&self, c: [f64; 2], mut visit: impl FnMut(usize)) {
        let radius = self.radius;
        let span = |k: usize| {
            let first = ((c[k] - radius - self.origin[k]) / self.cell).floor() - 1.0;
            let last = ((c[k] + radius - self.origin[k]) / self.cell).ceil() + 1.0;
            // Non-negative and below dims (the casts saturate).
            first.max(0.0) as usize..(last.max(0.0) as usize + 1).min(self.dims[k])
        };
        let (cell, origin) = (self.cell, self.origin);
        let r2 = radius * radius;
        let rows = span(1);
        for ix in span(0) {
            // Distance from the centre to the column's strip, then to each cell.
            let dx = gap(c[0], origin[0] + ix as f64 * cell, cell);
            let dx2 = dx * dx;
            let column = ix * self.dims[1];
            for iy in rows.clone() {
                let dy = gap(c[1], origin[1] + iy as f64 * cell, cell);
                if dx2 + dy * dy < r2 {
                    visit(column + iy);
                }
            }
        }
    }

    /// Number of cells.
    pub(super) fn len(&self) -> usize {
        self.dims[0] * self.dims[1]
    }

    /// The cell containing q, if q is inside the index.
    #[inline(always)]
    pub(super) fn cell_of(&self, q: [f64; 2]) -> Option<usize> {
        let fx = (q[0] - self.origin[0]) / self.cell;
        let fy = (q[1] - self.origin[1]) / self.cell;
        if !(fx >= 0.0 && fy >= 0.0 && fx < self.dims[0] as f64 && fy < self.dims[1] as f64) {
            return None;
        }
        Some(fx as usize * self.dims[1] + fy as usize)
    }
}

impl Candidates {
    /// The candidate centres of cell `c` (empty for a cell outside the index).
    #[inline(always)]
    pub(super) fn of_cell(&self, c: usize) -> &[u16] {
        match (self.cell_start.get(c), self.cell_start.get(c + 1)) {
            (Some(&a), Some(&b)) => self.cand_j.get(a as usize..b as usize).unwrap_or(&[]),
            _ => &[],
        }
    }
}

/// Distance from `c` to the interval [lo, lo + width], 0 inside: the same
/// value as max(lo − c, c − (lo + width), 0) up to the sign of a zero, by
/// comparisons (wasm32 has no f64 max that Rust's `max` may use, so each
/// `max` there is a call to `fmax`).
#[inline(always)]
fn gap(c: f64, lo: f64, width: f64) -> f64 {
    let hi = lo + width;
    if c < lo {
        lo - c
    } else if c > hi {
        c - hi
    } else {
        0.0
    }
}
