//! "Did you mean" for names that are close to a declared one.

/// The candidate closest to `name` by edit distance, when it is close enough to be a typo.
pub fn did_you_mean<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
    let limit = (name.chars().count() / 3).max(1);
    candidates
        .into_iter()
        .filter(|c| *c != name)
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
}
