//! Fuzzing of the page's parsers that take outside input: `lcl_command` and
//! the share link's query. Random bytes, random structurally valid JSON and
//! random queries of known keys must never panic, must answer within a time
//! bound (a hang detector, not a speed goal), and whatever they accept must
//! pass the app's own checks when applied.
#![cfg(all(feature = "app", not(target_arch = "wasm32")))]

use std::time::{Duration, Instant};

use proptest::prelude::*;
use serde_json::Value;

use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::{Resources, check, command, share};

/// Longest time one parse may take, for inputs up to 1 MiB.
const BOUND: Duration = Duration::from_secs(1);

fn timed<T>(f: impl FnOnce() -> T) -> (T, Duration) {
    #[allow(clippy::disallowed_methods)] // tests may read the clock
    let t0 = Instant::now();
    let out = f();
    (out, t0.elapsed())
}

/// Keys the parsers know, so random input reaches their checks.
const KEYS: [&str; 30] = [
    "action",
    "set",
    "slope",
    "foot_mass",
    "variance",
    "param",
    "case",
    "fast",
    "seed",
    "autostart",
    "workers",
    "variance_end",
    "reward",
    "r_step",
    "r_change",
    "r_time",
    "r_ankle",
    "r_hip",
    "batch",
    "elite",
    "iterations",
    "horizon",
    "trials",
    "learn",
    "virtual_slope",
    "push_kind",
    "virtual_gravity",
    "passive",
    "lesson",
    "mode",
];

fn leaf() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<f64>()
            .prop_map(|x| serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)),
        any::<i64>().prop_map(|n| Value::Number(n.into())),
        prop::sample::select(&KEYS[..]).prop_map(|k| Value::String(k.into())),
        ".{0,12}".prop_map(Value::String),
    ]
}

fn json_value() -> impl Strategy<Value = Value> {
    leaf().prop_recursive(4, 32, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..6).prop_map(Value::Array),
            prop::collection::vec(
                (
                    prop_oneof![
                        prop::sample::select(&KEYS[..]).prop_map(String::from),
                        ".{0,6}"
                    ],
                    inner
                ),
                0..6
            )
            .prop_map(|kv| Value::Object(kv.into_iter().collect())),
        ]
    })
}

/// Commands of the right shape with random contents, and random JSON.
fn command_json() -> impl Strategy<Value = Value> {
    let key = prop::sample::select(&KEYS[..]).prop_map(String::from);
    prop_oneof![
        json_value(),
        leaf().prop_map(|v| serde_json::json!({ "action": v })),
        prop::collection::btree_map(key, prop_oneof![leaf(), json_value()], 0..7)
            .prop_map(|m| serde_json::json!({ "set": m })),
    ]
}

fn query_value() -> impl Strategy<Value = String> {
    prop_oneof![
        any::<f64>().prop_map(|x| format!("{x:e}")),
        any::<u64>().prop_map(|n| n.to_string()),
        prop::sample::select(
            &[
                "pf",
                "unconstrained",
                "learn",
                "paper",
                "reference",
                "mass-modified"
            ][..]
        )
        .prop_map(String::from),
        "[%+&=a-z0-9.-]{0,10}",
    ]
}

thread_local! {
    static LAB: std::cell::RefCell<Lab> = std::cell::RefCell::new({
        let (res, error) = Resources::new(|| 0.0);
        Lab::new(res, error)
    });
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn command_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..512)) {
        let text = String::from_utf8_lossy(&bytes);
        let (_, t) = timed(|| command::parse(&text));
        prop_assert!(t < BOUND);
    }

    #[test]
    fn command_json_is_answered_and_what_it_accepts_passes_the_checks(v in command_json()) {
        let (out, t) = timed(|| command::parse(&v.to_string()));
        prop_assert!(t < BOUND);
        if let Ok(actions) = out {
            for a in &actions {
                prop_assert!(check(a).is_ok(), "{a:?} from {v}");
            }
        }
    }

    #[test]
    fn queries_never_panic_and_apply_cleanly(
        pairs in prop::collection::vec((prop::sample::select(&KEYS[..]), query_value()), 0..12),
        noise in "[?&=%+a-z0-9]{0,40}",
    ) {
        let q: String = pairs.iter().map(|(k, v)| format!("{k}={v}&")).collect::<String>() + &noise;
        let (parsed, t) = timed(|| share::parse(&q));
        prop_assert!(t < BOUND);
        for a in parsed.set.actions() {
            prop_assert!(check(&a).is_ok(), "{a:?} from {q}");
        }
        LAB.with(|lab| {
            let mut lab = lab.borrow_mut();
            startup::apply_query(&mut lab, &q);
            let notice = lab.state.notes.notice.clone().unwrap_or_default();
            assert!(notice.chars().count() <= 700, "{} chars", notice.len());
            lab.apply(limit_cycle_lab::app::state::Action::ResetAll);
        });
    }
}

#[test]
fn inputs_of_one_mebibyte_are_answered_in_time() {
    let mib = 1 << 20;
    let big_json = format!("{{\"set\":{{\"slope\":{}}}}}", "1".repeat(mib));
    let nested = format!("{}{}", "[".repeat(mib / 2), "]".repeat(mib / 2));
    let ascii: String = (0..mib).map(|i| (b'a' + (i % 26) as u8) as char).collect();
    for text in [&big_json, &nested, &ascii] {
        let (out, t) = timed(|| command::parse(text));
        assert!(out.is_err() && t < BOUND, "{t:?}");
        let (_, t) = timed(|| share::parse(text));
        assert!(t < BOUND, "{t:?}");
    }
    let many: String = (0..60_000).map(|i| format!("k{i}={i}&")).collect();
    let (q, t) = timed(|| share::parse(&many));
    assert!(t < BOUND && !q.notices.is_empty(), "{t:?}");
}
