//! `--shard K/N`: which of a command's work units this run does. Unit u
//! belongs to shard (u mod N) + 1, so every shard gets a share of each kind
//! of unit; every unit's seed is fixed, so a unit gives the same bits in any
//! shard, and `lcl merge` of all N parts equals the unsharded run.

use clap::Args;

use crate::limits::MAX_SHARDS;
use crate::out_file::check_out;

/// The output flags of a sharded command (`reproduce`, `sweep`).
#[derive(Args, Debug)]
pub struct ShardArgs {
    /// Run only shard K of N (1 ≤ K ≤ N ≤ 10000) and write that part to
    /// --out, for `lcl merge`.
    #[arg(long, value_parser = parse_shard, allow_hyphen_values = true)]
    pub shard: Option<Shard>,
    /// Write the JSON here (with --shard: the part), whole or not at all;
    /// checked before the work.
    #[arg(long)]
    pub out: Option<std::path::PathBuf>,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

impl ShardArgs {
    /// Checks the flags and `--out` before the work.
    pub fn check(&self) -> Result<(), String> {
        check_shard_output(self.shard, self.out.as_deref(), self.json)?;
        check_out(self.out.as_deref())
    }

    /// The shard to run (the whole run without --shard).
    pub fn shard(&self) -> Shard {
        self.shard.unwrap_or(Shard::WHOLE)
    }
}

/// Shard K of N (1 ≤ K ≤ N).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// K, from 1.
    pub k: usize,
    /// N, the number of shards.
    pub n: usize,
}

impl Shard {
    /// The whole run: shard 1 of 1.
    pub const WHOLE: Shard = Shard { k: 1, n: 1 };

    /// True when unit `u` is this shard's.
    pub fn owns(&self, u: usize) -> bool {
        u % self.n == self.k - 1
    }
}

/// Parses `K/N`, whole numbers with 1 ≤ K ≤ N ≤ 10000 (a value parser for clap).
pub fn parse_shard(s: &str) -> Result<Shard, String> {
    let bad = || format!("expected K/N with 1 ≤ K ≤ N ≤ {MAX_SHARDS}, got {s:?}");
    let (k, n) = s.trim().split_once('/').ok_or_else(bad)?;
    let whole = |t: &str| {
        let t = t.trim();
        (!t.is_empty() && t.bytes().all(|b| b.is_ascii_digit()))
            .then(|| t.parse::<usize>().unwrap_or(usize::MAX))
            .ok_or_else(bad)
    };
    let (k, n) = (whole(k)?, whole(n)?);
    if k >= 1 && k <= n && n <= MAX_SHARDS {
        Ok(Shard { k, n })
    } else {
        Err(bad())
    }
}

/// A sharded run writes its part to `--out` (or prints it with `--json`).
pub fn check_shard_output(
    shard: Option<Shard>,
    out: Option<&std::path::Path>,
    json: bool,
) -> Result<(), String> {
    if shard.is_some() && out.is_none() && !json {
        return Err("--shard needs --out PART.json (or --json) for its part".into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::shard::{Shard, parse_shard};

    #[test]
    fn shards_parse_and_split_the_units() {
        assert_eq!(parse_shard("2/3"), Ok(Shard { k: 2, n: 3 }));
        assert_eq!(parse_shard(" 1/1 "), Ok(Shard::WHOLE));
        for bad in [
            "0/3", "4/3", "1/0", "1/10001", "-1/3", "1/", "/2", "2", "1.5/3", "a/b",
        ] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
        let n = 3;
        for u in 0..10 {
            let owners = (1..=n).filter(|&k| Shard { k, n }.owns(u)).count();
            assert_eq!(owners, 1, "unit {u}");
        }
    }
}
