//! The properties of the lesson claims ([`Property`]), checked on the core
//! and, where a claim is about the page, on the page's own logic ([`Lab`]).

use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::lessons::claims::Property;
use limit_cycle_lab::app::lessons::{progress, step_work};
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::{Action, LearnSettings, Resources};
use limit_cycle_lab::learn::reward::RewardWeights;
use limit_cycle_lab::model::kinematics;
use limit_cycle_lab::prelude::*;
use limit_cycle_lab::sim::{StepOutcome, apply_disturbance};
use limit_cycle_lab::synthesis::training::{BasinOutcome, ScanGrid};

use super::fixtures::*;

fn ensure(ok: bool, why: impl FnOnce() -> String) -> Res<()> {
    if ok { Ok(()) } else { Err(why()) }
}

/// The slopes of `[lo, hi]` in steps of `step`, rad.
fn grid([lo, hi, step]: [f64; 3]) -> impl Iterator<Item = f64> {
    let n = ((hi - lo) / step + 1e-9).floor() as usize;
    (0..=n).map(move |i| ((lo + i as f64 * step) * 1e4).round() / 1e4)
}

/// The largest |θ_k − θ_k+lag| over the last 64 heel strikes of `w`.
fn lag_spread(w: &Walk, lag: usize) -> f64 {
    let th: Vec<f64> = w.steps.iter().map(|s| s.next.theta).collect();
    let tail = &th[th.len().saturating_sub(64)..];
    tail.windows(lag + 1)
        .map(|p| (p[0] - p[lag]).abs())
        .fold(0.0, f64::max)
}

