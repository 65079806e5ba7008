//! The table of `lcl learn`: mean ± std of the noise-free return per form, at
//! the first, every fifth and the last iteration.

use limit_cycle_lab::model::Case;

use super::args::LearnArgs;
use super::form_run::FormRun;
use crate::output::{Out, OutputError};

/// Writes the summary of the runs.
pub fn print(
    a: &LearnArgs,
    case: Case,
    runs: &[FormRun],
    seconds: f64,
    out: &mut Out,
) -> Result<(), OutputError> {
    let variances: Vec<String> = runs
        .iter()
        .map(|r| {
            let s = &r.settings;
            format!(
                "{} σ² {:.1e} → {:.1e}",
                r.param.as_str(),
                s.variance_start,
                s.variance_end
            )
        })
        .collect();
    writeln!(
        out,
        "{}: {} trial(s) × {} iterations from the {} policy, {}, {:?} reward; noise-free return mean ± std",
        case.as_str(),
        a.trials,
        a.iterations,
        if a.from == super::args::Start::Zero {
            "zero"
        } else {
            "fitted"
        },
        variances.join(", "),
        a.reward
    )?;
    write!(out, "{:>10}", "iteration")?;
    for r in runs {
        write!(out, " {:>22}", r.param.as_str())?;
    }
    writeln!(out)?;
    let len = runs.iter().map(|r| r.mean.len()).min().unwrap_or(0);
    for i in (0..len).filter(|i| *i == 0 || *i == len - 1 || i % 5 == 0) {
        write!(out, "{i:>10}")?;
        for r in runs {
            write!(out, " {:>13.4} ± {:<6.4}", r.mean[i], r.std[i])?;
        }
        writeln!(out)?;
    }
    for r in runs {
        writeln!(
            out,
            "{}: best return {:.4} (trial seed {})",
            r.param.as_str(),
            r.best_return,
            r.best_seed
        )?;
    }
    writeln!(out, "{seconds:.1} s")?;
    if let Some(path) = &a.out {
        writeln!(out, "wrote {}", path.display())?;
    }
    Ok(())
}
