//! Contour lines of a sampled scalar field by marching squares (pure Rust).
//!
//! The field is sampled on a regular grid; every cell whose four corners are
//! finite and straddle a level gets one or two line segments, with the end
//! points placed by linear interpolation along the cell edges. Cells with a
//! non-finite corner (ψ undefined outside every RBF support) are skipped.

/// Values of a field on a regular grid over `x0..=x0 + (nx − 1)·dx` and
/// `y0..=y0 + (ny − 1)·dy`; `values[j * nx + i]` is at (x0 + i·dx, y0 + j·dy).
#[derive(Clone, Debug, PartialEq)]
pub struct Grid {
    /// Lower-left corner.
    pub origin: [f64; 2],
    /// Spacing in x and y.
    pub step: [f64; 2],
    /// Nodes in x.
    pub nx: usize,
    /// Nodes in y.
    pub ny: usize,
    /// Row-major values, NaN where the field is undefined.
    pub values: Vec<f64>,
}

/// A line segment between two points.
pub type Segment = [[f64; 2]; 2];

impl Grid {
    /// Samples `f` on an `nx` × `ny` grid from `lo` to `hi` (NaN where it gives `None`).
    pub fn sample(
        lo: [f64; 2],
        hi: [f64; 2],
        nx: usize,
        ny: usize,
        f: impl Fn([f64; 2]) -> Option<f64>,
    ) -> Self {
        let mut sampler = GridSampler::new(lo, hi, nx, ny);
        while let Some(q) = sampler.next_node() {
            sampler.push(f(q));
        }
        sampler.finish()
    }

    fn at(&self, i: usize, j: usize) -> f64 {
        self.values
            .get(j * self.nx + i)
            .copied()
            .unwrap_or(f64::NAN)
    }

    fn point(&self, i: usize, j: usize) -> [f64; 2] {
        [
            self.origin[0] + i as f64 * self.step[0],
            self.origin[1] + j as f64 * self.step[1],
        ]
    }

    /// Smallest and largest finite value, if any.
    pub fn range(&self) -> Option<(f64, f64)> {
        self.values
            .iter()
            .filter(|v| v.is_finite())
            .fold(None, |acc, &v| match acc {
                None => Some((v, v)),
                Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
            })
    }
}

/// A [`Grid`] sampled a node at a time, row by row, so that a caller with
/// a time budget can spread an expensive field over several calls.
#[derive(Clone, Debug)]
pub struct GridSampler {
    grid: Grid,
}

impl GridSampler {
    /// An empty `nx` × `ny` grid from `lo` to `hi` (at least 2 × 2).
    pub fn new(lo: [f64; 2], hi: [f64; 2], nx: usize, ny: usize) -> Self {
        let (nx, ny) = (nx.max(2), ny.max(2));
        let step = [
            (hi[0] - lo[0]) / (nx - 1) as f64,
            (hi[1] - lo[1]) / (ny - 1) as f64,
        ];
        Self {
            grid: Grid {
                origin: lo,
                step,
                nx,
                ny,
                values: Vec::with_capacity(nx * ny),
            },
        }
    }

    /// The next node to sample, or `None` when every node has its value.
    pub fn next_node(&self) -> Option<[f64; 2]> {
        let g = &self.grid;
        let k = g.values.len();
        (k < g.nx * g.ny).then(|| g.point(k % g.nx, k / g.nx))
    }

    /// The next node's value (NaN for `None` or a non-finite value).
    pub fn push(&mut self, value: Option<f64>) {
        let v = value.filter(|v| v.is_finite()).unwrap_or(f64::NAN);
        self.grid.values.push(v);
    }

    /// The grid (NaN at nodes not sampled).
    pub fn finish(mut self) -> Grid {
        let n = self.grid.nx * self.grid.ny;
        self.grid.values.resize(n, f64::NAN);
        self.grid
    }
}