/// Whether `p` holds, or why not.
pub fn check(p: &Property) -> Res<()> {
    match *p {
        Property::Model(case, [slope, foot, hip, leg, g]) => {
            let q = case.params().ok_or("not a thesis case")?;
            let got = [q.slope, q.foot_mass, q.hip_mass, q.leg_length, q.gravity];
            ensure(got == [slope, foot, hip, leg, g], || {
                format!("{case:?} is {got:?}")
            })
        }
        Property::FootMassRatio(r) => {
            let (m, f) = (case_model(Case::MassModified), case_model(Case::Reference));
            let ratio = m.params().foot_mass / f.params().foot_mass;
            ensure((ratio - r).abs() < 1e-9, || format!("ratio {ratio}"))
        }
        Property::TopplesFromX0 {
            slopes,
            within,
            tight,
        } => grid(slopes).try_for_each(|g| topples_from_x0(g, within, tight)),
        Property::FallsFromX0 { slopes, within } => {
            grid(slopes).try_for_each(|g| falling_step(g, within, false).map(drop))
        }
        Property::SameStepsAsTight { slopes, within } => {
            grid(slopes).try_for_each(|g| same_steps_as_tight(g, within))
        }
        Property::FallsBackFromX0 { slopes, within } => {
            grid(slopes).try_for_each(|g| falls_back_from_x0(g, within))
        }
        Property::StartState(x) => {
            let x0 = State::THESIS_X0.to_array();
            let near = x0.iter().zip(x).all(|(a, b)| (a - b).abs() <= 5e-5);
            ensure(near, || format!("x0 is {x0:?}"))
        }
        Property::StepTimeLimit(t) => {
            let limit = thesis().max_step_time;
            ensure(limit == t, || format!("{limit} s"))
        }
        Property::LargestIntegratorStep(h) => {
            let largest = thesis().tolerances.max_step;
            ensure(largest == h, || format!("{largest} s"))
        }
        Property::WalksFromX0 { slope, steps } => walked_x0(slope, steps).map(drop),
        Property::WalksNearCycle { slope, strides } => {
            let w = walk_near_cycle(slope, strides)?;
            ensure(w.walked(), || {
                format!("γ = {slope}: falls after {} strides", w.steps.len())
            })
        }
        Property::FallsNearCycle { slope, strides } => {
            ensure(!walk_near_cycle(slope, strides)?.walked(), || {
                format!("γ = {slope}: walks {strides} strides")
            })
        }
        Property::SettlesWithPeriod {
            slope,
            period,
            strides,
        } => {
            let w = walk_near_cycle(slope, strides)?;
            ensure(w.walked(), || format!("γ = {slope}: falls"))?;
            let (p, half) = (lag_spread(&w, period), lag_spread(&w, (period / 2).max(1)));
            ensure(p < 1e-9 && (period == 1 || half > 1e-4), || {
                format!(
                    "γ = {slope}: lag {period}: {p:e}, lag {}: {half:e}",
                    period / 2
                )
            })
        }
        Property::NoShortPeriod { slope, strides } => {
            let w = walk_near_cycle(slope, strides)?;
            ensure(w.walked(), || format!("γ = {slope}: falls"))?;
            let spreads = [1, 2, 4, 8, 16, 32].map(|l| lag_spread(&w, l));
            ensure(spreads.iter().all(|s| *s > 1e-4), || {
                format!("γ = {slope}: {spreads:?}")
            })
        }
        Property::StableOn(slopes) => {
            for g in grid(slopes) {
                let fp = cycle(g, false).map_err(|e| format!("γ = {g}: {e}"))?;
                ensure(fp.stable(), || {
                    format!("γ = {g}: |λ|max {}", fp.spectral_radius)
                })?;
            }
            Ok(())
        }
        Property::PeriodDoubling { stable, unstable } => {
            let real_below = |fp: &FixedPoint, lo: f64, hi: f64| {
                fp.eigenvalues
                    .iter()
                    .any(|e| e.im == 0.0 && e.re > lo && e.re < hi)
            };
            let (a, b) = (cycle(stable, false)?, cycle(unstable, false)?);
            ensure(a.stable() && real_below(&a, -1.0, -0.98), || {
                format!("{stable}: {:?}", a.eigenvalues)
            })?;
            ensure(
                !b.stable() && real_below(&b, f64::NEG_INFINITY, -1.0),
                || format!("{unstable}: {:?}", b.eigenvalues),
            )
        }
        Property::RunsDown(n) => {
            let w = walked_x0(0.0, n)?;
            let shrink = w
                .steps
                .windows(2)
                .all(|s| s[1].next.theta < s[0].next.theta && s[1].impact_loss < s[0].impact_loss);
            ensure(shrink, || {
                "θ or the loss does not shrink at every step".to_owned()
            })
        }
        Property::StepTimes {
            slope,
            steps: [from, to],
            seconds: [lo, hi],
        } => {
            let w = walked_x0(slope, to)?;
            let out = w.steps[from..to]
                .iter()
                .find(|s| !(lo..=hi).contains(&s.step_time));
            ensure(out.is_none(), || {
                format!("a step of {:?} s", out.map(|s| s.step_time))
            })
        }
        Property::ThetaSweep {
            slope,
            steps,
            start,
            end,
        } => theta_sweep(slope, steps, start, end),
        Property::PushFactor { size, factor } => {
            let x = apply_disturbance(State::THESIS_X0, size);
            let f = x.theta_dot / State::THESIS_X0.theta_dot;
            ensure((f - factor).abs() < 1e-12, || format!("factor {f}"))
        }
        Property::PushedWalks { size, walks } => {
            let w = walk(
                &model(0.004),
                &Passive,
                WalkSpec::new(State::THESIS_X0, 10).pushed(Push::theta_dot(size)),
                &thesis(),
            )
            .map_err(|e| e.to_string())?;
            ensure(w.walked() == walks, || {
                format!("push {size}: walked {}", w.walked())
            })
        }
        Property::RecoversFromPush { size, from, to } => {
            let fp = cycle(0.004, false)?;
            let w = walk(
                &model(0.004),
                &Passive,
                WalkSpec::new(State::THESIS_X0, to).pushed(Push::theta_dot(size)),
                &thesis(),
            )
            .map_err(|e| e.to_string())?;
            ensure(w.walked(), || "falls".to_owned())?;
            let tol = progress::ON_CYCLE;
            let off = (from..=to).find(|k| {
                let x = w.steps[k - 1].next;
                (x.theta - fp.state.theta).abs() > tol[0]
                    || (x.theta_dot - fp.state.theta_dot).abs() > tol[1]
            });
            ensure(off.is_none(), || {
                format!("heel strike {off:?} is off the cycle")
            })
        }
        Property::OnCycleTolerance(t) => ensure(progress::ON_CYCLE == t, || {
            format!("{:?}", progress::ON_CYCLE)
        }),
        _ => check_more(p),
    }
}

