//! What the plots draw for a policy: τ(q) arrows on a grid, ψ contour
//! segments (PF form) and the RBF centres, computed from the core
//! ([`Controller::torque`], [`Policy::potential`]) a slice of grid nodes at
//! a time and then a contour level at a time ([`OverlayBuild`]), so that a
//! policy of thousands of centres spreads its evaluations over frames
//! instead of stalling one.

use crate::control::{Policy, PolicyForm};
use crate::job::{Budget, Job, Progress, step_units};
use crate::math::contour::{self, Grid, GridSampler, Segment};
use crate::sim::Controller;

/// Arrow grid nodes per axis.
pub const ARROW_NODES: usize = 15;
/// ψ sampling nodes per axis.
pub const CONTOUR_NODES: usize = 48;
/// ψ contour levels.
pub const CONTOUR_LEVELS: usize = 12;
/// Longest arrow as a fraction of the grid spacing.
const ARROW_FILL: f64 = 0.9;

/// The cached drawing data of one policy over one plot range.
#[derive(Clone, Debug, Default)]
pub struct Overlay {
    /// Arrow origins (θ, φ).
    pub origins: Vec<[f64; 2]>,
    /// Arrow tips.
    pub tips: Vec<[f64; 2]>,
    /// ψ contour segments (empty for the unconstrained form).
    pub contours: Vec<Segment>,
    /// RBF centres.
    pub centers: Vec<[f64; 2]>,
    /// RBF support radius, rad.
    pub radius: f64,
    /// Largest |τ| on the arrow grid, N·m.
    pub max_torque: f64,
    /// ψ sampled on the contour grid, for the heatmap (PF form only), J.
    pub psi: Option<Grid>,
    /// Which build this is (the cache numbers them), for what is made of it once.
    pub id: u64,
}

/// An overlay being computed for one policy and box: the arrow grid's
/// nodes, then ψ's (PF form), then the contours one level at a time.
#[derive(Clone, Debug)]
pub struct OverlayBuild {
    policy: Policy,
    lo: [f64; 2],
    hi: [f64; 2],
    origins: Vec<[f64; 2]>,
    torques: Vec<[f64; 2]>,
    /// Arrow nodes visited.
    arrows: usize,
    psi: Option<GridSampler>,
    /// ψ on its grid once sampled, with the contour levels still to trace.
    grid: Option<Grid>,
    levels: Vec<f64>,
    contours: Vec<Segment>,
}

impl OverlayBuild {
    /// A build of `policy`'s overlay over the box `lo`..`hi`.
    pub fn new(policy: &Policy, lo: [f64; 2], hi: [f64; 2]) -> Self {
        let pf = policy.form() == PolicyForm::Pf;
        Self {
            policy: policy.clone(),
            lo,
            hi,
            origins: Vec::with_capacity(ARROW_NODES * ARROW_NODES),
            torques: Vec::with_capacity(ARROW_NODES * ARROW_NODES),
            arrows: 0,
            psi: pf.then(|| GridSampler::new(lo, hi, CONTOUR_NODES, CONTOUR_NODES)),
            grid: None,
            levels: Vec::new(),
            contours: Vec::new(),
        }
    }

    /// The policy it is built for.
    pub fn policy(&self) -> &Policy {
        &self.policy
    }

    /// One node or one contour level; true when none is left.
    fn next_node(&mut self) -> bool {
        let n = ARROW_NODES;
        if self.arrows < n * n {
            let (i, j) = (self.arrows % n, self.arrows / n);
            self.arrows += 1;
            let h = self.spacing();
            // Cell centres, so that no arrow starts on the plot border.
            let q = [
                self.lo[0] + (i as f64 + 0.5) * h[0],
                self.lo[1] + (j as f64 + 0.5) * h[1],
            ];
            let t = self.policy.torque(q);
            if t.iter().all(|x| x.is_finite()) {
                self.origins.push(q);
                self.torques.push(t);
            }
            return false;
        }
        if let Some(sampler) = &mut self.psi {
            if let Some(q) = sampler.next_node() {
                sampler.push(self.policy.potential(q));
                if sampler.next_node().is_some() {
                    return false;
                }
            }
            self.sampled();
            return self.levels.is_empty();
        }
        match (&self.grid, self.levels.pop()) {
            (Some(grid), Some(level)) => {
                self.contours.extend(contour::marching_squares(grid, level));
                self.levels.is_empty()
            }
            _ => true,
        }
    }

    /// ψ is sampled: keeps its grid and the levels to trace (highest first
    /// off the end, so the segments come out lowest level first).
    fn sampled(&mut self) {
        let grid = self.psi.take().map(GridSampler::finish);
        self.levels = match grid.as_ref().and_then(Grid::range) {
            Some((a, b)) if b > a => contour::levels(a, b, CONTOUR_LEVELS),
            _ => Vec::new(),
        };
        self.levels.reverse();
        self.grid = grid;
    }

    fn spacing(&self) -> [f64; 2] {
        let n = ARROW_NODES as f64;
        [(self.hi[0] - self.lo[0]) / n, (self.hi[1] - self.lo[1]) / n]
    }

    fn finish(&mut self) -> Overlay {
        let h = self.spacing();
        let max_torque = self
            .torques
            .iter()
            .map(|t| t[0].hypot(t[1]))
            .fold(0.0_f64, f64::max);
        // Each axis is scaled to its own spacing: the longest arrow spans
        // ARROW_FILL of a cell whatever the aspect ratio of the plot.
        let scale = if max_torque > 0.0 {
            ARROW_FILL / max_torque
        } else {
            0.0
        };
        let tips = self
            .origins
            .iter()
            .zip(&self.torques)
            .map(|(q, t)| [q[0] + t[0] * scale * h[0], q[1] + t[1] * scale * h[1]])
            .collect();
        Overlay {
            origins: std::mem::take(&mut self.origins),
            tips,
            contours: std::mem::take(&mut self.contours),
            centers: self.policy.basis().centers().to_vec(),
            radius: self.policy.basis().radius(),
            max_torque,
            psi: self.grid.take(),
            id: 0,
        }
    }
}

impl Job for OverlayBuild {
    type Input<'a> = ();
    type Output = Overlay;

    /// Grid nodes (or contour levels) until `budget` runs out, at least one.
    fn step(&mut self, (): (), budget: &Budget) -> Progress<Overlay> {
        step_units(budget, || self.next_node().then(|| self.finish()))
    }
}

/// The box the overlay covers: the reference cycle's bounding box, padded by
/// a quarter of its extent (a unit box around 0 without a reference).
pub fn overlay_box(reference: &[[f64; 2]]) -> ([f64; 2], [f64; 2]) {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    for p in reference.iter().filter(|p| p.iter().all(|x| x.is_finite())) {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    for k in 0..2 {
        if hi[k].partial_cmp(&lo[k]) != Some(std::cmp::Ordering::Greater) {
            lo[k] = -0.5;
            hi[k] = 0.5;
        }
        let pad = 0.25 * (hi[k] - lo[k]);
        lo[k] -= pad;
        hi[k] += pad;
    }
    (lo, hi)
}
