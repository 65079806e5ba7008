//! The output of `lcl bench`: JSON, or one line per figure.

use serde_json::{Value, json};

use super::measure::{FIT_RUNS, Figures, POWER_ITERATIONS, POWER_RUNS};
use crate::output::{Out, OutputError};

/// The figures as the JSON document of `lcl bench --json`.
pub fn json(f: &Figures) -> Value {
    json!({
        "passive_stride_us": f.passive_us,
        "rhs_evals_per_stride": f.evals,
        "strides_timed": f.n.batch * f.n.batches,
        "tight_stride_us": f.tight_us,
        "controlled_stride_us": f.controlled_us,
        "controlled_rhs_evals_per_stride": f.controlled_evals,
        "basin_scan_and_fit_s": f.fit_s,
        "power_iteration_ms": f.power_iteration_ms,
        "tight_rhs_evals_per_stride": f.tight_evals,
        "libm_sincos_ns": f.libm_ns,
        "std_sincos_ns": f.std_ns,
        "libm_cost_per_stride_us": f.libm_extra_us,
    })
}

/// Writes the figures, one per line.
pub fn print(f: &Figures, out: &mut Out) -> Result<(), OutputError> {
    writeln!(
        out,
        "passive stride, thesis tolerances: {:.3} µs ({:.0} RHS evaluations), median of {} batches × {}",
        f.passive_us, f.evals, f.n.batches, f.n.batch
    )?;
    writeln!(
        out,
        "passive stride, tight tolerances:  {:.3} µs ({:.0} RHS evaluations)",
        f.tight_us, f.tight_evals
    )?;
    writeln!(
        out,
        "controlled stride (slope-modified PF, own limit cycle): {:.3} µs ({:.0} RHS evaluations)",
        f.controlled_us, f.controlled_evals
    )?;
    writeln!(
        out,
        "basin scan + PF fit: {:.3} s (median of {FIT_RUNS})",
        f.fit_s
    )?;
    writeln!(
        out,
        "one PoWER iteration (100 episodes × 10 strides, slope-modified unconstrained, one thread): {:.3} ms (median of {} iterations)",
        f.power_iteration_ms,
        POWER_RUNS * POWER_ITERATIONS
    )?;
    writeln!(
        out,
        "sin+cos pair: libm {:.2} ns, std {:.2} ns → libm costs {:+.3} µs per thesis stride",
        f.libm_ns, f.std_ns, f.libm_extra_us
    )
}
