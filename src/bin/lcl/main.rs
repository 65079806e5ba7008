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
mod error;
#[cfg(not(target_arch = "wasm32"))]
mod figures;
#[cfg(not(target_arch = "wasm32"))]
mod fit;
#[cfg(not(target_arch = "wasm32"))]
mod gait;
#[cfg(not(target_arch = "wasm32"))]
mod input_file;
#[cfg(not(target_arch = "wasm32"))]
mod learn;
#[cfg(not(target_arch = "wasm32"))]
mod limits;
#[cfg(not(target_arch = "wasm32"))]
mod merge;
#[cfg(not(target_arch = "wasm32"))]
mod out_dir;
#[cfg(not(target_arch = "wasm32"))]
mod out_file;
#[cfg(not(target_arch = "wasm32"))]
mod output;
#[cfg(not(target_arch = "wasm32"))]
mod part;
#[cfg(not(target_arch = "wasm32"))]
mod reproduce;
#[cfg(not(target_arch = "wasm32"))]
mod rescue;
#[cfg(not(target_arch = "wasm32"))]
mod robustness;
#[cfg(not(target_arch = "wasm32"))]
mod shard;
#[cfg(not(target_arch = "wasm32"))]
mod sweep;
#[cfg(not(target_arch = "wasm32"))]
mod trials;
#[cfg(not(target_arch = "wasm32"))]
mod walk;

#[cfg(not(target_arch = "wasm32"))]
use clap::{Parser, Subcommand};
#[cfg(not(target_arch = "wasm32"))]
use error::{CliError, CliResult};
#[cfg(not(target_arch = "wasm32"))]
use output::{Out, warn};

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
    /// Reproduce the thesis' Table 1 (15 rows), ours beside the thesis' values.
    Reproduce(reproduce::ReproduceArgs),
    /// The exploration-variance sweep (both reward sets, both cases, both forms).
    Sweep(sweep::SweepArgs),
    /// Which fitted policies fail on heavier feet and slopes, and whether learning rescues them.
    Rescue(rescue::RescueArgs),
    /// Combine the parts of a sharded sweep or reproduce into its output.
    Merge(merge::MergeArgs),
    /// Write the thesis' figures as SVG files, with an index.json.
    Figures(figures::FiguresArgs),
    /// Benchmarks of the core (median over repetitions).
    Bench(bench::BenchArgs),
}

#[cfg(not(target_arch = "wasm32"))]
impl Command {
    /// Runs the subcommand, writing its tables or JSON to `out`.
    fn run(&self, out: &mut Out) -> CliResult {
        match self {
            Self::Gait(a) => gait::run(a, out),
            Self::Walk(a) => walk::run(a, out),
            Self::Robustness(a) => robustness::run(a, out),
            Self::Fit(a) => fit::run(a, out),
            Self::Learn(a) => learn::run(a, out),
            Self::Reproduce(a) => reproduce::run(a, out),
            Self::Sweep(a) => sweep::run(a, out),
            Self::Rescue(a) => rescue::run(a, out),
            Self::Merge(a) => merge::run(a, out),
            Self::Figures(a) => figures::run(a, out),
            Self::Bench(a) => bench::run(a, out),
        }
    }
}

/// Parses the arguments. Help and version text go through `out` when it is
/// not a terminal (so a full disk is reported); usage errors go to stderr
/// with clap's exit code 2.
#[cfg(not(target_arch = "wasm32"))]
fn parse(out: &mut Out) -> Result<Cli, CliResult> {
    use std::io::IsTerminal;
    Cli::try_parse().map_err(|e| {
        if e.use_stderr() || std::io::stdout().is_terminal() {
            let _ = e.print();
            std::process::exit(e.exit_code());
        }
        write!(out, "{}", e.render()).map_err(CliError::from)
    })
}

/// Exit codes: 0 on success, and also when the reader of stdout closed the
/// pipe early (`lcl walk | head -1` ends quietly); 1 with an `error:` line on
/// stderr for bad input, a failed computation or output that cannot be
/// written (a full disk); 2 for a usage error (from clap).
#[cfg(not(target_arch = "wasm32"))]
fn main() {
    // A write over a file-size limit (`ulimit -f`) then fails with EFBIG, and
    // is reported, instead of SIGXFSZ ending the process mid-file.
    let _ = signal_hook::flag::register(
        signal_hook::consts::SIGXFSZ,
        std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false)),
    );
    let mut out = Out::stdout();
    let result = match parse(&mut out) {
        Ok(cli) => cli.command.run(&mut out),
        Err(help) => help,
    };
    // Output written before a failure still goes out, ahead of the message.
    let flushed = out.flush().map_err(CliError::from);
    let code = match result.and(flushed) {
        Ok(()) => 0,
        Err(CliError::Output(e)) if e.is_closed_pipe() => 0,
        Err(CliError::Output(e)) => {
            warn(format_args!("error: {e}"));
            1
        }
        Err(CliError::Message(message)) => {
            warn(format_args!("error: {message}"));
            1
        }
    };
    std::process::exit(code);
}
