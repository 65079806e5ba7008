//! The data of `lcl figures`: walks sampled every 0.01 s, the policies'
//! fields on a (θ, φ) grid, learning curves and the passive bifurcation.

use limit_cycle_lab::benchmark::limit_cycle_from_x0;
use limit_cycle_lab::control::Policy;
use limit_cycle_lab::control::centers::{BasisSettings, GRID_PHI, GRID_THETA, select_centers};
use limit_cycle_lab::gait::passive_gait;
use limit_cycle_lab::math::contour::{Grid, levels, marching_squares};
use limit_cycle_lab::model::{State, Swm, SwmParams};
use limit_cycle_lab::sim::{Controller, Passive, Sample, StepOptions, StepOutcome, step, walk};
use limit_cycle_lab::synthesis::TrainingData;
use limit_cycle_lab::synthesis::training::BasinOutcome;

use super::plot::{Kind, Series};

/// Sample interval of the plotted steps, s (the training data's).
const SAMPLE_DT: f64 = 0.01;

fn sampled(options: &StepOptions) -> StepOptions {
    StepOptions {
        sample_dt: Some(SAMPLE_DT),
        track_energy: true,
        ..*options
    }
}

/// Fig. 2 (left): the scanned initial conditions by outcome.
pub fn basin(data: &TrainingData) -> Vec<Series> {
    [
        (BasinOutcome::Converged, "converged (training data)"),
        (BasinOutcome::Walked, "walked 10 steps, not converged"),
        (BasinOutcome::Fell, "fell"),
    ]
    .into_iter()
    .map(|(o, label)| {
        let pts = data
            .points
            .iter()
            .filter(|p| p.outcome == o)
            .map(|p| (p.theta, p.theta_dot))
            .collect();
        Series::new(label, Kind::Points, pts)
    })
    .collect()
}

/// Fig. 3: the reference step's (θ, φ) path, the RBF centres the fit selects
/// on it (Section 5.1) and each centre's support circle of radius 10°.
pub fn centers(data: &TrainingData) -> Vec<Series> {
    let basis = BasisSettings::default();
    let chosen = select_centers(&data.reference_path, basis.n_centers);
    let path = data.reference_path.iter().map(|p| (p[0], p[1])).collect();
    let centres = chosen.iter().map(|c| (c[0], c[1])).collect();
    const SIDES: usize = 24;
    let r = basis.support_radius;
    let at = |c: &[f64; 2], k: usize| {
        let a = std::f64::consts::TAU * k as f64 / SIDES as f64;
        (c[0] + r * a.cos(), c[1] + r * a.sin())
    };
    let circles = chosen
        .iter()
        .flat_map(|c| (0..SIDES).flat_map(move |k| [at(c, k), at(c, k + 1)]))
        .collect();
    vec![
        Series::new(
            format!(
                "support radius {}° of each centre (a circle in rad; the axes' scales differ)",
                r.to_degrees().round()
            ),
            Kind::Segments,
            circles,
        ),
        Series::new("reference limit-cycle step (θ, φ)", Kind::Line, path),
        Series::new(
            format!(
                "{} RBF centres (grid {GRID_THETA} × {GRID_PHI} rad)",
                chosen.len()
            ),
            Kind::Points,
            centres,
        ),
    ]
}

/// The samples of a walk of `steps` steps from `start`, times from the walk's start.
pub fn walk_samples<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    steps: usize,
) -> Result<Vec<Sample>, String> {
    let w = walk(
        model,
        controller,
        start,
        steps,
        0.0,
        &sampled(&StepOptions::default()),
    )
    .map_err(|e| e.to_string())?;
    let mut t0 = 0.0;
    let mut all = Vec::new();
    for s in &w.steps {
        for x in s.trajectory.iter().flatten() {
            all.push(Sample { t: t0 + x.t, ..*x });
        }
        t0 += s.step_time;
    }
    Ok(all)
}

/// Fig. 2 (right): θ and φ over a walk.
pub fn joints(samples: &[Sample]) -> Vec<Series> {
    vec![
        Series::new(
            "θ (stance leg)",
            Kind::Line,
            samples.iter().map(|s| (s.t, s.state.theta)).collect(),
        ),
        Series::new(
            "φ (inter-leg)",
            Kind::Line,
            samples.iter().map(|s| (s.t, s.state.phi)).collect(),
        ),
    ]
}

/// One step on the controller's limit cycle (tight mode), or step 1 from
/// x0 when it reaches none; the flag says which.
pub fn cycle_step<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
) -> Result<(Vec<Sample>, bool), String> {
    let options = StepOptions::thesis_with_retry();
    let lc = limit_cycle_from_x0(model, controller, 10, &options).map_err(|e| e.to_string())?;
    let (start, opts) = match &lc {
        Some(c) => (
            c.fixed_point,
            StepOptions::with_tolerances(limit_cycle_lab::integrate::Tolerances::TIGHT),
        ),
        None => (State::THESIS_X0, StepOptions::default()),
    };
    match step(model, controller, start, &sampled(&opts)).map_err(|e| e.to_string())? {
        StepOutcome::HeelStrike(hs) => Ok((hs.trajectory.unwrap_or_default(), lc.is_some())),
        StepOutcome::Fall(f) => Ok((f.trajectory.unwrap_or_default(), false)),
    }
}

/// τ_θ and τ_φ over a step.
pub fn torques(samples: &[Sample]) -> Vec<Series> {
    vec![
        Series::new(
            "τ_θ (ankle)",
            Kind::Line,
            samples.iter().map(|s| (s.t, s.torque[0])).collect(),
        ),
        Series::new(
            "τ_φ (hip)",
            Kind::Line,
            samples.iter().map(|s| (s.t, s.torque[1])).collect(),
        ),
    ]
}

