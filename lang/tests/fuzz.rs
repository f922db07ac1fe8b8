//! Property tests: parsing and checking never panic, and every error is located.

use proptest::prelude::*;
use readylog_lang::check::{check, load};

const CORPUS: &[&str] = &[
    include_str!("../../programs/classic/grid_delivery.rlg"),
    "domain D = { a, b }\nfluent f(d: D): int = 0\naction set(d: D) { requires f(d) < 3; effect { f(d) := f(d) + 1; } }\nproc main() { pick d in D where f(d) == 0 { set(d); } }\n",
    "continuous fluent x: real = 0.0\naction go { effect { x := linear(0.0, 1.5); } }\nproc main() { go; wait_for x >= 3.0; report \"at\", now; }\n",
    "extern domain Room = { lab, hall }\nextern sensed fluent here: Room? = none\nproc main() { pconc { whenever here == lab { nil; } } then { search (budget: 10) { star { nil; } } } }\n",
];

/// Checks `text` as one file; asserts every diagnostic lies inside the text.
fn check_located(text: &str) {
    let (program, mut diags) = load("fuzz.rlg", text.to_string(), &mut |_| {
        Err("no imports here".into())
    });
    if diags.is_empty() {
        diags = check(&program).1;
    }
    for d in &diags {
        let len = program.sources.get(d.file).text.len();
        assert!(
            d.span.start <= d.span.end && d.span.end <= len,
            "span {:?} outside text of {len} bytes",
            d.span
        );
        assert!(!d.message.is_empty());
        let _ = d.render(&program.sources, false);
    }
}

fn mutate(base: &str, edits: &[(usize, u8, char)]) -> String {
    let mut chars: Vec<char> = base.chars().collect();
    for &(pos, kind, c) in edits {
        if chars.is_empty() {
            chars.push(c);
            continue;
        }
        let i = pos % chars.len();
        match kind % 3 {
            0 => {
                chars.remove(i);
            }
            1 => chars.insert(i, c),
            _ => chars[i] = c,
        }
    }
    chars.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..300)) {
        check_located(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn random_token_soup_never_panics(words in proptest::collection::vec(prop::sample::select(vec![
        "proc", "main", "(", ")", "{", "}", ";", "fluent", "x", ":", "int", "=", "1", "action",
        "effect", ":=", "choose", "or", "pick", "in", "D", "where", "solve", "horizon", "if", "then",
        "else", "not", "and", "+", "*", "?", "!", "??", "[", "]", ",", "outcome", "prob", "0.5",
        "domain", "exists", "sum", "\"t\"", "..", "while", "test", "none", "self", "import",
    ]), 0..60)) {
        check_located(&words.join(" "));
    }

    #[test]
    fn mutated_programs_never_panic(
        which in 0..CORPUS.len(),
        edits in proptest::collection::vec((any::<usize>(), any::<u8>(), prop::char::range(' ', '~')), 1..6),
    ) {
        check_located(&mutate(CORPUS[which], &edits));
    }
}

#[test]
fn the_corpus_itself_checks_clean() {
    for text in CORPUS {
        let (program, diags) = load("corpus.rlg", (*text).to_string(), &mut |_| {
            Err("none".into())
        });
        assert!(diags.is_empty(), "{diags:?}");
        let (_, diags) = check(&program);
        assert!(
            diags.is_empty(),
            "{:?}",
            diags
                .iter()
                .map(|d| d.render(&program.sources, false))
                .collect::<Vec<_>>()
        );
    }
}
