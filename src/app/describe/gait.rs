//! The sentences of the gait's plots: the phase portrait, the return map,
//! the convergence to x*, the stride map's eigenvalues, the bifurcation
//! diagram and the basin of attraction.

use super::{count, num};
use crate::app::jobs::{
    Attractor, BIFURCATION_RECORDED, Bifurcation, Cycle, PERIOD_TOLERANCE, period_of, slope_count,
};
use crate::app::lessons::convergence::{convergence_points, distance, mean_factor};
use crate::app::walker::{WalkerSim, fall_words};
use crate::model::State;
use crate::synthesis::training::{BasinOutcome, BasinPoint};

/// Within this of x* (the basin scan's tolerances: 0.001 rad and 0.01
/// rad/s), a heel strike is on the cycle.
const ON_CYCLE: [f64; 3] = [1e-3, 1e-2, 1e-2];

/// Whether heel strike `x` is on the cycle through `fixed`, by [`ON_CYCLE`].
fn on_cycle(x: &State, fixed: &State) -> bool {
    let d = [
        x.theta - fixed.theta,
        x.theta_dot - fixed.theta_dot,
        x.phi_dot - fixed.phi_dot,
    ];
    d.iter().zip(ON_CYCLE).all(|(d, tol)| d.abs() <= tol)
}

/// Where the walker is against the cycle, in words.
fn orbit_words(sim: &WalkerSim, cycle: Option<&Cycle>) -> String {
    if let Some(e) = sim.error() {
        return format!("the simulation stopped: {e}");
    }
    if let Some(reason) = sim.fallen() {
        return format!("the walker {}", fall_words(reason));
    }
    let last = sim.heel_strikes().last().filter(|_| sim.steps() > 0);
    match (cycle, last) {
        (_, None) => "the first stride is under way".to_owned(),
        (None, Some(_)) => "no period-one cycle is known for this model and controller".to_owned(),
        (Some(c), Some(_)) if !c.fixed_point.stable() => format!(
            "the period-one cycle is unstable (largest |λ| {}), so the orbit does not close onto it",
            num(c.fixed_point.spectral_radius, 2)
        ),
        (Some(c), Some(x)) if on_cycle(x, &c.fixed_point.state) => {
            "the orbit is on the limit cycle (its last heel strike within 0.001 rad and 0.01 rad/s of x*)".to_owned()
        }
        (Some(c), Some(x)) => format!(
            "the orbit is approaching the limit cycle (the last heel strike is {} from x*)",
            sci(distance(*x, c.fixed_point.state))
        ),
    }
}

/// `x` in scientific notation with two significant figures.
fn sci(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.1e}")
    } else {
        "–".to_owned()
    }
}

/// The phase portrait: of the stance leg, or of the swing leg (`swing`).
pub fn portrait(sim: &WalkerSim, cycle: Option<&Cycle>, swing: bool) -> String {
    let axes = if swing {
        "(φ, dφ/dt)"
    } else {
        "(θ, dθ/dt)"
    };
    let strikes = sim
        .history()
        .filter(|r| r.end.is_some() && r.next.is_some())
        .count();
    format!(
        "Phase portrait {axes}: {}; {} shown.",
        orbit_words(sim, cycle),
        count(strikes, "heel strike", "heel strikes")
    )
}

/// The return map θ_k → θ_k+1.
pub fn return_map(sim: &WalkerSim, cycle: Option<&Cycle>, attractor: Option<&Attractor>) -> String {
    let thetas: Vec<f64> = sim.heel_strikes().iter().map(|s| s.theta).collect();
    let pairs = thetas.len().saturating_sub(1);
    let mut out = format!(
        "Return map θ_k → θ_k+1: {}",
        count(pairs, "stride", "strides")
    );
    if let Some(c) = cycle {
        let fp = &c.fixed_point;
        let verdict = if fp.stable() { "stable" } else { "unstable" };
        out += &format!(
            "; θ* = {} rad, largest |λ| {}: {verdict}",
            num(fp.state.theta, 4),
            num(fp.spectral_radius, 2)
        );
        if let Some(last) = thetas.last().filter(|_| pairs > 0) {
            out += &format!(
                "; the last is {} rad from θ*",
                sci((last - fp.state.theta).abs())
            );
        }
    } else {
        out += "; no period-one gait";
    }
    out += &match attractor {
        None => String::new(),
        Some(a) if a.fall.is_some() => "; from near the cycle the walker falls".to_owned(),
        Some(Attractor {
            period: Some(p), ..
        }) => format!("; the walker settles with period {p}"),
        Some(_) => "; no period up to 8 (chaotic or unsettled)".to_owned(),
    };
    out + "."
}

