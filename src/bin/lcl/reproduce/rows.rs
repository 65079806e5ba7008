//! The rows of `lcl reproduce` from its units: per case and form the fitted
//! policy and the learned one (the best trial, with the mean ± std over the
//! trials), then the case's virtual-gravity row; each beside the thesis'.

use limit_cycle_lab::benchmark::thesis_table::thesis_row;
use limit_cycle_lab::model::Case;
use serde_json::{Map, Value, json};

use super::over_trials::over_trials;
use super::run::ReproduceRun;
use super::units::{FORMS, Unit, layout};
use crate::part::Units;

/// A row's JSON: the criteria (the old fields keep their meaning: `walks`,
/// `energy_bound` and `work` are from x0), `walks_10`, the cycle's
/// `retraction`, and the thesis' row.
fn row(case: Case, param: &str, policy: &str, unit: &Value, thesis: Value) -> Map<String, Value> {
    let c = &unit["criteria"];
    let mut m = Map::new();
    m.insert("case".into(), json!(case.as_str()));
    m.insert("param".into(), json!(param));
    m.insert("policy".into(), json!(policy));
    for key in [
        "walks",
        "energy_bound",
        "pf_budget",
        "work",
        "max_velocity_disturbance",
        "limit_cycle",
        "lc",
        "retries",
    ] {
        m.insert(key.into(), c[key].clone());
    }
    m.insert("walks_10".into(), c["walks"].clone());
    // Swing-leg retraction at the cycle's heel strike (null without a cycle).
    m.insert("retraction".into(), c["lc"]["retraction"].clone());
    m.insert("thesis".into(), thesis);
    m
}

/// Each trial's return, chosen iteration, limit cycle and the cycle's
/// retraction (null without a cycle), in trial order.
fn per_trial(units: &[&Value]) -> Value {
    units
        .iter()
        .map(|u| {
            let c = &u["criteria"];
            json!({"trial": u["trial"], "return": u["return"], "iteration": u["iteration"],
                "limit_cycle": c["limit_cycle"], "retraction": c["lc"]["retraction"]})
        })
        .collect()
}

/// Table 1's printed row as JSON, or null.
fn thesis(case: Case, param: limit_cycle_lab::control::PolicyForm, learned: bool) -> Value {
    thesis_row(case, param, learned).map_or(Value::Null, |t| {
        json!({"walks": t.walks, "energy_bound": t.energy_bound, "work": t.work,
            "max_velocity_disturbance": t.max_velocity_disturbance})
    })
}

/// The rows, in Table 1's order.
pub fn rows(all: &Units<ReproduceRun>) -> Vec<Value> {
    let trials = all.config.trials;
    let layout = layout(trials);
    // The rows read the (checked) unit results as JSON.
    let units: Vec<Value> = (0..layout.len())
        .map(|u| {
            all.units
                .get(&u)
                .and_then(|r| serde_json::to_value(r).ok())
                .unwrap_or(Value::Null)
        })
        .collect();
    let at = |unit: Unit| {
        let u = layout.iter().position(|x| *x == unit).unwrap_or(usize::MAX);
        units.get(u).unwrap_or(&Value::Null)
    };
    let mut rows = Vec::new();
    for case in Case::THESIS {
        for param in FORMS {
            let initial = at(Unit::Initial(case, param));
            rows.push(Value::Object(row(
                case,
                param.as_str(),
                "initial",
                initial,
                thesis(case, param, false),
            )));
            let units: Vec<&Value> = (0..trials)
                .map(|t| at(Unit::Trial(case, param, t)))
                .collect();
            // The last of equal returns, as `max_by` (and the listing's sorted last row).
            let best = units
                .iter()
                .copied()
                .max_by(|a, b| {
                    let j = |v: &Value| v["return"].as_f64().unwrap_or(f64::NEG_INFINITY);
                    j(a).total_cmp(&j(b))
                })
                .unwrap_or(&Value::Null);
            let mut m = row(
                case,
                param.as_str(),
                "learned",
                best,
                thesis(case, param, true),
            );
            for key in ["trial", "seed", "iteration", "return"] {
                m.insert(key.into(), best[key].clone());
            }
            m.insert("over_trials".into(), over_trials(&units));
            m.insert("per_trial".into(), per_trial(&units));
            rows.push(Value::Object(m));
        }
        let vg = at(Unit::VirtualGravity(case));
        let mut m = row(case, "virtual-gravity", "virtual-gravity", vg, Value::Null);
        m.insert("virtual_slope".into(), json!(all.config.virtual_gravity));
        rows.push(Value::Object(m));
    }
    rows
}
