//! The numbers of the lesson claims ([`Quantity`]), measured on the core.

use limit_cycle_lab::app::lessons::claims::{Part, Quantity};
use limit_cycle_lab::app::lessons::convergence;
use limit_cycle_lab::app::state::LearnSettings;
use limit_cycle_lab::control::VirtualGravity;
use limit_cycle_lab::control::pf_budget::pf_budget;
use limit_cycle_lab::learn::episode::rollout;
use limit_cycle_lab::model::{energy, kinematics};
use limit_cycle_lab::prelude::*;
use limit_cycle_lab::sim::{HeelStrike, StepOutcome, apply_disturbance};
use limit_cycle_lab::synthesis::training::{BasinOutcome, inverse_dynamics_torques};

use super::fixtures::*;

/// The value of `q`, or why it cannot be measured.
pub fn measure(q: &Quantity) -> Res<f64> {
    match *q {
        Quantity::CycleImpactLoss(slope) => Ok(cycle(slope, false)?.impact_loss),
        Quantity::CycleDrop(slope) => cycle_drop(slope),
        Quantity::CycleEnergyImbalance(slope) => {
            let p = *model(slope).params();
            let mgh = p.total_mass() * p.gravity * cycle_drop(slope)?;
            Ok((mgh - cycle(slope, false)?.impact_loss).abs())
        }
        Quantity::CycleStartEnergyChange(slope) => {
            let fp = cycle(slope, false)?;
            let w = walk(
                &model(slope),
                &Passive,
                WalkSpec::new(fp.state, 6),
                &thesis(),
            )
            .map_err(|e| e.to_string())?;
            let e: Vec<f64> = w.steps.iter().map(|s| s.energy_start).collect();
            Ok(e.windows(2)
                .map(|p| (p[1] - p[0]).abs())
                .fold(0.0, f64::max))
        }
        Quantity::EnergyAtX0(slope) => {
            Ok(energy::total(&model(slope), State::THESIS_X0.to_array()))
        }
        Quantity::KineticAtX0(slope) => {
            Ok(energy::kinetic(&model(slope), State::THESIS_X0.to_array()))
        }
        Quantity::NormalForceZeroTheta(slope) => Ok(normal_force_zero(slope)?.theta),
        Quantity::CentripetalOverGravity(slope) => {
            let x = normal_force_zero(slope)?;
            let p = model(slope).params().to_owned();
            Ok(p.leg_length * x.theta_dot * x.theta_dot / (p.gravity * x.theta.cos()))
        }
        Quantity::RecordedFallTheta(slope) => {
            let w = walk_x0(slope, 20)?;
            Ok(w.fall.ok_or("does not fall")?.state.theta)
        }
        Quantity::RiseToHeelStrike(slope) => rise_to_heel_strike(slope),
        Quantity::FirstStartEnergyChange(slope) => {
            let w = walked_x0(slope, 2)?;
            Ok((w.steps[1].energy_start - w.steps[0].energy_start).abs())
        }
        Quantity::StanceEnergyDrift { slope, steps } => {
            let w = walked_x0(slope, steps)?;
            let drift = |s: &HeelStrike| s.energy_max - s.energy_min;
            Ok(w.steps.iter().map(drift).fold(0.0, f64::max))
        }
        Quantity::ThetaAfter {
            slope,
            steps,
            tight,
        } => Ok(heel_strikes_x0_at(slope, steps, tight)?[steps].theta),
        Quantity::ImpactLossOfStep { slope, step } => {
            Ok(walked_x0(slope, step)?.steps[step - 1].impact_loss)
        }
        Quantity::FixedPointTheta(slope) => Ok(cycle(slope, false)?.state.theta),
        Quantity::Eigenvalue {
            slope,
            index,
            part,
            tight,
        } => eigenvalue(slope, index, part, tight),
        Quantity::ThetaError { slope, k, tight } => {
            let fp = cycle(slope, tight)?;
            Ok((heel_strikes_x0_at(slope, k, tight)?[k].theta - fp.state.theta).abs())
        }
        Quantity::MeanErrorFactor { slope, strides } => {
            let xs = heel_strikes_x0(slope, strides)?;
            let points = convergence::convergence_points(&xs, 0, cycle(slope, false)?.state);
            convergence::mean_factor(&points).ok_or_else(|| "too few strides".to_owned())
        }
        Quantity::DistanceGrowth { slope, k } => {
            let d = distances_x0(slope, k + 1, false)?;
            Ok(d[k + 1] / d[k])
        }
        Quantity::GrowingStrides { slope, strides } => {
            let d = distances_x0(slope, strides, false)?;
            Ok(d.windows(2).filter(|p| p[1] > p[0]).count() as f64)
        }
        Quantity::ConvergenceTimeScale => Ok(convergence::TIME_SCALE_S),
        Quantity::AverageErrorRate { slope, strides } => {
            let d = distances_x0(slope, strides, true)?;
            Ok((d[strides] / d[0]).powf(1.0 / strides as f64))
        }
        Quantity::PushBoundary {
            negative,
            from_cycle,
        } => {
            let start = if from_cycle {
                cycle(0.004, false)?.state
            } else {
                State::THESIS_X0
            };
            let r = robustness(&model(0.004), &Passive, start, 10, &thesis())
                .map_err(|e| e.to_string())?;
            Ok(if negative {
                r.negative_boundary
            } else {
                r.positive_boundary
            })
        }
        Quantity::PushEnergy(size) => {
            let m = model(0.004);
            let x0 = State::THESIS_X0;
            let pushed = apply_disturbance(x0, size);
            Ok(energy::kinetic(&m, pushed.to_array()) - energy::kinetic(&m, x0.to_array()))
        }
        Quantity::BasinCount(outcome) => Ok(training()
            .points
            .iter()
            .filter(|p| p.outcome == outcome)
            .count() as f64),
        Quantity::YellowConvergedAfter(steps) => yellow_converged(steps),
        Quantity::X0PhiDot => Ok(State::THESIS_X0.phi_dot),
        _ => measure_control(q),
    }
}

