//! Which figures `lcl figures` draws: the passive walker's (Figs. 2 and 4, the
//! bifurcation diagram), each case's and form's (Figs. 5–15), and the σ² sweep.

use indicatif::ProgressBar;
use limit_cycle_lab::control::{Policy, PolicyForm};
use limit_cycle_lab::learn::PowerSettings;
use limit_cycle_lab::model::{Case, State, Swm};
use limit_cycle_lab::sim::Passive;
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

use super::plot::{Chart, Kind, Panel, Series};
use super::writer::{Settings, Writer};
use super::{data, field, palette, step_panels};
use crate::trials::{Select, Trial, paper_variances, run_trials};

const T_AXIS: &str = "t (s)";

/// A chart of `panels` over x axis `x`.
fn chart(title: &str, x: &str, panels: Vec<Panel>, equal_scale: bool) -> Chart {
    Chart {
        title: title.into(),
        x: x.into(),
        panels,
        equal_scale,
    }
}

/// Figs. 2, 3 and 4 and the bifurcation diagram.
pub fn passive(w: &mut Writer, s: &Settings) -> Result<(), String> {
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let title = "Fig. 2: basin of attraction scan, γ = 0.004 rad (φ = 2θ, φ̇ = 0)";
    w.figure(
        "fig02_basin.svg",
        "Fig. 2",
        title,
        ["θ (rad)", "θ̇ (rad/s)"],
        data::basin(&data),
    )?;
    let title = "Fig. 2: joint trajectories of the basin's converged (training) runs";
    let runs = chart(title, T_AXIS, data::training_runs(&data)?, false);
    w.chart("fig02_training.svg", "Fig. 2", &runs)?;
    let model = Swm::reference();
    let walk = data::walk_steps(&model, &Passive, State::THESIS_X0, 10)?;
    let title = "Fig. 2: joint trajectories of the passive walker from x0, 10 steps (no line across the leg swap)";
    w.figure(
        "fig02_joints.svg",
        "Fig. 2",
        title,
        [T_AXIS, "angle (rad)"],
        data::joints(&walk),
    )?;
    let title = "Fig. 3: RBF centre locations on the reference step, support radius 10°";
    let centres = Panel::new("φ (rad)", data::centers(&data));
    w.chart(
        "fig03_centres.svg",
        "Fig. 3",
        &chart(title, "θ (rad)", vec![centres], true),
    )?;
    let (step, _) = data::cycle_step(&model, &Passive)?;
    let title = "Fig. 4: energy of the SWM over one limit-cycle step, γ = 0.004 rad";
    let energy = chart(title, T_AXIS, step_panels::energy(&step), false);
    w.chart("fig04_energy.svg", "Fig. 4", &energy)?;
    let n = ((0.019 - 0.001) / s.slope_step).round() as usize;
    let slopes: Vec<f64> = (0..=n).map(|i| 0.001 + i as f64 * s.slope_step).collect();
    let title = "Ours: bifurcation diagram of the passive gait (period doubling)";
    let series = data::bifurcation(&slopes, 150, 16)?;
    w.figure(
        "bifurcation.svg",
        "ours",
        title,
        ["slope γ (rad)", "θ at step start (rad)"],
        series,
    )
}

/// (case, thesis figures of the initial policy: phase, torques/energy; of the
/// learned: learning curve, phase, torques/energy); "" where the thesis has none.
const CASES: [(Case, [&str; 5]); 3] = [
    (Case::Reference, ["Fig. 5", "Fig. 6", "", "", ""]),
    (
        Case::SlopeModified,
        ["Fig. 7", "Fig. 8", "Fig. 9", "Fig. 10", "Fig. 11"],
    ),
    (
        Case::MassModified,
        [
            "Fig. 12",
            "ours (as Fig. 8)",
            "Fig. 13",
            "Fig. 14",
            "Fig. 15",
        ],
    ),
];

/// The learned policy of `trials` as reproduce picks it: each trial's best
/// updated policy, and of those the best return (the last of equal ones).
fn learned(trials: &[Trial]) -> Option<(&Policy, usize, usize)> {
    trials
        .iter()
        .map(|t| Select::Updated.pick(t))
        .enumerate()
        .max_by(|a, b| a.1.1.total_cmp(&b.1.1))
        .map(|(t, (p, _, it))| (p, t, it))
}

