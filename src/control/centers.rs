//! RBF centre selection (Section 5.1, Figure 3; docs/conventions.md): the grid on multiples
//! of 0.05 rad in θ and 0.1 rad in φ, keeping the N grid points closest to the
//! reference limit-cycle step in (θ, φ).

use glam::DVec2;
use serde::{Deserialize, Serialize};

/// Grid spacing in θ, rad.
pub const GRID_THETA: f64 = 0.05;
/// Grid spacing in φ, rad.
pub const GRID_PHI: f64 = 0.1;
/// Support radius of 10°, in rad: s = 1/0.17453 rad⁻¹ (`par.support_base = 10`).
pub const SUPPORT_RADIUS_10_DEG: f64 = 10.0 * std::f64::consts::PI / 180.0;

/// How the basis is laid out.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct BasisSettings {
    /// Number of centres N (50 in the thesis).
    pub n_centers: usize,
    /// Support radius 1/s in rad (10° by default; 5° is the "diameter 10°" reading).
    pub support_radius: f64,
}

impl Default for BasisSettings {
    fn default() -> Self {
        Self {
            n_centers: 50,
            support_radius: SUPPORT_RADIUS_10_DEG,
        }
    }
}

impl BasisSettings {
    /// The scale s = 1/radius in 1/rad.
    pub fn scale(&self) -> f64 {
        1.0 / self.support_radius
    }
}

/// The `n` grid points nearest to the polyline `path` of (θ, φ) points, ordered
/// by distance (ties by θ, then φ), so the choice is deterministic.
pub fn select_centers(path: &[[f64; 2]], n: usize) -> Vec<[f64; 2]> {
    if path.is_empty() || n == 0 {
        return Vec::new();
    }
    let lo = [0, 1].map(|k| path.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min));
    let hi = [0, 1].map(|k| path.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max));
    // Enough margin that n points always fit.
    let margin = 0.5 * (n as f64).sqrt() * GRID_PHI;
    let range = |k: usize, h: f64| {
        let a = ((lo[k] - margin) / h).floor() as i64;
        let b = ((hi[k] + margin) / h).ceil() as i64;
        a..=b
    };
    let mut scored: Vec<(f64, [f64; 2])> = Vec::new();
    for i in range(0, GRID_THETA) {
        for j in range(1, GRID_PHI) {
            let c = [i as f64 * GRID_THETA, j as f64 * GRID_PHI];
            scored.push((distance_to_path(c, path), c));
        }
    }
    scored.sort_by(|a, b| {
        a.0.total_cmp(&b.0)
            .then(a.1[0].total_cmp(&b.1[0]))
            .then(a.1[1].total_cmp(&b.1[1]))
    });
    scored.into_iter().take(n).map(|(_, c)| c).collect()
}

/// Distance in rad from `c` to the polyline `path` (a single point if it has one).
fn distance_to_path(c: [f64; 2], path: &[[f64; 2]]) -> f64 {
    let c = DVec2::from_array(c);
    // Distance to the segment a–b: to its nearest point a + t (b − a), t ∈ [0, 1].
    let seg = |a: [f64; 2], b: [f64; 2]| {
        let (a, b) = (DVec2::from_array(a), DVec2::from_array(b));
        let ab = b - a;
        let len2 = ab.dot(ab);
        let t = if len2 > 0.0 {
            ((c - a).dot(ab) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (a + t * ab - c).length()
    };
    if path.len() == 1 {
        return seg(path[0], path[0]);
    }
    path.windows(2)
        .map(|w| seg(w[0], w[1]))
        .fold(f64::INFINITY, f64::min)
}