/// The convergence plot's distances |x_k − x*| from x0 at `slope` over `strides` strides.
fn distances_x0(slope: f64, strides: usize, tight_tol: bool) -> Res<Vec<f64>> {
    let fp = cycle(slope, tight_tol)?;
    let xs = heel_strikes_x0_at(slope, strides, tight_tol)?;
    Ok(xs
        .iter()
        .map(|x| convergence::distance(*x, fp.state))
        .collect())
}

/// From x0 at `slope` (tight tolerances, samples every 1 ms), in the last
/// step before the fall: the heel strike's time less that of the last
/// sample where the swing foot has come above ground in front (θ < 0), s.
fn rise_to_heel_strike(slope: f64) -> Res<f64> {
    let m = model(slope);
    let options = StepOptions {
        sample_dt: Some(1e-3),
        ..tight()
    };
    let w = walk_x0_with(slope, 20, &options)?;
    let last = w.steps.last().ok_or("no heel strike")?;
    let below = |x: &State| kinematics::positions(m.params(), x.theta, x.phi)[2].y < 0.0;
    let samples = last.trajectory.as_deref().ok_or("no samples")?;
    let rise = samples
        .windows(2)
        .rev()
        .find(|p| p[1].state.theta < 0.0 && below(&p[0].state) && !below(&p[1].state))
        .ok_or("the swing foot never comes above ground in front")?;
    Ok(last.step_time - rise[1].t)
}

/// From x0 at `slope`, in the step that falls: the first state sampled
/// (every 0.5 ms) where the stance foot's normal force is ≤ 0.
fn normal_force_zero(slope: f64) -> Res<State> {
    use limit_cycle_lab::model::dynamics;
    let m = model(slope);
    let options = StepOptions {
        sample_dt: Some(5e-4),
        ..thesis()
    };
    let w = walk(&m, &Passive, WalkSpec::new(State::THESIS_X0, 20), &options)
        .map_err(|e| e.to_string())?;
    let fall = w.fall.ok_or("does not fall")?;
    let normal = |x: State| {
        let terms = dynamics::stance_terms(&m, x.to_array());
        let qdd = terms.accelerations([0.0, 0.0]);
        terms.contact_force(&m, x.to_array(), qdd).y
    };
    fall.trajectory
        .iter()
        .flatten()
        .map(|s| s.state)
        .find(|x| normal(*x) <= 0.0)
        .ok_or_else(|| "the normal force stays positive".to_owned())
}

/// How much lower each new stance foot is on the cycle: step length × sin γ, m.
fn cycle_drop(slope: f64) -> Res<f64> {
    let m = model(slope);
    let fp = cycle(slope, false)?;
    let StepOutcome::HeelStrike(hs) =
        step(&m, &Passive, fp.state, &thesis()).map_err(|e| e.to_string())?
    else {
        return Err("the cycle's step falls".to_owned());
    };
    let swing = kinematics::positions(m.params(), hs.end.theta, hs.end.phi)[2];
    if swing.y.abs() > 1e-9 {
        return Err(format!(
            "the swing foot is {} m off the ground at heel strike",
            swing.y
        ));
    }
    Ok(swing.x * slope.sin())
}

