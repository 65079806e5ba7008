//! Mutations of valid files for the fuzz targets (`tests/fuzz_files.rs`,
//! `tests/fuzz_parts.rs`): edits of the JSON tree (values replaced, keys
//! added and removed anywhere) and damage to the text.
#![allow(dead_code)]

use proptest::prelude::*;
use serde_json::{Value, json};

use crate::common::SplitMix64;

/// Values that stress a parser: extreme and special numbers, NaN-like
/// strings, empty and nested containers.
pub fn leaf() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(json!(0.0)),
        Just(json!(-0.0)),
        Just(json!(1e308)),
        Just(json!(-1e308)),
        Just(json!(5e-324)),
        Just(json!(u64::MAX)),
        Just(json!(i64::MIN)),
        Just(json!(-1)),
        any::<f64>().prop_map(|v| json!(v)),
        Just(json!("NaN")),
        Just(json!("inf")),
        Just(json!("1e999")),
        Just(json!("")),
        "[a-z_]{0,12}".prop_map(Value::String),
        Just(Value::Null),
        any::<bool>().prop_map(Value::Bool),
        Just(json!([])),
        Just(json!({})),
        (1usize..200).prop_map(nested),
        prop::collection::vec(-1e3f64..1e3, 0..40).prop_map(|v| json!(v)),
    ]
}

/// `[[[…[0]…]]]`, `depth` deep.
pub fn nested(depth: usize) -> Value {
    (0..depth).fold(json!(0), |v, _| json!([v]))
}

/// One edit of a JSON tree, at a node chosen by `at`.
#[derive(Clone, Debug)]
pub enum Edit {
    Replace { at: u64, with: Value },
    AddKey { at: u64, key: String, with: Value },
    RemoveKey { at: u64 },
}

pub fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<u64>(), leaf()).prop_map(|(at, with)| Edit::Replace { at, with }),
        (any::<u64>(), "[a-z_]{1,10}", leaf()).prop_map(|(at, key, with)| Edit::AddKey {
            at,
            key,
            with
        }),
        any::<u64>().prop_map(|at| Edit::RemoveKey { at }),
    ]
}

/// The node reached by walking down from `v`, choosing children by `at`.
pub fn node(v: &mut Value, at: u64) -> &mut Value {
    let mut rng = SplitMix64::new(at);
    let mut v = v;
    // Stop at a random depth (also at the root).
    while !rng.next_u64().is_multiple_of(4) {
        let n = match &*v {
            Value::Object(m) => m.len(),
            Value::Array(a) => a.len(),
            _ => 0,
        };
        if n == 0 {
            break;
        }
        let k = (rng.next_u64() % n as u64) as usize;
        v = match v {
            Value::Object(m) => m.values_mut().nth(k).expect("k < len"),
            Value::Array(a) => &mut a[k],
            _ => unreachable!("containers only"),
        };
    }
    v
}

pub fn apply(mut v: Value, edits: &[Edit]) -> Value {
    for e in edits {
        match e {
            Edit::Replace { at, with } => *node(&mut v, *at) = with.clone(),
            Edit::AddKey { at, key, with } => {
                if let Value::Object(m) = node(&mut v, *at) {
                    m.insert(key.clone(), with.clone());
                }
            }
            Edit::RemoveKey { at } => {
                if let Value::Object(m) = node(&mut v, *at) {
                    let k = (*at as usize) % m.len().max(1);
                    if let Some(key) = m.keys().nth(k).cloned() {
                        m.remove(&key);
                    }
                }
            }
        }
    }
    v
}

/// Text-level damage after serializing: none, a cut, a splice of bytes
/// that JSON reads specially, or a digit replaced by an overflowing exponent.
pub fn damage(text: String, how: u8, at: usize, splice: &str) -> String {
    let cut = |t: &str| {
        let mut i = at % (t.len() + 1);
        while !t.is_char_boundary(i) {
            i -= 1;
        }
        i
    };
    match how % 4 {
        0 => text,
        1 => text[..cut(&text)].to_owned(),
        2 => {
            let i = cut(&text);
            format!("{}{splice}{}", &text[..i], &text[i..])
        }
        _ => text.replacen('1', "1e999", 1 + at % 3),
    }
}

pub fn splice() -> impl Strategy<Value = String> {
    prop_oneof![
        Just("\u{feff}".to_owned()),
        Just("\\u0000".to_owned()),
        Just("\"".to_owned()),
        Just(",".to_owned()),
        Just("}".to_owned()),
        Just("[".repeat(300)),
        Just("-".to_owned()),
        Just("e".to_owned()),
        "[ -~]{0,8}",
    ]
}