/// The falling step from x0 at `slope` within `within` steps, sampled every 0.01 s.
fn falling_step(slope: f64, within: usize, tight: bool) -> Res<limit_cycle_lab::sim::Fall> {
    let base = if tight {
        super::fixtures::tight()
    } else {
        thesis()
    };
    let options = StepOptions {
        sample_dt: Some(0.01),
        ..base
    };
    let w = walk_x0_with(slope, within, &options)?;
    w.fall
        .ok_or_else(|| format!("γ = {slope}: walks {within} steps"))
}

/// Whether the swing foot is below ground level at `x`.
fn foot_below(m: &Swm, x: &State) -> bool {
    kinematics::positions(m.params(), x.theta, x.phi)[2].y < 0.0
}

fn topples_from_x0(slope: f64, within: usize, tight: bool) -> Res<()> {
    let m = model(slope);
    let fall = falling_step(slope, within, tight)?;
    let samples: Vec<State> = fall.trajectory.iter().flatten().map(|s| s.state).collect();
    let below = |x: &State| foot_below(&m, x);
    let dip = samples
        .iter()
        .position(|x| x.theta < 0.0 && below(x))
        .ok_or_else(|| format!("γ = {slope}: the swing foot stays above ground"))?;
    let at = samples[dip].theta;
    let back = samples[dip..].iter().position(|x| !below(x));
    let end = fall.state;
    ensure(at > -0.15 && back.is_none() && below(&end), || {
        format!("γ = {slope}: dips at θ = {at}, back above at sample {back:?}")
    })?;
    ensure(
        fall.reason.as_str() == "liftoff" && end.theta < -0.5 && end.theta_dot < 0.0,
        || format!("γ = {slope}: ends by {} at {end:?}", fall.reason.as_str()),
    )
}

/// Whether, from x0 at `slope`, the page's walker misses a heel strike in
/// its falling step: after the mid-stance dip the swing foot comes above
/// ground in front and goes back below, and at tight tolerances the walk
/// falls one step later.
/// From x0 on `slope`, the page's walk and the tight one take the same
/// number of steps (at most `within`) before they fall.
fn same_steps_as_tight(slope: f64, within: usize) -> Res<()> {
    let steps = |options: &StepOptions| -> Res<usize> {
        let w = walk_x0_with(slope, within, options)?;
        ensure(w.fall.is_some(), || {
            format!("γ = {slope}: walks {within} steps")
        })?;
        Ok(w.steps.len())
    };
    let (page, exact) = (steps(&thesis())?, steps(&super::fixtures::tight())?);
    ensure(page == exact, || {
        format!("γ = {slope}: {page} steps on the page, {exact} at tight tolerances")
    })
}

fn falls_back_from_x0(slope: f64, within: usize) -> Res<()> {
    let fall = falling_step(slope, within, false)?;
    let forward = fall
        .trajectory
        .iter()
        .flatten()
        .find(|s| s.state.theta <= 0.0);
    let end = fall.state;
    ensure(
        fall.reason.as_str() == "timeout" && forward.is_none() && end.theta_dot > 0.0,
        || {
            format!(
                "γ = {slope}: {} at {end:?}, over the foot at {forward:?}",
                fall.reason.as_str()
            )
        },
    )
}

fn theta_sweep(slope: f64, steps: usize, start: [f64; 2], end: [f64; 2]) -> Res<()> {
    let m = model(slope);
    let options = StepOptions {
        sample_dt: Some(0.01),
        ..thesis()
    };
    let mut x = State::THESIS_X0;
    for k in 0..steps {
        let StepOutcome::HeelStrike(hs) =
            step(&m, &Passive, x, &options).map_err(|e| e.to_string())?
        else {
            return Err(format!("falls in step {}", k + 1));
        };
        let hip = kinematics::positions(m.params(), x.theta, x.phi)[1];
        ensure(
            (start[0]..=start[1]).contains(&x.theta) && hip.x < 0.0,
            || format!("step {k} starts at θ = {}", x.theta),
        )?;
        ensure((end[0]..=end[1]).contains(&hs.end.theta), || {
            format!("step {k} ends at θ = {}", hs.end.theta)
        })?;
        let forward = hs
            .trajectory
            .iter()
            .flatten()
            .all(|s| s.state.theta_dot < 0.0);
        ensure(forward, || format!("dθ/dt ≥ 0 in step {k}"))?;
        x = hs.next;
    }
    Ok(())
}

