//! The memory a file's parse needs is a small multiple of its size: files of
//! the 64 MiB cap, parsed straight into typed structs (no tree of JSON
//! values), measured by the peak resident set of this process (`VmHWM`, reset
//! through `/proc/self/clear_refs`). One test per binary, so nothing else runs
//! beside it. Linux only.
#![cfg(target_os = "linux")]

mod common;

use common::random_policy_json;
use limit_cycle_lab::control::PolicyForm;
use limit_cycle_lab::learn::{CurveFile, PowerSettings, TrialCurve};
use limit_cycle_lab::model::Case;
use limit_cycle_lab::synthesis::file_text::MAX_FILE_BYTES;
use limit_cycle_lab::synthesis::policy_file::PolicyFile;
use serde_json::{Map, Value, json};

/// A `kB` field of `/proc/self/status`, in bytes.
fn status_bytes(field: &str) -> usize {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    let line = status
        .lines()
        .find(|l| l.starts_with(field))
        .unwrap_or_else(|| panic!("no {field}"));
    let kb: usize = line
        .split_whitespace()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .expect("a number of kB");
    kb * 1024
}

/// The peak resident memory that `f` adds to what is resident now, bytes.
fn peak_added(f: impl FnOnce()) -> usize {
    // "5" resets the peak (VmHWM) to the current resident set.
    std::fs::write("/proc/self/clear_refs", "5").expect("reset the peak");
    let before = status_bytes("VmRSS:");
    f();
    status_bytes("VmHWM:").saturating_sub(before)
}

/// `v` with its provenance replaced, as text padded to exactly `MAX_FILE_BYTES`
/// by a string of `'x'` under the key "padding".
fn at_cap(mut v: Value) -> String {
    v["provenance"] = json!({"padding": ""});
    let bare = v.to_string().len();
    v["provenance"]["padding"] = json!("x".repeat(MAX_FILE_BYTES - bare));
    let text = v.to_string();
    assert_eq!(text.len(), MAX_FILE_BYTES);
    text
}

/// A curve file of 8 trials whose returns fill the cap ("0.5," each).
fn curve_at_cap() -> String {
    // 8 trials of three lists of n numbers, and the mean and std: 26 n numbers.
    let n = MAX_FILE_BYTES / 110;
    let trial = |seed| TrialCurve {
        seed,
        returns: vec![0.5; n],
        batch_mean: vec![0.5; n - 1],
        best: vec![0.5; n],
    };
    let settings = PowerSettings {
        iterations: n - 1,
        ..PowerSettings::paper()
    };
    let params = Case::SlopeModified.params().expect("case");
    let file = CurveFile::new(
        "custom",
        PolicyForm::Pf,
        params,
        settings,
        (0..8).map(trial).collect(),
        Map::new(),
    );
    let text = serde_json::to_string(&file).expect("json");
    assert!(text.len() <= MAX_FILE_BYTES, "{} bytes", text.len());
    text
}

#[test]
fn files_at_the_size_cap_parse_in_a_small_multiple_of_their_size() {
    let policy: Value = serde_json::from_str(&random_policy_json(50, 0.3, 1)).expect("json");
    // A 64 MiB string in the provenance: legal, and held once more as a String.
    let legal = at_cap(policy.clone());
    let added = peak_added(|| assert!(PolicyFile::from_json(&legal).is_ok()));
    println!("policy with a 64 MiB string: {added} bytes added at peak");
    assert!(
        added < 2 * MAX_FILE_BYTES,
        "policy with a 64 MiB string: {added} bytes"
    );
    drop(legal);
    // 33 M characters of zeros in the provenance (the file): a tree
    // of them took 1.1 GB; they are refused after 65,536 values.
    let mut zeros = policy;
    let n = (MAX_FILE_BYTES - zeros.to_string().len() - 100) / 2;
    zeros["provenance"] = json!({"zeros": vec![0; n]});
    let zeros = zeros.to_string();
    assert!(zeros.len() <= MAX_FILE_BYTES);
    let added = peak_added(|| assert!(PolicyFile::from_json(&zeros).is_err()));
    println!(
        "policy of {} bytes of zeros: {added} bytes added at peak",
        zeros.len()
    );
    assert!(
        added < MAX_FILE_BYTES / 8,
        "policy of 33 M zeros: {added} bytes"
    );
    drop(zeros);
    // Numbers of a curve parse to 8 bytes each from 4 characters or more.
    let curve = curve_at_cap();
    let added = peak_added(|| {
        let parsed = CurveFile::from_json(&curve);
        assert!(parsed.is_ok(), "{:?}", parsed.err());
    });
    println!(
        "curve of {} bytes: {added} bytes added at peak",
        curve.len()
    );
    assert!(
        added < 4 * curve.len(),
        "curve of {} bytes: {added} bytes",
        curve.len()
    );
}
