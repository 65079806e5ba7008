//! The Markdown output of `lcl reproduce`: Table 1 with the thesis' value in
//! parentheses after ours (its "walks", energy bound and work read on the
//! limit cycle; the x0 figures beside them), then the learned rows' mean ± std
//! over the trials.

use limit_cycle_lab::benchmark::thesis_table::cell;
use serde_json::Value;

use crate::output::{Out, OutputError};

/// A number of a JSON value as a cell ("–" for null).
fn num(v: &Value, digits: usize) -> String {
    cell(v.as_f64(), digits)
}

/// "yes", "no" or "–".
fn yes_no(v: &Value) -> &'static str {
    match v.as_bool() {
        Some(true) => "yes",
        Some(false) => "no",
        None => "–",
    }
}

/// The cycle's retraction: whether the hip angle |φ| closes before heel strike (by how
/// many rad over how many ms) or still opens, and whether the swing leg
/// rotates back or forward in the slope frame; "–" without a cycle.
fn retraction(r: &Value) -> String {
    let (Some(closing), Some(back)) = (
        r["inter_leg_closing"].as_bool(),
        r["swing_leg_backward"].as_bool(),
    ) else {
        return "–".into();
    };
    let phi = if closing {
        format!(
            "hip angle closes {} rad in {} ms",
            num(&r["closing_angle"], 4),
            cell(r["closing_time"].as_f64().map(|t| 1e3 * t), 1)
        )
    } else {
        "hip angle opens".into()
    };
    let leg = if back { "leg back" } else { "leg forward" };
    format!("{phi}; {leg}")
}

/// Where a row's policy came from: "fit", "trial 3, it. 17" or "γ_v = 0.004".
fn origin(r: &Value) -> String {
    match r["policy"].as_str() {
        Some("learned") => format!("trial {}, it. {}", r["trial"], r["iteration"]),
        Some("virtual-gravity") => format!("γ_v = {}", r["virtual_slope"]),
        _ => "fit".into(),
    }
}

/// Writes Table 1 and the over-trials table.
pub fn print(
    rows: &[Value],
    config: &Value,
    seconds: f64,
    out: &mut Out,
) -> Result<(), OutputError> {
    if config["quick"] == true {
        writeln!(
            out,
            "Quick run: {} trials × {} iterations per learned row (the full run uses 10 × 30).\n",
            config["trials"], config["iterations"]
        )?;
    }
    writeln!(
        out,
        "| case | form | policy | from | limit cycle (thesis walks) | LC energy bound J (thesis) | LC work J (thesis) | LC impact loss J | LC max abs λ | LC φ̇ at heel strike rad/s | LC swing-leg rate rad/s | LC retraction | walks 10 steps | x0 energy bound J | x0 work J | PF budget J | max vel. disturbance (thesis) | retries |"
    )?;
    writeln!(out, "|{}", "---|".repeat(18))?;
    for r in rows {
        let t = &r["thesis"];
        let lc = &r["lc"];
        writeln!(
            out,
            "| {} | {} | {} | {} | {} ({}) | {} ({}) | {} ({}) | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} ({}) | {} |",
            r["case"].as_str().unwrap_or(""),
            r["param"].as_str().unwrap_or(""),
            r["policy"].as_str().unwrap_or(""),
            origin(r),
            yes_no(&r["limit_cycle"]),
            yes_no(&t["walks"]),
            num(&lc["energy_bound"], 4),
            num(&t["energy_bound"], 4),
            num(&lc["work"], 4),
            num(&t["work"], 4),
            num(&lc["impact_loss"], 4),
            num(&lc["spectral_radius"], 3),
            num(&r["retraction"]["phi_dot"], 4),
            num(&r["retraction"]["swing_leg_rate"], 3),
            retraction(&r["retraction"]),
            yes_no(&r["walks_10"]),
            num(&r["energy_bound"], 4),
            num(&r["work"], 4),
            num(&r["pf_budget"], 4),
            num(&r["max_velocity_disturbance"], 2),
            num(&t["max_velocity_disturbance"], 2),
            r["retries"],
        )?;
    }
    print_over_trials(rows, config, out)?;
    writeln!(
        out,
        "\n{seconds:.1} s. Learned: the best trial's {} policy (`--select`). Work is the physical ∫(τ_θ θ̇ + τ_φ φ̇) dt over one step (LC: on the limit cycle, tight tolerances; x0: step 1); disturbance is the fraction in θ̇ ← θ̇(1 − mag). Retraction at the cycle's heel strike: φ̇ and the swing leg's rate θ̇ − φ̇ (slope frame, + forward); \"hip angle closes\": the inter-leg angle shrinks before impact, the swing leg moving back relative to the stance leg (by the angle from its peak, over the time since), \"leg back\": the swing leg rotates back in the slope frame (Hobbelen & Wisse 2008).",
        config["select"].as_str().unwrap_or("")
    )
}

/// The learned rows' mean ± std over the trials.
fn print_over_trials(rows: &[Value], config: &Value, out: &mut Out) -> Result<(), OutputError> {
    writeln!(
        out,
        "\nLearned policies, mean ± std over the {} trials:\n",
        config["trials"]
    )?;
    let keys = [
        ("limit_cycle", 2),
        ("lc_energy_bound", 4),
        ("lc_work", 4),
        ("lc_spectral_radius", 3),
        ("lc_phi_dot_heel_strike", 4),
        ("lc_swing_leg_rate", 3),
        ("lc_inter_leg_closing", 2),
        ("lc_closing_angle", 4),
        ("walks_10", 2),
        ("max_velocity_disturbance", 3),
        ("return", 3),
        ("iteration", 1),
    ];
    writeln!(
        out,
        "| case | form | limit cycle | LC energy bound J | LC work J | LC max abs λ | LC φ̇ at heel strike rad/s | LC swing-leg rate rad/s | LC hip angle closing | LC closing angle rad | walks 10 steps | max vel. disturbance | return | iteration |"
    )?;
    writeln!(out, "|{}", "---|".repeat(14))?;
    for r in rows.iter().filter(|r| r["policy"] == "learned") {
        let cells: Vec<String> = keys
            .iter()
            .map(|(k, d)| {
                let s = &r["over_trials"][*k];
                format!("{} ± {}", num(&s["mean"], *d), num(&s["std"], *d))
            })
            .collect();
        writeln!(
            out,
            "| {} | {} | {} |",
            r["case"].as_str().unwrap_or(""),
            r["param"].as_str().unwrap_or(""),
            cells.join(" | ")
        )?;
    }
    Ok(())
}