/// The convergence plot: log |x_k − x*| against the stride k.
pub fn convergence(sim: &WalkerSim, cycle: Option<&Cycle>) -> String {
    let Some(c) = cycle else {
        return "Convergence: no period-one fixed point to converge to.".to_owned();
    };
    let fixed = c.fixed_point.state;
    let points = convergence_points(sim.heel_strikes(), sim.first_heel_strike_index(), fixed);
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return "Convergence: no heel strike yet.".to_owned();
    };
    let factor = mean_factor(&points).map_or(String::new(), |f| {
        format!(", by a factor {} a stride on average", num(f, 2))
    });
    format!(
        "Convergence to x*: {}; the distance went from {} to {}{factor} (largest |λ| {}).",
        count(points.len(), "heel strike", "heel strikes"),
        sci(10f64.powf(first[1])),
        sci(10f64.powf(last[1])),
        num(c.fixed_point.spectral_radius, 2)
    )
}

/// The stride map's eigenvalues against the unit circle.
pub fn eigenvalues(cycle: Option<&Cycle>) -> String {
    let Some(fp) = cycle.map(|c| &c.fixed_point) else {
        return "Eigenvalues: no period-one fixed point.".to_owned();
    };
    let moduli: Vec<String> = fp.eigenvalues.iter().map(|z| num(z.abs(), 3)).collect();
    let complex = fp.eigenvalues.iter().any(|z| z.im != 0.0);
    let verdict = if fp.stable() {
        "all inside the unit circle: the cycle is stable"
    } else {
        "one or more outside the unit circle: the cycle is unstable"
    };
    format!(
        "Eigenvalues of the stride map: |λ| = {}{}; {verdict}.",
        moduli.join(", "),
        if complex {
            ", a complex pair among them"
        } else {
            ""
        }
    )
}

/// The periods along the diagram, as runs of slopes: "period 1 from γ = a to b rad".
fn period_runs(points: &[[f64; 2]]) -> Vec<String> {
    let mut runs: Vec<(String, f64, f64)> = Vec::new();
    for slope_points in points.chunk_by(|a, b| a[0] == b[0]) {
        let slope = slope_points[0][0];
        let thetas: Vec<f64> = slope_points.iter().map(|p| p[1]).collect();
        let what = match period_of(&thetas, PERIOD_TOLERANCE) {
            _ if thetas.len() < BIFURCATION_RECORDED => "falls".to_owned(),
            Some(p) => format!("period {p}"),
            None => "no period up to 8".to_owned(),
        };
        match runs.last_mut() {
            Some(run) if run.0 == what => run.2 = slope,
            _ => runs.push((what, slope, slope)),
        }
    }
    runs.into_iter()
        .map(|(what, a, b)| {
            if a == b {
                format!("{what} at γ = {} rad", num(a, 4))
            } else {
                format!("{what} from γ = {} to {} rad", num(a, 4), num(b, 4))
            }
        })
        .collect()
}

/// The bifurcation diagram over the slope, with the walker's `slope`.
pub fn bifurcation(b: Option<&Bifurcation>, slope: f64) -> String {
    let Some(b) = b else {
        return "Bifurcation diagram: not computed yet.".to_owned();
    };
    if let Err(e) = &b.tracker {
        return format!("Bifurcation diagram: could not be computed: {e}.");
    }
    let runs = period_runs(&b.points);
    let found = if runs.is_empty() {
        "nothing yet".to_owned()
    } else {
        runs.join("; ")
    };
    format!(
        "Bifurcation diagram: {} of {} slopes computed; {found}; the walker's slope is γ = {} rad.",
        b.next.min(slope_count()),
        slope_count(),
        num(slope, 4)
    )
}

/// The basin map: what the scanned starts did, the scan's progress, and the walker's start.
pub fn basin(points: &[BasinPoint], scan: Option<(usize, usize)>, start: State) -> String {
    let n = |o: BasinOutcome| points.iter().filter(|p| p.outcome == o).count();
    let progress = scan.map_or(String::new(), |(done, total)| {
        format!(" (scanning, {} %)", 100 * done / total.max(1))
    });
    let found = if points.is_empty() {
        "not scanned yet".to_owned()
    } else {
        format!(
            "of {} scanned starts, {} reach the limit cycle, {} walk without settling in 10 \
             steps and {} fall",
            points.len(),
            n(BasinOutcome::Converged),
            n(BasinOutcome::Walked),
            n(BasinOutcome::Fell)
        )
    };
    format!(
        "Basin of attraction: {found}{progress}; the walker starts at θ₀ = {} rad, dθ₀/dt = {} rad/s.",
        num(start.theta, 3),
        num(start.theta_dot, 3)
    )
}
