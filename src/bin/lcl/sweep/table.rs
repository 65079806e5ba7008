//! The table of `lcl sweep`: one row per point.

use serde_json::Value;

use crate::output::{Out, OutputError};

/// Writes the sweep's points as a table.
pub fn print(points: &[Value], out: &mut Out) -> Result<(), OutputError> {
    writeln!(
        out,
        "{:>15} {:>13} {:>8} {:>8} {:>9} {:>10} {:>10} {:>12} {:>10} {:>9}",
        "case",
        "param",
        "reward",
        "σ²start",
        "J0",
        "final J",
        "best J",
        "work/step J",
        "best upd J",
        "LC trials"
    )?;
    for p in points {
        let num = |key: &str| p[key].as_f64().unwrap_or(0.0);
        writeln!(
            out,
            "{:>15} {:>13} {:>8} {:>8.0e} {:>9.4} {:>10.4} {:>10.4} {:>12.6} {:>10.4} {:>9}",
            p["case"].as_str().unwrap_or(""),
            p["param"].as_str().unwrap_or(""),
            p["reward"].as_str().unwrap_or(""),
            num("variance_start"),
            num("initial_return"),
            num("mean_final_return"),
            num("mean_best_return"),
            num("mean_work_per_step"),
            num("mean_best_updated_return"),
            p["limit_cycles"]
        )?;
    }
    Ok(())
}
