//! Policy files at the edges: the largest accepted basis loads and a larger
//! one is refused; unknown keys anywhere and physical nonsense in the model
//! are refused with messages that name the field and the range.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::random_policy_json;
use limit_cycle_lab::control::pf_budget::pf_budget;
use limit_cycle_lab::control::rbf::{MAX_CELLS, MAX_CENTERS};
use limit_cycle_lab::synthesis::policy_file::PolicyFile;
use serde_json::{Value, json};

/// The side in rad of a square of centres whose index (`per_radius` cells
/// per support radius of 10°, a radius of margin on each side) has nearly
/// [`MAX_CELLS`] cells.
fn widest_side_rad(per_radius: f64) -> f64 {
    let radii = (MAX_CELLS as f64).sqrt() / per_radius - 3.0;
    radii * 10f64.to_radians()
}

fn refused(text: &str) -> String {
    PolicyFile::from_json(text)
        .expect_err("must be refused")
        .to_string()
}

#[test]
fn a_policy_of_max_centers_loads_and_one_more_is_refused() {
    // Spread over 83 support radii and over 166 (the widest index a basis
    // may have), and packed inside one support.
    for side in [widest_side_rad(12.0), widest_side_rad(6.0), 0.1] {
        let file = PolicyFile::from_json(&random_policy_json(MAX_CENTERS, side, 1))
            .unwrap_or_else(|e| panic!("side {side} rad: {e}"));
        let policy = file.policy().expect("valid policy");
        assert_eq!(policy.basis().len(), MAX_CENTERS);
        // The field is defined near its centres: a torque inside the supports.
        let c = policy.basis().centers()[0];
        let tau = limit_cycle_lab::sim::Controller::torque(&policy, c);
        assert!(tau.iter().all(|t| t.is_finite()), "{tau:?}");
        // Its energy budget is sampled on a bounded grid, however wide the basis.
        let (budget, _) = pf_budget(&policy, c, 40).expect("a PF budget");
        assert!(budget.is_finite() && budget > 0.0, "{budget}");
    }
    let e = refused(&random_policy_json(MAX_CENTERS + 1, 1.0, 2));
    assert!(
        e.contains("field \"centers\"")
            && e.contains(&format!(
                "need 1 to {MAX_CENTERS} centres, got {}",
                MAX_CENTERS + 1
            )),
        "{e}"
    );
}

fn edited(edit: impl FnOnce(&mut Value)) -> String {
    let mut v: Value = serde_json::from_str(&random_policy_json(5, 0.3, 3)).expect("json");
    edit(&mut v);
    v.to_string()
}

#[test]
fn unknown_keys_are_refused_by_name_at_the_top_and_in_the_model() {
    assert!(PolicyFile::from_json(&edited(|_| ())).is_ok());
    let e = refused(&edited(|v| v["colour"] = json!("red")));
    assert!(e.contains("unknown field `colour`"), "{e}");
    let e = refused(&edited(|v| v["model"]["mass"] = json!(1.0)));
    assert!(
        e.contains("unknown field `mass`") && e.contains("`foot_mass`"),
        "{e}"
    );
    // `provenance` is free-form: anything worth keeping may go there.
    assert!(PolicyFile::from_json(&edited(|v| v["provenance"]["note"] = json!([1, 2]))).is_ok());
}

#[test]
fn physical_nonsense_in_the_model_is_refused_through_the_range_table() {
    for (field, value, message) in [
        (
            "gravity",
            json!(1e300),
            "field \"model.gravity\": gravity 1e300 m/s² is outside [0.1, 100] m/s²",
        ),
        (
            "hip_mass",
            json!(1e300),
            "field \"model.hip_mass\": hip mass 1e300 kg is outside [0.01, 1000] kg",
        ),
        (
            "hip_mass",
            json!(1e-300),
            "field \"model.hip_mass\": hip mass 1e-300 kg is outside [0.01, 1000] kg",
        ),
        (
            "leg_length",
            json!(1e-300),
            "field \"model.leg_length\": leg length 1e-300 m is outside [0.01, 100] m",
        ),
        (
            "leg_length",
            json!(1e300),
            "field \"model.leg_length\": leg length 1e300 m is outside [0.01, 100] m",
        ),
        (
            "foot_mass",
            json!(1e300),
            "field \"model.foot_mass\": foot mass 1e300 kg is outside [1e-9, 1] kg",
        ),
        (
            "slope",
            json!(2.0),
            "field \"model.slope\": slope 2 rad is outside [-0.5, 0.5] rad",
        ),
    ] {
        let e = refused(&edited(|v| v["model"][field] = value));
        assert_eq!(e, message);
    }
}

#[test]
fn a_bad_radius_scale_names_its_field() {
    let e = refused(&edited(|v| v["radius_scale"] = json!(-1.0)));
    assert!(e.starts_with("field \"radius_scale\": "), "{e}");
    let e = refused(&edited(|v| v["centers"][2] = json!([1e300, 0.0])));
    assert!(e.starts_with("field \"centers\": "), "{e}");
}

#[test]
fn a_repeated_key_is_refused_at_every_depth() {
    let text = edited(|v| v["provenance"]["case"] = json!("slope-modified"));
    assert!(PolicyFile::from_json(&text).is_ok());
    // serde_json keeps the last of two equal keys in a `Value`; the file
    // refuses them, at the top, in the model and anywhere in the provenance.
    for (from, to) in [
        ("\"version\":1", "\"version\":1,\"version\":1"),
        ("\"gravity\":10.0", "\"gravity\":10.0,\"gravity\":10.0"),
        (
            "\"case\":\"slope-modified\"",
            "\"case\":\"slope-modified\",\"case\":\"mass-modified\"",
        ),
    ] {
        assert!(text.contains(from), "{from} not in {text}");
        let e = refused(&text.replacen(from, to, 1));
        assert!(
            e.starts_with("not a valid policy file: ")
                && (e.contains("duplicate field") || e.contains("repeats the key \"case\"")),
            "{e}"
        );
    }
    let nested = edited(|v| v["provenance"]["fit"] = json!({"lambda": 0.1}));
    let e = refused(&nested.replacen("\"lambda\":0.1", "\"lambda\":0.1,\"lambda\":0.2", 1));
    assert!(e.contains("repeats the key \"lambda\""), "{e}");
}

#[test]
fn a_provenance_of_too_many_values_is_refused_without_building_them() {
    use limit_cycle_lab::synthesis::provenance::MAX_PROVENANCE_VALUES;
    // The object itself and its array count too: n zeros make n + 2 values.
    for (n, ok) in [
        (MAX_PROVENANCE_VALUES - 2, true),
        (MAX_PROVENANCE_VALUES - 1, false),
    ] {
        let text = edited(|v| v["provenance"] = json!({"zeros": vec![0; n]}));
        let result = PolicyFile::from_json(&text);
        assert_eq!(result.is_ok(), ok, "{n} zeros: {:?}", result.err());
        if let Err(e) = result {
            assert!(
                e.to_string().contains(&format!(
                    "provenance holds more than {MAX_PROVENANCE_VALUES} values"
                )),
                "{e}"
            );
        }
    }
}