/// An eigenvalue, sorted by size (largest first; of a pair, Im > 0 first).
fn eigenvalue(slope: f64, index: usize, part: Part, tight: bool) -> Res<f64> {
    let fp = cycle(slope, tight)?;
    let mut eig = fp.eigenvalues.to_vec();
    eig.sort_by(|a, b| {
        let size = |c: &Complex| c.re.hypot(c.im);
        size(b).total_cmp(&size(a)).then(b.im.total_cmp(&a.im))
    });
    let e = eig.get(index).ok_or("no such eigenvalue")?;
    Ok(match part {
        Part::Re => e.re,
        Part::Im => e.im,
        Part::Abs => e.re.hypot(e.im),
    })
}

type Complex = limit_cycle_lab::linalg::Complex;

/// Yellow starts within the scan's tolerance of the cycle after `steps` steps.
fn yellow_converged(steps: usize) -> Res<f64> {
    let fp = cycle(0.004, false)?;
    let tol = scan_tolerance();
    let mut n = 0;
    for p in training()
        .points
        .iter()
        .filter(|p| p.outcome == BasinOutcome::Walked)
    {
        let start = State::on_section(p.theta, p.theta_dot, 0.0);
        let w = walk(
            &model(0.004),
            &Passive,
            WalkSpec::new(start, steps),
            &thesis(),
        )
        .map_err(|e| e.to_string())?;
        if let (true, Some(x)) = (w.walked(), w.final_state())
            && (x.theta - fp.state.theta).abs() <= tol[0]
            && (x.theta_dot - fp.state.theta_dot).abs() <= tol[1]
        {
            n += 1;
        }
    }
    Ok(n as f64)
}

/// The least and largest |τ| at `joint` of the inverse-dynamics torques of
/// the training samples on `model`, N·m.
fn target_torque_range(model: &Swm, joint: usize) -> Res<[f64; 2]> {
    let tau = inverse_dynamics_torques(model, &training().samples);
    let sizes = tau.iter().map(|t| t[joint].abs());
    let range = sizes.fold([f64::INFINITY, 0.0], |[lo, hi], x| [lo.min(x), hi.max(x)]);
    Ok(range)
}

