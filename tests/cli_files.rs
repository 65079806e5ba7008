//! The CLI's files under a hostile user (issue "Reliability II"), each row
//! against the built binary: parts of absurd shard counts, bad values and
//! inconsistent settings refused by field; `--out` whole or not at all on a
//! full disk (a file-size limit, `ulimit -f`), with two writers, to a FIFO;
//! `figures` interrupted by a real SIGINT; a 64 MiB policy under a 1 GB
//! address-space limit.
#![cfg(target_os = "linux")]

#[path = "cli/run.rs"]
mod run;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

use serde_json::{Value, json};

/// A fresh temporary directory, removed at the end.
fn temp_dir() -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix("lcl-cli-files-")
        .tempdir()
        .expect("temp dir")
}

fn path_str(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// `lcl ARGS` within `secs`: the outcome, checked for no panic or abort.
fn lcl(args: &[&str], secs: u64) -> run::Outcome {
    let o = run::run(args, secs);
    assert!(!o.timed_out, "lcl {args:?} ran over {secs} s");
    assert_clean(args, &o);
    o
}

/// Exit 0 or 1, never a panic (101), an abort (134) or a signal.
fn assert_clean(what: &[&str], o: &run::Outcome) {
    assert!(
        matches!(o.code, Some(0 | 1)),
        "lcl {what:?}: exit {:?}\n{}",
        o.code,
        o.stderr
    );
    assert!(
        !o.stderr.contains("panicked") && !o.stderr.contains("backtrace"),
        "lcl {what:?}: {}",
        o.stderr
    );
}

/// `lcl ARGS` under a shell line run first (`ulimit …`).
fn lcl_under(limit: &str, args: &[&str], secs: u64) -> run::Outcome {
    let mut cmd = Command::new("sh");
    cmd.arg("-c")
        .arg(format!("{limit} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_lcl"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped());
    let o = run::finish(cmd, Duration::from_secs(secs));
    assert!(
        !o.timed_out,
        "lcl {args:?} under {limit:?} ran over {secs} s"
    );
    assert_clean(args, &o);
    o
}

/// Shards 1/2 and 2/2 of `cmd` as part files in `dir`, named `name1.json`, `name2.json`.
fn parts(dir: &Path, name: &str, cmd: &[&str]) -> [PathBuf; 2] {
    [1, 2].map(|k| {
        let p = dir.join(format!("{name}{k}.json"));
        let shard = format!("{k}/2");
        let args = [cmd, &["--shard", &shard, "--out", path_str(&p)]].concat();
        let o = lcl(&args, 600);
        assert_eq!(o.code, Some(0), "{args:?}: {}", o.stderr);
        p
    })
}

const SWEEP: &[&str] = &["sweep", "--trials", "2", "--iterations", "2"];
const REPRODUCE: &[&str] = &["reproduce", "--quick"];

fn read_json(p: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(p).expect("read")).expect("JSON")
}

/// `lcl merge first edited` where `edited` is `part` changed by `edit`: its stderr.
fn merge_refused(dir: &Path, first: &Path, part: &Value, edit: impl FnOnce(&mut Value)) -> String {
    let mut v = part.clone();
    edit(&mut v);
    let bad = dir.join("edited.json");
    std::fs::write(&bad, v.to_string()).expect("write");
    let o = lcl(&["merge", path_str(first), path_str(&bad)], 60);
    assert_eq!(o.code, Some(1), "accepted: {}", o.stdout);
    let line = o.stderr.trim_end();
    assert!(
        line.starts_with(&format!("error: {}: ", bad.display())) && !line.contains('\n'),
        "{line}"
    );
    line.to_owned()
}

#[test]
fn parts_are_read_through_one_typed_schema() {
    let dir = temp_dir();
    let [p1, p2] = parts(dir.path(), "p", SWEEP);
    let [r1, r2] = parts(dir.path(), "r", REPRODUCE);
    let (sweep2, repro2) = (read_json(&p2), read_json(&r2));
    assert_eq!(sweep2["crate_version"], env!("CARGO_PKG_VERSION"));
    let refused = |part: &Value, first: &Path, edit: &dyn Fn(&mut Value), needle: &str| {
        let e = merge_refused(dir.path(), first, part, edit);
        assert!(e.contains(needle), "{needle:?} not in {e}");
    };
    // Rows 1 and 2: N from a file is held to 1 ≤ K ≤ N ≤ 10000 before any allocation.
    for n in [
        json!(18446744073709551615_u64),
        json!(1u64 << 62),
        json!(1_000_000_000_000_u64),
    ] {
        let cut = |v: &mut Value| {
            v["shard"] = json!([1, n.clone()]);
            v["units"] = json!([v["units"][0].clone()]);
        };
        refused(&sweep2, &p1, &cut, "field \"shard\"");
    }
    // Row 7: values of the wrong type or out of range.
    let units = sweep2["units"].as_array().expect("units").len();
    for bad in [json!(null), json!("x")] {
        let all = move |v: &mut Value| {
            for i in 0..units {
                v["units"][i][1] = bad.clone();
            }
        };
        refused(&sweep2, &p1, &all, "not a valid part file: invalid type");
    }
    refused(
        &sweep2,
        &p1,
        &|v| v["units"][0][1]["best_return"] = json!("999"),
        "invalid type: string \"999\"",
    );
    refused(
        &sweep2,
        &p1,
        &|v| v["units"][0][1]["limit_cycle"] = json!("yes"),
        "expected a boolean",
    );
    refused(
        &sweep2,
        &p1,
        &|v| v["units"][1][1]["best_return"] = json!(1.7e308),
        "field \"units[1].best_return\" is 1.7e308, outside [0, 10]",
    );
    refused(
        &sweep2,
        &p1,
        &|v| v["units"][0][1]["work_per_step"] = json!(-1e300),
        "work_per_step",
    );
    refused(
        &sweep2,
        &p1,
        &|v| v["units"][0][1]["colour"] = json!(1),
        "unknown field `colour`",
    );
    // Row 8: settings that contradict the units, both parts edited alike.
    for (edit, needle) in [
        (
            json!({"trials": 0, "iterations": 2}),
            "trials is 0, --trials takes 1 to 10000",
        ),
        (
            json!({"trials": 3, "iterations": 2}),
            "field \"total_units\": is 96, but the settings give 144",
        ),
        (json!({"trials": {}, "iterations": 2}), "invalid type: map"),
    ] {
        let both = [(read_json(&p1), "a.json"), (sweep2.clone(), "b.json")].map(|(mut v, name)| {
            v["config"] = edit.clone();
            let path = dir.path().join(name);
            std::fs::write(&path, v.to_string()).expect("write");
            path
        });
        let o = lcl(&["merge", path_str(&both[0]), path_str(&both[1])], 60);
        assert_eq!(o.code, Some(1), "{needle}: accepted");
        let named = format!("error: {}: ", both[0].display());
        assert!(
            o.stderr.starts_with(&named) && o.stderr.contains(needle),
            "{needle}: {}",
            o.stderr
        );
    }
    refused(
        &sweep2,
        &p1,
        &|v| v["total_units"] = json!(4),
        "field \"total_units\": is 4",
    );
    refused(
        &repro2,
        &r1,
        &|v| v["config"]["trials"] = json!(3),
        "but quick = true runs 2 × 5",
    );
    refused(
        &repro2,
        &r1,
        &|v| v["units"][0][1]["criteria"]["retries"] = json!(1_000_000_000),
        "retries",
    );
    refused(
        &repro2,
        &r1,
        &|v| v["units"][0][1]["criteria"]["limit_cycle"] = json!(false),
        "limit_cycle must say",
    );
    refused(
        &repro2,
        &r1,
        &|v| {
            let rest: Vec<Value> = v["units"].as_array().expect("units")[1..].to_vec();
            v["units"] = json!(rest);
        },
        "holds 9 units, but shard 2/2 has 10",
    );
    refused(
        &repro2,
        &p1,
        &|_| (),
        "field \"command\": is \"reproduce\", expected \"sweep\"",
    );
    // Parts of another build, another version, a repeated key.
    refused(
        &sweep2,
        &p1,
        &|v| v["crate_version"] = json!("0.0.9"),
        "field \"crate_version\" is \"0.0.9\"",
    );
    refused(
        &sweep2,
        &p1,
        &|v| v["version"] = json!(1),
        "field \"version\" is 1",
    );
    let text = std::fs::read_to_string(&p2).expect("read").replacen(
        "\"seconds\":",
        "\"seconds\": 1, \"seconds\":",
        1,
    );
    let dup = dir.path().join("dup.json");
    std::fs::write(&dup, text).expect("write");
    let o = lcl(&["merge", path_str(&p1), path_str(&dup)], 60);
    assert!(
        o.code == Some(1) && o.stderr.contains("duplicate field `seconds`"),
        "{}",
        o.stderr
    );
    // The untouched parts still merge.
    assert_eq!(
        lcl(&["merge", path_str(&p1), path_str(&p2)], 60).code,
        Some(0)
    );
    assert_eq!(
        lcl(&["merge", path_str(&r1), path_str(&r2)], 60).code,
        Some(0)
    );
}

/// Regular files left in `dir` (names).
fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("list")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn an_out_file_appears_whole_or_not_at_all() {
    let dir = temp_dir();
    let [p1, p2] = parts(dir.path(), "p", SWEEP);
    let [r1, r2] = parts(dir.path(), "r", REPRODUCE);
    let out = dir.path().join("out");
    std::fs::create_dir(&out).expect("dir");
    // Rows 3 and 4: a write over a 4 KiB file-size limit (the merged sweep
    // is ~25 KB) fails with a message; an old file is untouched, a new one absent.
    let old = out.join("e.json");
    std::fs::write(&old, "earlier results").expect("write");
    for target in [old.clone(), out.join("new.json")] {
        let args = [
            "merge",
            path_str(&p1),
            path_str(&p2),
            "--out",
            path_str(&target),
        ];
        let o = lcl_under("ulimit -f 8", &args, 60);
        assert_eq!(o.code, Some(1), "{}", o.stderr);
        assert!(o.stderr.contains("File too large"), "{}", o.stderr);
        assert!(
            o.stdout.is_empty(),
            "a table was printed before the failed write"
        );
    }
    assert_eq!(
        std::fs::read_to_string(&old).expect("read"),
        "earlier results"
    );
    assert_eq!(
        entries(&out),
        ["e.json"],
        "no new or temporary file is left"
    );
    // Row 5: two writers to one --out leave one of the two results whole.
    let shared = out.join("c.json");
    let sweep_json = lcl(&["merge", path_str(&p1), path_str(&p2), "--json"], 60).stdout;
    let repro_json = lcl(&["merge", path_str(&r1), path_str(&r2), "--json"], 60).stdout;
    let results = [without_seconds(&sweep_json), without_seconds(&repro_json)];
    for round in 0..100 {
        let spawn = |a: &Path, b: &Path| {
            run::command(&[
                "merge",
                path_str(a),
                path_str(b),
                "--out",
                path_str(&shared),
            ])
            .stdout(Stdio::null())
            .spawn()
            .expect("spawn")
        };
        let (mut x, mut y) = (spawn(&p1, &p2), spawn(&r1, &r2));
        assert!(x.wait().expect("wait").success() && y.wait().expect("wait").success());
        let text = std::fs::read_to_string(&shared).expect("read");
        assert!(
            results.contains(&without_seconds(&text)),
            "round {round}: a mixed file"
        );
    }
    assert_eq!(entries(&out), ["c.json", "e.json"]);
}

/// The JSON text without its "seconds" (the time differs between runs).
fn without_seconds(text: &str) -> Value {
    let mut v: Value = serde_json::from_str(text).expect("JSON");
    v.as_object_mut().expect("object").remove("seconds");
    v
}

#[test]
fn out_to_a_fifo_a_device_or_a_directory_is_refused_before_the_work() {
    let dir = temp_dir();
    let fifo = dir.path().join("f");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .expect("mkfifo")
            .success()
    );
    // Row 6: the check opened the FIFO, and the write then blocked for ever.
    for (target, kind) in [
        (path_str(&fifo), "a FIFO"),
        ("/dev/null", "a device"),
        (path_str(dir.path()), "a directory"),
    ] {
        let o = lcl(
            &[
                "fit",
                "--case",
                "slope-modified",
                "--param",
                "pf",
                "--out",
                target,
            ],
            20,
        );
        assert_eq!(o.code, Some(1));
        assert!(
            o.stderr.contains(&format!(
                "cannot write {target}: not a regular file ({kind})"
            )),
            "{}",
            o.stderr
        );
    }
}