fn check_more(p: &Property) -> Res<()> {
    match *p {
        Property::ThetaDoesNotFixNext { slope, strides } => theta_does_not_fix_next(slope, strides),
        Property::RateIsLambdaMax { slope, strides } => rate_is_lambda_max(slope, strides),
        Property::ComplexPair { slope, complex } => {
            let e = cycle(slope, false)?.eigenvalues;
            let is_pair = e.iter().filter(|c| c.im.abs() > 0.05).count() == 2;
            let all_real = e.iter().all(|c| c.im == 0.0);
            ensure(if complex { is_pair } else { all_real }, || {
                format!("γ = {slope}: {e:?}")
            })
        }
        Property::TimeScaleIsLegOverGravity => {
            let scale = limit_cycle_lab::app::lessons::convergence::TIME_SCALE_S;
            let off = [Case::Reference, Case::SlopeModified, Case::MassModified]
                .map(|c| c.params().expect("a case"))
                .into_iter()
                .find(|p| ((p.leg_length / p.gravity).sqrt() - scale).abs() > 1e-12);
            ensure(off.is_none(), || format!("{off:?}"))
        }
        Property::BasinKey {
            outcome,
            name,
            marker,
        } => {
            use limit_cycle_lab::app::palette::{Pattern, basin};
            let swatch = match outcome {
                BasinOutcome::Converged => basin::CONVERGED,
                BasinOutcome::Walked => basin::WALKED,
                BasinOutcome::Fell => basin::FELL,
            };
            ensure(
                swatch.name == name && swatch.pattern == Pattern::Marker(marker),
                || format!("{outcome:?}: {swatch:?}"),
            )
        }
        Property::ThetaErrorTurns { slope, strides, n } => {
            let fp = cycle(slope, false)?;
            let e: Vec<f64> = heel_strikes_x0(slope, strides)?
                .iter()
                .map(|x| x.theta - fp.state.theta)
                .collect();
            let turns = e.windows(2).filter(|w| w[0] * w[1] < 0.0).count();
            ensure(turns >= n, || format!("{turns} sign changes in {e:?}"))
        }
        Property::StabilityLessonRestarts => stability_lesson_restarts(),
        Property::ScanGrid {
            starts,
            theta,
            theta_dot,
            steps,
            tolerance,
        } => {
            let g = ScanGrid::default();
            let ok = g.len() == starts
                && g.theta == theta
                && g.theta_dot == theta_dot
                && g.steps == steps
                && g.tolerance == tolerance;
            ensure(ok, || format!("{g:?}"))
        }
        Property::ScanOnSlice => {
            let g = ScanGrid::default();
            let off = (0..g.len())
                .map(|i| g.initial_condition(i))
                .find(|x| x.phi != 2.0 * x.theta || x.phi_dot != 0.0);
            ensure(off.is_none(), || format!("{off:?}"))
        }
        Property::GreenCellsConvergeOnPage => green_cells_converge_on_the_page(),
        Property::TargetDependsOnVelocity { case, depends } => {
            target_depends_on_velocity(case, depends)
        }
        Property::BasisSize(n) => {
            let sizes = [Case::SlopeModified, Case::MassModified]
                .map(|c| fit(c, PolicyForm::Pf).policy.basis().len());
            ensure(sizes == [n, n], || format!("{sizes:?}"))
        }
        Property::PfStepBound(n) => pf_step_bound(n),
        Property::PfZeroFarAway => {
            let p = fit(Case::SlopeModified, PolicyForm::Pf).policy;
            let q = [1.0, 2.0];
            ensure(
                p.potential(q).is_none() && p.torque(q) == [0.0, 0.0],
                || format!("ψ {:?}", p.potential(q)),
            )
        }
        Property::StepWorkResolution(n) => ensure(step_work::RESOLUTION == n, || {
            format!("{}", step_work::RESOLUTION)
        }),
        Property::PowerDefaults {
            batch,
            elite,
            horizon,
            variance,
            variance_end,
        } => {
            let s = LearnSettings::default().power;
            let ok = s == PowerSettings::teaching()
                && s.batch == batch
                && s.elite == elite
                && s.episode.horizon == horizon
                && s.variance_start == variance
                && s.variance_end == variance_end;
            ensure(ok, || format!("{s:?}"))
        }
        Property::RewardPaysPerStep(r) => {
            let w = LearnSettings::default().power.episode.reward;
            let ok = w == RewardWeights::LISTING
                && w.step == r
                && w.change > 0.0
                && w.time > 0.0
                && w.torque_ankle > 0.0
                && w.torque_hip > 0.0;
            ensure(ok, || format!("{w:?}"))
        }
        Property::PageSeed(seed) => ensure(LearnSettings::default().seed == seed, || {
            format!("{}", LearnSettings::default().seed)
        }),
        Property::LearningReproducible => {
            let a = learn(PolicyForm::Pf, 1e-8, 1);
            let mut settings = LearnSettings::default();
            settings.set_variance(1e-8);
            let fit = fit(Case::MassModified, PolicyForm::Pf).policy;
            let mut again = Power::new(case_model(Case::MassModified), fit, settings.power, 1)
                .map_err(|e| e.to_string())?;
            for _ in 0..3 {
                again.next_iter().ok_or("no iteration")?;
            }
            let other = learn(PolicyForm::Pf, 1e-8, 2);
            ensure(
                again.returns() == a.returns.as_slice() && other.returns[1] != a.returns[1],
                || "seeds".to_owned(),
            )
        }
        Property::EpisodesStartFromX0 => {
            let s = LearnSettings::default().power.episode.start;
            ensure(s == State::THESIS_X0, || format!("{s:?}"))
        }
        _ => Err(format!("{p:?} has no check")),
    }
}

