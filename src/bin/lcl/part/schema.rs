//! The part file's typed schema and its checks. The text is parsed straight
//! into typed structs (unknown and repeated keys refused, no tree of JSON
//! values), then: the format, version and build; the shard (1 ≤ K ≤ N ≤
//! 10000); the settings against the command's flag limits and the unit count
//! they give; each unit index below it, owned by the shard, once, all of the
//! shard's present; each result through the command's checks; the time.
//!
//! ```json
//! {"format":"limit-cycle-lab/part","version":2,"crate_version":"0.1.0",
//!  "command":"sweep","config":{"trials":2,"iterations":2},"total_units":96,
//!  "shard":[1,2],"units":[[0,{…}],[2,{…}],…],"seconds":1.5}
//! ```

use limit_cycle_lab::synthesis::file_error::{FileError, parse};
use limit_cycle_lab::synthesis::file_header::{CRATE_VERSION, check_build, check_header};
use serde::{Deserialize, Serialize};

use serde::de::DeserializeOwned;
use std::collections::BTreeMap;

use crate::limits::MAX_SHARDS;
use crate::shard::Shard;

/// The `format` of a part file.
pub const PART_FORMAT: &str = "limit-cycle-lab/part";
/// Its version (2: the typed schema, with `crate_version`).
pub const PART_VERSION: u32 = 2;

/// Why a part file cannot be merged; the message names the field.
pub type PartError = FileError<PartProblem>;

/// A sharded command: its settings and the result of one unit, and the
/// checks a part's values pass (the limits of the command's own flags).
pub trait Sharded {
    /// "sweep" or "reproduce".
    const COMMAND: &'static str;
    /// The settings every part of a run shares.
    type Config: Clone + PartialEq + std::fmt::Debug + Serialize + DeserializeOwned;
    /// One unit's result.
    type Unit: Clone + std::fmt::Debug + Serialize + DeserializeOwned;
    /// The run's number of units, once the settings pass the flags' checks.
    fn total_units(config: &Self::Config) -> Result<usize, PartError>;
    /// Checks unit `u`'s result (`field` names it in messages).
    fn check_unit(
        config: &Self::Config,
        u: usize,
        unit: &Self::Unit,
        field: &str,
    ) -> Result<(), PartError>;
}

/// A command's unit results.
pub struct Units<R: Sharded> {
    /// The settings every part must share (trials, iterations, …).
    pub config: R::Config,
    /// Units of the whole run.
    pub total: usize,
    /// Which shard these are (1/1 for all of them).
    pub shard: Shard,
    /// Unit index → result.
    pub units: BTreeMap<usize, R::Unit>,
    /// Time spent, s (summed over merged parts).
    pub seconds: f64,
}

impl<R: Sharded> Units<R> {
    /// The part file's JSON text.
    pub fn to_json(&self) -> String {
        to_json::<R>(self)
    }

    /// Reads a part file's JSON text, checked value by value.
    pub fn from_json(text: &str) -> Result<Self, PartError> {
        from_json::<R>(text)
    }
}

/// What only a part file can get wrong (see [`FileError`]).
#[derive(Debug, thiserror::Error)]
pub enum PartProblem {
    /// Not 1 ≤ K ≤ N ≤ [`MAX_SHARDS`].
    #[error("is [{k}, {n}]; a shard is [K, N] with 1 ≤ K ≤ N ≤ {MAX_SHARDS}")]
    Shard {
        /// K.
        k: usize,
        /// N.
        n: usize,
    },
    /// Another command's part.
    #[error("is {found:?}, expected {expected:?} (every part of a run has one command)")]
    Command {
        /// The part's command.
        found: String,
        /// The first part's.
        expected: &'static str,
    },
    /// A setting the command's flags refuse, or settings that contradict each other.
    #[error("{0}")]
    Setting(String),
    /// `total_units` is not what the settings give.
    #[error("is {found}, but the settings give {expected} units")]
    Total {
        /// The file's.
        found: usize,
        /// The settings'.
        expected: usize,
    },
    /// A unit index at or past `total_units`.
    #[error("unit index {index} is not below total_units = {total}")]
    Index {
        /// The index.
        index: usize,
        /// `total_units`.
        total: usize,
    },
    /// A unit of another shard.
    #[error("unit {index} belongs to shard {owner}/{n}, not this part's {k}/{n}")]
    NotOwned {
        /// The index.
        index: usize,
        /// Its shard.
        owner: usize,
        /// This part's K.
        k: usize,
        /// N.
        n: usize,
    },
    /// A unit given twice.
    #[error("unit {0} is given twice")]
    Repeated(usize),
    /// Units missing from the shard.
    #[error("holds {got} units, but shard {k}/{n} has {expected}")]
    Count {
        /// Units in the file.
        got: usize,
        /// Units of the shard.
        expected: usize,
        /// K.
        k: usize,
        /// N.
        n: usize,
    },
    /// A result that does not fit its place in the run.
    #[error("{0}")]
    Unit(String),
}

