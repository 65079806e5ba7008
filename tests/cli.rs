//! The `lcl` command-line contract: JSON fields, errors with a non-zero exit,
//! the limit of every count, negative numbers, output errors and input files.
#![cfg(not(target_arch = "wasm32"))]

#[path = "cli/run.rs"]
mod run;

use std::time::Duration;

/// `lcl ARGS`: exit code (-1 if killed), stdout, stderr; killed after 5 minutes.
fn lcl(args: &[&str]) -> (i32, String, String) {
    let o = run::run(args, 300);
    assert!(!o.timed_out, "lcl {args:?} ran over 5 minutes");
    (o.code.unwrap_or(-1), o.stdout, o.stderr)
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
    // Every command with `--out`, failing on bad input: neither a new empty
    // file nor a touched existing one is left behind.
    let dir = temp_dir("failed-out");
    let fresh = dir.join("new.json");
    let old = dir.join("old.json");
    std::fs::write(&old, "earlier results").expect("write");
    for path in [&fresh, &old] {
        let p = path.to_str().expect("utf-8 path");
        for (args, needle) in [
            (learn(&["--elite", "200", "--out", p]), "elite"),
            (learn(&["--variance-start", "-1", "--out", p]), "variance"),
            (
                vec!["fit", "--case", "custom", "--param", "pf", "--out", p],
                "custom",
            ),
            (vec!["sweep", "--trials", "0", "--out", p], "--trials"),
            (
                vec!["rescue", "--iterations", "-1", "--out", p],
                "--iterations",
            ),
            (
                vec!["reproduce", "--virtual-gravity", "2", "--out", p],
                "virtual slope",
            ),
            (vec!["sweep", "--shard", "0/2", "--out", p], "--shard"),
            (
                vec!["merge", "/nonexistent/part.json", "--out", p],
                "cannot read",
            ),
        ] {
            let (code, _, stderr) = lcl(&args);
            assert_ne!(code, 0, "{args:?}");
            assert!(stderr.contains(needle), "{args:?}: {stderr}");
        }
    }
    assert!(!fresh.exists(), "a failed run left {}", fresh.display());
    assert_eq!(
        std::fs::read_to_string(&old).expect("read"),
        "earlier results"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// No `panicked` in stderr, no backtrace.
fn assert_no_panic(what: &str, o: &run::Outcome) {
    assert!(
        !o.stderr.contains("panicked") && !o.stderr.contains("backtrace"),
        "{what} panicked: {}",
        o.stderr
    );
}

#[test]
fn a_closed_stdout_ends_the_run_quietly_with_success() {
    for args in [
        &["walk", "--steps", "100000"][..],
        &["walk", "--steps", "100000", "--json"],
        &["gait", "--sweep", "0.001:0.019:0.001"],
        &["--help"],
    ] {
        // Like `lcl ARGS | head -1`.
        let o = run::finish_reading(run::command(args), Duration::from_secs(120), Some(1));
        assert!(!o.timed_out, "{args:?} kept running");
        assert_no_panic(&format!("{args:?}"), &o);
        assert_eq!(o.code, Some(0), "{args:?}: {}", o.stderr);
        assert_eq!(o.stderr, "", "{args:?} should end without a message");
    }
}

#[test]
fn a_full_disk_is_an_error_not_a_panic() {
    for args in [
        &["gait", "--json"][..],
        &["walk", "--steps", "3"],
        &["walk", "--steps", "100000"],
        &["--help"],
    ] {
        let mut cmd = run::command(args);
        cmd.stdout(
            std::fs::OpenOptions::new()
                .write(true)
                .open("/dev/full")
                .expect("/dev/full"),
        );
        let o = run::finish(cmd, Duration::from_secs(120));
        assert_no_panic(&format!("{args:?}"), &o);
        assert_eq!(o.code, Some(1), "{args:?}: {}", o.stderr);
        assert!(
            o.stderr.starts_with("error: cannot write output: ")
                && o.stderr.contains("No space left on device"),
            "{args:?}: {}",
            o.stderr
        );
    }
    // With stderr full too there is nowhere to report: exit 1, no panic.
    let mut cmd = run::command(&["walk", "--policy", "/nonexistent/p.json"]);
    cmd.stderr(
        std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .expect("/dev/full"),
    );
    let o = run::finish(cmd, Duration::from_secs(60));
    assert_eq!(o.code, Some(1));
}

/// Every count: (subcommand, flag, smallest, largest, arguments the subcommand needs).
const COUNTS: [(&str, &str, u64, u64, &[&str]); 13] = [
    ("walk", "--steps", 0, 100_000, &[]),
    ("robustness", "--steps", 1, 1000, &[]),
    ("learn", "--iterations", 0, 1_000_000, LEARN),
    ("learn", "--trials", 1, 10_000, LEARN),
    ("learn", "--batch", 1, 100_000, LEARN),
    ("learn", "--elite", 1, 100_000, LEARN),
    ("learn", "--horizon", 1, 10_000, LEARN),
    ("sweep", "--trials", 1, 10_000, &[]),
    ("sweep", "--iterations", 0, 1_000_000, &[]),
    ("rescue", "--trials", 1, 10_000, &[]),
    ("rescue", "--iterations", 0, 1_000_000, &[]),
    ("bench", "--batch", 1, 1_000_000, &[]),
    ("bench", "--batches", 1, 10_000, &[]),
];
const LEARN: &[&str] = &["--case", "reference", "--param", "pf"];

/// The `--help` text of a subcommand's flag (clap puts it on the flag's line
/// or, when long, on the next).
fn help_line(sub: &str, flag: &str) -> String {
    let o = run::run(&[sub, "--help"], 60);
    let lines: Vec<&str> = o.stdout.lines().collect();
    let i = lines
        .iter()
        .position(|l| l.trim_start().starts_with(&format!("{flag} <")))
        .unwrap_or_else(|| panic!("no {flag} in `lcl {sub} --help`:\n{}", o.stdout));
    lines[i..(i + 2).min(lines.len())].join(" ")
}

#[test]
fn every_count_has_a_stated_limit_checked_before_any_work() {
    for (sub, flag, min, max, base) in COUNTS {
        let range = format!("{min} to {max}");
        let line = help_line(sub, flag);
        assert!(line.contains(&range), "`lcl {sub} --help` {flag}: {line}");
        let over = (max + 1).to_string();
        let mut bad = vec![
            over.as_str(),
            "18446744073709551615",
            "99999999999999999999999",
        ];
        let under = min.checked_sub(1).map(|u| u.to_string());
        bad.extend(under.as_deref());
        for value in bad {
            let mut args = vec![sub];
            args.extend_from_slice(base);
            args.extend([flag, value]);
            let o = run::run(&args, 20);
            assert!(!o.timed_out, "{args:?} started the work");
            assert_no_panic(&format!("{args:?}"), &o);
            assert_eq!(o.code, Some(2), "{args:?}: {}", o.stderr);
            assert!(
                o.stderr.contains(flag) && o.stderr.contains(&format!("from {range}")),
                "{args:?}: {}",
                o.stderr
            );
        }
    }
    // bench also bounds the strides of a series, and gait the sweep's points.
    let o = run::run(&["bench", "--batch", "1000000", "--batches", "11"], 20);
    assert_eq!(o.code, Some(1), "{}", o.stderr);
    assert!(
        o.stderr.contains("at most 10000000 strides"),
        "{}",
        o.stderr
    );
    assert!(help_line("bench", "--batches").contains("at most 10000000"));
    assert!(help_line("gait", "--sweep").contains("at most 10000 points"));
    let o = run::run(&["gait", "--sweep", "0:10000:1"], 20);
    assert_eq!(o.code, Some(1), "{}", o.stderr);
    assert!(o.stderr.contains("more than 10000 points"), "{}", o.stderr);
}

/// Every numeric flag of every subcommand, with arguments that make the run
/// short, and a negative value (an exponent too, which clap's own negative
/// number check does not take for a number).
const NUMERIC: [(&str, &[&str], &str, &str); 42] = [
    ("gait", &[], "--slope", "-1e-3"),
    ("gait", &[], "--foot-mass", "-1e-3"),
    ("gait", &[], "--sweep", "-1e-3:1e-3:1e-3"),
    ("walk", &["--steps", "2", "--json"], "--slope", "-1e-3"),
    ("walk", &[], "--foot-mass", "-1e-3"),
    (
        "walk",
        &["--steps", "2", "--json"],
        "--state",
        "-1e-2,-0.3,-0.4,-1e-2",
    ),
    (
        "walk",
        &["--steps", "2", "--json"],
        "--disturbance",
        "-1e-3",
    ),
    ("walk", &[], "--steps", "-1"),
    ("robustness", &[], "--slope", "-1e3"),
    ("robustness", &[], "--foot-mass", "-1e-3"),
    (
        "robustness",
        &["--steps", "2", "--json"],
        "--state",
        "-1e-2,-0.3,-0.4,-1e-2",
    ),
    ("robustness", &[], "--steps", "-1"),
    ("fit", FIT_FAST, "--slope", "-1e-3"),
    ("fit", FIT_FAST, "--foot-mass", "-1e-3"),
    ("learn", LEARN_FAST, "--slope", "-1e-3"),
    ("learn", LEARN_FAST, "--foot-mass", "-1e-3"),
    ("learn", LEARN_FAST, "--iterations", "-1"),
    ("learn", LEARN_FAST, "--trials", "-1"),
    ("learn", LEARN_FAST, "--seed", "-1"),
    ("learn", LEARN_FAST, "--batch", "-1"),
    ("learn", LEARN_FAST, "--elite", "-1"),
    ("learn", LEARN_FAST, "--horizon", "-1"),
    ("learn", LEARN_FAST, "--variance-start", "-1e-8"),
    ("learn", LEARN_FAST, "--variance-end", "-1e-13"),
    ("sweep", &[], "--trials", "-1"),
    ("sweep", &[], "--iterations", "-1"),
    ("rescue", &[], "--trials", "-1"),
    ("rescue", &[], "--iterations", "-1"),
    ("bench", &[], "--batch", "-1"),
    ("bench", &[], "--batches", "-1"),
    ("bench", &[], "--batch", "-1e3"),
    ("gait", &[], "--slope", "-0.5"),
    ("walk", &["--steps", "2", "--json"], "--slope", "-2e-3"),
    ("fit", FIT_FAST, "--slope", "-1"),
    ("fit", FIT_FAST, "--sample-weights", "-1,1"),
    ("gait", &[], "--virtual-gravity", "-1e-3"),
    (
        "walk",
        &["--steps", "2", "--json"],
        "--virtual-gravity",
        "-1e-3",
    ),
    (
        "robustness",
        &["--steps", "2"],
        "--virtual-gravity",
        "-1e-3",
    ),
    ("reproduce", REPRODUCE_FAST, "--virtual-gravity", "-1e-3"),
    ("reproduce", REPRODUCE_FAST, "--sample-weights", "-1e-3,1"),
    ("reproduce", REPRODUCE_FAST, "--shard", "-1/2"),
    ("sweep", &[], "--shard", "-1/2"),
];
/// Stops at the `--out` check, after the arguments.
const REPRODUCE_FAST: &[&str] = &["--quick", "--out", "/nonexistent/r.json"];
/// Stops at the `--out` check, after the arguments.
const FIT_FAST: &[&str] = &[
    "--case",
    "reference",
    "--param",
    "pf",
    "--out",
    "/nonexistent/p.json",
];
const LEARN_FAST: &[&str] = &[
    "--case",
    "reference",
    "--param",
    "pf",
    "--out",
    "/nonexistent/p.json",
];
/// Flags whose values are no numbers.
const NOT_NUMERIC: [&str; 9] = [
    "--case",
    "--param",
    "--reward",
    "--policy",
    "--out",
    "--disturb",
    "--select",
    "--from",
    "--sweep-file",
];

#[test]
fn a_negative_value_after_a_space_means_the_same_as_after_equals() {
    for (sub, base, flag, value) in NUMERIC {
        let mut spaced = vec![sub];
        spaced.extend_from_slice(base);
        let mut joined = spaced.clone();
        spaced.extend([flag, value]);
        let pair = format!("{flag}={value}");
        joined.push(&pair);
        let (a, b) = (run::run(&spaced, 120), run::run(&joined, 120));
        assert!(!a.timed_out && !b.timed_out, "{spaced:?}");
        assert!(
            !a.stderr.contains("unexpected argument"),
            "{spaced:?}: {}",
            a.stderr
        );
        assert_no_panic(&format!("{spaced:?}"), &a);
        assert_eq!(
            (a.code, &a.stdout, &a.stderr),
            (b.code, &b.stdout, &b.stderr),
            "{spaced:?} and {joined:?} differ"
        );
    }
}

#[test]
fn the_negative_number_list_covers_every_flag_with_a_value() {
    for sub in [
        "gait",
        "walk",
        "robustness",
        "fit",
        "learn",
        "reproduce",
        "sweep",
        "rescue",
        "merge",
        "bench",
    ] {
        let help = run::run(&[sub, "--help"], 60).stdout;
        // The usage line names positional arguments (`merge <PARTS>...`), no flags.
        for line in help
            .lines()
            .map(str::trim_start)
            .filter(|l| !l.starts_with("Usage:"))
        {
            let Some((flag, _)) = line.split_once(" <") else {
                continue;
            };
            let flag = flag.rsplit(' ').next().unwrap_or(flag);
            let listed = NUMERIC.iter().any(|(s, _, f, _)| *s == sub && *f == flag);
            assert!(
                listed || NOT_NUMERIC.contains(&flag),
                "lcl {sub} {flag}: add it to NUMERIC (or NOT_NUMERIC)"
            );
        }
    }
}

/// A fresh temporary directory for one test.
fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("lcl-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

#[test]
fn fit_checks_out_before_the_fit() {
    let dir = temp_dir("fit-out");
    let good = dir.join("p.json");
    let fit = |out: &str| {
        let o = run::run(
            &[
                "fit",
                "--case",
                "reference",
                "--param",
                "pf",
                "--json",
                "--out",
                out,
            ],
            300,
        );
        assert!(!o.timed_out);
        o
    };
    let ok = fit(good.to_str().expect("utf-8"));
    assert_eq!(ok.code, Some(0), "{}", ok.stderr);
    let work: serde_json::Value = serde_json::from_str(&ok.stdout).expect("JSON");
    assert!(work["seconds"].as_f64().is_some());
    for bad in ["/nonexistent/p.json", dir.to_str().expect("utf-8")] {
        let o = fit(bad);
        assert_eq!(o.code, Some(1));
        assert!(
            o.stderr.contains("cannot write") && o.stderr.contains(bad),
            "{}",
            o.stderr
        );
        // Refused before the basin scan and fit (`check_out` runs first): no
        // output at all. No wall-clock bound: load must not fail a test.
        assert!(o.stdout.is_empty(), "{bad}: {}", o.stdout);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn input_files_are_checked_and_decoded() {
    let dir = temp_dir("input");
    let plain = dir.join("plain.json");
    let (code, _, stderr) = lcl(&[
        "fit",
        "--case",
        "slope-modified",
        "--param",
        "pf",
        "--out",
        plain.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 0, "{stderr}");
    let bytes = std::fs::read(&plain).expect("read the policy");
    let walk = |path: &std::path::Path| {
        let p = path.to_str().expect("utf-8").to_owned();
        lcl(&["walk", "--policy", &p, "--steps", "3", "--json"])
    };
    // A byte-order mark is skipped: the same walk as without it.
    let bom = dir.join("bom.json");
    std::fs::write(&bom, [b"\xEF\xBB\xBF".as_slice(), &bytes].concat()).expect("write");
    let (code, with_bom, stderr) = walk(&bom);
    assert_eq!(code, 0, "{stderr}");
    assert_eq!(with_bom, walk(&plain).1);
    // Invalid UTF-8 is named with its byte offset.
    let at = bytes.iter().position(|&b| b == b'"').expect("a string") + 1;
    let mut broken = bytes.clone();
    broken.insert(at, 0xFF);
    let bad = dir.join("bad.json");
    std::fs::write(&bad, broken).expect("write");
    let (code, _, stderr) = walk(&bad);
    assert_eq!(code, 1);
    assert!(
        stderr.contains(bad.to_str().expect("utf-8"))
            && stderr.contains("not UTF-8")
            && stderr.contains(&format!("offset {at}")),
        "{stderr}"
    );
    // Over 64 MiB (a sparse file: no disk space used) is refused unread.
    let big = dir.join("big.json");
    std::fs::File::create(&big)
        .and_then(|f| f.set_len(64 * 1024 * 1024 + 1))
        .expect("sparse file");
    let (code, _, stderr) = walk(&big);
    assert_eq!(code, 1);
    assert!(
        stderr.contains("64 MiB") && stderr.contains("big.json"),
        "{stderr}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn only_regular_files_are_read() {
    let dir = temp_dir("special");
    let fifo = dir.join("fifo");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo");
    assert!(made.success());
    for path in [
        "/dev/zero",
        dir.to_str().expect("utf-8"),
        fifo.to_str().expect("utf-8"),
    ] {
        // Under a 4 GB address-space limit, so reading /dev/zero to its
        // (missing) end aborts instead of filling the machine's memory.
        let mut cmd = std::process::Command::new("sh");
        cmd.args(["-c", "ulimit -v 4000000 && exec \"$0\" \"$@\""])
            .arg(env!("CARGO_BIN_EXE_lcl"))
            .args(["walk", "--policy", path])
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped());
        let o = run::finish(cmd, Duration::from_secs(20));
        assert!(!o.timed_out, "{path}: still reading");
        assert_no_panic(path, &o);
        assert_eq!(o.code, Some(1), "{path}: {}", o.stderr);
        assert!(
            o.stderr
                .contains(&format!("cannot read {path}: not a regular file")),
            "{path}: {}",
            o.stderr
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
