//! Large constructs: deep nesting, long chains of operators, huge literals, long statement
//! lists, at the limits of the checker (128 levels, 10,000 operators) and beyond.

use super::edit::insert_at_random;
use rand::Rng;
use rand::seq::IndexedRandom;
use rand_chacha::ChaCha8Rng;

/// Depths around the nesting limit and far past it.
const DEPTHS: &[usize] = &[64, 127, 128, 129, 200, 1000, 20_000];

/// Lengths of chains around the operator limit and far past it.
const LENGTHS: &[usize] = &[1000, 9999, 10_000, 10_001, 30_000];

/// A large expression, chosen at random.
#[must_use]
pub fn big_expr(rng: &mut ChaCha8Rng) -> String {
    let d = *DEPTHS.choose(rng).unwrap_or(&64);
    let n = *LENGTHS.choose(rng).unwrap_or(&1000);
    match rng.random_range(0..11) {
        0 => wrap("(", "1", ")", d),
        1 => wrap("[", "1", "]", d),
        2 => format!("{}true", "not ".repeat(d)),
        3 => format!("{}1", "- ".repeat(d)),
        4 => chain("1", " + ", n),
        5 => chain("none", " ?? ", n),
        6 => chain("true", " and ", n),
        7 => "9".repeat(*[400usize, 10_000, 100_000].choose(rng).unwrap_or(&400)),
        8 => format!("1.{}e5", "0".repeat(10_000)),
        9 => format!("\"{}\"", "a".repeat(100_000)),
        _ => wrap("if true then (", "1", ") else 0", d),
    }
}

/// A large statement list, chosen at random.
#[must_use]
pub fn big_stmt(rng: &mut ChaCha8Rng) -> String {
    let d = *DEPTHS.choose(rng).unwrap_or(&64);
    let n = *LENGTHS.choose(rng).unwrap_or(&1000);
    match rng.random_range(0..5) {
        0 => wrap("if true { ", "nil;", " }", d),
        1 => wrap("{ ", "nil;", " }", d),
        2 => "nil; ".repeat(n * 3),
        3 => format!("choose {{ nil; }}{}", " or { nil; }".repeat(n / 10)),
        _ => wrap("while false { ", "nil;", " }", d),
    }
}

/// `open` `depth` times, `inner`, `close` `depth` times.
#[must_use]
pub fn wrap(open: &str, inner: &str, close: &str, depth: usize) -> String {
    format!("{}{inner}{}", open.repeat(depth), close.repeat(depth))
}

/// `n` copies of `operand` joined by `op`.
#[must_use]
pub fn chain(operand: &str, op: &str, n: usize) -> String {
    let mut s = String::with_capacity(n * (operand.len() + op.len()));
    for i in 0..n {
        if i > 0 {
            s.push_str(op);
        }
        s.push_str(operand);
    }
    s
}

/// Replaces a number literal with a large expression (or inserts one).
pub fn replace_with_big(text: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    let e = big_expr(rng);
    let digits: Vec<usize> = (0..text.len())
        .filter(|&i| text[i].is_ascii_digit() && (i == 0 || !is_word(text[i - 1])))
        .collect();
    match digits.choose(rng) {
        Some(&a) => {
            let b = (a..text.len())
                .find(|&j| !is_word(text[j]))
                .unwrap_or(text.len());
            text.splice(a..b, e.bytes());
        }
        None => insert_at_random(text, e.as_bytes(), rng),
    }
}

/// Inserts a large statement list after a `{` (or anywhere).
pub fn insert_big_statement(text: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    let s = big_stmt(rng);
    let opens: Vec<usize> = (0..text.len()).filter(|&i| text[i] == b'{').collect();
    match opens.choose(rng) {
        Some(&a) => drop(text.splice(a + 1..a + 1, format!(" {s} ").bytes())),
        None => insert_at_random(text, s.as_bytes(), rng),
    }
}

fn is_word(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_' || b == b'.'
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_and_chain_build_what_they_say() {
        assert_eq!(wrap("(", "1", ")", 3), "(((1)))");
        assert_eq!(chain("1", " + ", 3), "1 + 1 + 1");
    }
}
