//! What the plots draw for a policy: τ(q) arrows on a grid, ψ contour
//! segments (PF form), the RBF centres, and the PF energy budget. Computed
//! from the core ([`Controller::torque`], [`Policy::potential`],
//! [`PfBudgetScan`]) and cached; the budget, up to tens of thousands of ψ
//! evaluations, is scanned a slice per frame so no frame waits for it.

use crate::control::pf_budget::PfBudgetScan;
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
        }
    }
}

/// While the policy keeps changing (learning), the overlay is rebuilt at
/// most this often, ms; a still policy is drawn as it is at once.
const REBUILD_EVERY_MS: f64 = 500.0;
/// `pf_budget`'s grid per support radius for a still policy (the Table 1 reading).
const PRECISE_BUDGET: usize = 40;
/// Its grid while the policy changes: 16× fewer ψ evaluations.
const QUICK_BUDGET: usize = 10;
/// A policy unchanged this long, ms, gets the precise budget.
const STILL_MS: f64 = 1000.0;
/// ψ evaluations of the budget scan per frame.
const BUDGET_POINTS_PER_FRAME: usize = 4096;

/// What an overlay was computed for: the policy's form and weights, its basis
/// (by identity: copies share it) and the plot's box.
#[derive(Clone, Debug, PartialEq)]
struct Key {
    form: PolicyForm,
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

    fn same_basis(&self, policy: &Policy) -> bool {
        self.form == policy.form() && self.basis == std::ptr::from_ref(policy.basis()) as usize
    }

    fn matches(&self, policy: &Policy, lo: [f64; 2], hi: [f64; 2]) -> bool {
        self.same_basis(policy)
            && self.lo == lo
            && self.hi == hi
            && self.weights == policy.weights()
    }
}

/// The PF budget of the cached policy: its scan, or the value once done.
#[derive(Clone, Debug, PartialEq)]
pub enum Budget {
    /// Not a potential field.
    None,
    /// Being scanned: the fraction done.
    Scanning(f32),
    /// max ψ − min ψ, J.
    Done(f64),
}

/// The overlay of the last policy seen: rebuilt when the policy changes,
/// but while it changes every few milliseconds (learning), at most every
/// [`REBUILD_EVERY_MS`]; its budget scanned in slices, quickly while the
/// policy changes and precisely once it is still.
#[derive(Debug, Default)]
pub struct OverlayCache {
    key: Option<Key>,
    overlay: Option<Overlay>,
    built_ms: f64,
    scan: Option<(PfBudgetScan, bool)>,
    budget: Option<f64>,
}

impl OverlayCache {
    /// The overlay of `policy` over `lo`..`hi` (`None` without a policy) at
    /// time `now_ms`; advances the budget's scan by one slice.
    pub fn get(
        &mut self,
        policy: Option<&Policy>,
        lo: [f64; 2],
        hi: [f64; 2],
        now_ms: f64,
    ) -> Option<&Overlay> {
        let Some(policy) = policy else {
            *self = Self::default();
            return None;
        };
        let fresh = self.key.as_ref().is_some_and(|k| k.matches(policy, lo, hi));
        let age = (now_ms - self.built_ms).abs();
        // The same basis with other weights: a recent overlay stands in for a while.
        let recent =
            self.key.as_ref().is_some_and(|k| k.same_basis(policy)) && age < REBUILD_EVERY_MS;
        if !fresh && !recent {
            // A policy that changed twice within 2 STILL_MS is being learned.
            let changing = self.overlay.is_some() && age < 2.0 * STILL_MS;
            let resolution = if changing {
                QUICK_BUDGET
            } else {
                PRECISE_BUDGET
            };
            self.overlay = Some(Overlay::compute(policy, lo, hi));
            self.key = Some(Key::of(policy, lo, hi));
            self.built_ms = now_ms;
            self.scan = PfBudgetScan::new(policy, resolution).map(|s| (s, !changing));
            self.budget = None;
        } else if fresh
            && age >= STILL_MS
            && self.scan.as_ref().is_some_and(|(_, precise)| !precise)
        {
            self.scan = PfBudgetScan::new(policy, PRECISE_BUDGET).map(|s| (s, true));
        }
        if fresh {
            self.advance_budget(policy);
        }
        self.overlay.as_ref()
    }

    fn advance_budget(&mut self, policy: &Policy) {
        let Some((scan, precise)) = &mut self.scan else {
            return;
        };
        if scan.advance(policy, BUDGET_POINTS_PER_FRAME) {
            let q0 = [State::THESIS_X0.theta, State::THESIS_X0.phi];
            self.budget = scan.result(policy, q0).map(|(b, _)| b);
            if *precise {
                self.scan = None;
            }
        }
    }

    /// The cached policy's PF budget.
    pub fn budget(&self, policy: Option<&Policy>) -> Budget {
        match (policy, &self.scan, self.budget) {
            (None, _, _) => Budget::None,
            (Some(p), _, _) if p.form() != PolicyForm::Pf => Budget::None,
            (_, _, Some(b)) => Budget::Done(b),
            (Some(p), Some((scan, _)), None) => {
                let (done, total) = scan.progress(p);
                Budget::Scanning(done as f32 / total.max(1) as f32)
            }
            (Some(_), None, None) => Budget::Scanning(0.0),
        }
    }
}
