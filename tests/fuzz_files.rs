//! Fuzzing the two file parsers, `PolicyFile::from_json` and
//! `CurveFile::from_json`: random bytes, valid files mutated at random
//! (keys added and removed anywhere, values replaced by huge, tiny, NaN-like
//! or deeply nested ones, text truncated or spliced), and large inputs up to
//! 1 MiB. No input may panic, and each parse must answer within
//! [`HANG_BOUND_S`], a hang detector rather than a speed goal. About 10 000
//! cases in all.
#![cfg(not(target_arch = "wasm32"))]

mod common;
#[path = "fuzz/mutate.rs"]
mod mutate;

use common::{SplitMix64, random_policy_json};
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::{CurveFile, PowerSettings, TrialCurve};
use limit_cycle_lab::model::Case;
use limit_cycle_lab::synthesis::policy_file::PolicyFile;
use mutate::{apply, damage, edit, splice};
use proptest::prelude::*;
use serde_json::{Map, Value, json};

/// Longest a parse may take, s: a hang detector only, tens of thousands of
/// times a real parse (about a millisecond for 1 MiB), so that a loaded
/// machine cannot fail it.
const HANG_BOUND_S: f64 = 30.0;
/// The largest input fed to the parsers.
const MAX_INPUT: usize = 1 << 20;

/// Parses `text` both ways; panics if a parse takes longer than the bound.
#[allow(clippy::disallowed_methods)] // a hang detector needs a clock
fn parse_both(text: &str) {
    let t0 = std::time::Instant::now();
    if let Ok(file) = PolicyFile::from_json(text) {
        // A file that parses must make its policy.
        file.policy().expect("a parsed policy file makes a policy");
    }
    let policy_s = t0.elapsed().as_secs_f64();
    let t0 = std::time::Instant::now();
    let _ = CurveFile::from_json(text);
    let curve_s = t0.elapsed().as_secs_f64();
    assert!(
        policy_s < HANG_BOUND_S && curve_s < HANG_BOUND_S,
        "{} bytes: policy {policy_s} s, curve {curve_s} s",
        text.len()
    );
}

fn valid_policy() -> Value {
    serde_json::from_str(&random_policy_json(12, 0.4, 5)).expect("json")
}

fn valid_curve() -> Value {
    let trial = |seed, returns: Vec<f64>| TrialCurve {
        seed,
        batch_mean: returns[1..].to_vec(),
        best: returns.clone(),
        returns,
    };
    let file = CurveFile::new(
        "slope-modified",
        PolicyForm::Pf,
        Case::SlopeModified.params().expect("case"),
        PowerSettings::teaching(),
        vec![trial(1, vec![0.5, 0.6, 0.7]), trial(2, vec![0.4, 0.5, 0.8])],
        Map::new(),
    );
    serde_json::from_str(&file.to_json()).expect("json")
}

/// Large inputs, built from a seed: random bytes, deep nesting, long
/// arrays, a huge number of keys or centres, long strings.
fn large_input(kind: u8, size: usize, seed: u64) -> String {
    let mut rng = SplitMix64::new(seed);
    let size = size.min(MAX_INPUT);
    match kind % 6 {
        0 => {
            let bytes: Vec<u8> = (0..size).map(|_| rng.next_u64() as u8).collect();
            String::from_utf8_lossy(&bytes).into_owned()
        }
        1 => "[".repeat(size / 2) + &"]".repeat(size / 2),
        2 => {
            let mut v = valid_policy();
            let n = size / 48;
            v["centers"] = json!(
                (0..n)
                    .map(|i| [i as f64 * 1e-3, rng.unit()])
                    .collect::<Vec<_>>()
            );
            v["weights"] = json!(vec![0.5; n]);
            v.to_string()
        }
        3 => {
            // One long valid trial: the statistics pass runs over all of it.
            let n = (size / 60).max(1);
            let returns: Vec<f64> = (0..n).map(|_| rng.unit()).collect();
            let trial = TrialCurve {
                seed,
                batch_mean: returns[1..].to_vec(),
                best: returns.clone(),
                returns,
            };
            CurveFile::new(
                "custom",
                PolicyForm::Unconstrained,
                Case::SlopeModified.params().expect("case"),
                PowerSettings {
                    iterations: n - 1,
                    ..PowerSettings::paper()
                },
                vec![trial],
                Map::new(),
            )
            .to_json()
        }
        4 => {
            let keys: Map<String, Value> = (0..size / 16)
                .map(|i| (format!("k{i}"), json!(i)))
                .collect();
            let mut v = valid_policy();
            v["provenance"] = Value::Object(keys);
            v.to_string()
        }
        _ => {
            let mut v = valid_policy();
            v["format"] = json!("x".repeat(size));
            v.to_string()
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..2048)) {
        parse_both(&String::from_utf8_lossy(&bytes));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn mutated_policy_files_never_panic(
        edits in prop::collection::vec(edit(), 0..6),
        how in any::<u8>(),
        at in any::<usize>(),
        splice in splice(),
    ) {
        let text = apply(valid_policy(), &edits).to_string();
        parse_both(&damage(text, how, at, &splice));
    }

    #[test]
    fn mutated_curve_files_never_panic(
        edits in prop::collection::vec(edit(), 0..6),
        how in any::<u8>(),
        at in any::<usize>(),
        splice in splice(),
    ) {
        let text = apply(valid_curve(), &edits).to_string();
        parse_both(&damage(text, how, at, &splice));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(60))]

    #[test]
    fn inputs_up_to_a_mebibyte_answer_in_time(kind in any::<u8>(), size in 0..=MAX_INPUT, seed in any::<u64>()) {
        parse_both(&large_input(kind, size, seed));
    }
}

/// The mutations keep a fair share of the files valid, so the fuzzing also
/// reaches the checks behind the JSON syntax (the model, the basis, the weights).
#[test]
fn unmutated_bases_are_valid_files() {
    assert!(PolicyFile::from_json(&valid_policy().to_string()).is_ok());
    assert!(CurveFile::from_json(&valid_curve().to_string()).is_ok());
    assert!(PolicyFile::from_json(&large_input(2, 4096 * 48, 1)).is_ok());
    assert!(CurveFile::from_json(&large_input(3, MAX_INPUT, 1)).is_ok());
}
