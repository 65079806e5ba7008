//! The data of `lcl figures`: the basin scan and its training runs, walks
//! sampled every 0.01 s, the RBF centres, learning curves and the passive
//! bifurcation.

use limit_cycle_lab::benchmark::limit_cycle_from_x0;
use limit_cycle_lab::control::centers::{BasisSettings, GRID_PHI, GRID_THETA, select_centers};
use limit_cycle_lab::gait::passive_gait;
use limit_cycle_lab::model::{State, Swm, SwmParams};
use limit_cycle_lab::sim::WalkSpec;
use limit_cycle_lab::sim::{Controller, Passive, Sample, StepOptions, StepOutcome, step, walk};
use limit_cycle_lab::synthesis::TrainingData;
use limit_cycle_lab::synthesis::training::BasinOutcome;

use plotters::style::RGBColor;

use super::palette;
use super::plot::{Kind, Panel, Series};

/// Sample interval of the plotted steps, s (the training data's).
const SAMPLE_DT: f64 = 0.01;

fn sampled(options: &StepOptions) -> StepOptions {
    StepOptions {
        sample_dt: Some(SAMPLE_DT),
        track_energy: true,
        ..*options
    }
}

/// Fig. 2 (left): the scanned initial conditions by outcome, in the page's
/// colours and each with its own marker (fell first, so the basin is on top).
pub fn basin(data: &TrainingData) -> Vec<Series> {
    [
        (BasinOutcome::Fell, "fell", palette::BASIN_FELL),
        (
            BasinOutcome::Walked,
            "walked 10 steps, not converged within them",
            palette::BASIN_NOT_CONVERGED,
        ),
        (
            BasinOutcome::Converged,
            "converged within 10 steps (training data)",
            palette::BASIN_CONVERGED,
        ),
    ]
    .into_iter()
    .map(|(o, label, look)| {
        let pts: Vec<(f64, f64)> = data
            .points
            .iter()
            .filter(|p| p.outcome == o)
            .map(|p| (p.theta, p.theta_dot))
            .collect();
        let label = format!("{label} ({})", pts.len());
        Series::new(label, Kind::Points, pts).with_look(look)
    })
    .collect()
}

/// Fig. 2: θ and φ over time of every converged training run (10 steps
/// each from its scanned start), every other 0.01 s sample, one polyline a
/// step (no line across the leg swap), in two panels.
pub fn training_runs(data: &TrainingData) -> Result<Vec<Panel>, String> {
    let model = Swm::reference();
    let (mut theta, mut phi) = (Vec::new(), Vec::new());
    let starts = data
        .points
        .iter()
        .filter(|p| p.outcome == BasinOutcome::Converged);
    let mut runs = 0;
    for p in starts {
        let start = State::on_section(p.theta, p.theta_dot, 0.0);
        for step in walk_steps(&model, &Passive, start, 10)? {
            let kept = step.iter().step_by(2);
            theta.extend(kept.clone().map(|s| (s.t, s.state.theta)));
            phi.extend(kept.map(|s| (s.t, s.state.phi)));
            theta.push((f64::NAN, f64::NAN));
            phi.push((f64::NAN, f64::NAN));
        }
        runs += 1;
    }
    let panel = |name: &str, axis: &str, pts, color| {
        let label = format!("{name} of the {runs} converged runs, 10 steps each (every 0.02 s)");
        let series = Series::new(label, Kind::Line, pts).with_look(palette::thin(color));
        Panel::new(axis, vec![series])
    };
    Ok(vec![
        panel("θ (stance leg)", "θ (rad)", theta, palette::BLUE),
        panel("φ (inter-leg)", "φ (rad)", phi, palette::VERMILLION),
    ])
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
            format!("support radius {}° of each centre", r.to_degrees().round()),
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
        )
        .with_look(palette::Look {
            color: palette::BLUISH_GREEN,
            marker: palette::Marker::Circle,
            size: 4,
        }),
    ]
}

/// The samples of each step of a walk of `steps` steps from `start`, times
/// from the walk's start.
pub fn walk_steps<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    steps: usize,
) -> Result<Vec<Vec<Sample>>, String> {
    let options = sampled(&StepOptions::default());
    let w = walk(model, controller, WalkSpec::new(start, steps), &options)
        .map_err(|e| e.to_string())?;
    let mut t0 = 0.0;
    let mut all = Vec::new();
    for s in &w.steps {
        let step = s.trajectory.iter().flatten();
        all.push(step.map(|x| Sample { t: t0 + x.t, ..*x }).collect());
        t0 += s.step_time;
    }
    Ok(all)
}

/// Fig. 2 (right): θ and φ over a walk's steps, one polyline a step: the
/// leg swap at heel strike relabels the legs (θ⁺ = −θ⁻, φ⁺ = −2θ⁻ = −φ⁻,
/// eq. B-19); it is no motion, so no line is drawn across it.
pub fn joints(steps: &[Vec<Sample>]) -> Vec<Series> {
    let trace = |f: fn(&Sample) -> f64| -> Vec<(f64, f64)> {
        steps
            .iter()
            .flat_map(|step| {
                let line = step.iter().map(move |s| (s.t, f(s)));
                line.chain([(f64::NAN, f64::NAN)])
            })
            .collect()
    };
    vec![
        Series::new("θ (stance leg)", Kind::Line, trace(|s| s.state.theta)),
        Series::new("φ (inter-leg)", Kind::Line, trace(|s| s.state.phi)),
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

/// The noise-free return per iteration over trials, in `color`: the mean
/// (wide), and the min and max (thin, one series), which stay within the
/// returns' range (≥ 0) where mean ± std need not.
pub fn learning_curve(label: &str, returns: &[Vec<f64>], color: RGBColor) -> Vec<Series> {
    let n = returns.iter().map(Vec::len).min().unwrap_or(0);
    let at = |i: usize| returns.iter().map(move |r| r[i]);
    let mean: Vec<(f64, f64)> = (0..n)
        .map(|i| (i as f64, at(i).sum::<f64>() / returns.len().max(1) as f64))
        .collect();
    let lowest = (0..n).map(|i| (i as f64, at(i).fold(f64::INFINITY, f64::min)));
    let highest = (0..n).map(|i| (i as f64, at(i).fold(f64::NEG_INFINITY, f64::max)));
    let band = lowest
        .chain([(f64::NAN, f64::NAN)])
        .chain(highest)
        .collect();
    let wide = palette::Look {
        size: 2,
        ..palette::thin(color)
    };
    vec![
        Series::new(format!("{label}: mean"), Kind::Line, mean).with_look(wide),
        Series::new(
            format!(
                "{label}: min and max over the {} trials (thin)",
                returns.len()
            ),
            Kind::Line,
            band,
        )
        .with_look(palette::thin(color)),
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
        let Ok(w) = walk(&model, &Passive, WalkSpec::new(x, steps), &options) else {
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
