//! The output of `lcl reproduce`: JSON, or a Markdown table with the thesis'
//! value in parentheses after ours.

use limit_cycle_lab::benchmark::thesis_table::{ThesisRow, cell};
use serde_json::{Value, json};

use super::rows::{Row, Size};
use crate::output::{Out, OutputError};

/// The rows as the JSON document of `lcl reproduce --json`.
pub fn json(rows: &[Row], size: &Size, quick: bool, seconds: f64) -> Value {
    let items: Vec<Value> = rows
        .iter()
        .map(|r| {
            let c = &r.ours;
            json!({
                "case": r.case.as_str(), "param": r.param.as_str(), "policy": r.policy,
                "walks": c.walks, "energy_bound": c.energy_bound, "pf_budget": c.pf_budget,
                "work": c.work, "max_velocity_disturbance": c.max_velocity_disturbance,
                "thesis": r.thesis.as_ref().map(|t| json!({"walks": t.walks, "energy_bound": t.energy_bound, "work": t.work, "max_velocity_disturbance": t.max_velocity_disturbance})),
            })
        })
        .collect();
    json!({"quick": quick, "trials": size.trials, "iterations": size.iterations, "rows": items, "seconds": seconds})
}

/// Writes the rows as a Markdown table.
pub fn print(
    rows: &[Row],
    size: &Size,
    quick: bool,
    seconds: f64,
    out: &mut Out,
) -> Result<(), OutputError> {
    if quick {
        writeln!(
            out,
            "Quick run: {} trials × {} iterations per learned row (the full run uses 10 × 30).\n",
            size.trials, size.iterations
        )?;
    }
    writeln!(
        out,
        "| case | form | policy | walks (thesis) | energy bound J (thesis) | PF budget J | work J (thesis) | max vel. disturbance (thesis) |"
    )?;
    writeln!(out, "|---|---|---|---|---|---|---|---|")?;
    let yes_no = |b: bool| if b { "yes" } else { "no" };
    for r in rows {
        let c = &r.ours;
        let t = |f: fn(&ThesisRow) -> Option<f64>, d: usize| {
            r.thesis.as_ref().map_or("–".into(), |row| cell(f(row), d))
        };
        writeln!(
            out,
            "| {} | {} | {} | {} ({}) | {} ({}) | {} | {} ({}) | {} ({}) |",
            r.case.as_str(),
            r.param.as_str(),
            r.policy,
            yes_no(c.walks),
            r.thesis.as_ref().map_or("–", |row| yes_no(row.walks)),
            cell(c.energy_bound, 4),
            t(|row| row.energy_bound, 4),
            cell(c.pf_budget, 4),
            cell(c.work, 4),
            t(|row| row.work, 4),
            cell(c.max_velocity_disturbance, 2),
            t(|row| row.max_velocity_disturbance, 2),
        )?;
    }
    writeln!(
        out,
        "\n{seconds:.1} s. Work is the physical ∫(τ_θ θ̇ + τ_φ φ̇) dt over step 1; disturbance is the fraction in θ̇ ← θ̇(1 − mag)."
    )
}