/// The file, typed by the command's settings `C` and unit results `U`.
#[derive(Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PartFile<C, U> {
    format: String,
    version: u32,
    crate_version: String,
    command: String,
    config: C,
    total_units: usize,
    shard: [usize; 2],
    units: Vec<(usize, U)>,
    seconds: f64,
}

/// The header and the command of a part, read before the rest (other keys
/// are skipped unread, so this costs no memory).
#[derive(Deserialize)]
struct Peek {
    format: String,
    version: u32,
    command: String,
}

/// A part's command, after its format and version are checked.
pub fn peek_command(text: &str) -> Result<String, PartError> {
    let peek: Peek = parse(text, "part")?;
    check_header((&peek.format, peek.version), (PART_FORMAT, PART_VERSION))?;
    Ok(peek.command)
}

/// Most seconds a part may report (about 30 years).
const MAX_SECONDS: f64 = 1e9;

fn to_json<R: Sharded>(units: &Units<R>) -> String {
    let file = PartFile {
        format: PART_FORMAT.to_owned(),
        version: PART_VERSION,
        crate_version: CRATE_VERSION.to_owned(),
        command: R::COMMAND.to_owned(),
        config: units.config.clone(),
        total_units: units.total,
        shard: [units.shard.k, units.shard.n],
        units: units.units.iter().map(|(u, v)| (*u, v.clone())).collect(),
        seconds: units.seconds,
    };
    serde_json::to_string_pretty(&file).unwrap_or_else(|e| format!("{{\"error\":\"{e}\"}}"))
}

fn from_json<R: Sharded>(text: &str) -> Result<Units<R>, PartError> {
    let command = peek_command(text)?;
    if command != R::COMMAND {
        let problem = PartProblem::Command {
            found: command,
            expected: R::COMMAND,
        };
        return Err(FileError::field("command", problem));
    }
    let file: PartFile<R::Config, R::Unit> = parse(text, "part")?;
    check_build(&file.crate_version)?;
    let [k, n] = file.shard;
    if !(1 <= k && k <= n && n <= MAX_SHARDS) {
        return Err(FileError::field("shard", PartProblem::Shard { k, n }));
    }
    let shard = Shard { k, n };
    let total = R::total_units(&file.config)?;
    if file.total_units != total {
        let problem = PartProblem::Total {
            found: file.total_units,
            expected: total,
        };
        return Err(FileError::field("total_units", problem));
    }
    let mut units = BTreeMap::new();
    for (i, (u, result)) in file.units.into_iter().enumerate() {
        let field = format!("units[{i}]");
        check_index(u, total, shard).map_err(|p| FileError::field(field.clone(), p))?;
        R::check_unit(&file.config, u, &result, &field)?;
        if units.insert(u, result).is_some() {
            return Err(FileError::field(field, PartProblem::Repeated(u)));
        }
    }
    let expected = (0..total).filter(|&u| shard.owns(u)).count();
    if units.len() != expected {
        let problem = PartProblem::Count {
            got: units.len(),
            expected,
            k,
            n,
        };
        return Err(FileError::field("units", problem));
    }
    FileError::check_range(|| "seconds".into(), file.seconds, [0.0, MAX_SECONDS], " s")?;
    Ok(Units {
        config: file.config,
        total,
        shard,
        units,
        seconds: file.seconds,
    })
}

/// Unit `u` is below `total` and `shard`'s.
fn check_index(u: usize, total: usize, shard: Shard) -> Result<(), PartProblem> {
    if u >= total {
        return Err(PartProblem::Index { index: u, total });
    }
    if !shard.owns(u) {
        return Err(PartProblem::NotOwned {
            index: u,
            owner: u % shard.n + 1,
            k: shard.k,
            n: shard.n,
        });
    }
    Ok(())
}