/// Figs. 5–15 for every case and form.
pub fn policies(w: &mut Writer, s: &Settings) -> Result<(), String> {
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    for (case, figs) in CASES {
        let target = case.params().ok_or("case without model")?;
        let model = Swm::new(target).map_err(|e| e.to_string())?;
        let mut curves = Vec::new();
        for (form, part) in [(PolicyForm::Unconstrained, "a"), (PolicyForm::Pf, "b")] {
            let initial = fit_policy(&data, &target, form, &FitSettings::default())
                .map_err(|e| e.to_string())?
                .policy;
            let what = format!("{} {}, initial", case.as_str(), form.as_str());
            one_policy(w, &model, &initial, [figs[0], figs[1]], part, &what)?;
            if figs[2].is_empty() {
                continue;
            }
            let (vs, ve) = paper_variances(case, form);
            let settings = PowerSettings {
                iterations: s.iterations,
                variance_start: vs,
                variance_end: ve,
                ..PowerSettings::paper()
            };
            let trials = run_trials(
                &model,
                &initial,
                &settings,
                0,
                s.trials,
                &ProgressBar::hidden(),
            )?;
            let label = format!("{} (σ² {vs:e} → {ve:e})", form.as_str());
            let color = match form {
                PolicyForm::Unconstrained => palette::BLUE,
                PolicyForm::Pf => palette::VERMILLION,
            };
            let returns: Vec<Vec<f64>> = trials.iter().map(|t| t.returns.clone()).collect();
            curves.extend(data::learning_curve(&label, &returns, color));
            let (best, t, it) = learned(&trials).ok_or("no trials")?;
            let what = format!(
                "{} {}, learned (trial {t}, iteration {it})",
                case.as_str(),
                form.as_str()
            );
            one_policy(w, &model, best, [figs[3], figs[4]], part, &what)?;
        }
        if !curves.is_empty() {
            let file = format!("{}_learning.svg", file_of(figs[2]));
            let title = format!(
                "{}: learning curves, {} case, mean, min and max over {} trials",
                figs[2],
                case.as_str(),
                s.trials
            );
            w.figure(
                &file,
                figs[2],
                &title,
                ["iteration", "noise-free return J (dimensionless)"],
                curves,
            )?;
        }
    }
    Ok(())
}

/// "Fig. 10" → "fig10"; "ours (as Fig. 8)" → "ours_as_fig08".
fn file_of(fig: &str) -> String {
    let num: String = fig.chars().filter(char::is_ascii_digit).collect();
    let num = format!("{:0>2}", num);
    if fig.starts_with("ours") {
        format!("ours_as_fig{num}")
    } else {
        format!("fig{num}")
    }
}

/// The phase plot, the torques and the energy of one policy's limit-cycle step.
fn one_policy(
    w: &mut Writer,
    model: &Swm,
    p: &Policy,
    figs: [&str; 2],
    part: &str,
    what: &str,
) -> Result<(), String> {
    let (step, on_cycle) = data::cycle_step(model, p)?;
    let which = if on_cycle {
        "one limit-cycle step"
    } else {
        "step 1 from x0 (no limit cycle)"
    };
    let stem = |fig: &str, kind: &str| {
        format!(
            "{}{part}_{}_{kind}.svg",
            file_of(fig),
            what.split(',').next().unwrap_or("").replace(' ', "_")
        )
    };
    let f = |fig: &str| match fig.strip_suffix(')') {
        Some(ours) => format!("{ours}({part}))"),
        None => format!("{fig}({part})"),
    };
    let title = format!(
        "{}: {what}, torque field{} and {which}",
        f(figs[0]),
        if p.form() == PolicyForm::Pf {
            ", ψ contours"
        } else {
            ""
        }
    );
    let field = vec![field::field(p, &step)];
    w.chart(
        &stem(figs[0], "field"),
        &f(figs[0]),
        &chart(&title, "θ (rad)", field, true),
    )?;
    let title = format!("{}: {what}, control torques over {which}", f(figs[1]));
    let torques = vec![step_panels::torques(&step)];
    w.chart(
        &stem(figs[1], "torques"),
        &f(figs[1]),
        &chart(&title, T_AXIS, torques, false),
    )?;
    let title = format!("{}: {what}, energy over {which}", f(figs[1]));
    let energy = step_panels::energy(&step);
    w.chart(
        &stem(figs[1], "energy"),
        &f(figs[1]),
        &chart(&title, T_AXIS, energy, false),
    )
}
/// Ours: the σ² sweep, mean final noise-free return (listing reward) per σ²_start.
pub fn sweep(w: &mut Writer, s: &Settings) -> Result<(), String> {
    let data = TrainingData::generate().map_err(|e| e.to_string())?;
    let mut series = Vec::new();
    for case in [Case::SlopeModified, Case::MassModified] {
        let target = case.params().ok_or("case without model")?;
        let model = Swm::new(target).map_err(|e| e.to_string())?;
        for form in [PolicyForm::Unconstrained, PolicyForm::Pf] {
            let initial = fit_policy(&data, &target, form, &FitSettings::default())
                .map_err(|e| e.to_string())?
                .policy;
            let mut pts = Vec::new();
            for vs in crate::sweep::VARIANCES {
                let settings = PowerSettings {
                    iterations: s.iterations,
                    variance_start: vs,
                    variance_end: vs / 1e5,
                    ..PowerSettings::paper()
                };
                let trials = run_trials(
                    &model,
                    &initial,
                    &settings,
                    0,
                    s.sweep_trials,
                    &ProgressBar::hidden(),
                )?;
                let finals: Vec<f64> = trials
                    .iter()
                    .filter_map(|t| t.returns.last().copied())
                    .collect();
                pts.push((
                    vs.log10(),
                    finals.iter().sum::<f64>() / finals.len().max(1) as f64,
                ));
            }
            series.push(Series::new(
                format!("{} {}", case.as_str(), form.as_str()),
                Kind::Line,
                pts,
            ));
        }
    }
    let title = format!(
        "Ours: σ² sweep, mean final noise-free return over {} trials (listing reward)",
        s.sweep_trials
    );
    w.figure(
        "sigma_sweep.svg",
        "ours",
        &title,
        ["log10 σ²_start", "mean final return J (dimensionless)"],
        series,
    )
}
