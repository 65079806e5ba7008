//! `lcl gait`: the passive long-period gait by continuation, or a sweep over
//! slopes; or the gait under virtual gravity.

use clap::Args;
use limit_cycle_lab::gait::{FixedPoint, GaitTracker, find_fixed_point, passive_gait};
use limit_cycle_lab::model::SwmParams;
use serde_json::{Value, json};

use crate::args::{ModelArgs, Walker, fmt_state, parse_finite, virtual_gravity};
use crate::error::CliResult;
use crate::limits::MAX_SWEEP_POINTS;
use crate::output::Out;

/// Arguments of `lcl gait`.
#[derive(Args, Debug)]
pub struct GaitArgs {
    #[command(flatten)]
    pub model: ModelArgs,
    /// Sweep START:END:STEP in rad instead of one slope (continuation from slope
    /// to slope), at most 10000 points.
    #[arg(long, allow_hyphen_values = true)]
    pub sweep: Option<String>,
    /// The gait under virtual gravity towards the virtual slope GAMMA in rad
    /// (flat ground unless --slope): Newton from the passive gait on GAMMA.
    #[arg(long = "virtual-gravity", value_name = "GAMMA", value_parser = parse_finite, allow_hyphen_values = true)]
    pub virtual_gravity: Option<f64>,
}

/// JSON object of one gait (the CLI contract).
pub fn gait_json(slope: f64, foot_mass: f64, fp: &FixedPoint) -> Value {
    json!({
        "slope": slope,
        "foot_mass": foot_mass,
        "fixed_point": fp.state.to_array(),
        "step_time": fp.step_time,
        "eigenvalues": fp.eigenvalues.iter().map(|z| [z.re, z.im]).collect::<Vec<_>>(),
        "spectral_radius": fp.spectral_radius,
        "stable": fp.stable(),
        "energy": fp.energy,
        "impact_loss": fp.impact_loss,
    })
}

fn parse_sweep(s: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let bad = || format!("--sweep expects START:END:STEP (rad), got {s:?}");
    let [a, b, c] = parts.as_slice() else {
        return Err(bad());
    };
    let num = |x: &str| {
        x.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(bad)
    };
    let (start, end, step) = (num(a)?, num(b)?, num(c)?);
    if step <= 0.0 {
        return Err("--sweep STEP must be positive".into());
    }
    let n = ((end - start) / step + 1e-9).floor();
    if n < 0.0 {
        return Err("--sweep END must not be below START".into());
    }
    if n >= MAX_SWEEP_POINTS as f64 {
        return Err(format!("--sweep has more than {MAX_SWEEP_POINTS} points"));
    }
    Ok((0..=n as usize).map(|i| start + step * i as f64).collect())
}

/// A slope and its gait, or why there is none.
type GaitRow = (f64, Result<FixedPoint, String>);

/// The gait under virtual gravity towards `gamma`, from the passive long-period
/// gait on the slope `gamma` (the same gait when the real slope is 0).
fn run_virtual_gravity(a: &GaitArgs, gamma: f64) -> Result<Vec<GaitRow>, String> {
    if a.sweep.is_some() {
        return Err("--sweep follows the passive gait over slopes; it cannot be combined with --virtual-gravity".into());
    }
    let (model, vg) = virtual_gravity(&a.model, gamma)?;
    let Walker::VirtualGravity(vg) = vg else {
        return Err("no virtual gravity".into());
    };
    let options = a.model.options();
    let on_slope = SwmParams {
        slope: gamma,
        ..*model.params()
    };
    let guess = passive_gait(on_slope, options).map_err(|e| e.to_string())?;
    let fp = find_fixed_point(&model, &vg, guess.state, &options).map_err(|e| e.to_string())?;
    Ok(vec![(model.params().slope, Ok(fp))])
}

/// Runs `lcl gait`.
pub fn run(a: &GaitArgs, out: &mut Out) -> CliResult {
    if let Some(gamma) = a.virtual_gravity {
        let rows = run_virtual_gravity(a, gamma)?;
        return print(a, &rows, out);
    }
    a.model.model()?;
    let slopes = match &a.sweep {
        Some(s) => parse_sweep(s)?,
        None => vec![a.model.params().slope],
    };
    let mut tracker =
        GaitTracker::new(a.model.params(), a.model.options()).map_err(|e| e.to_string())?;
    let mut rows = Vec::new();
    for &slope in &slopes {
        // Keep a sweep going past a slope without a gait; report it.
        match tracker.solve(slope) {
            Ok(fp) => rows.push((slope, Ok(fp))),
            Err(e) if a.sweep.is_some() => rows.push((slope, Err(e.to_string()))),
            Err(e) => return Err(e.to_string().into()),
        }
    }
    print(a, &rows, out)
}

/// The gaits as JSON or a table.
fn print(a: &GaitArgs, rows: &[GaitRow], out: &mut Out) -> CliResult {
    let foot_mass = a.model.params().foot_mass;
    if a.model.json {
        let items: Vec<Value> = rows
            .iter()
            .map(|(s, r)| match r {
                Ok(fp) => gait_json(*s, foot_mass, fp),
                Err(e) => json!({"slope": s, "foot_mass": foot_mass, "error": e}),
            })
            .map(|mut v| {
                if let Some(g) = a.virtual_gravity {
                    v["virtual_slope"] = json!(g);
                }
                v
            })
            .collect();
        return Ok(out.json(&if a.sweep.is_some() {
            Value::Array(items)
        } else {
            items.into_iter().next().unwrap_or(Value::Null)
        })?);
    }
    writeln!(
        out,
        "{:>8} {:>46} {:>9} {:>8} {:>6} {:>10} {:>8}  eigenvalues",
        "slope", "fixed point [θ, φ, θ̇, φ̇]", "step (s)", "|λ|max", "stable", "E (J)", "loss (J)"
    )?;
    for (slope, r) in rows {
        match r {
            Ok(fp) => writeln!(
                out,
                "{:>8.4} {:>46} {:>9.5} {:>8.5} {:>6} {:>10.6} {:>8.6}  {}",
                slope,
                fmt_state(&fp.state),
                fp.step_time,
                fp.spectral_radius,
                if fp.stable() { "yes" } else { "no" },
                fp.energy,
                fp.impact_loss,
                fp.eigenvalues
                    .iter()
                    .map(|z| format!("{:.4}{:+.4}i", z.re, z.im))
                    .collect::<Vec<_>>()
                    .join(", ")
            )?,
            Err(e) => writeln!(out, "{slope:>8.4} {e}")?,
        }
    }
    Ok(())
}