/// V, T and E = V + T over a step (Fig. 4's three curves).
pub fn energy(samples: &[Sample]) -> Vec<Series> {
    let pick = |f: fn(&Sample) -> f64| samples.iter().map(|s| (s.t, f(s))).collect();
    vec![
        Series::new("V (potential)", Kind::Line, pick(|s| s.potential)),
        Series::new("T (kinetic)", Kind::Line, pick(|s| s.kinetic)),
        Series::new("E = V + T", Kind::Line, pick(|s| s.potential + s.kinetic)),
    ]
}

/// The (θ, φ) window of the phase plots, rad.
const WINDOW: ([f64; 2], [f64; 2]) = ([-0.25, -0.4], [0.25, 0.4]);

/// The policy's torque field as arrows on a grid, the PF's contour lines,
/// and the step's (θ, φ) path.
pub fn field(policy: Option<&Policy>, samples: &[Sample], n: usize) -> Vec<Series> {
    let (lo, hi) = WINDOW;
    let h = [(hi[0] - lo[0]) / n as f64, (hi[1] - lo[1]) / n as f64];
    let mut out = Vec::new();
    if let Some(p) = policy {
        let at: Vec<([f64; 2], [f64; 2])> = (0..=n)
            .flat_map(|i| (0..=n).map(move |j| [lo[0] + i as f64 * h[0], lo[1] + j as f64 * h[1]]))
            .map(|q| (q, p.torque(q)))
            .collect();
        let big = at.iter().map(|(_, t)| t[0].hypot(t[1])).fold(0.0, f64::max);
        let scale = if big > 0.0 {
            0.8 * h[0].min(h[1]) / big
        } else {
            0.0
        };
        let arrows = at
            .iter()
            .filter(|(_, t)| t[0] != 0.0 || t[1] != 0.0)
            .flat_map(|(q, t)| [(q[0], q[1]), (q[0] + scale * t[0], q[1] + scale * t[1])])
            .collect();
        out.push(Series::new(
            format!("torque field (τ_θ, τ_φ), longest {big:.2e} N·m"),
            Kind::Segments,
            arrows,
        ));
        if let Some(contours) = contours(p) {
            out.push(contours);
        }
    }
    out.push(Series::new(
        "step (θ, φ)",
        Kind::Line,
        samples
            .iter()
            .map(|s| (s.state.theta, s.state.phi))
            .collect(),
    ));
    out
}

/// The PF's contour lines of ψ in the window (`None` for the unconstrained form).
fn contours(p: &Policy) -> Option<Series> {
    let (lo, hi) = WINDOW;
    let grid = Grid::sample(lo, hi, 81, 81, |q| p.potential(q));
    let (a, b) = grid.range()?;
    let segs = levels(a, b, 12)
        .into_iter()
        .flat_map(|l| marching_squares(&grid, l))
        .flat_map(|[p0, p1]| [(p0[0], p0[1]), (p1[0], p1[1])])
        .collect();
    Some(Series::new(
        "contours of ψ (12 levels)",
        Kind::Segments,
        segs,
    ))
}

/// Mean ± std over trials of the noise-free return per iteration.
pub fn learning_curve(label: &str, returns: &[Vec<f64>]) -> Vec<Series> {
    let n = returns.iter().map(Vec::len).min().unwrap_or(0);
    let stat = |i: usize| {
        let v: Vec<f64> = returns.iter().map(|r| r[i]).collect();
        let m = v.iter().sum::<f64>() / v.len().max(1) as f64;
        let s = (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / v.len().max(1) as f64).sqrt();
        (m, s)
    };
    let ms: Vec<(f64, f64)> = (0..n).map(stat).collect();
    let line = |f: fn((f64, f64)) -> f64| {
        ms.iter()
            .enumerate()
            .map(|(i, &x)| (i as f64, f(x)))
            .collect()
    };
    vec![
        Series::new(format!("{label}: mean"), Kind::Line, line(|(m, _)| m)),
        Series::new(
            format!("{label}: mean + std"),
            Kind::Line,
            line(|(m, s)| m + s),
        ),
        Series::new(
            format!("{label}: mean − std"),
            Kind::Line,
            line(|(m, s)| m - s),
        ),
    ]
}

/// The passive walker's step-start θ over the last `keep` of `steps` steps
/// per slope, continued from slope to slope from the gait at `slopes[0]`.
pub fn bifurcation(slopes: &[f64], steps: usize, keep: usize) -> Result<Vec<Series>, String> {
    let first = SwmParams {
        slope: slopes.first().copied().unwrap_or(0.004),
        ..SwmParams::default()
    };
    let options = StepOptions::default();
    let mut x = passive_gait(first, options)
        .map_err(|e| e.to_string())?
        .state;
    let mut pts = Vec::new();
    for &slope in slopes {
        let model = Swm::new(SwmParams {
            slope,
            ..SwmParams::default()
        })
        .map_err(|e| e.to_string())?;
        let Ok(w) = walk(&model, &Passive, x, steps, 0.0, &options) else {
            break;
        };
        if !w.walked() {
            break;
        }
        let from = w.steps.len().saturating_sub(keep);
        pts.extend(w.steps[from..].iter().map(|s| (slope, s.start.theta)));
        x = w.final_state().unwrap_or(x);
    }
    Ok(vec![Series::new(
        "θ at step start, last steps",
        Kind::Points,
        pts,
    )])
}
