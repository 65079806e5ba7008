//! `lcl`: the command-line face of Limit Cycle Lab. It reproduces the thesis'
//! experiments on the same core the browser app uses, prints tables for people
//! and JSON (`--json`) for scripts, and runs the benchmarks.

mod args;
mod bench;
mod gait;
mod robustness;
mod walk;

use clap::{Parser, Subcommand};

/// Limit Cycle Lab: the Simplest Walking Model, its limit cycle, and learned walking.
#[derive(Parser)]
#[command(name = "lcl", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Find the passive period-one (long-period) gait: fixed point, eigenvalues, stability.
    Gait(gait::GaitArgs),
    /// Walk N steps from a start state, optionally disturbed at step 1.
    Walk(walk::WalkArgs),
    /// Velocity-disturbance robustness: the range of θ̇ disturbances that still walk.
    Robustness(robustness::RobustnessArgs),
    /// Benchmarks of the core (median over repetitions).
    Bench(bench::BenchArgs),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Gait(a) => gait::run(&a),
        Command::Walk(a) => walk::run(&a),
        Command::Robustness(a) => robustness::run(&a),
        Command::Bench(a) => bench::run(&a),
    };
    if let Err(message) = result {
        eprintln!("error: {message}");
        std::process::exit(1);
    }
}