/// The return map's points (θ_k − θ*, θ_k+1 − θ*) over `strides` strides
/// from x0: two with θ_k on one side of θ* and θ_k+1 on opposite sides.
fn theta_does_not_fix_next(slope: f64, strides: usize) -> Res<()> {
    let fp = cycle(slope, false)?;
    let e: Vec<f64> = heel_strikes_x0(slope, strides)?
        .iter()
        .map(|x| x.theta - fp.state.theta)
        .collect();
    let points: Vec<[f64; 2]> = e
        .windows(2)
        .map(|w| [w[0], w[1]])
        .filter(|p| p[0].abs() < 2e-4 && p[0] != 0.0)
        .collect();
    let split = points.iter().any(|a| {
        points
            .iter()
            .any(|b| a[0] * b[0] > 0.0 && a[1] * b[1] < 0.0)
    });
    ensure(split, || {
        format!("the points {points:?} fit one monotone curve")
    })
}

/// The average rate of the convergence distance against |λ|max, and its per-step ratios.
fn rate_is_lambda_max(slope: f64, strides: usize) -> Res<()> {
    use limit_cycle_lab::app::lessons::convergence::distance;
    let fp = cycle(slope, true)?;
    let d: Vec<f64> = heel_strikes_x0_at(slope, strides, true)?
        .iter()
        .map(|x| distance(*x, fp.state))
        .collect();
    let rate = (d[strides] / d[0]).powf(1.0 / strides as f64);
    let ratios: Vec<f64> = d.windows(2).map(|p| p[1] / p[0]).collect();
    let late = &ratios[ratios.len() / 2..];
    let swings = late.iter().any(|r| *r > 1.0) && late.iter().any(|r| *r < 0.5);
    ensure((rate - fp.spectral_radius).abs() < 0.01 && swings, || {
        format!(
            "rate {rate} against {}; late ratios {late:?}",
            fp.spectral_radius
        )
    })
}

/// The inverse-dynamics torque at a training sample's q for two velocities
/// consistent with the reference model's motion there.
fn target_depends_on_velocity(case: Case, depends: bool) -> Res<()> {
    use limit_cycle_lab::model::dynamics;
    use limit_cycle_lab::synthesis::training::{Sample, inverse_dynamics_torques};
    let reference = case_model(Case::Reference);
    let s = training().samples[training().samples.len() / 2];
    let qd = [1.2 * s.qd[0], 1.2 * s.qd[1]];
    let x = [s.q[0], s.q[1], qd[0], qd[1]];
    let qdd = dynamics::stance_terms(&reference, x).accelerations([0.0, 0.0]);
    let other = Sample { qd, qdd, ..s };
    let tau = inverse_dynamics_torques(&case_model(case), &[s, other]);
    let gap = (tau[0][0] - tau[1][0])
        .abs()
        .max((tau[0][1] - tau[1][1]).abs());
    let ok = if depends { gap > 1e-6 } else { gap < 1e-12 };
    ensure(ok, || {
        format!("{case:?}: the torques differ by {gap:e} N·m")
    })
}