#[test]
fn an_interrupted_figures_run_leaves_the_old_folder_or_none() {
    let dir = temp_dir();
    // Row 10: SIGINT after 2 s, while the figures are computed.
    let old = dir.path().join("old");
    std::fs::create_dir(&old).expect("dir");
    std::fs::write(old.join("index.json"), "{\"earlier\": true}").expect("write");
    std::fs::write(old.join("fig02_basin.svg"), "<svg/>").expect("write");
    for (out, expected) in [
        (old.clone(), vec!["fig02_basin.svg", "index.json"]),
        (dir.path().join("new"), vec![]),
    ] {
        // SIGINT while the figures are computed: a fast machine may finish
        // `--quick` before a late signal, so the delay shrinks until one lands.
        let interrupted = [1000, 300, 100, 30, 10].into_iter().any(|ms| {
            let mut child = run::command(&["figures", "--quick", "--out", path_str(&out)])
                .spawn()
                .expect("spawn");
            std::thread::sleep(Duration::from_millis(ms));
            let killed = Command::new("kill")
                .args(["-INT", &child.id().to_string()])
                .status()
                .expect("kill");
            assert!(killed.success());
            let finished = child.wait().expect("wait").success();
            if finished && !expected.is_empty() {
                // It replaced the old folder: put the old one back for the next try.
                std::fs::remove_dir_all(&out).expect("remove");
                std::fs::create_dir(&out).expect("dir");
                std::fs::write(out.join("index.json"), "{\"earlier\": true}").expect("write");
                std::fs::write(out.join("fig02_basin.svg"), "<svg/>").expect("write");
            } else if finished {
                std::fs::remove_dir_all(&out).expect("remove");
            }
            !finished
        });
        assert!(interrupted, "figures finished before every signal");
        if expected.is_empty() {
            assert!(!out.exists(), "an interrupted run left {}", out.display());
        } else {
            assert_eq!(entries(&out), expected);
            assert_eq!(
                std::fs::read_to_string(out.join("index.json")).expect("read"),
                "{\"earlier\": true}"
            );
        }
    }
    assert_eq!(entries(dir.path()), ["old"], "no temporary folder is left");
    // A folder that holds anything but figures is refused, before the work.
    std::fs::write(old.join("notes.txt"), "mine").expect("write");
    let o = lcl(&["figures", "--quick", "--out", path_str(&old)], 20);
    assert!(
        o.code == Some(1) && o.stderr.contains("\"notes.txt\""),
        "{}",
        o.stderr
    );
}

