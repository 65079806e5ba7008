//! A seeded PoWER run (thesis Section 3, Algorithm 2) on the slope-modified
//! case: the fitted potential-field policy is perturbed, scored over
//! 10-step episodes and updated for 5 iterations; prints the learning curve
//! (the noise-free return J after each update; J0 is the fitted policy's).
//!
//! `cargo run --example learn` (about a second)

use limit_cycle_lab::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let data = TrainingData::generate()?;
    let target = Case::SlopeModified.params().ok_or("the case has a model")?;
    let initial = fit_policy(&data, &target, PolicyForm::Pf, &FitSettings::default())?.policy;
    // The app's variances (σ² from 1e-8 to 1e-13), 5 iterations of 100 episodes.
    let settings = PowerSettings {
        iterations: 5,
        ..PowerSettings::teaching()
    };
    let seed = 1;
    let mut power = Power::new(Swm::new(target)?, initial, settings, seed)?;
    println!(
        "PoWER, seed {seed}: batch {}, elite {}",
        settings.batch, settings.elite
    );
    println!("iteration  σ²        J (noise-free)  batch mean  best J");
    println!("{:>9}  {:8}  {:14.6}", 0, "", power.noise_free_return());
    while let Some(r) = power.next_iter() {
        println!(
            "{:>9}  {:8.1e}  {:14.6}  {:10.6}  {:.6}",
            r.iteration, r.variance, r.noise_free_return, r.batch_mean, r.best_return
        );
    }
    let (_, best) = power.best();
    println!("best noise-free return {best:.6} (of at most 10, one per step)");
    Ok(())
}
