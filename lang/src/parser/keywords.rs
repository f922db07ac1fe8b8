//! The reserved words and the keyword tokens, both taken from the grammar: the words from its
//! `keyword` rule (the one list of them), the tokens from the rules named `K_...`.

use super::Rule;
use std::sync::LazyLock;

/// The grammar's text, which holds the one list of reserved words.
const GRAMMAR: &str = include_str!("../grammar.pest");

/// The reserved words, in the order the grammar's `keyword` rule lists them.
static WORDS: LazyLock<Vec<String>> = LazyLock::new(|| rule_words(GRAMMAR, "keyword"));

/// The same words sorted, for lookups.
static SORTED: LazyLock<Vec<&'static str>> = LazyLock::new(|| {
    let mut words: Vec<&str> = WORDS.iter().map(String::as_str).collect();
    words.sort_unstable();
    words
});

/// For each rule (by its index), whether it is a keyword token such as `K_test`.
static TOKENS: LazyLock<Vec<bool>> = LazyLock::new(|| {
    let rules = Rule::all_rules();
    let len = rules.iter().map(|r| *r as usize + 1).max().unwrap_or(0);
    let mut tokens = vec![false; len];
    for r in rules {
        tokens[*r as usize] = format!("{r:?}").starts_with("K_");
    }
    tokens
});

/// The reserved words, which cannot name anything, in the grammar's order.
#[cfg(test)]
pub(crate) fn keywords() -> &'static [String] {
    &WORDS
}

/// True for a reserved word.
pub(crate) fn is_keyword(word: &str) -> bool {
    SORTED.binary_search(&word).is_ok()
}

/// True for a keyword token such as `K_test`, which builders skip.
pub(crate) fn is_keyword_token(r: Rule) -> bool {
    TOKENS.get(r as usize).copied().unwrap_or(false)
}

/// The words of rule `name` in `grammar`, written one first letter a line followed by the
/// rests of the words that start with it: `"a" ~ ("ction" ~ !ident_char | "nd" ~ ...)`.
fn rule_words(grammar: &str, name: &str) -> Vec<String> {
    let Some(body) = rule_body(grammar, name) else {
        return Vec::new();
    };
    let mut words = Vec::new();
    for line in body.lines() {
        let mut literals = line.split('"').skip(1).step_by(2);
        if let Some(first) = literals.next() {
            words.extend(literals.map(|rest| format!("{first}{rest}")));
        }
    }
    words
}

/// The text of rule `name`'s body: what follows `name = ` up to its closing brace.
fn rule_body<'g>(grammar: &'g str, name: &str) -> Option<&'g str> {
    let start = grammar.lines().find(|l| {
        l.strip_prefix(name)
            .is_some_and(|rest| rest.trim_start().starts_with('='))
    })?;
    let from = start.as_ptr() as usize - grammar.as_ptr() as usize;
    let rest = &grammar[from..];
    let open = rest.find('{')?;
    let mut depth = 0usize;
    for (i, c) in rest[open..].char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 1 => return Some(&rest[open + 1..open + i]),
            '}' => depth -= 1,
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::super::grammar::Grammar;
    use super::*;
    use pest::Parser as _;
    use std::collections::HashSet;

    /// The rules that spell one or more words and end at a word boundary: the keyword tokens
    /// and the other word rules (`true_lit`, `not_op`, `fluent_kind`...).
    fn word_rules() -> Vec<(&'static str, Vec<&'static str>)> {
        GRAMMAR
            .lines()
            .filter_map(|l| {
                let (name, body) = l.split_once('=')?;
                let name = name.trim();
                let is_rule =
                    !name.is_empty() && name.chars().all(|c| c.is_alphanumeric() || c == '_');
                let words: Vec<&str> = body.split('"').skip(1).step_by(2).collect();
                let is_word = |w: &&str| {
                    w.chars().any(|c| c.is_ascii_lowercase())
                        && w.chars().all(|c| c.is_ascii_lowercase() || c == '_')
                };
                let spells = !words.is_empty() && words.iter().all(is_word);
                (is_rule && spells && name != "keyword").then_some((name, words))
            })
            .collect()
    }

    #[test]
    fn the_list_is_read_from_the_grammar() {
        assert_eq!(keywords().len(), 56, "{:?}", keywords());
        assert!(is_keyword("with_ctrl") && is_keyword("in") && !is_keyword("count"));
        assert!(is_keyword_token(Rule::K_test) && !is_keyword_token(Rule::ident));
    }

    #[test]
    fn the_keyword_rule_takes_each_word_whole_and_only_at_a_word_boundary() {
        for w in keywords() {
            let parsed = Grammar::parse(Rule::keyword, w).map(|mut p| p.next().map(|p| p.as_str()));
            assert_eq!(
                parsed.ok().flatten(),
                Some(w.as_str()),
                "`{w}` is not taken whole"
            );
            for tail in ["x", "_", "1"] {
                let longer = format!("{w}{tail}");
                assert!(
                    Grammar::parse(Rule::keyword, &longer).is_err(),
                    "`{longer}` is taken as a keyword"
                );
            }
        }
    }

    #[test]
    fn every_word_rule_spells_listed_words_and_every_word_is_used() {
        // `count`, `sum`, `min` and `max` are aggregates only before `x in`: not reserved.
        let contextual = ["count", "sum", "min", "max"];
        let mut used = HashSet::new();
        for (name, words) in word_rules() {
            for w in words {
                assert!(
                    is_keyword(w) || (name == "agg_kw" && contextual.contains(&w)),
                    "rule `{name}` spells `{w}`, which the keyword list lacks"
                );
                used.insert(w);
            }
        }
        for w in keywords() {
            assert!(
                used.contains(w.as_str()),
                "the keyword `{w}` is used by no rule"
            );
        }
    }

    #[test]
    fn every_word_rule_ends_at_a_word_boundary() {
        for (name, _) in word_rules() {
            let line = GRAMMAR
                .lines()
                .find(|l| l.split('=').next().map(str::trim) == Some(name));
            assert!(
                line.is_some_and(|l| l.contains("!ident_char")),
                "rule `{name}` does not end at a word boundary"
            );
        }
    }

    #[test]
    fn the_language_reference_lists_the_same_keywords() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/language.md");
        let doc = std::fs::read_to_string(path).expect("docs/language.md exists");
        let after = doc
            .split("**Keywords**")
            .nth(1)
            .expect("a Keywords paragraph");
        let block = after
            .split("```text")
            .nth(1)
            .and_then(|b| b.split("```").next());
        let mut listed: Vec<&str> = block.expect("a text block").split_whitespace().collect();
        let mut words: Vec<&str> = keywords().iter().map(String::as_str).collect();
        listed.sort_unstable();
        words.sort_unstable();
        assert_eq!(listed, words);
    }
}