#[test]
fn a_64_mib_policy_is_read_in_bounded_memory() {
    let dir = temp_dir();
    let plain = dir.path().join("p.json");
    let o = lcl(
        &[
            "fit",
            "--case",
            "slope-modified",
            "--param",
            "pf",
            "--out",
            path_str(&plain),
        ],
        300,
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
    let mut v = read_json(&plain);
    let cap = 64 * 1024 * 1024;
    // Row 11: 33 M characters of zeros in the provenance took 1.1 GB; under a
    // 1 GB address-space limit the read aborted. Now: refused at 65,536 values.
    let n = (cap - v.to_string().len() - 100) / 2;
    v["provenance"]["zeros"] = json!(vec![0; n]);
    let zeros = dir.path().join("zeros.json");
    std::fs::write(&zeros, v.to_string()).expect("write");
    let limit = "ulimit -v 1000000";
    let o = lcl_under(
        limit,
        &["walk", "--policy", path_str(&zeros), "--steps", "1"],
        60,
    );
    assert_eq!(o.code, Some(1));
    assert!(
        o.stderr.contains("provenance holds more than 65536 values"),
        "{}",
        o.stderr
    );
    // The largest legal file: a provenance string up to the 64 MiB cap.
    v["provenance"]["zeros"] = json!("");
    let pad = cap - v.to_string().len();
    v["provenance"]["zeros"] = json!("0".repeat(pad));
    let big = dir.path().join("big.json");
    std::fs::write(&big, v.to_string()).expect("write");
    assert_eq!(std::fs::metadata(&big).expect("meta").len(), cap as u64);
    let o = lcl_under(
        limit,
        &["walk", "--policy", path_str(&big), "--steps", "1"],
        60,
    );
    assert_eq!(o.code, Some(0), "{}", o.stderr);
}

#[test]
fn every_decade_of_foot_mass_has_a_gait_with_both_tolerances() {
    // Row 9: "no fixed point found: Newton did not converge".
    for m in ["1", "1e-1", "1e-3", "1e-7", "1e-8", "1e-9"] {
        for tight in [false, true] {
            let mut args = vec!["gait", "--foot-mass", m, "--json"];
            if tight {
                args.push("--tight");
            }
            let o = lcl(&args, 120);
            assert_eq!(o.code, Some(0), "{args:?}: {}", o.stderr);
            let g: Value = serde_json::from_str(&o.stdout).expect("JSON");
            assert!(
                g["step_time"].as_f64().is_some_and(|t| t > 1.05),
                "{args:?}: {g}"
            );
        }
    }
}

#[test]
fn the_refused_files_of_the_page_test_are_refused_by_the_cli_with_its_messages() {
    // tests/e2e/robust_e2e.cjs imports these into the page and expects the
    // same messages there: one parser, one message.
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/e2e/refused");
    let messages = read_json(&dir.join("messages.json"));
    let messages = messages.as_object().expect("an object");
    assert_eq!(messages.len(), 3);
    for (name, message) in messages {
        let path = dir.join(name);
        let o = lcl(&["walk", "--policy", path_str(&path), "--steps", "1"], 60);
        assert_eq!(o.code, Some(1), "{name}");
        let expected = format!(
            "error: {}: {}\n",
            path.display(),
            message.as_str().expect("text")
        );
        assert_eq!(o.stderr, expected, "{name}");
    }
}

#[test]
fn numbers_are_read_alike_and_states_and_disturbances_have_ranges() {
    // Leading spaces: `--steps ' 1'` was accepted, `gait --slope ' 1e-3'` refused.
    for args in [
        &["walk", "--steps", " 1"][..],
        &["walk", "--steps", "1", "--slope", " 0.004 "],
        &["gait", "--slope", " 0.004"],
        &["walk", "--steps", "1", "--foot-mass", " 0.001"],
    ] {
        let o = lcl(args, 120);
        assert_eq!(o.code, Some(0), "{args:?}: {}", o.stderr);
    }
    // NaN exited 1 in gait and walk, 2 in fit: a usage error everywhere.
    for args in [
        &["gait", "--slope", "NaN"][..],
        &["walk", "--foot-mass", "nan"],
        &[
            "fit",
            "--case",
            "reference",
            "--param",
            "pf",
            "--slope",
            "NaN",
        ],
        &[
            "learn",
            "--case",
            "reference",
            "--param",
            "pf",
            "--variance-start",
            "NaN",
        ],
        &["walk", "--disturbance", "NaN"],
    ] {
        let o = run::run(args, 60);
        assert_eq!(o.code, Some(2), "{args:?}: {}", o.stderr);
        assert!(
            o.stderr.contains("must be finite"),
            "{args:?}: {}",
            o.stderr
        );
    }
    // 1e308 ran and printed 300-digit numbers: now out of the stated range.
    for (args, needle) in [
        (
            &["walk", "--disturbance", "1e308"][..],
            "disturbance 1e308 is outside [-10, 10]",
        ),
        (
            &["walk", "--state", "1e308,0,0,0"],
            "θ 1e308 rad is outside [-3.141592653589793, 3.141592653589793] rad",
        ),
        (
            &["walk", "--state", "0.15,0.3,-0.5,1e3"],
            "φ̇ 1000 rad/s is outside [-100, 100] rad/s",
        ),
    ] {
        let o = run::run(args, 60);
        assert_eq!(o.code, Some(2), "{args:?}: {}", o.stderr);
        assert!(o.stderr.contains(needle), "{args:?}: {}", o.stderr);
    }
    // The ranges are in --help.
    for (sub, range) in [
        ("gait", "1e-9 to 1"),
        ("walk", "1e-9 to 1"),
        ("fit", "1e-9 to 1"),
        ("learn", "1e-9 to 1"),
    ] {
        let o = lcl(&[sub, "--help"], 60);
        let help = o.stdout.replace('\n', " ");
        let at = help
            .find("--foot-mass")
            .unwrap_or_else(|| panic!("{sub}: no --foot-mass"));
        assert!(
            help[at..].contains(range),
            "lcl {sub} --help: {}",
            &help[at..at + 200]
        );
    }
}