fn pf_step_bound(n: usize) -> Res<()> {
    use limit_cycle_lab::control::pf_budget::pf_budget;
    let p = fit(Case::SlopeModified, PolicyForm::Pf).policy;
    let x0 = [State::THESIS_X0.theta, State::THESIS_X0.phi];
    let (_, start) = pf_budget(&p, x0, step_work::RESOLUTION).ok_or("no budget")?;
    let min = p.potential(x0).ok_or("no ψ")? - start;
    let sampled = StepOptions {
        sample_dt: Some(0.01),
        ..thesis()
    };
    let w = walk(
        &case_model(Case::SlopeModified),
        &p,
        WalkSpec::new(State::THESIS_X0, n),
        &sampled,
    )
    .map_err(|e| e.to_string())?;
    let outside = w
        .steps
        .iter()
        .flat_map(|s| s.trajectory.iter().flatten())
        .find(|x| p.potential([x.state.theta, x.state.phi]).is_none());
    ensure(w.walked() && outside.is_none(), || {
        format!("a sample outside the supports: {outside:?}")
    })?;
    for (k, s) in w.steps.iter().enumerate() {
        let bound = p.potential([s.start.theta, s.start.phi]).ok_or("no ψ")? - min;
        let rise = s.energy_max - s.energy_start;
        ensure(s.work <= bound && rise <= bound, || {
            format!("step {k}: work {} rise {rise} bound {bound}", s.work)
        })?;
    }
    Ok(())
}

fn lab(query: &str) -> Lab {
    let (res, error) = Resources::new(|| 0.0);
    let mut lab = Lab::new(res, error);
    startup::start(&mut lab, None, query);
    lab
}

fn stride(lab: &mut Lab) {
    lab.apply(Action::OneStride);
    lab.frame(1.0 / 60.0);
}

fn stability_lesson_restarts() -> Res<()> {
    let mut lab = lab("?lesson=2");
    lab.apply(Action::SetModel {
        slope: Some(0.012),
        foot_mass: None,
    });
    lab.apply(Action::ResetWalker);
    (0..20).for_each(|_| stride(&mut lab));
    let fp = cycle(0.012, false)?;
    let start = lab.state.walker.start();
    ensure(
        !lab.state.walker.is_fallen() && (start.theta - fp.state.theta).abs() < 1e-9,
        || format!("restarted from {start:?}"),
    )
}

fn green_cells_converge_on_the_page() -> Res<()> {
    let mut lab = lab("?lesson=3");
    for _ in 0..400 {
        if lab.res.training.is_some() {
            break;
        }
        lab.frame(1.0 / 60.0);
    }
    let points = lab.res.training.as_ref().ok_or("no scan")?.points.clone();
    let fp = cycle(0.004, false)?;
    let tol = scan_tolerance();
    for p in points
        .iter()
        .filter(|p| p.outcome == BasinOutcome::Converged)
    {
        // A click off the cell's centre, within the cell.
        let click = State::on_section(p.theta + 0.002, p.theta_dot - 0.002, 0.0);
        lab.apply(Action::StartFromBasin(click));
        let cell = State::on_section(p.theta, p.theta_dot, 0.0);
        ensure(lab.state.walker.start() == cell, || {
            format!("started from {:?}", lab.state.walker.start())
        })?;
        (0..10).for_each(|_| stride(&mut lab));
        let last = *lab.state.walker.heel_strikes().last().ok_or("no strides")?;
        let near = (last.theta - fp.state.theta).abs() <= tol[0]
            && (last.theta_dot - fp.state.theta_dot).abs() <= tol[1];
        ensure(!lab.state.walker.is_fallen() && near, || {
            format!("cell {p:?} ends at {last:?}")
        })?;
    }
    Ok(())
}
