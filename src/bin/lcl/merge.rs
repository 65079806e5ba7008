//! `lcl merge PART…`: combines the parts of a sharded `sweep` or `reproduce`
//! (`--shard K/N --out PART.json`, every shard once) and prints what the
//! unsharded command prints (its `seconds` is the parts' sum).

use clap::Args;

use crate::error::CliResult;
use crate::input_file::read_text;
use crate::limits::MAX_SHARDS;
use crate::out_file::check_out;
use crate::output::Out;
use crate::part::Units;

/// Arguments of `lcl merge`.
#[derive(Args, Debug)]
pub struct MergeArgs {
    /// The part files, every shard 1…N of one run (at most 10000 files).
    #[arg(required = true, num_args = 1..)]
    pub parts: Vec<std::path::PathBuf>,
    /// Write the merged JSON here (as the command's --out would); checked before the work.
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
    let mut parts = Vec::with_capacity(a.parts.len());
    for path in &a.parts {
        let name = path.display().to_string();
        parts.push((name.clone(), Units::from_json(&read_text(path)?, &name)?));
    }
    let all = Units::merge(parts)?;
    match all.command.as_str() {
        "sweep" => crate::sweep::finish(&all, a.json, a.out.as_deref(), out),
        "reproduce" => crate::reproduce::finish(&all, a.json, a.out.as_deref(), out),
        other => Err(
            format!("parts of an unknown command {other:?}: expected sweep or reproduce").into(),
        ),
    }
}
