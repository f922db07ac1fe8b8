//! The seeds an `eval` runs: `--runs N` (1..N) or `--seeds A..B` (both ends included).

use std::ops::RangeInclusive;

/// The most runs one `eval` makes of a scenario.
const MAX_RUNS: u64 = 1_000_000;

/// The seeds `--seeds A..B` or `--runs N` name (1..10 without either); an error for an empty,
/// reversed, malformed or too large range.
pub fn range(seeds: Option<&str>, runs: Option<u64>) -> Result<RangeInclusive<u64>, String> {
    let r = match (seeds, runs) {
        (Some(text), _) => parse(text)?,
        (None, Some(0)) => return Err("--runs must be at least 1".into()),
        (None, n) => 1..=n.unwrap_or(10),
    };
    if r.end() - r.start() >= MAX_RUNS {
        return Err(format!("at most {MAX_RUNS} runs at once (split the seeds)"));
    }
    Ok(r)
}

/// `A..B`, both ends included, A <= B.
fn parse(text: &str) -> Result<RangeInclusive<u64>, String> {
    let bad = || {
        format!("--seeds `{text}` is not a range of seeds: write A..B with 0 <= A <= B (`51..100`)")
    };
    let (a, b) = text.split_once("..").ok_or_else(bad)?;
    let (a, b): (u64, u64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if a > b {
        return Err(bad());
    }
    Ok(a..=b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_ranges_include_both_ends_and_refuse_nonsense() {
        assert_eq!(parse("51..100"), Ok(51..=100));
        assert_eq!(parse("7..7"), Ok(7..=7));
        for bad in [
            "",
            "5",
            "9..3",
            "a..b",
            "-1..4",
            "1...4",
            "1..18446744073709551616",
        ] {
            assert!(parse(bad).is_err(), "{bad}");
        }
        assert_eq!(range(None, None), Ok(1..=10));
        assert_eq!(range(None, Some(3)), Ok(1..=3));
        assert!(range(None, Some(0)).is_err());
        assert!(range(Some("0..18446744073709551615"), None).is_err());
    }
}
