//! The learning-curve file: lossless JSON round trip, CSV layout, and clear
//! errors naming the field for wrong, truncated or inconsistent files.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::control::PolicyForm;

use limit_cycle_lab::learn::{CurveFile, PowerSettings, TrialCurve};
use limit_cycle_lab::model::Case;
use serde_json::{Map, Value, json};

fn sample() -> CurveFile {
    let trials = vec![
        TrialCurve {
            seed: 7,
            returns: vec![0.5, 0.625, 0.7],
            batch_mean: vec![0.4, 0.55],
            best: vec![0.5, 0.625, 0.7],
        },
        TrialCurve {
            seed: 8,
            returns: vec![0.5, 0.375, 0.9],
            batch_mean: vec![0.3, 0.6],
            best: vec![0.5, 0.5, 0.9],
        },
    ];
    let mut prov = Map::new();
    prov.insert("tolerance".into(), json!("thesis"));
    CurveFile::new(
        "slope-modified",
        PolicyForm::Pf,
        Case::SlopeModified.params().expect("case"),
        PowerSettings::teaching(),
        trials,
        prov,
    )
}

#[test]
fn mean_and_std_are_computed_over_trials() {
    let f = sample();
    assert_eq!(f.mean, vec![0.5, 0.5, 0.8]);
    assert_eq!(f.std[0], 0.0);
    assert!((f.std[1] - 0.125).abs() < 1e-15);
    assert!((f.std[2] - 0.1).abs() < 1e-15);
    assert_eq!(f.provenance["crate_version"], env!("CARGO_PKG_VERSION"));
}

#[test]
fn json_round_trip_is_lossless() {
    let f = sample();
    let back = CurveFile::from_json(&f.to_json()).expect("reads its own output");
    assert_eq!(back, f);
}

#[test]
fn csv_has_provenance_comments_a_header_and_one_row_per_trial_iteration() {
    let csv = sample().to_csv();
    let comments = csv.lines().take_while(|l| l.starts_with('#')).count();
    assert!(comments >= 4, "{csv}");
    assert!(
        csv.contains("\"variance_start\":1e-8"),
        "settings in the comments: {csv}"
    );
    let rows: Vec<&str> = csv.lines().skip(comments).collect();
    assert_eq!(
        rows[0],
        "iteration,trial,seed,noise_free_return,batch_mean,best_return,mean,std"
    );
    assert_eq!(rows.len(), 1 + 2 * 3);
    assert!(
        rows[1].starts_with("0,0,7,5e-1,,5e-1,5e-1,0e0"),
        "{}",
        rows[1]
    );
    assert!(
        rows[6].starts_with("2,1,8,9e-1,6e-1,9e-1,8e-1,"),
        "{}",
        rows[6]
    );
    for r in &rows[1..] {
        assert_eq!(r.split(',').count(), 8, "{r}");
    }
}

fn edited(edit: impl FnOnce(&mut Value)) -> String {
    let mut v: Value = serde_json::from_str(&sample().to_json()).expect("json");
    edit(&mut v);
    v.to_string()
}

#[test]
fn bad_files_give_errors_that_name_the_field() {
    let cases: Vec<(String, &str)> = vec![
        ("{".to_owned(), "not a valid learning-curve file"),
        (
            sample().to_json()[..200].to_owned(),
            "not a valid learning-curve file",
        ),
        ("[1,2]".to_owned(), "not a valid learning-curve file"),
        (
            edited(|v| v["format"] = json!("limit-cycle-lab/policy")),
            "\"format\"",
        ),
        (edited(|v| v["version"] = json!(2)), "\"version\""),
        (
            edited(|v| v["model"]["foot_mass"] = json!(-1.0)),
            "field \"model.foot_mass\": foot mass -1 kg is outside [1e-9, 1] kg",
        ),
        (
            edited(|v| v["settings"]["batch"] = json!(0)),
            "\"settings\"",
        ),
        (edited(|v| v["trials"] = json!([])), "\"trials\""),
        (
            edited(|v| v["trials"][1]["returns"][2] = json!(-0.5)),
            "\"trials[1].returns[2]\" is -0.5, outside [0, 10]",
        ),
        (
            edited(|v| v["trials"][0]["batch_mean"] = json!([0.1])),
            "\"trials[0].batch_mean\"",
        ),
        (
            edited(|v| v["trials"][0]["best"] = json!([0.1])),
            "\"trials[0].best\"",
        ),
        (edited(|v| v["mean"][1] = json!(0.9)), "\"mean\""),
        (edited(|v| v["std"] = json!([])), "\"std\""),
        (edited(|v| v["extra"] = json!(1)), "unknown field `extra`"),
        (
            edited(|v| v["settings"]["iterations"] = json!(1)),
            "field \"trials[0].returns\": has 3 entries, but settings.iterations = 1 gives at most 2",
        ),
        (
            edited(|v| v["trials"][0]["returns"][1] = json!(1e308)),
            "field \"trials[0].returns[1]\" is 1e308, outside [0, 10]",
        ),
        (
            sample()
                .to_json()
                .replacen("\"seed\": ", "\"seed\": 3, \"seed\": ", 1),
            "duplicate field `seed`",
        ),
        (edited(|v| v["param"] = json!("neural")), "unknown variant"),
    ];
    for (text, expected) in cases {
        let err = CurveFile::from_json(&text)
            .expect_err(&format!("accepted: {text}"))
            .to_string();
        assert!(err.contains(expected), "error {err:?} lacks {expected:?}");
    }
}