/// The point on the edge from `a` (value `va`) to `b` (value `vb`) where the
/// linear interpolant equals `level`.
fn cross(a: [f64; 2], b: [f64; 2], va: f64, vb: f64, level: f64) -> [f64; 2] {
    let t = if vb == va {
        0.5
    } else {
        ((level - va) / (vb - va)).clamp(0.0, 1.0)
    };
    [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
}

/// The segments of the contour `value = level` (marching squares).
///
/// A corner counts as "above" when its value is ≥ `level`. Per cell the
/// corners go counter-clockwise 0 = (i, j), 1 = (i+1, j), 2 = (i+1, j+1),
/// 3 = (i, j+1); edge k joins corner k and k+1. Every edge with one corner
/// above and one below holds one crossing; there are 0, 2 or 4 of them. Two
/// crossings make one segment; four (a saddle) are paired by the cell-centre
/// mean so that the segments never cross.
pub fn marching_squares(grid: &Grid, level: f64) -> Vec<Segment> {
    let mut out = Vec::new();
    for j in 0..grid.ny.saturating_sub(1) {
        for i in 0..grid.nx.saturating_sub(1) {
            let idx = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let v = idx.map(|(a, b)| grid.at(a, b));
            if v.iter().any(|x| !x.is_finite()) {
                continue;
            }
            let p = idx.map(|(a, b)| grid.point(a, b));
            let above = v.map(|x| x >= level);
            let mut hits: Vec<[f64; 2]> = Vec::with_capacity(4);
            for k in 0..4 {
                let n = (k + 1) % 4;
                if above[k] != above[n] {
                    hits.push(cross(p[k], p[n], v[k], v[n], level));
                }
            }
            match hits.len() {
                2 => out.push([hits[0], hits[1]]),
                4 => {
                    // Crossings lie on edges 0, 1, 2, 3 in order. If the centre is on
                    // corner 0's side, corner 0 and 2 are joined: cut corners 1 and 3.
                    let centre_above = (v[0] + v[1] + v[2] + v[3]) / 4.0 >= level;
                    if centre_above == above[0] {
                        out.push([hits[0], hits[1]]);
                        out.push([hits[2], hits[3]]);
                    } else {
                        out.push([hits[3], hits[0]]);
                        out.push([hits[1], hits[2]]);
                    }
                }
                _ => {}
            }
        }
    }
    out
}

/// `n` levels evenly inside the open interval (lo, hi).
pub fn levels(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    (1..=n)
        .map(|k| lo + (hi - lo) * k as f64 / (n + 1) as f64)
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_contour_lies_on_the_circle() {
        // f = x² + y² on [-1, 1]²; the level 0.25 is the circle of radius 0.5.
        let grid = Grid::sample([-1.0, -1.0], [1.0, 1.0], 41, 41, |q| {
            Some(q[0] * q[0] + q[1] * q[1])
        });
        let segs = marching_squares(&grid, 0.25);
        assert!(segs.len() > 20);
        for s in &segs {
            for p in s {
                let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
                assert!((r - 0.5).abs() < 0.01, "r = {r}");
            }
        }
    }

    #[test]
    fn linear_field_gives_exact_straight_line_and_skips_nan() {
        // f = x: the level 0.3 is the vertical line x = 0.3 in every row.
        let grid = Grid::sample([0.0, 0.0], [1.0, 1.0], 11, 6, |q| Some(q[0]));
        let segs = marching_squares(&grid, 0.3);
        assert_eq!(segs.len(), 5);
        assert!(segs.iter().flatten().all(|p| (p[0] - 0.3).abs() < 1e-12));
        let holes = Grid::sample([0.0, 0.0], [1.0, 1.0], 11, 6, |_| None);
        assert!(marching_squares(&holes, 0.3).is_empty());
        assert_eq!(holes.range(), None);
        assert_eq!(levels(0.0, 1.0, 3), vec![0.25, 0.5, 0.75]);
    }
}
