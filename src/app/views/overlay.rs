//! What the phase plot draws for a policy: τ(q) arrows on a grid, ψ contour
//! segments (PF form) and the RBF centres. Computed once per policy from the
//! core ([`Controller::torque`], [`Policy::potential`]) and cached: a frame
//! only compares the policy with the cached one.

use crate::control::{Policy, PolicyForm};
use crate::math::contour::{self, Grid, Segment};
use crate::model::State;
use crate::sim::Controller;

/// Arrow grid nodes per axis.
const ARROW_NODES: usize = 15;
/// ψ sampling nodes per axis.
const CONTOUR_NODES: usize = 48;
/// ψ contour levels.
const CONTOUR_LEVELS: usize = 12;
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
    /// `pf_budget` = max ψ − min ψ over the supports (PF form only), J.
    pub pf_budget: Option<f64>,
}

impl Overlay {
    /// Computes the overlay of `policy` over the box `lo`..`hi`.
    pub fn compute(policy: &Policy, lo: [f64; 2], hi: [f64; 2]) -> Self {
        let n = ARROW_NODES;
        let h = [(hi[0] - lo[0]) / n as f64, (hi[1] - lo[1]) / n as f64];
        let mut origins = Vec::with_capacity(n * n);
        let mut torques = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                // Cell centres, so that no arrow starts on the plot border.
                let q = [
                    lo[0] + (i as f64 + 0.5) * h[0],
                    lo[1] + (j as f64 + 0.5) * h[1],
                ];
                let t = policy.torque(q);
                if t.iter().all(|x| x.is_finite()) {
                    origins.push(q);
                    torques.push(t);
                }
            }
        }
        let max_torque = torques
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
        let tips = origins
            .iter()
            .zip(&torques)
            .map(|(q, t)| [q[0] + t[0] * scale * h[0], q[1] + t[1] * scale * h[1]])
            .collect();
        let psi = (policy.form() == PolicyForm::Pf).then(|| {
            Grid::sample(lo, hi, CONTOUR_NODES, CONTOUR_NODES, |q| {
                policy.potential(q)
            })
        });
        let contours = match psi.as_ref().and_then(Grid::range) {
            Some((a, b)) if b > a => contour::levels(a, b, CONTOUR_LEVELS)
                .into_iter()
                .flat_map(|level| {
                    psi.as_ref()
                        .map_or_else(Vec::new, |g| contour::marching_squares(g, level))
                })
                .collect(),
            _ => Vec::new(),
        };
        Self {
            origins,
            tips,
            contours,
            centers: policy.basis().centers().to_vec(),
            radius: policy.basis().radius(),
            max_torque,
            psi,
            pf_budget: policy
                .pf_budget([State::THESIS_X0.theta, State::THESIS_X0.phi], 40)
                .map(|(budget, _)| budget),
        }
    }
}

/// While the policy keeps changing (learning), the overlay is rebuilt at
/// most this often, ms; a still policy is drawn as it is at once.
const REBUILD_EVERY_MS: f64 = 500.0;

/// What an overlay was computed for: the policy's form and weights, its basis
/// (by identity: copies share it) and the plot's box.
#[derive(Clone, Debug, PartialEq)]
struct Key {
    form: crate::control::PolicyForm,
    weights: Vec<f64>,
    basis: usize,
    lo: [f64; 2],
    hi: [f64; 2],
}

impl Key {
    fn of(policy: &Policy, lo: [f64; 2], hi: [f64; 2]) -> Self {
        Self {
            form: policy.form(),
            weights: policy.weights().to_vec(),
            basis: std::ptr::from_ref(policy.basis()) as usize,
            lo,
            hi,
        }
    }

    fn matches(&self, policy: &Policy, lo: [f64; 2], hi: [f64; 2]) -> bool {
        self.form == policy.form()
            && self.basis == std::ptr::from_ref(policy.basis()) as usize
            && self.lo == lo
            && self.hi == hi
            && self.weights == policy.weights()
    }
}

/// The overlay of the last policy seen: rebuilt when the policy changes,
/// but while it changes every few milliseconds (learning), at most every
/// [`REBUILD_EVERY_MS`].
#[derive(Debug, Default)]
pub struct OverlayCache {
    key: Option<Key>,
    overlay: Option<Overlay>,
    built_ms: f64,
}

impl OverlayCache {
    /// The overlay of `policy` over `lo`..`hi` (`None` without a policy) at
    /// time `now_ms`.
    pub fn get(
        &mut self,
        policy: Option<&Policy>,
        lo: [f64; 2],
        hi: [f64; 2],
        now_ms: f64,
    ) -> Option<&Overlay> {
        let Some(policy) = policy else {
            self.key = None;
            self.overlay = None;
            return None;
        };
        let key = self.key.as_ref();
        let fresh = key.is_some_and(|k| k.matches(policy, lo, hi));
        // The same basis with other weights: a recent overlay stands in for a while.
        let recent = key.is_some_and(|k| {
            k.form == policy.form()
                && k.basis == std::ptr::from_ref(policy.basis()) as usize
                && (now_ms - self.built_ms).abs() < REBUILD_EVERY_MS
        });
        if !fresh && !recent {
            self.overlay = Some(Overlay::compute(policy, lo, hi));
            self.key = Some(Key::of(policy, lo, hi));
            self.built_ms = now_ms;
        }
        self.overlay.as_ref()
    }
}
