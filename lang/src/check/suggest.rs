//! "Did you mean" for names that are close to a declared one.

/// Names longer than this get no suggestion: the edit distance costs the product of the two
/// lengths, and a name of thousands of characters is no typo.
pub(crate) const MAX_SUGGESTED: usize = 64;

/// The candidate closest to `name` by edit distance, when it is close enough to be a typo.
pub fn did_you_mean<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    let len = name.chars().count();
    if len > MAX_SUGGESTED {
        return None;
    }
    let limit = (len / 3).max(1);
    candidates
        .into_iter()
        .filter(|c| *c != name && c.chars().count().abs_diff(len) <= limit)
        .map(|c| (strsim::damerau_levenshtein(name, c), c))
        .filter(|(d, _)| *d <= limit)
        .min()
        .map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_near_misses_only() {
        let names = ["holding", "deliver", "move"];
        assert_eq!(did_you_mean("holdng", names), Some("holding"));
        assert_eq!(did_you_mean("mvoe", names), Some("move"));
        assert_eq!(did_you_mean("xyz", names), None);
    }

    #[test]
    fn long_names_get_no_suggestion_and_cost_nothing() {
        // Found by the fuzzer: two names of 100,000 characters took 38 s to compare.
        let long = "x".repeat(100_000);
        let near = format!("{}y", "x".repeat(99_999));
        assert_eq!(did_you_mean(&near, [long.as_str()]), None);
        let at_limit = "a".repeat(MAX_SUGGESTED);
        let typo = format!("{}b", "a".repeat(MAX_SUGGESTED - 1));
        assert_eq!(
            did_you_mean(&typo, [at_limit.as_str()]),
            Some(at_limit.as_str())
        );
    }
}
