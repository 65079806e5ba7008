//! The mean ± std over the trials of each criterion of a learned row
//! (population std, as the learning curves' `learn::trials::mean_std`).

use serde_json::{Map, Value, json};

/// The criteria averaged over trials: (name, path in a trial unit).
const CRITERIA: [(&str, &[&str]); 18] = [
    ("limit_cycle", &["criteria", "limit_cycle"]),
    ("walks_10", &["criteria", "walks"]),
    ("lc_energy_bound", &["criteria", "lc", "energy_bound"]),
    ("lc_work", &["criteria", "lc", "work"]),
    ("lc_impact_loss", &["criteria", "lc", "impact_loss"]),
    ("lc_step_time", &["criteria", "lc", "step_time"]),
    ("lc_spectral_radius", &["criteria", "lc", "spectral_radius"]),
    (
        "lc_phi_dot_heel_strike",
        &["criteria", "lc", "retraction", "phi_dot"],
    ),
    (
        "lc_swing_leg_rate",
        &["criteria", "lc", "retraction", "swing_leg_rate"],
    ),
    (
        "lc_inter_leg_closing",
        &["criteria", "lc", "retraction", "inter_leg_closing"],
    ),
    (
        "lc_closing_angle",
        &["criteria", "lc", "retraction", "closing_angle"],
    ),
    ("energy_bound", &["criteria", "energy_bound"]),
    ("work", &["criteria", "work"]),
    ("pf_budget", &["criteria", "pf_budget"]),
    (
        "max_velocity_disturbance",
        &["criteria", "max_velocity_disturbance"],
    ),
    ("retries", &["criteria", "retries"]),
    ("return", &["return"]),
    ("iteration", &["iteration"]),
];

/// A unit's number at `path`: a bool counts 0 or 1; `None` where absent.
fn number(unit: &Value, path: &[&str]) -> Option<f64> {
    let v = path.iter().fold(unit, |v, key| &v[*key]);
    v.as_f64()
        .or_else(|| v.as_bool().map(|b| f64::from(u8::from(b))))
}

/// `{criterion: {"mean", "std", "n"}}` over the trial units (the trials
/// where a criterion is defined, `n` of them; null mean and std for none).
pub fn over_trials(trials: &[&Value]) -> Value {
    let mut m = Map::new();
    for (name, path) in CRITERIA {
        let xs: Vec<f64> = trials.iter().filter_map(|u| number(u, path)).collect();
        let n = xs.len() as f64;
        let stats = if xs.is_empty() {
            json!({"mean": null, "std": null, "n": 0})
        } else {
            let mean = xs.iter().sum::<f64>() / n;
            let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n;
            json!({"mean": mean, "std": var.sqrt(), "n": xs.len()})
        };
        m.insert(name.into(), stats);
    }
    Value::Object(m)
}