/// The quantities of lessons 5 to 7.
fn measure_control(q: &Quantity) -> Res<f64> {
    let flat = case_model(Case::SlopeModified);
    let pf = || fit(Case::SlopeModified, PolicyForm::Pf).policy;
    let x0q = [State::THESIS_X0.theta, State::THESIS_X0.phi];
    match *q {
        Quantity::FitRms { case, form, joint } => Ok(fit(case, form).rms_error[joint]),
        Quantity::CentreOfPressureOffset => centre_of_pressure_offset(&flat),
        Quantity::TargetTorqueMax { joint } => target_torque_range(&flat, joint).map(|r| r[1]),
        Quantity::TargetTorqueMin { joint } => target_torque_range(&flat, joint).map(|r| r[0]),
        Quantity::WeightTorque { hip } => {
            let p = flat.params();
            let mass = if hip { p.foot_mass } else { p.hip_mass };
            Ok(mass * p.gravity * p.leg_length)
        }
        Quantity::FitRmsOverTargetMax { joint } => {
            let rms = fit(Case::SlopeModified, PolicyForm::Pf).rms_error[joint];
            Ok(rms / target_torque_range(&flat, joint)?[1])
        }
        Quantity::VirtualGravityMismatch => {
            let vg = VirtualGravity::new(&flat, 0.004).map_err(|e| e.to_string())?;
            let tau = inverse_dynamics_torques(&flat, &training().samples);
            let gap = |(s, t): (&limit_cycle_lab::synthesis::training::Sample, &[f64; 2])| {
                let v = vg.torque(s.q);
                (v[0] - t[0]).abs().max((v[1] - t[1]).abs())
            };
            Ok(training()
                .samples
                .iter()
                .zip(&tau)
                .map(gap)
                .fold(0.0, f64::max))
        }
        Quantity::PfWork(n) => Ok(pf_walk(n)?.steps.iter().map(|s| s.work).sum()),
        Quantity::PfBudget => Ok(pf_budget(&pf(), x0q, 40).ok_or("no budget")?.0),
        Quantity::PfStartBound => Ok(pf_budget(&pf(), x0q, 40).ok_or("no budget")?.1),
        Quantity::PfStepWorkMinusLoss(n) => {
            let gap = |s: &HeelStrike| (s.work - s.impact_loss).abs();
            Ok(pf_walk(n)?.steps.iter().map(gap).fold(0.0, f64::max))
        }
        Quantity::PfWalkWorkMinusLoss(n) => {
            let w = pf_walk(n)?;
            let (work, loss) =
                (w.steps.iter()).fold((0.0, 0.0), |(a, b), s| (a + s.work, b + s.impact_loss));
            Ok((work - loss).abs())
        }
        Quantity::PfWorkOverBudget(n) => {
            Ok(measure(&Quantity::PfWork(n))? / measure(&Quantity::PfBudget)?)
        }
        Quantity::PfWorkMinusPotentialDrop(n) => {
            let policy = pf();
            let psi = |s: State| policy.potential([s.theta, s.phi]).unwrap_or(f64::NAN);
            let gap = |s: &HeelStrike| (s.work - (psi(s.start) - psi(s.end))).abs();
            Ok(pf_walk(n)?.steps.iter().map(gap).fold(0.0, f64::max))
        }
        Quantity::PfCycleWork => Ok(pf_cycle()?.0),
        Quantity::PfCycleWorkMinusLoss => {
            let (work, loss) = pf_cycle()?;
            Ok((work - loss).abs())
        }
        Quantity::PfThetaSpread { from, to } => {
            let w = pf_walk(to)?;
            let th = w.steps[from..to].iter().map(|s| s.start.theta);
            let (lo, hi) = th.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| {
                (a.min(t), b.max(t))
            });
            Ok(hi - lo)
        }
        Quantity::ReferenceFitTorqueMax(form) => {
            let p = fit(Case::Reference, form).policy;
            let size = |s: &limit_cycle_lab::synthesis::training::Sample| {
                let t = p.torque(s.q);
                t[0].abs().max(t[1].abs())
            };
            Ok(training().samples.iter().map(size).fold(0.0, f64::max))
        }
        Quantity::FormsEnergyMaxDifference => {
            let emax = |form| -> Res<f64> {
                let p = fit(Case::SlopeModified, form).policy;
                let w = walk(&flat, &p, WalkSpec::new(State::THESIS_X0, 1), &thesis())
                    .map_err(|e| e.to_string())?;
                w.steps
                    .first()
                    .map(|s| s.energy_max)
                    .ok_or_else(|| "falls".to_owned())
            };
            Ok((emax(PolicyForm::Pf)? - emax(PolicyForm::Unconstrained)?).abs())
        }
        Quantity::LearnReturn {
            form,
            variance,
            iteration,
        } => Ok(learn(form, variance, 1).returns[iteration]),
        Quantity::LearnReturnMove {
            form,
            variance,
            iteration,
        } => {
            let r = learn(form, variance, 1).returns;
            Ok((r[iteration] - r[iteration - 1]).abs())
        }
        Quantity::FitReturn { form, foot_mass } => {
            let params = SwmParams::with_slope_and_foot_mass(0.0, foot_mass);
            let policy = fit_for(params, form).policy;
            let settings = LearnSettings::default().power.episode;
            let m = Swm::new(params).map_err(|e| e.to_string())?;
            let e = rollout(&m, &policy, &settings);
            if e.fell {
                return Err(format!("m_f = {foot_mass}: the fitted walker falls"));
            }
            Ok(e.ret)
        }
        Quantity::LearnZeroTrials {
            form,
            variance,
            iteration,
        } => Ok(learn(form, variance, 1).zeros[iteration] as f64),
        _ => Err(format!("{q:?} has no measurement")),
    }
}

/// The largest |τ_ankle| / N over the training samples, slope-modified
/// inverse dynamics (N: the normal force of the samples' motion), m.
fn centre_of_pressure_offset(flat: &Swm) -> Res<f64> {
    use limit_cycle_lab::model::dynamics;
    let samples = &training().samples;
    let tau = inverse_dynamics_torques(flat, samples);
    let mut worst: f64 = 0.0;
    for (s, t) in samples.iter().zip(&tau) {
        let x = [s.q[0], s.q[1], s.qd[0], s.qd[1]];
        let n = dynamics::stance_terms(flat, x)
            .contact_force(flat, x, s.qdd)
            .y;
        if n <= 0.0 {
            return Err(format!("a sample with normal force {n} N"));
        }
        worst = worst.max(t[0].abs() / n);
    }
    Ok(worst)
}

/// The slope-modified PF's cycle at tight tolerances: (work, impact loss) of its step.
fn pf_cycle() -> Res<(f64, f64)> {
    let flat = case_model(Case::SlopeModified);
    let policy = fit(Case::SlopeModified, PolicyForm::Pf).policy;
    let fp =
        find_fixed_point(&flat, &policy, State::THESIS_X0, &tight()).map_err(|e| e.to_string())?;
    match step(&flat, &policy, fp.state, &tight()).map_err(|e| e.to_string())? {
        StepOutcome::HeelStrike(hs) => Ok((hs.work, hs.impact_loss)),
        StepOutcome::Fall(f) => Err(format!("the PF cycle's step falls ({})", f.reason.as_str())),
    }
}
