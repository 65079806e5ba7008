//! The `lcl` command-line contract: JSON fields, and errors with a non-zero exit.
#![cfg(not(target_arch = "wasm32"))]

use std::process::Command;

fn lcl(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_lcl"))
        .args(args)
        .output()
        .expect("run lcl");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(args: &[&str]) -> serde_json::Value {
    let (code, stdout, stderr) = lcl(args);
    assert_eq!(code, 0, "lcl {args:?} failed: {stderr}");
    serde_json::from_str(&stdout).expect("valid JSON")
}

#[test]
fn gait_json_has_the_contract_fields() {
    let g = json(&["gait", "--json"]);
    for key in [
        "slope",
        "foot_mass",
        "fixed_point",
        "step_time",
        "eigenvalues",
        "spectral_radius",
        "stable",
        "energy",
        "impact_loss",
    ] {
        assert!(g.get(key).is_some(), "missing {key}");
    }
    assert_eq!(g["fixed_point"].as_array().map(Vec::len), Some(4));
    assert_eq!(g["stable"], true);
    let sweep = json(&["gait", "--sweep", "0.003:0.005:0.001", "--json"]);
    assert_eq!(sweep.as_array().map(Vec::len), Some(3));
}

#[test]
fn walk_and_robustness_json() {
    let w = json(&["walk", "--steps", "3", "--json"]);
    assert_eq!(w["outcome"], "walked");
    assert!(w["fall_reason"].is_null());
    let step = &w["steps"][0];
    for key in [
        "start",
        "end",
        "step_time",
        "energy_start",
        "energy_max",
        "work",
        "impact_loss",
    ] {
        assert!(step.get(key).is_some(), "missing {key}");
    }
    let fell = json(&["walk", "--state", "0.15,0.3,-4,0", "--json"]);
    assert_eq!(fell["outcome"], "fell");
    assert_eq!(fell["fall_reason"], "liftoff");
    let r = json(&["robustness", "--json"]);
    assert_eq!(r["negative"], -0.05);
    assert!(r["negative_boundary"].as_f64().is_some() && r["positive"].as_f64().is_some());
}

#[test]
fn fit_then_walk_with_the_policy_file() {
    let path = std::env::temp_dir().join(format!("lcl-cli-test-{}.json", std::process::id()));
    let p = path.to_str().expect("utf-8 path");
    let f = json(&[
        "fit",
        "--case",
        "slope-modified",
        "--param",
        "pf",
        "--out",
        p,
        "--json",
    ]);
    for key in [
        "case",
        "param",
        "n_centers",
        "n_initial_conditions",
        "n_converged",
        "n_samples",
        "rms_error",
        "pf_budget",
        "seconds",
    ] {
        assert!(f.get(key).is_some(), "missing {key}");
    }
    assert_eq!(f["n_initial_conditions"], 1281);
    let w = json(&["walk", "--policy", p, "--steps", "10", "--json"]);
    assert_eq!(
        w["outcome"], "walked",
        "the slope-modified PF policy walks on flat ground"
    );
    let _ = std::fs::remove_file(&path);
}

/// `lcl learn` on the slope-modified PF case with extra arguments.
fn learn<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = vec!["learn", "--case", "slope-modified", "--param", "pf"];
    v.extend_from_slice(extra);
    v
}

#[test]
fn bad_input_is_a_clear_error() {
    for (args, needle) in [
        (vec!["walk", "--state", "1,2,3"], "four"),
        (vec!["walk", "--foot-mass", "-1"], "foot mass"),
        (vec!["walk", "--slope", "NaN"], "slope"),
        (vec!["gait", "--slope", "-0.002"], "no fixed point"),
        (
            vec!["walk", "--policy", "/nonexistent/policy.json"],
            "cannot read",
        ),
        (vec!["fit", "--case", "custom", "--param", "pf"], "custom"),
        (
            vec![
                "learn",
                "--case",
                "reference",
                "--param",
                "pf",
                "--elite",
                "200",
            ],
            "elite",
        ),
        // Huge counts are refused before any allocation or work.
        (learn(&["--trials", "18446744073709551615"]), "--trials"),
        (learn(&["--batch", "100000000000"]), "batch"),
        (learn(&["--horizon", "18446744073709551615"]), "horizon"),
        (
            learn(&["--iterations", "18446744073709551615"]),
            "iterations",
        ),
        (
            learn(&["--seed", "18446744073709551615", "--trials", "2"]),
            "seed",
        ),
        (learn(&["--foot-mass", "-0.1"]), "foot mass"),
        (learn(&["--out", "/nonexistent/p.json"]), "cannot write"),
        (vec!["sweep", "--trials", "0"], "--trials"),
        (
            vec!["sweep", "--out", "/nonexistent/s.json"],
            "cannot write",
        ),
    ] {
        let (code, _, stderr) = lcl(&args);
        assert_ne!(code, 0, "{args:?} should fail");
        assert!(stderr.contains(needle), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    }
}

#[test]
fn learn_json_has_n_plus_one_returns() {
    let l = json(&[
        "learn",
        "--case",
        "slope-modified",
        "--param",
        "unconstrained",
        "--iterations",
        "2",
        "--trials",
        "2",
        "--batch",
        "10",
        "--elite",
        "3",
        "--seed",
        "4",
        "--variance-start",
        "1e-8",
        "--variance-end",
        "1e-13",
        "--json",
    ]);
    let trials = l["trials"].as_array().expect("trials");
    assert_eq!(trials.len(), 2);
    assert_eq!(trials[1]["seed"], 5);
    assert_eq!(trials[0]["returns"].as_array().map(Vec::len), Some(3));
    assert_eq!(l["mean"].as_array().map(Vec::len), Some(3));
    assert_eq!(trials[0]["best_policy"]["format"], "limit-cycle-lab/policy");
}

#[test]
fn a_failed_run_leaves_out_files_as_they_were() {
    // `--out` is checked before the work; a run that fails after the check
    // must neither leave a new empty file nor touch an existing one.
    let dir = std::env::temp_dir().join(format!("lcl-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let fresh = dir.join("new.json");
    let old = dir.join("old.json");
    std::fs::write(&old, "earlier results").expect("write");
    for path in [&fresh, &old] {
        let p = path.to_str().expect("utf-8 path");
        let (code, _, stderr) = lcl(&[
            "learn",
            "--case",
            "reference",
            "--param",
            "pf",
            "--elite",
            "200",
            "--out",
            p,
        ]);
        assert_ne!(code, 0);
        assert!(stderr.contains("elite"), "{stderr}");
    }
    assert!(!fresh.exists(), "a failed run left {}", fresh.display());
    assert_eq!(
        std::fs::read_to_string(&old).expect("read"),
        "earlier results"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
