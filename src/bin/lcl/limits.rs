//! The range of every count the CLI takes. The argument parser checks them, so
//! a count out of range is refused before any work or allocation; each flag's
//! `--help` states its range (tests/cli.rs checks that the two agree).

pub use limit_cycle_lab::learn::power_settings::{MAX_BATCH, MAX_HORIZON, MAX_ITERATIONS};

/// Most steps of `lcl walk`.
pub const MAX_WALK_STEPS: usize = 100_000;
/// Most steps the walker must complete in `lcl robustness` (each of its
/// disturbances is a walk of this many steps).
pub const MAX_ROBUSTNESS_STEPS: usize = 1_000;
/// Most trials per run, sweep point or rescued policy.
pub const MAX_TRIALS: usize = 10_000;
/// Most points of `lcl gait --sweep`.
pub const MAX_SWEEP_POINTS: usize = 10_000;
/// Most strides per timed batch of `lcl bench`.
pub const MAX_BENCH_BATCH: usize = 1_000_000;
/// Most timed batches of `lcl bench`.
pub const MAX_BENCH_BATCHES: usize = 10_000;
/// Most strides of one timed series of `lcl bench` (batch × batches): about
/// minutes, not hours, per series.
pub const MAX_BENCH_STRIDES: usize = 10_000_000;

/// Most shards of a sharded `sweep` or `reproduce`, and most parts `lcl merge` reads.
pub const MAX_SHARDS: usize = 10_000;

/// Parses a whole number from `MIN` to `MAX` (a value parser for clap).
pub fn count<const MIN: usize, const MAX: usize>(s: &str) -> Result<usize, String> {
    let t = s.trim();
    let digits = !t.is_empty() && t.bytes().all(|b| b.is_ascii_digit());
    // All digits but beyond usize: out of range like any other big number.
    let n = digits.then(|| t.parse::<usize>().unwrap_or(usize::MAX));
    match n {
        Some(n) if (MIN..=MAX).contains(&n) => Ok(n),
        _ => Err(format!("must be a whole number from {MIN} to {MAX}")),
    }
}

/// Parses a seed, a whole number from 0 to 2^64 − 1 (a value parser for clap).
pub fn seed(s: &str) -> Result<u64, String> {
    let t = s.trim();
    t.parse::<u64>()
        .ok()
        .filter(|_| t.bytes().all(|b| b.is_ascii_digit()))
        .ok_or_else(|| format!("must be a whole number from 0 to {}", u64::MAX))
}

#[cfg(test)]
mod tests {
    use crate::limits::{count, seed};

    #[test]
    fn counts_are_whole_numbers_in_range() {
        assert_eq!(count::<1, 10>("1"), Ok(1));
        assert_eq!(count::<1, 10>(" 10 "), Ok(10));
        assert_eq!(count::<0, 10>("0"), Ok(0));
        for bad in [
            "0",
            "11",
            "-1",
            "1.5",
            "1e3",
            "",
            "+3",
            "x",
            "99999999999999999999999",
        ] {
            let e = count::<1, 10>(bad).expect_err(bad);
            assert_eq!(e, "must be a whole number from 1 to 10", "{bad}");
        }
        assert_eq!(seed("18446744073709551615"), Ok(u64::MAX));
        for bad in ["-1", "+1", "18446744073709551616", "1e3", ""] {
            assert!(seed(bad).is_err(), "{bad}");
        }
    }
}
