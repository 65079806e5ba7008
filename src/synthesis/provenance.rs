//! Where a fitted policy came from: the provenance map written into policy
//! and learning-curve files (the CLI and the app write the same one).

use serde_json::{Map, Value, json};

use crate::model::Case;
use crate::synthesis::{FitSettings, TrainingData};

/// Case, tolerance, training data, RBF convention and fit method of a policy
/// fitted by [`crate::synthesis::fit_policy`] (thesis Section 4).
pub fn fit_provenance(
    case: Case,
    settings: &FitSettings,
    data: &TrainingData,
) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("case".into(), json!(case.as_str()));
    m.insert("tolerance".into(), json!("thesis"));
    m.insert(
        "training".into(),
        json!(format!(
            "basin scan of {} initial conditions on the reference model (γ = 0.004, m_f = 0.001), {} converged, sampled every 0.01 s; torques by inverse dynamics on the case's model",
            data.points.len(),
            data.n_converged()
        )),
    );
    m.insert(
        "rbf".into(),
        json!({"function": "wendland-c2", "normalized": true, "support_radius_rad": settings.basis.support_radius, "n_centers": settings.basis.n_centers, "grid": [0.05, 0.1]}),
    );
    m.insert(
        "fit".into(),
        json!({"method": "recursive least squares", "lambda": 0.1, "weighting": settings.weighting}),
    );
    m
}

/// Most values a provenance read from a file may hold, nested ones included:
/// the programs write a few dozen, and the cap bounds the memory of a parse
/// (a tree of JSON values takes 16 to 32 times its text).
pub const MAX_PROVENANCE_VALUES: usize = 65_536;

/// Reads a provenance (`#[serde(deserialize_with)]`): a JSON object whose
/// keys, at every depth, each appear once, with at most
/// [`MAX_PROVENANCE_VALUES`] values.
pub fn deserialize<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Map<String, Value>, D::Error> {
    let budget = std::cell::Cell::new(MAX_PROVENANCE_VALUES);
    match d.deserialize_map(Strict { budget: &budget })? {
        Value::Object(m) => Ok(m),
        _ => Err(serde::de::Error::custom("provenance must be an object")),
    }
}

/// A JSON value read strictly (see [`deserialize`]), counting down `budget`.
#[derive(Clone, Copy)]
struct Strict<'a> {
    budget: &'a std::cell::Cell<usize>,
}

impl Strict<'_> {
    fn count<E: serde::de::Error>(&self) -> Result<(), E> {
        let left = self.budget.get().checked_sub(1).ok_or_else(|| {
            E::custom(format!(
                "provenance holds more than {MAX_PROVENANCE_VALUES} values"
            ))
        })?;
        self.budget.set(left);
        Ok(())
    }
}

impl<'de> serde::de::DeserializeSeed<'de> for Strict<'_> {
    type Value = Value;
    fn deserialize<D: serde::Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> serde::de::Visitor<'de> for Strict<'_> {
    type Value = Value;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a JSON value")
    }
    fn visit_bool<E: serde::de::Error>(self, v: bool) -> Result<Value, E> {
        self.count().map(|()| Value::Bool(v))
    }
    fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<Value, E> {
        self.count().map(|()| Value::from(v))
    }
    fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<Value, E> {
        self.count().map(|()| Value::from(v))
    }
    fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<Value, E> {
        self.count().map(|()| Value::from(v))
    }
    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Value, E> {
        self.count().map(|()| Value::from(v))
    }
    fn visit_string<E: serde::de::Error>(self, v: String) -> Result<Value, E> {
        self.count().map(|()| Value::String(v))
    }
    fn visit_unit<E: serde::de::Error>(self) -> Result<Value, E> {
        self.count().map(|()| Value::Null)
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        self.count()?;
        let mut v = Vec::new();
        while let Some(x) = seq.next_element_seed(self)? {
            v.push(x);
        }
        Ok(Value::Array(v))
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        self.count()?;
        let mut m = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            if m.contains_key(&key) {
                return Err(serde::de::Error::custom(format!(
                    "provenance repeats the key {key:?}"
                )));
            }
            let value = map.next_value_seed(self)?;
            m.insert(key, value);
        }
        Ok(Value::Object(m))
    }
}
