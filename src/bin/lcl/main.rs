//! `lcl`: the command-line face of Limit Cycle Lab. It reproduces the thesis'
//! experiments on the same core the browser app uses, prints tables for people
//! and JSON (`--json`) for scripts, and runs the benchmarks.

// Native only. Trunk builds every target of the crate for wasm32, so there the
// binary is an empty `main`.
#[cfg(not(target_arch = "wasm32"))]
mod args;
#[cfg(not(target_arch = "wasm32"))]
mod bench;
#[cfg(not(target_arch = "wasm32"))]
mod fit;
#[cfg(not(target_arch = "wasm32"))]
mod gait;
#[cfg(not(target_arch = "wasm32"))]
mod learn;
#[cfg(not(target_arch = "wasm32"))]
mod reproduce;
#[cfg(not(target_arch = "wasm32"))]
mod robustness;
#[cfg(not(target_arch = "wasm32"))]
mod sweep;
#[cfg(not(target_arch = "wasm32"))]
mod trials;
#[cfg(not(target_arch = "wasm32"))]
mod walk;

#[cfg(not(target_arch = "wasm32"))]
use clap::{Parser, Subcommand};

#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
/// Limit Cycle Lab: the Simplest Walking Model, its limit cycle, and learned walking.
#[derive(Parser)]
#[command(name = "lcl", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[cfg(not(target_arch = "wasm32"))]
#[derive(Subcommand)]
enum Command {
    /// Find the passive period-one (long-period) gait: fixed point, eigenvalues, stability.
    Gait(gait::GaitArgs),
    /// Walk N steps from a start state, optionally disturbed at step 1.
    Walk(walk::WalkArgs),
    /// Velocity-disturbance robustness: the range of θ̇ disturbances that still walk.
    Robustness(robustness::RobustnessArgs),
    /// Fit an initial policy (unconstrained or potential field) for a case.
    Fit(fit::FitArgs),
    /// Improve a fitted policy by PoWER policy search, over seeded trials.
    Learn(learn::LearnArgs),
    /// Reproduce the thesis' Table 1 (12 rows), ours beside the thesis' values.
    Reproduce(reproduce::ReproduceArgs),
    /// The exploration-variance sweep (both reward sets, both cases, both forms).
    Sweep(sweep::SweepArgs),
    /// Which fitted policies fail on heavier feet and slopes, and whether learning rescues them.
    Rescue(sweep::SweepArgs),
    /// Benchmarks of the core (median over repetitions).
    Bench(bench::BenchArgs),
}

#[cfg(not(target_arch = "wasm32"))]
fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Gait(a) => gait::run(&a),
        Command::Walk(a) => walk::run(&a),
        Command::Robustness(a) => robustness::run(&a),
        Command::Fit(a) => fit::run(&a),
        Command::Learn(a) => learn::run(&a),
        Command::Reproduce(a) => reproduce::run(&a),
        Command::Sweep(a) => sweep::run(&a),
        Command::Rescue(a) => sweep::run_rescue(&a),
        Command::Bench(a) => bench::run(&a),
    };
    if let Err(message) = result {
        eprintln!("error: {message}");
        std::process::exit(1);
    }
}
