//! `lcl merge PART…`: combines the parts of a sharded `sweep` or `reproduce`
//! (`--shard K/N --out PART.json`, every shard once) and prints what the
//! unsharded command prints (its `seconds` is the parts' sum). Each part is
//! read through the typed schema of `part`, so a part the command could not
//! have written is refused with the field at fault.

use clap::Args;

use crate::error::CliResult;
use crate::input_file::read_text;
use crate::limits::MAX_SHARDS;
use crate::out_file::check_out;
use crate::output::Out;
use crate::part::{Sharded, Units, peek_command};
use crate::reproduce::ReproduceRun;
use crate::sweep::SweepRun;

/// Arguments of `lcl merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// The part files, every shard 1…N of one run (at most 10000 files).
    #[arg(required = true, num_args = 1..)]
    pub parts: Vec<std::path::PathBuf>,
    /// Write the merged JSON here (as the command's --out would), whole or
    /// not at all; checked before the work.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// Runs `lcl merge`.
pub fn run(a: &MergeArgs, out: &mut Out) -> CliResult {
    if a.parts.len() > MAX_SHARDS {
        return Err(format!("at most {MAX_SHARDS} part files, got {}", a.parts.len()).into());
    }
    check_out(a.out.as_deref())?;
    let first = &a.parts[0];
    let text = read_text(first)?;
    let command = peek_command(&text).map_err(|e| format!("{}: {e}", first.display()))?;
    match command.as_str() {
        "sweep" => {
            let all = read_all::<SweepRun>(a, text)?;
            crate::sweep::finish(&all, a.json, a.out.as_deref(), out)
        }
        "reproduce" => {
            let all = read_all::<ReproduceRun>(a, text)?;
            crate::reproduce::finish(&all, a.json, a.out.as_deref(), out)
        }
        other => Err(format!(
            "{}: field \"command\" is {other:?}, expected \"sweep\" or \"reproduce\"",
            first.display()
        )
        .into()),
    }
}

/// Reads every part as a part of `R` (the first one's text is `first`) and merges them.
fn read_all<R: Sharded>(a: &MergeArgs, first: String) -> Result<Units<R>, String> {
    let mut parts = Vec::with_capacity(a.parts.len());
    let mut text = Some(first);
    for path in &a.parts {
        let name = path.display().to_string();
        let t = match text.take() {
            Some(t) => t,
            None => read_text(path)?,
        };
        parts.push((
            name.clone(),
            Units::<R>::from_json(&t).map_err(|e| format!("{name}: {e}"))?,
        ));
    }
    Units::merge(parts)
}
