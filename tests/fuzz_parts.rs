//! Fuzzing the part files that `lcl merge` reads, beside `tests/fuzz_files.rs`
//! and with its mutations: real parts of a sharded sweep and reproduce,
//! their JSON trees edited at random (values replaced by huge, tiny,
//! NaN-like or nested ones, keys added and removed anywhere), their text cut
//! or spliced, and random bytes. Each case runs the built binary: it must
//! exit 0, or 1 with one `error:` line that names the part and says what is
//! wrong (a syntax error, the header, or a field); never a panic, an abort
//! or a hang. 2000 cases.
#![cfg(not(target_arch = "wasm32"))]

mod common;
#[path = "fuzz/mutate.rs"]
mod mutate;
#[path = "cli/run.rs"]
mod run;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::Duration;

use mutate::{apply, damage, edit, splice};
use proptest::prelude::*;
use serde_json::Value;

/// Shards 1/2 and 2/2 of a quick sweep and of a quick reproduce, made once.
struct Parts {
    _dir: tempfile::TempDir,
    sweep: [PathBuf; 2],
    reproduce: [PathBuf; 2],
}

fn parts() -> &'static Parts {
    static PARTS: OnceLock<Parts> = OnceLock::new();
    PARTS.get_or_init(|| {
        let dir = tempfile::tempdir().expect("temp dir");
        let make = |name: &str, cmd: &[&str]| {
            [1, 2].map(|k| {
                let p = dir.path().join(format!("{name}{k}.json"));
                let shard = format!("{k}/2");
                let out = p.to_str().expect("utf-8").to_owned();
                let args = [cmd, &["--shard", &shard, "--out", &out]].concat();
                let o = run::run(&args, 600);
                assert_eq!(o.code, Some(0), "{args:?}: {}", o.stderr);
                p
            })
        };
        let sweep = make("s", &["sweep", "--trials", "1", "--iterations", "1"]);
        let reproduce = make("r", &["reproduce", "--quick"]);
        Parts {
            _dir: dir,
            sweep,
            reproduce,
        }
    })
}

/// `lcl merge first second`: accepted, or refused with one clear line.
fn merge(first: &Path, second: &Path) {
    let args = [
        "merge",
        first.to_str().expect("utf-8"),
        second.to_str().expect("utf-8"),
        "--json",
    ];
    let o = run::finish(run::command(&args), Duration::from_secs(60));
    assert!(!o.timed_out, "merge hangs");
    match o.code {
        Some(0) => {
            let v: Value = serde_json::from_str(&o.stdout).expect("merged output is JSON");
            assert!(v.is_object(), "{v}");
        }
        Some(1) => {
            // The text's own failures (size, UTF-8) are said as a failed read.
            let line = o.stderr.trim_end();
            let part = second.display();
            let typed = [
                format!("error: {part}: not a valid part file: "),
                format!("error: {part}: field \""),
                format!("error: cannot read {part}: the file is not UTF-8"),
            ];
            assert!(
                !line.contains('\n') && typed.iter().any(|t| line.starts_with(t.as_str())),
                "not one line naming the part and what is wrong: {line}"
            );
        }
        code => panic!("exit {code:?}: {}", o.stderr),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, ..ProptestConfig::default() })]

    #[test]
    fn mutated_parts_are_merged_or_refused_by_field(
        reproduce in any::<bool>(),
        edits in prop::collection::vec(edit(), 0..4),
        how in any::<u8>(),
        at in any::<usize>(),
        splice in splice(),
        bytes in prop::option::weighted(0.05, prop::collection::vec(any::<u8>(), 0..300)),
    ) {
        let p = parts();
        let [first, second] = if reproduce { &p.reproduce } else { &p.sweep };
        let dir = tempfile::tempdir().expect("temp dir");
        let mutated = dir.path().join("part.json");
        let content = match bytes {
            Some(b) => b,
            None => {
                let v: Value = serde_json::from_str(&std::fs::read_to_string(second).expect("read"))
                    .expect("JSON");
                damage(apply(v, &edits).to_string(), how, at, &splice).into_bytes()
            }
        };
        std::fs::write(&mutated, content).expect("write");
        merge(first, &mutated);
    }
}
