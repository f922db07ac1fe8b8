//! Where a dotted key (`office.rooms[2].goal`, `robots[1].start`) is written in a TOML
//! file's text: its line and column, for error messages.

use toml::de::{DeTable, DeValue};

/// Line and column (1-based) of byte offset `at` in `text`.
#[must_use]
pub fn line_col(text: &str, at: usize) -> (usize, usize) {
    let mut at = at.min(text.len());
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// One step of a dotted key: a table key or an array index.
#[derive(Debug, PartialEq)]
enum Step<'a> {
    Key(&'a str),
    Index(usize),
}

fn steps(key: &str) -> Vec<Step<'_>> {
    let mut out = Vec::new();
    for part in key.split('.') {
        let mut pieces = part.split('[');
        if let Some(name) = pieces.next().filter(|n| !n.is_empty()) {
            out.push(Step::Key(name));
        }
        for idx in pieces {
            if let Ok(i) = idx.trim_end_matches(']').parse() {
                out.push(Step::Index(i));
            }
        }
    }
    out
}

/// The line and column of `key` in `text`: where its last part is written (the key of a
/// table entry, or the element of an array). When only a prefix of the key is written (a
/// default left out), where that prefix is; `None` when nothing of it is, or the text
/// does not parse.
#[must_use]
pub fn locate_key(text: &str, key: &str) -> Option<(usize, usize)> {
    let doc = DeTable::parse(text).ok()?;
    let mut table: Option<&DeTable<'_>> = Some(doc.get_ref());
    let mut value: Option<&DeValue<'_>> = None;
    let mut found = None;
    for step in steps(key) {
        let next = match (step, table, value) {
            (Step::Key(k), Some(t), _) => t
                .iter()
                .find(|(name, _)| name.get_ref().as_ref() == k)
                .map(|(name, v)| (name.span(), v)),
            (Step::Index(i), _, Some(DeValue::Array(a))) => a.get(i).map(|v| (v.span(), v)),
            _ => None,
        };
        let Some((span, v)) = next else { break };
        found = Some(span.start);
        value = Some(v.get_ref());
        table = match v.get_ref() {
            DeValue::Table(t) => Some(t),
            _ => None,
        };
    }
    found.map(|at| line_col(text, at))
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "world = \"office\"\n\n[[robots]]\nname = \"a\"\nstart = [1, 2, 0]\n\n\
                        [[robots]]\nname = \"b\"\nstart = [3, 4, 0]\n\n[office]\nmap = \"m\"\n\
                        rooms = [{ name = \"r\", rect = [0, 0, 1, 1], goal = [0.5, 0.5] }]\n\n\
                        [office.people]\ncount = 3\n";

    #[test]
    fn keys_in_arrays_of_tables_and_inline_tables_are_found() {
        assert_eq!(locate_key(TEXT, "robots[1].start"), Some((9, 1)));
        assert_eq!(locate_key(TEXT, "robots[0].start"), Some((5, 1)));
        assert_eq!(locate_key(TEXT, "office.people.count"), Some((16, 1)));
        assert_eq!(locate_key(TEXT, "office.rooms[0].goal"), Some((13, 45)));
        assert_eq!(locate_key(TEXT, "robots[1].start[1]"), Some((9, 13)));
    }

    #[test]
    fn a_key_left_out_is_placed_at_what_is_written_of_it() {
        assert_eq!(locate_key(TEXT, "office.people.speed"), Some((15, 9)));
        assert_eq!(locate_key(TEXT, "params.dt"), None);
        assert_eq!(locate_key("a = [", "a"), None);
    }

    #[test]
    fn line_and_column_count_characters() {
        assert_eq!(line_col("ab\nçd", 5), (2, 2));
        assert_eq!(line_col("ab", 99), (1, 3));
    }
}
