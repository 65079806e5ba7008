//! The results of a command's work units: all of them (an unsharded run), or
//! one shard's, written as a part file by `--shard K/N --out PART.json` and
//! combined by `lcl merge`. A command's output is made from its units alone,
//! so the merged parts print what the unsharded run prints. Numbers keep their
//! bits through the file (`serde_json`'s `float_roundtrip`). A part is read
//! back through one typed schema (`part/schema.rs`): every value passes the
//! checks of the command that wrote it.

mod schema;

pub use schema::{PartError, PartProblem, Sharded, Units, peek_command};

use std::collections::BTreeMap;

use crate::error::CliResult;
use crate::out_file::save_and_print;
use crate::output::Out;
use crate::shard::Shard;

impl<R: Sharded> Units<R> {
    /// Every shard 1…N of one run, each once, combined into all its units.
    pub fn merge(parts: Vec<(String, Units<R>)>) -> Result<Units<R>, String> {
        let Some((first_name, first)) = parts.first() else {
            return Err("no part files".into());
        };
        let (first_name, n) = (first_name.clone(), first.shard.n);
        let mut seen = vec![false; n];
        let mut all = Units {
            config: first.config.clone(),
            total: first.total,
            shard: Shard::WHOLE,
            units: BTreeMap::new(),
            seconds: 0.0,
        };
        for (name, p) in parts {
            if p.shard.n != n {
                return Err(format!(
                    "{name}: field \"shard\": N = {}, but {first_name} has N = {n}",
                    p.shard.n
                ));
            }
            if p.config != all.config {
                return Err(format!(
                    "{name}: field \"config\": the settings differ from {first_name}'s (parts of one run share them)"
                ));
            }
            if std::mem::replace(&mut seen[p.shard.k - 1], true) {
                return Err(format!(
                    "{name}: field \"shard\": shard {}/{n} is given twice",
                    p.shard.k
                ));
            }
            all.seconds += p.seconds;
            all.units.extend(p.units);
        }
        if let Some(k) = seen.iter().position(|s| !s) {
            return Err(format!("shard {}/{n} is missing", k + 1));
        }
        Ok(all)
    }

    /// The results of units `range`, in order (all present in a merged run).
    pub fn slice(&self, range: std::ops::Range<usize>) -> Vec<&R::Unit> {
        range.filter_map(|u| self.units.get(&u)).collect()
    }
}

/// Writes a shard's part to `path` (and prints it with `json`), or says where it went.
pub fn write_part<R: Sharded>(
    part: &Units<R>,
    path: Option<&std::path::Path>,
    json: bool,
    out: &mut Out,
) -> CliResult {
    let value: serde_json::Value =
        serde_json::from_str(&part.to_json()).map_err(|e| format!("part: {e}"))?;
    save_and_print(&value, path, json, out)?;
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
