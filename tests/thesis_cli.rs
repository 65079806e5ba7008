//! The `lcl` contracts of issue 16: Table 1's new criteria in `reproduce
//! --json`, virtual gravity, the swing-leg push, learning from zero, the
//! per-sample weights, and sharded runs that merge into the unsharded output.
#![cfg(not(target_arch = "wasm32"))]

#[path = "cli/run.rs"]
#[allow(dead_code)] // shared with tests/cli.rs, which reads every field
mod run;

/// `lcl ARGS` that must succeed: its stdout.
fn ok(args: &[&str]) -> String {
    let o = run::run(args, 600);
    assert!(!o.timed_out, "lcl {args:?} ran over 10 minutes");
    assert_eq!(o.code, Some(0), "lcl {args:?} failed: {}", o.stderr);
    o.stdout
}

fn json(args: &[&str]) -> serde_json::Value {
    serde_json::from_str(&ok(args)).expect("valid JSON")
}

/// `lcl ARGS` that must fail with `needle` in its message.
fn fails(args: &[&str], needle: &str) {
    let o = run::run(args, 120);
    assert_ne!(o.code, Some(0), "{args:?} should fail");
    assert!(o.stderr.contains(needle), "{args:?}: {}", o.stderr);
    assert!(!o.stderr.contains("panicked"), "{args:?}: {}", o.stderr);
}

#[test]
fn reproduce_json_has_the_limit_cycle_criteria() {
    let r = json(&["reproduce", "--quick", "--json"]);
    assert_eq!(r["select"], "updated");
    let rows = r["rows"].as_array().expect("rows");
    assert_eq!(rows.len(), 15, "3 cases × (2 forms × 2 + virtual gravity)");
    for row in rows {
        for key in [
            "case",
            "param",
            "policy",
            "walks",
            "energy_bound",
            "pf_budget",
            "work",
        ] {
            assert!(row.get(key).is_some(), "missing {key}: {row}");
        }
        for key in ["max_velocity_disturbance", "thesis", "retries"] {
            assert!(row.get(key).is_some(), "missing {key}: {row}");
        }
        assert!(row["limit_cycle"].is_boolean() && row["walks_10"] == row["walks"]);
        let lc = &row["lc"];
        assert_eq!(lc.is_null(), row["limit_cycle"] == false, "{row}");
        if !lc.is_null() {
            assert_eq!(lc["fixed_point"].as_array().map(Vec::len), Some(4));
            for key in [
                "step_time",
                "spectral_radius",
                "energy_bound",
                "work",
                "impact_loss",
            ] {
                assert!(lc[key].is_number(), "lc.{key}: {lc}");
            }
        }
        // Swing-leg retraction at the cycle's heel strike, consistent with its signs.
        let ret = &row["retraction"];
        assert_eq!(ret, &lc["retraction"], "{row}");
        if !lc.is_null() {
            let f = |k: &str| ret[k].as_f64().unwrap_or_else(|| panic!("{k}: {ret}"));
            let (phi, phi_dot, rate) = (f("phi"), f("phi_dot"), f("swing_leg_rate"));
            assert!(phi < 0.0, "heel strike with the swing foot ahead: {ret}");
            assert_eq!(ret["inter_leg_closing"], phi * phi_dot < 0.0, "{ret}");
            assert_eq!(ret["swing_leg_backward"], rate < 0.0, "{ret}");
            let (angle, time) = (f("closing_angle"), f("closing_time"));
            assert_eq!(ret["inter_leg_closing"], angle > 0.0, "{ret}");
            assert!(
                angle >= 0.0 && time >= 0.0 && (angle > 0.0) == (time > 0.0),
                "{ret}"
            );
        }
        match row["policy"].as_str() {
            Some("learned") => {
                assert!(row["trial"].as_u64().is_some_and(|t| t < 2), "{row}");
                assert!(
                    row["iteration"]
                        .as_u64()
                        .is_some_and(|i| (1..=5).contains(&i))
                );
                let over = &row["over_trials"];
                for key in [
                    "limit_cycle",
                    "lc_energy_bound",
                    "lc_work",
                    "max_velocity_disturbance",
                    "lc_phi_dot_heel_strike",
                    "lc_swing_leg_rate",
                    "lc_inter_leg_closing",
                    "lc_closing_angle",
                ] {
                    assert!(over[key].get("mean").is_some() && over[key].get("std").is_some());
                }
                assert_eq!(over["walks_10"]["n"], 2);
                // Each trial's retraction; the best trial's is the row's, and
                // the over-trials swing-leg rate is their mean.
                let per = row["per_trial"].as_array().expect("per_trial");
                assert_eq!(per.len(), 2, "{row}");
                for (t, p) in per.iter().enumerate() {
                    assert_eq!(p["trial"], t as u64, "{p}");
                    assert!(p["return"].is_number() && p["limit_cycle"].is_boolean());
                    assert_eq!(p["retraction"].is_null(), p["limit_cycle"] == false);
                }
                let best = &per[row["trial"].as_u64().expect("trial") as usize];
                assert_eq!(best["retraction"], row["retraction"], "{row}");
                assert_eq!(best["return"], row["return"], "{row}");
                let rates: Vec<f64> = per
                    .iter()
                    .filter_map(|p| p["retraction"]["swing_leg_rate"].as_f64())
                    .collect();
                let mean = rates.iter().sum::<f64>() / rates.len() as f64;
                let over_mean = over["lc_swing_leg_rate"]["mean"].as_f64();
                assert!(
                    rates.is_empty() || over_mean.is_some_and(|m| (m - mean).abs() < 1e-12),
                    "{over_mean:?} vs {mean}"
                );
            }
            Some("virtual-gravity") => {
                assert_eq!(row["param"], "virtual-gravity");
                assert_eq!(row["virtual_slope"], 0.004);
                assert!(row["thesis"].is_null());
            }
            Some("initial") => assert!(row.get("trial").is_none()),
            other => panic!("policy {other:?}"),
        }
    }
    // The fitted slope-modified rows reach a cycle whose work replaces the impact loss.
    let pf = &rows[7];
    assert_eq!(
        (pf["case"].as_str(), pf["param"].as_str()),
        (Some("slope-modified"), Some("pf"))
    );
    let lc = &pf["lc"];
    let (w, loss) = (
        lc["work"].as_f64().expect("work"),
        lc["impact_loss"].as_f64().expect("loss"),
    );
    assert!((w - loss).abs() < 1e-8, "{lc}");
}

