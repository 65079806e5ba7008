//! The results of a command's work units: all of them (an unsharded run), or
//! one shard's, written as a part file by `--shard K/N --out PART.json` and
//! combined by `lcl merge`. A command's output is made from its units alone,
//! so the merged parts print what the unsharded run prints. Numbers keep their
//! bits through the file (`serde_json`'s `float_roundtrip`).

use std::collections::BTreeMap;

use serde_json::{Value, json};

use crate::error::CliResult;
use crate::out_file::save_and_print;
use crate::output::Out;
use crate::shard::Shard;

/// The `format` of a part file.
pub const PART_FORMAT: &str = "limit-cycle-lab/part";
/// Its version.
pub const PART_VERSION: u64 = 1;

/// A command's unit results.
#[derive(Clone, Debug, PartialEq)]
pub struct Units {
    /// "sweep" or "reproduce".
    pub command: String,
    /// The settings every part must share (trials, iterations, …).
    pub config: Value,
    /// Units of the whole run.
    pub total: usize,
    /// Which shard these are (1/1 for all of them).
    pub shard: Shard,
    /// Unit index → result.
    pub units: BTreeMap<usize, Value>,
    /// Time spent, s (summed over merged parts).
    pub seconds: f64,
}

impl Units {
    /// The part file's JSON.
    pub fn to_json(&self) -> Value {
        let units: Vec<Value> = self.units.iter().map(|(u, v)| json!([u, v])).collect();
        json!({
            "format": PART_FORMAT, "version": PART_VERSION, "command": self.command,
            "config": self.config, "total_units": self.total,
            "shard": [self.shard.k, self.shard.n], "units": units, "seconds": self.seconds,
        })
    }

    /// Reads a part file's JSON text; `name` (the path) prefixes every message.
    pub fn from_json(text: &str, name: &str) -> Result<Self, String> {
        let fail = |why: &str| format!("{name}: {why}");
        let v: Value = serde_json::from_str(text).map_err(|e| fail(&format!("not JSON: {e}")))?;
        if v["format"] != PART_FORMAT || v["version"] != PART_VERSION {
            return Err(fail(&format!(
                "not a part file (format {PART_FORMAT:?}, version {PART_VERSION} expected)"
            )));
        }
        let whole = |key: &str| v[key].as_u64().map(|x| x as usize);
        let total = whole("total_units").ok_or_else(|| fail("no total_units"))?;
        let shard = match v["shard"].as_array().map(Vec::as_slice) {
            Some([k, n]) => k.as_u64().zip(n.as_u64()),
            _ => None,
        }
        .map(|(k, n)| Shard {
            k: k as usize,
            n: n as usize,
        })
        .filter(|s| s.k >= 1 && s.k <= s.n)
        .ok_or_else(|| fail("shard must be [K, N] with 1 ≤ K ≤ N"))?;
        let mut units = BTreeMap::new();
        for item in v["units"].as_array().ok_or_else(|| fail("no units"))? {
            let pair = item.as_array().map(Vec::as_slice);
            let Some([u, value]) = pair else {
                return Err(fail("each unit must be [index, result]"));
            };
            let u = u.as_u64().map(|u| u as usize).filter(|&u| u < total);
            let u = u.ok_or_else(|| fail("a unit index is not below total_units"))?;
            if !shard.owns(u) || units.insert(u, value.clone()).is_some() {
                return Err(fail(&format!(
                    "unit {u} is not shard {}/{}'s, or repeated",
                    shard.k, shard.n
                )));
            }
        }
        Ok(Self {
            command: v["command"]
                .as_str()
                .ok_or_else(|| fail("no command"))?
                .to_owned(),
            config: v["config"].clone(),
            total,
            shard,
            units,
            seconds: v["seconds"].as_f64().unwrap_or(0.0),
        })
    }

    /// Every shard 1…N of one run, each once, combined into all its units.
    pub fn merge(parts: Vec<(String, Units)>) -> Result<Units, String> {
        let Some((first_name, first)) = parts.first().cloned() else {
            return Err("no part files".into());
        };
        let mut seen = vec![false; first.shard.n];
        let mut all = Units {
            shard: Shard::WHOLE,
            units: BTreeMap::new(),
            seconds: 0.0,
            ..first.clone()
        };
        for (name, p) in parts {
            let same = p.command == first.command && p.config == first.config;
            if !same || p.total != first.total || p.shard.n != first.shard.n {
                return Err(format!(
                    "{name} is not a part of the same run as {first_name} (command, settings or N differ)"
                ));
            }
            if std::mem::replace(&mut seen[p.shard.k - 1], true) {
                return Err(format!(
                    "{name}: shard {}/{} is given twice",
                    p.shard.k, p.shard.n
                ));
            }
            all.seconds += p.seconds;
            all.units.extend(p.units);
        }
        if let Some(k) = seen.iter().position(|s| !s) {
            return Err(format!("shard {}/{} is missing", k + 1, first.shard.n));
        }
        if all.units.len() != all.total {
            return Err(format!(
                "the parts hold {} of the run's {} units",
                all.units.len(),
                all.total
            ));
        }
        Ok(all)
    }

    /// The results of units `range`, in order (`Null` where one is missing).
    pub fn slice(&self, range: std::ops::Range<usize>) -> Vec<&Value> {
        range
            .map(|u| self.units.get(&u).unwrap_or(&Value::Null))
            .collect()
    }
}

/// Writes a shard's part to `path` (and prints it with `json`), or says where it went.
pub fn write_part(
    part: &Units,
    path: Option<&std::path::Path>,
    json: bool,
    out: &mut Out,
) -> CliResult {
    save_and_print(&part.to_json(), path, json, out)?;
    if let (Some(path), false) = (path, json) {
        writeln!(
            out,
            "shard {}/{}: {} of {} units, wrote {}",
            part.shard.k,
            part.shard.n,
            part.units.len(),
            part.total,
            path.display()
        )?;
    }
    Ok(())
}
