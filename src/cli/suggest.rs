//! "Did you mean" for names given on the command line.

/// The candidate closest to `name` by edit distance, when it is close enough to be a typo (at
/// most a third of its length, and at least one edit); names over 64 characters get none.
pub fn nearest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let len = name.chars().count();
    if len > 64 {
        return None;
    }
    let limit = (len / 3).max(1);
    candidates
        .into_iter()
        .filter(|c| *c != name)
        .map(|c| (strsim::damerau_levenshtein(name, c), c))
        .filter(|(d, _)| *d <= limit)
        .min()
        .map(|(_, c)| c)
}

/// `names` joined by commas, the first `most` of them, then how many more.
pub fn list(names: &[&str], most: usize) -> String {
    let mut text = names[..names.len().min(most)].join(", ");
    if names.len() > most {
        text.push_str(&format!(" and {} more", names.len() - most));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn near_misses_only() {
        assert_eq!(nearest("mian", ["main", "serve"]), Some("main"));
        assert_eq!(nearest("xyz", ["main", "serve"]), None);
        assert_eq!(nearest(&"m".repeat(100), ["main"]), None);
    }

    #[test]
    fn long_lists_are_cut() {
        assert_eq!(list(&["a", "b", "c"], 2), "a, b and 1 more");
        assert_eq!(list(&["a"], 2), "a");
    }
}
