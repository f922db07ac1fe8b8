//! Byte and token edits: delete, insert, duplicate, splice, swap, and literals replaced by
//! edge values.

use rand::Rng;
use rand::seq::IndexedRandom;
use rand_chacha::ChaCha8Rng;

/// Numbers at the edges of what the language and the machine hold.
pub const EDGE_NUMBERS: &[&str] = &[
    "9223372036854775807",
    "9223372036854775808",
    "-9223372036854775808",
    "18446744073709551616",
    "1e308",
    "1e309",
    "-1e308",
    "1e-400",
    "-0.0",
    "0.0",
    "NaN",
    "nan",
    "inf",
    "1.7976931348623157e308",
    "4.9e-324",
    "0",
    "-1",
    "1.",
    ".5",
    "1_000",
    "0x10",
];

/// Small numbers: mutants that stay well typed and cheap to run.
pub const SMALL_NUMBERS: &[&str] = &["0", "1", "2", "3", "-1", "0.5", "1.0", "0.0", "100"];

/// Words of the language, to insert.
const TOKENS: &[&str] = &[
    "proc",
    "main",
    "(",
    ")",
    "{",
    "}",
    ";",
    "fluent",
    "x",
    ":",
    "int",
    "=",
    "1",
    "action",
    "effect",
    ":=",
    "choose",
    "or",
    "pick",
    "in",
    "where",
    "solve",
    "horizon",
    "if",
    "then",
    "else",
    "not",
    "and",
    "+",
    "*",
    "?",
    "!",
    "??",
    "[",
    "]",
    ",",
    "outcome",
    "prob",
    "0.5",
    "domain",
    "exists",
    "sum",
    "\"t\"",
    "..",
    "while",
    "test",
    "none",
    "self",
    "import",
    "search",
    "budget",
    "loop",
    "star",
    "conc",
    "pconc",
    "whenever",
    "wait_for",
    "let",
    "report",
    "fail",
    "nil",
    "real",
    "bool",
    "text",
    "list<int>",
    "vec2",
    "duration",
    "requires",
    "sensed",
    "exogenous",
    "extern",
    "reward",
    "fn",
    "return",
    "now",
    "//",
    "/*",
    "*/",
    "\"",
    "\\",
    "-",
    "/",
    "%",
    "<",
    ">=",
    "==",
    "!=",
    "@",
    "#",
    "\n",
    "\t",
    "é",
    "\u{0}",
];

/// The byte ranges of the tokens of `text`: runs of word characters, runs of spaces, and
/// single other bytes (a UTF-8 sequence is kept whole).
#[must_use]
pub fn tokens(text: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < text.len() {
        let j = token_end(text, i);
        out.push((i, j));
        i = j;
    }
    out
}

fn token_end(text: &[u8], i: usize) -> usize {
    let word = |b: u8| b.is_ascii_alphanumeric() || b == b'_' || b == b'.';
    let class = |b: u8| {
        if word(b) {
            0
        } else if b.is_ascii_whitespace() {
            1
        } else {
            2
        }
    };
    let c = class(text[i]);
    let mut j = i + 1;
    if c == 2 {
        while j < text.len() && text[j] & 0xC0 == 0x80 {
            j += 1;
        }
        return j;
    }
    while j < text.len() && class(text[j]) == c {
        j += 1;
    }
    j
}

/// A random token's range, if `text` has any.
fn pick_token(text: &[u8], rng: &mut ChaCha8Rng, number: bool) -> Option<(usize, usize)> {
    let all = tokens(text);
    let wanted: Vec<_> = all
        .into_iter()
        .filter(|&(a, _)| !number || text[a].is_ascii_digit())
        .collect();
    wanted.choose(rng).copied()
}

/// Replaces a number literal with one of `values` (or inserts one where there is none).
pub fn replace_literal(text: &mut Vec<u8>, rng: &mut ChaCha8Rng, values: &[&str]) {
    let v = values.choose(rng).copied().unwrap_or("0").as_bytes();
    match pick_token(text, rng, true) {
        Some((a, b)) => drop(text.splice(a..b, v.iter().copied())),
        None => insert_at_random(text, v, rng),
    }
}

