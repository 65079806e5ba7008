//! Fuzzing of the page's parsers that take outside input: `lcl_command` and
//! the share link's query. Random bytes, random structurally valid JSON and
//! random queries of the known keys (the one table, `state::keys`) must never
//! panic, inputs of a mebibyte are answered (refused), and whatever they
//! accept must pass the app's own checks when applied. No wall-clock bound:
//! a test that times itself fails on a busy machine.

use proptest::prelude::*;
use serde_json::Value;

use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::{Resources, check, command, keys, share};

/// Keys the parsers know, so random input reaches their checks: the one table.
fn known_keys() -> Vec<&'static str> {
    keys::all()
}

fn leaf() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        any::<f64>()
            .prop_map(|x| serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)),
        any::<i64>().prop_map(|n| Value::Number(n.into())),
        prop::sample::select(known_keys()).prop_map(|k| Value::String(k.into())),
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
                        prop::sample::select(known_keys()).prop_map(String::from),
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
    let key = prop::sample::select(known_keys()).prop_map(String::from);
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
        let _ = command::parse(&text);
    }

    #[test]
    fn command_json_is_answered_and_what_it_accepts_passes_the_checks(v in command_json()) {
        if let Ok(actions) = command::parse(&v.to_string()) {
            for a in &actions {
                prop_assert!(check(a).is_ok(), "{a:?} from {v}");
            }
        }
    }

    #[test]
    fn queries_never_panic_and_apply_cleanly(
        pairs in prop::collection::vec((prop::sample::select(known_keys()), query_value()), 0..12),
        noise in "[?&=%+a-z0-9]{0,40}",
    ) {
        let q: String = pairs.iter().map(|(k, v)| format!("{k}={v}&")).collect::<String>() + &noise;
        let parsed = share::parse(&q);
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
fn inputs_of_one_mebibyte_are_answered() {
    let mib = 1 << 20;
    let big_json = format!("{{\"set\":{{\"slope\":{}}}}}", "1".repeat(mib));
    let nested = format!("{}{}", "[".repeat(mib / 2), "]".repeat(mib / 2));
    let ascii: String = (0..mib).map(|i| (b'a' + (i % 26) as u8) as char).collect();
    for text in [&big_json, &nested, &ascii] {
        assert!(command::parse(text).is_err());
        let q = share::parse(text);
        assert!(q.set.actions().is_empty());
    }
    let many: String = (0..60_000).map(|i| format!("k{i}={i}&")).collect();
    assert!(!share::parse(&many).notices.is_empty());
}

/// The one table serves every parser: each plain command action parses to
/// its action, each argument action and setting key is known to its
/// parser, and each link key with a valid value is taken (none is "unknown").
#[test]
fn the_key_table_is_what_the_parsers_know() {
    for (name, action) in keys::COMMAND_ACTIONS {
        let json = format!(r#"{{"action":"{name}"}}"#);
        assert_eq!(command::parse(&json), Ok(vec![action]), "{name}");
    }
    let start = r#"{"action":"start_from","state":[0.15,0.3,-0.49,-0.02]}"#;
    assert!(command::parse(start).is_ok());
    let e = command::parse(r#"{"action":"nope"}"#).expect_err("unknown");
    for name in keys::command_action_names() {
        assert!(e.contains(name), "the message lists {name}: {e}");
    }
    let set_values = [
        ("slope", "0.004"),
        ("foot_mass", "0.001"),
        ("variance", "1e-8"),
        ("param", "\"pf\""),
        ("case", "\"reference\""),
        ("fast", "true"),
        ("lesson", "2"),
        ("mode", "\"lab\""),
        ("virtual_slope", "0.004"),
        ("push_kind", "\"phi-dot\""),
        ("theme", "\"light\""),
    ];
    let named: Vec<&str> = set_values.iter().map(|(k, _)| *k).collect();
    assert_eq!(named, keys::SET_KEYS, "a sample value for every set key");
    for (k, v) in set_values {
        let json = format!(r#"{{"set":{{"{k}":{v}}}}}"#);
        assert!(
            command::parse(&json).is_ok(),
            "{json}: {:?}",
            command::parse(&json)
        );
    }
    let link_values = [
        ("mode", "lab"),
        ("lesson", "1"),
        ("workers", "0"),
        ("case", "reference"),
        ("param", "pf"),
        ("slope", "0.004"),
        ("foot_mass", "0.001"),
        ("variance", "1e-8"),
        ("seed", "3"),
        ("autostart", "learn"),
        ("variance_end", "1e-12"),
        ("reward", "paper"),
        ("r_step", "1"),
        ("r_change", "10"),
        ("r_time", "1"),
        ("r_ankle", "10"),
        ("r_hip", "100"),
        ("batch", "50"),
        ("elite", "5"),
        ("iterations", "3"),
        ("horizon", "10"),
        ("trials", "2"),
    ];
    for (k, v) in link_values {
        assert!(keys::is_link_key(k), "{k}");
        let q = share::parse(&format!("?{k}={v}"));
        assert!(q.notices.is_empty(), "?{k}={v}: {:?}", q.notices);
    }
    let linked =
        keys::LINK_SCREEN_KEYS.len() + keys::LINK_LAB_KEYS.len() + keys::LINK_LEARN_KEYS.len();
    assert_eq!(
        link_values.len(),
        linked,
        "a sample value for every link key"
    );
    assert!(!share::parse("?nope=1").notices.is_empty());
    // The link the page writes uses only the table's keys.
    let link = share::share_url(
        &limit_cycle_lab::app::state::AppState::default(),
        "http://x/",
    );
    let query = link.split_once('?').map_or("", |(_, q)| q);
    for pair in query.split('&').filter(|p| !p.is_empty()) {
        let key = pair.split_once('=').map_or(pair, |(k, _)| k);
        assert!(keys::is_link_key(key), "{key} in {link}");
    }
}
