//! Mutation operators: byte and token edits ([`edit`]), large constructs ([`big`]), and the
//! mixes the targets draw from.

pub mod big;
pub mod edit;

use rand::Rng;
use rand::seq::IndexedRandom;
use rand_chacha::ChaCha8Rng;

/// Whether a mix may produce large inputs and bytes that are not UTF-8.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Strength {
    /// One or two small edits, so that many mutants still check clean (run, solve).
    Mild,
    /// Up to eight edits of every kind, large constructs included (parse, check, fmt).
    Wild,
}

/// A mutant of one of `seeds`: a few edits, some splicing from another seed.
#[must_use]
pub fn mutant(seeds: &[String], rng: &mut ChaCha8Rng, strength: Strength) -> Vec<u8> {
    let mut text = seeds.choose(rng).cloned().unwrap_or_default().into_bytes();
    let edits = match strength {
        Strength::Mild => rng.random_range(1..=2),
        Strength::Wild => rng.random_range(1..=8),
    };
    for _ in 0..edits {
        apply(&mut text, seeds, rng, strength);
    }
    text
}

/// One edit of `text`, chosen at random among those `strength` allows.
fn apply(text: &mut Vec<u8>, seeds: &[String], rng: &mut ChaCha8Rng, strength: Strength) {
    let wild = strength == Strength::Wild;
    // Mild mixes leave out the large expressions until the runtime's solve and evaluator
    // survive 10,000-operator chains (fuzz/tests/fuzz_regressions/open/): the short tests
    // of run and solve would abort on them.
    match rng.random_range(0..if wild { 12 } else { 6 }) {
        0 => edit::replace_literal(text, rng, edit::EDGE_NUMBERS),
        1 => edit::swap_tokens(text, rng),
        2 => edit::insert_token(text, rng),
        3 => edit::delete_token(text, rng),
        4 => edit::duplicate_line(text, rng),
        5 => edit::replace_literal(text, rng, edit::SMALL_NUMBERS),
        6 => edit::splice(text, seeds.choose(rng).map_or("", String::as_str), rng),
        7 => edit::delete_range(text, rng),
        8 => edit::insert_bytes(text, rng),
        9 => big::replace_with_big(text, rng),
        10 => big::insert_big_statement(text, rng),
        _ => edit::long_name(text, rng),
    }
}
