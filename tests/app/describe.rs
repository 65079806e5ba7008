//! Each plot's text alternative and CSV table (issue 29), from a lab driven
//! to typical states: the passive walker settled on its limit cycle (and
//! still approaching it), fallen, learning, and under a potential field with
//! its PF budget. Each sentence is checked against the data it claims, and
//! each table against the numbers it was made from.

use limit_cycle_lab::app::describe::{self, tables};
use limit_cycle_lab::app::jobs::{Bifurcation, PfBudget};
use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::lessons::Plot;
use limit_cycle_lab::app::lessons::convergence::distance;
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::{Action, Effect, Resources};
use limit_cycle_lab::model::{Case, State};
use limit_cycle_lab::synthesis::training::{BasinOutcome, BasinPoint};

// The page's clock moves at every look, so a frame's work budget runs out
// (a clock that stands still would let one frame run a whole learning run).
use super::page::{clock, still};

/// The lab with the passive walker on `case`, showing `plots`.
fn lab(case: Case, plots: &[Plot]) -> Lab {
    lab_timed(case, plots, clock)
}

/// [`lab`] on `clock`.
fn lab_timed(case: Case, plots: &[Plot], clock: fn() -> f64) -> Lab {
    let (res, error) = Resources::new(clock);
    let mut lab = Lab::new(res, error);
    startup::start(&mut lab, None, "?mode=lab");
    lab.apply_all([
        Action::Preset(case),
        Action::Passive,
        Action::ResetWalker,
        Action::PlotsShown(plots.to_vec()),
    ]);
    lab
}

/// `n` strides, each followed by a frame (the cycle and attractor jobs run in frames).
fn strides(lab: &mut Lab, n: usize) {
    for _ in 0..n {
        lab.apply(Action::OneStride);
        lab.frame(1.0 / 60.0);
    }
}

/// Frames until `done` (at most `n`).
fn frames_until(lab: &mut Lab, n: usize, done: impl Fn(&Lab) -> bool) {
    for _ in 0..n {
        if done(lab) {
            return;
        }
        lab.frame(1.0 / 60.0);
    }
    assert!(done(lab), "not within {n} frames");
}

fn says(lab: &Lab, plot: Plot) -> String {
    describe::describe(plot, &lab.state, &lab.res, &lab.lessons)
}

#[test]
fn the_passive_walker_s_orbit_closes_into_its_limit_cycle() {
    let plots = [Plot::Portrait, Plot::ReturnMap, Plot::Eigenvalues];
    let mut lab = lab(Case::Reference, &plots);
    strides(&mut lab, 2);
    frames_until(&mut lab, 2000, |l| {
        l.state.cycle.is_current() && !l.state.cycle.is_working()
    });
    let fixed = lab.state.cycle.last().expect("a cycle").fixed_point.state;
    let near = |l: &Lab| {
        distance(
            *l.state.walker.heel_strikes().last().expect("strides"),
            fixed,
        )
    };
    // Sixty strides settle it (|λ|max ≈ 0.6: 0.6⁶⁰ ≈ 10⁻¹³).
    strides(&mut lab, 60);
    assert!(near(&lab) < 1e-6, "{}", near(&lab));
    let late = says(&lab, Plot::Portrait);
    assert!(
        late.starts_with("Phase portrait (θ, dθ/dt): the orbit is on the limit cycle"),
        "{late}"
    );
    let shown = (lab.state.walker.history())
        .filter(|r| r.end.is_some() && r.next.is_some())
        .count();
    assert!(
        late.ends_with(&format!("; {shown} heel strikes shown.")),
        "{late}"
    );
    // A push sends it off the cycle: on its way back, it is approaching.
    lab.apply(Action::Push);
    strides(&mut lab, 1);
    // Off the cycle by more than the "closed" tolerance on θ (the distance
    // is in rad, its rates scaled by √(L/g)).
    assert!(near(&lab) > 1e-3, "{}", near(&lab));
    let early = says(&lab, Plot::Portrait);
    assert!(early.contains("approaching the limit cycle"), "{early}");
    let map = says(&lab, Plot::ReturnMap);
    let theta = format!("θ* = {:.4} rad", fixed.theta);
    assert!(map.contains(&theta) && map.contains(": stable"), "{map}");
    let eig = says(&lab, Plot::Eigenvalues);
    assert!(
        eig.contains("all inside the unit circle: the cycle is stable"),
        "{eig}"
    );
    // The swing leg's portrait says so too.
    lab.apply(Action::SetPortraitSwing(true));
    assert!(
        says(&lab, Plot::Portrait)
            .starts_with("Phase portrait (φ, dφ/dt): the orbit is approaching")
    );
}