#[test]
fn best_seen_may_return_the_initial_policy() {
    let r = json(&["reproduce", "--quick", "--json", "--select", "best-seen"]);
    assert_eq!(r["select"], "best-seen");
    let learned: Vec<_> = r["rows"]
        .as_array()
        .expect("rows")
        .iter()
        .filter(|x| x["policy"] == "learned")
        .collect();
    assert!(
        learned.iter().any(|x| x["iteration"] == 0),
        "with the paper's σ² some best-seen policy is the initial one"
    );
}

#[test]
fn virtual_gravity_gives_the_passive_gait_of_its_slope() {
    let passive = json(&["gait", "--tight", "--slope", "0.006", "--json"]);
    let vg = json(&["gait", "--tight", "--virtual-gravity", "0.006", "--json"]);
    assert_eq!(vg["slope"], 0.0);
    assert_eq!(vg["virtual_slope"], 0.006);
    for k in 0..4 {
        let (a, b) = (&vg["fixed_point"][k], &passive["fixed_point"][k]);
        assert!(
            (a.as_f64().expect("x") - b.as_f64().expect("x")).abs() < 1e-8,
            "{a} {b}"
        );
    }
    let w = json(&[
        "walk",
        "--virtual-gravity",
        "0.004",
        "--steps",
        "20",
        "--json",
    ]);
    assert_eq!(w["outcome"], "walked");
    let r = json(&["robustness", "--virtual-gravity", "0.004", "--json"]);
    assert_eq!(
        r["negative"], -0.05,
        "the passive walker's −0.05, now on flat ground"
    );
    fails(
        &["walk", "--virtual-gravity", "0.004", "--policy", "p.json"],
        "two controllers",
    );
    fails(&["gait", "--virtual-gravity", "0.9"], "virtual slope");
    fails(
        &[
            "gait",
            "--virtual-gravity",
            "0.004",
            "--sweep",
            "0.001:0.002:0.001",
        ],
        "--sweep",
    );
    fails(&["reproduce", "--virtual-gravity", "0.9"], "virtual slope");
}

#[test]
fn the_swing_leg_push_scales_phi_dot() {
    let w = json(&[
        "walk",
        "--steps",
        "1",
        "--disturb",
        "phi-dot",
        "--disturbance",
        "1",
        "--json",
    ]);
    assert_eq!(w["steps"][0]["start"][3], 0.0, "φ̇ ← φ̇ (1 − 1) = 0");
    assert_eq!(w["steps"][0]["start"][2], -0.4942);
    let r = json(&["robustness", "--disturb", "phi-dot", "--json"]);
    assert_eq!(r["disturb"], "phi-dot");
    assert_ne!(
        r["negative_boundary"],
        json(&["robustness", "--json"])["negative_boundary"]
    );
    fails(&["walk", "--disturb", "psi-dot"], "theta-dot or phi-dot");
}

