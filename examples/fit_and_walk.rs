//! The thesis' slope-modified case (Section 5.2): fit a potential-field
//! policy to the reference walker's trajectories (Section 4.2: basin scan,
//! inverse dynamics eq. 15, recursive least squares, Appendix C) and let it
//! walk 20 steps on flat ground, where the passive walker cannot.
//!
//! `cargo run --example fit_and_walk` (about a second)

use limit_cycle_lab::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let data = TrainingData::generate()?;
    println!(
        "basin scan: {} initial conditions, {} converged, {} samples",
        data.points.len(),
        data.n_converged(),
        data.samples.len()
    );
    let target = Case::SlopeModified.params().ok_or("the case has a model")?;
    let fit = fit_policy(&data, &target, PolicyForm::Pf, &FitSettings::default())?;
    println!(
        "PF policy with {} centres, RMS torque error [{:.2e}, {:.2e}] N·m",
        fit.policy.basis().len(),
        fit.rms_error[0],
        fit.rms_error[1]
    );
    let model = Swm::new(target)?;
    let options = StepOptions::default();
    let walked = walk(
        &model,
        &fit.policy,
        WalkSpec::new(State::THESIS_X0, 20),
        &options,
    )?;
    println!("step  time (s)   θ next (rad)  θ̇ next (rad/s)  work (J)    E max (J)");
    for (i, s) in walked.steps.iter().enumerate() {
        println!(
            "{:>4}  {:8.4}  {:13.6}  {:15.6}  {:9.2e}  {:10.5}",
            i + 1,
            s.step_time,
            s.next.theta,
            s.next.theta_dot,
            s.work,
            s.energy_max
        );
    }
    match &walked.fall {
        None => println!("walked all 20 steps on flat ground"),
        Some(f) => println!(
            "fell in step {}: {}",
            walked.steps.len() + 1,
            f.reason.as_str()
        ),
    }
    // Without a slope nothing replaces the impact losses: the passive
    // walker slows down step by step (no limit cycle).
    let passive = walk(
        &model,
        &Passive,
        WalkSpec::new(State::THESIS_X0, 20),
        &options,
    )?;
    let rate = |w: &Walk| w.final_state().map_or(f64::NAN, |s| s.theta_dot);
    println!(
        "θ̇ at the start of step 21: {:.4} rad/s with the policy, {:.4} rad/s passive ({}), x0 has {:.4}",
        rate(&walked),
        rate(&passive),
        passive
            .fall
            .as_ref()
            .map_or("still walking", |f| f.reason.as_str()),
        State::THESIS_X0.theta_dot
    );
    Ok(())
}