#[test]
fn a_fall_is_said_in_words() {
    let mut lab = lab(Case::Reference, &[Plot::Portrait]);
    lab.apply(Action::SetModel {
        slope: Some(0.012),
        foot_mass: None,
    });
    lab.apply(Action::ResetWalker);
    for _ in 0..60 {
        if lab.state.walker.is_fallen() {
            break;
        }
        strides(&mut lab, 1);
        lab.frame(5.0);
    }
    let reason = lab
        .state
        .walker
        .fallen()
        .expect("from x0 it falls at 0.012 rad");
    let text = says(&lab, Plot::Portrait);
    let words = limit_cycle_lab::app::walker::fall_words(reason);
    assert!(text.contains(&format!("the walker {words}")), "{text}");
}

#[test]
fn the_passive_walker_has_no_torques_and_no_field() {
    let mut lab = lab(Case::Reference, &[Plot::Torque, Plot::Energy, Plot::Field]);
    strides(&mut lab, 1);
    assert_eq!(
        says(&lab, Plot::Torque),
        "Torques over the current stride: both zero, the walker is passive."
    );
    let field = says(&lab, Plot::Field);
    assert!(field.ends_with("no policy, so no torque field."), "{field}");
    let energy = says(&lab, Plot::Energy);
    assert!(!energy.contains("budget"), "no PF, no budget: {energy}");
    // E₀ as the energy plot's footer shows it.
    let p = &lab.state.walker.stride().expect("a stride").samples[0];
    let e0 = format!("E₀ = {:.4} J", p.potential + p.kinetic);
    assert!(energy.contains(&e0), "{energy}");
}

#[test]
fn the_potential_field_s_budget_and_torques_are_said() {
    let mut lab = lab_timed(Case::SlopeModified, &[Plot::Energy, Plot::Field], still);
    lab.apply(Action::Fit);
    frames_until(&mut lab, 4000, |l| l.state.policy.fit.is_none());
    strides(&mut lab, 1);
    frames_until(&mut lab, 4000, |l| {
        let s = &l.state;
        matches!(s.overlay.budget(s.walker.policy()), PfBudget::Done(_))
    });
    let PfBudget::Done(b) = lab.state.overlay.budget(lab.state.walker.policy()) else {
        unreachable!("checked above")
    };
    let energy = says(&lab, Plot::Energy);
    assert!(
        energy.ends_with(&format!("max ψ − min ψ is {b:.4} J.")),
        "{energy}"
    );
    let work = lab.state.walker.stride().expect("a stride").work;
    assert!(
        energy.contains(&format!("did {work:.4} J of work")),
        "{energy}"
    );
    let torques = says(&lab, Plot::Torque);
    assert!(
        torques.contains("ankle τ_θ from") && torques.contains("N·m."),
        "{torques}"
    );
    let field = says(&lab, Plot::Field);
    assert!(
        field.contains("the pf policy's torque arrows τ(q)"),
        "{field}"
    );
    // While ψ is scanned the sentence says how far.
    let sim = &lab.state.walker;
    let scanning = describe::energy(sim, PfBudget::Scanning(0.5));
    assert!(
        scanning.ends_with("is being computed (50 %)."),
        "{scanning}"
    );
    // An earlier policy's budget is said to be that, not the current one's.
    let earlier = describe::energy(sim, PfBudget::Earlier(0.02261));
    assert!(
        earlier.ends_with(
            "max ψ − min ψ of the current policy is not known yet; an earlier policy's was 0.0226 J."
        ),
        "{earlier}"
    );
}

#[test]
fn learning_is_said_with_its_iterations_and_returns() {
    let mut lab = lab(Case::SlopeModified, &[Plot::Learning]);
    assert_eq!(
        says(&lab, Plot::Learning),
        "Learning curve: no learning run yet."
    );
    lab.apply(Action::Learn);
    frames_until(&mut lab, 20_000, |l| {
        l.state
            .learning
            .job
            .as_ref()
            .is_some_and(|j| j.iteration().0 >= 1)
    });
    let job = lab.state.learning.job.as_ref().expect("a run");
    let (done, total) = job.iteration();
    let text = says(&lab, Plot::Learning);
    assert!(
        text.starts_with(&format!(
            "Learning curve: {done} of {total} iterations, running"
        )),
        "{text}"
    );
    let (now, best) = job.returns();
    assert!(
        text.contains(&format!("to {now:.3}, best {best:.3}")),
        "{text}"
    );
    lab.apply(Action::Pause);
    assert!(says(&lab, Plot::Learning).contains("iterations, paused"));
}