#[test]
fn learning_from_zero_starts_without_torque() {
    let args = [
        "learn",
        "--case",
        "slope-modified",
        "--param",
        "pf",
        "--iterations",
        "1",
        "--batch",
        "4",
        "--elite",
        "2",
        "--json",
    ];
    let zero = json(&[&args[..], &["--from", "zero"]].concat());
    let fit = json(&args);
    assert_eq!(zero["from"], "zero");
    assert_eq!(fit["from"], "fit");
    let j0 = |v: &serde_json::Value| v["trials"][0]["returns"][0].as_f64().expect("J0");
    assert!(
        j0(&zero) < j0(&fit),
        "no torque on flat ground earns less: {} vs {}",
        j0(&zero),
        j0(&fit)
    );
    let policy = &zero["trials"][0]["best_policy"];
    assert_eq!(policy["provenance"]["learning"]["from"], "zero");
}

#[test]
fn the_sample_weights_are_an_option_of_fit() {
    let plain = json(&["fit", "--case", "slope-modified", "--param", "pf", "--json"]);
    let weighted = json(&[
        "fit",
        "--case",
        "slope-modified",
        "--param",
        "pf",
        "--sample-weights",
        "1,0.1",
        "--json",
    ]);
    assert_ne!(plain["rms_error"], weighted["rms_error"]);
    fails(
        &[
            "fit",
            "--case",
            "slope-modified",
            "--param",
            "pf",
            "--sample-weights",
            "1,0",
        ],
        "positive",
    );
    fails(
        &[
            "fit",
            "--case",
            "slope-modified",
            "--param",
            "pf",
            "--sample-weights",
            "1",
        ],
        "LP,LE",
    );
}

/// Drops the lines that hold a run's time, which the parts and the whole
/// run need not share.
fn without_seconds(text: &str) -> String {
    text.lines()
        .filter(|l| !l.contains("\"seconds\""))
        // The table's footer "12.3 s. …".
        .filter(|l| {
            l.split_once(" s. ")
                .is_none_or(|(t, _)| t.parse::<f64>().is_err())
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// `cmd` run whole and in N parts merged, for N = 1, 2, 3: the same output,
/// JSON and table, to the bit (the seconds aside).
fn merged_equals_whole(cmd: &[&str], dir: &std::path::Path) {
    let whole_json = ok(&[cmd, &["--json"]].concat());
    let whole_table = ok(cmd);
    for n in 1..=3 {
        let mut parts = Vec::new();
        for k in 1..=n {
            let path = dir.join(format!("{}-{k}-of-{n}.json", cmd[0]));
            let p = path.to_str().expect("utf-8").to_owned();
            let shard = format!("{k}/{n}");
            ok(&[cmd, &["--shard", &shard, "--out", &p]].concat());
            parts.push(p);
        }
        parts.reverse(); // any order
        let merge: Vec<&str> = std::iter::once("merge")
            .chain(parts.iter().map(String::as_str))
            .collect();
        let json = ok(&[&merge[..], &["--json"]].concat());
        assert_eq!(
            without_seconds(&json),
            without_seconds(&whole_json),
            "{cmd:?}, N = {n}"
        );
        assert_eq!(
            without_seconds(&ok(&merge)),
            without_seconds(&whole_table),
            "{cmd:?}, N = {n}"
        );
        if n == 3 {
            fails(&merge[..2], "missing");
            let twice: Vec<&str> = [&merge[..], &merge[1..2]].concat();
            fails(&twice, "twice");
        }
    }
}

#[test]
fn sharded_runs_merge_into_the_unsharded_output() {
    let dir = std::env::temp_dir().join(format!("lcl-shards-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    merged_equals_whole(&["sweep", "--trials", "2", "--iterations", "1"], &dir);
    merged_equals_whole(&["reproduce", "--quick"], &dir);
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "{}").expect("write");
    fails(
        &["merge", bad.to_str().expect("utf-8")],
        "not a valid part file",
    );
    fails(&["sweep", "--shard", "1/2"], "--out");
    fails(&["sweep", "--shard", "3/2", "--json"], "K/N");
    let _ = std::fs::remove_dir_all(&dir);
}