/// Swaps two tokens.
pub fn swap_tokens(text: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    let (Some(x), Some(y)) = (pick_token(text, rng, false), pick_token(text, rng, false)) else {
        return;
    };
    let (first, second) = if x.0 <= y.0 { (x, y) } else { (y, x) };
    if first.1 > second.0 {
        return;
    }
    let a = text[first.0..first.1].to_vec();
    let b = text[second.0..second.1].to_vec();
    text.splice(second.0..second.1, a);
    text.splice(first.0..first.1, b);
}

/// Inserts a word of the language at a token boundary, with a space either side.
pub fn insert_token(text: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    let t = format!(" {} ", TOKENS.choose(rng).copied().unwrap_or("x"));
    let at = pick_token(text, rng, false).map_or(0, |(a, _)| a);
    text.splice(at..at, t.bytes());
}

/// Deletes one token.
pub fn delete_token(text: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    if let Some((a, b)) = pick_token(text, rng, false) {
        text.drain(a..b);
    }
}

/// Duplicates a line after itself.
pub fn duplicate_line(text: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    let starts: Vec<usize> = std::iter::once(0)
        .chain(
            text.iter()
                .enumerate()
                .filter(|(_, b)| **b == b'\n')
                .map(|(i, _)| i + 1),
        )
        .filter(|&i| i < text.len())
        .collect();
    let Some(&a) = starts.choose(rng) else {
        return;
    };
    let b = text[a..]
        .iter()
        .position(|&c| c == b'\n')
        .map_or(text.len(), |n| a + n + 1);
    let line = text[a..b].to_vec();
    text.splice(b..b, line);
}

/// Inserts a random range of `other` at a random place.
pub fn splice(text: &mut Vec<u8>, other: &str, rng: &mut ChaCha8Rng) {
    let o = other.as_bytes();
    if o.is_empty() {
        return;
    }
    let a = rng.random_range(0..o.len());
    let b = rng.random_range(a..=o.len().min(a + 400));
    insert_at_random(text, &o[a..b], rng);
}

/// Deletes a random range of up to 200 bytes.
pub fn delete_range(text: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    if text.is_empty() {
        return;
    }
    let a = rng.random_range(0..text.len());
    let b = rng.random_range(a..=text.len().min(a + 200));
    text.drain(a..b);
}

/// Inserts up to 16 random bytes, which may make the text invalid UTF-8.
pub fn insert_bytes(text: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    let n = rng.random_range(1..=16);
    let bytes: Vec<u8> = (0..n).map(|_| rng.random()).collect();
    insert_at_random(text, &bytes, rng);
}

/// Replaces a word with a very long name (up to 100,000 characters).
pub fn long_name(text: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    let n = *[64usize, 1000, 10_000, 100_000].choose(rng).unwrap_or(&64);
    let name = "x".repeat(n);
    match pick_token(text, rng, false) {
        Some((a, b)) if text[a].is_ascii_alphabetic() => drop(text.splice(a..b, name.bytes())),
        _ => insert_at_random(text, name.as_bytes(), rng),
    }
}

/// Inserts `bytes` at a random byte offset.
pub fn insert_at_random(text: &mut Vec<u8>, bytes: &[u8], rng: &mut ChaCha8Rng) {
    let at = rng.random_range(0..=text.len());
    text.splice(at..at, bytes.iter().copied());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_cover_the_text_and_keep_utf8_sequences_whole() {
        let t = "a1 := f(é);".as_bytes();
        let ranges = tokens(t);
        let words: Vec<&str> = ranges
            .iter()
            .map(|&(a, b)| std::str::from_utf8(&t[a..b]).unwrap())
            .collect();
        assert_eq!(words, ["a1", " ", ":", "=", " ", "f", "(", "é", ")", ";"]);
    }
}