#[test]
fn the_basin_counts_what_the_scan_found() {
    let point = |theta, outcome| BasinPoint {
        theta,
        theta_dot: -0.5,
        outcome,
    };
    let points = [
        point(0.15, BasinOutcome::Converged),
        point(0.16, BasinOutcome::Converged),
        point(0.17, BasinOutcome::Walked),
        point(0.18, BasinOutcome::Fell),
    ];
    let x0 = State::THESIS_X0;
    let text = describe::basin(&points, Some((4, 16)), x0);
    assert!(
        text.starts_with(
            "Basin of attraction: of 4 scanned starts, 2 reach the limit cycle, 1 walk without \
             settling in 10 steps and 1 fall (scanning, 25 %)"
        ),
        "{text}"
    );
    assert!(text.ends_with(&format!(
        "θ₀ = {:.3} rad, dθ₀/dt = {:.3} rad/s.",
        x0.theta, x0.theta_dot
    )));
    assert!(describe::basin(&[], None, x0).contains("not scanned yet"));
}

#[test]
fn the_bifurcation_diagram_is_read_row_by_row() {
    let mut b = Bifurcation::start(Case::Reference.params().expect("a thesis case"));
    let at =
        |slope: f64, thetas: &[f64]| thetas.iter().map(move |t| [slope, *t]).collect::<Vec<_>>();
    b.points = [
        at(0.0100, &[0.20; 16]),
        at(0.0120, &[0.21; 16]),
        at(0.0160, &[0.22, 0.23].repeat(8)),
        at(0.0200, &[0.24, 0.25, 0.26]),
    ]
    .concat();
    b.next = 4;
    let text = describe::bifurcation(Some(&b), 0.004);
    assert!(
        text.contains(
            "period 1 from γ = 0.0100 to 0.0120 rad; period 2 at γ = 0.0160 rad; falls at γ = 0.0200 rad"
        ),
        "{text}"
    );
    assert!(
        text.ends_with("the walker's slope is γ = 0.0040 rad."),
        "{text}"
    );
    assert_eq!(
        describe::bifurcation(None, 0.0),
        "Bifurcation diagram: not computed yet."
    );
}

/// The numbers of a CSV row.
fn numbers(row: &str) -> Vec<f64> {
    row.split(',')
        .map(|x| x.parse().expect("a number"))
        .collect()
}

#[test]
fn the_tables_hold_the_numbers_the_plots_draw() {
    let mut lab = lab(Case::Reference, &[Plot::Energy]);
    let empty = tables::table(Plot::Basin, &lab.state, &lab.res, &lab.lessons);
    assert_eq!(
        empty.expect_err("not scanned"),
        "nothing to save from the basin plot yet"
    );
    strides(&mut lab, 3);
    let t = tables::table(Plot::Energy, &lab.state, &lab.res, &lab.lessons).expect("a table");
    assert_eq!(t.file_name, "energy.csv");
    let samples = &lab.state.walker.stride().expect("a stride").samples;
    let lines: Vec<&str> = t.text.lines().collect();
    assert_eq!(lines[0], "t_s,V_J,T_J,E_J");
    assert_eq!(lines.len(), samples.len() + 1);
    for (row, p) in lines[1..].iter().zip(samples) {
        // Written in full: the numbers come back bit for bit.
        assert_eq!(
            numbers(row),
            [p.t, p.potential, p.kinetic, p.potential + p.kinetic]
        );
    }
    let map = tables::table(Plot::ReturnMap, &lab.state, &lab.res, &lab.lessons).expect("a map");
    let strikes = lab.state.walker.heel_strikes();
    let rows: Vec<Vec<f64>> = map.text.lines().skip(1).map(numbers).collect();
    assert_eq!(rows.len(), strikes.len() - 1);
    assert_eq!(rows[0][1..], [strikes[0].theta, strikes[1].theta]);
    // Through the lab: a download and a note.
    let effects = lab.apply(Action::ExportPlotData(Plot::Torque));
    assert!(
        matches!(effects.as_slice(), [Effect::Download { file_name, mime: "text/csv", .. }] if file_name == "torque.csv"),
        "{effects:?}"
    );
    let note = lab.state.notes.file_note.clone().unwrap_or_default();
    assert!(note.starts_with("saved torque.csv ("), "{note}");
    assert!(
        lab.apply(Action::ExportPlotData(Plot::Basin)).is_empty(),
        "nothing scanned"
    );
}
