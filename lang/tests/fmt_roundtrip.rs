//! The formatter on every `.rlg` file of the repository and on random programs:
//! `parse(fmt(p)) == p` apart from spans (comments included) and `fmt(fmt(x)) == fmt(x)`.

mod fmt_gen;

use proptest::prelude::*;
use proptest::sample::Index;
use readylog_lang::ast::File;
use readylog_lang::fmt::{format_expr, format_file};
use readylog_lang::{parse, parse_expr};
use std::path::{Path, PathBuf};

/// Every `.rlg` file under `dir`, recursively.
fn rlg_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            rlg_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rlg") {
            out.push(path);
        }
    }
}

/// Formats `text` and checks the round trip and idempotence; returns the formatted text.
fn check_round_trip(text: &str) -> Result<String, String> {
    let file = parse(0, text).map_err(|e| format!("does not parse: {e:?}"))?;
    let out = format_file(&file, text);
    let again = parse(0, &out).map_err(|e| format!("output does not parse: {e:?}\n{out}"))?;
    if again != file {
        return Err(format!("round trip changed the tree:\n{out}"));
    }
    let twice = format_file(&again, &out);
    if twice != out {
        return Err(format!(
            "not idempotent:\n--- once\n{out}--- twice\n{twice}"
        ));
    }
    Ok(out)
}

#[test]
fn every_program_and_doc_example_round_trips() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = Vec::new();
    rlg_files(&root.join("programs"), &mut files);
    rlg_files(&root.join("docs"), &mut files);
    files.sort();
    assert!(
        files
            .iter()
            .any(|f| f.ends_with("programs/classic/grid_delivery.rlg")),
        "the walk found no programs: {files:?}"
    );
    let mut failures = Vec::new();
    for path in &files {
        let text = std::fs::read_to_string(path).unwrap();
        if let Err(e) = check_round_trip(&text) {
            failures.push(format!("{}: {e}", path.display()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// The code blocks marked `readylog` in a Markdown file.
fn readylog_blocks(markdown: &str) -> Vec<String> {
    let mut blocks = Vec::new();
    let mut current: Option<String> = None;
    for line in markdown.lines() {
        match current.as_mut() {
            None if matches!(line.trim_end(), "```readylog" | "```readylog-syntax") => {
                current = Some(String::new())
            }
            None => {}
            Some(_) if line.trim_end() == "```" => blocks.extend(current.take()),
            Some(block) => {
                block.push_str(line);
                block.push('\n');
            }
        }
    }
    blocks
}

#[test]
fn every_readylog_block_of_the_docs_round_trips() {
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs");
    let mut failures = Vec::new();
    let mut count = 0;
    for entry in std::fs::read_dir(&docs).unwrap().flatten() {
        let path = entry.path();
        if path.extension().is_none_or(|e| e != "md") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        for (i, block) in readylog_blocks(&text).iter().enumerate() {
            count += 1;
            if let Err(e) = check_round_trip(block) {
                failures.push(format!("{} block {}: {e}", path.display(), i + 1));
            }
        }
    }
    assert!(count >= 2, "found only {count} readylog blocks in docs/");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// `docs/formatting.md` shows an input and its output: the formatter must agree.
#[test]
fn the_example_of_docs_formatting_md_is_what_fmt_prints() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/formatting.md");
    let doc = std::fs::read_to_string(path).unwrap();
    let blocks = readylog_blocks(&doc);
    let [before, after, ..] = blocks.as_slice() else {
        panic!("docs/formatting.md has no input and output blocks");
    };
    assert_eq!(&check_round_trip(before).unwrap(), after);
    assert_eq!(&check_round_trip(after).unwrap(), after);
}

/// A change to the layout of a formatted program that keeps its meaning.
#[derive(Clone, Debug)]
enum Noise {
    /// A block comment between two tokens.
    Block(&'static str),
    /// A line comment at the end of a line.
    Line(&'static str),
    /// A line comment and a line break between two tokens (inside an expression, say).
    Break(&'static str),
    /// An extra empty line.
    BlankLine,
    /// Two lines joined into one.
    Join,
}

fn noise() -> impl Strategy<Value = Noise> {
    prop_oneof![
        prop::sample::select(vec![
            "/* b */",
            "/* with // inside */",
            "/***/",
            "/* two\n   lines */"
        ])
        .prop_map(Noise::Block),
        prop::sample::select(vec!["// l", "// with /* inside", "//", "/// doc"])
            .prop_map(Noise::Line),
        prop::sample::select(vec!["// broken", "// b /* c */"]).prop_map(Noise::Break),
        Just(Noise::BlankLine),
        Just(Noise::Join),
    ]
}

/// Inserts noise between tokens of `text`, which has no comments and no raw spaces or
/// newlines inside its text literals: every space and newline separates tokens.
fn insert_noise(text: &str, noise: &[(Index, Noise)]) -> String {
    let mut joined = text.to_string();
    let newlines: Vec<usize> = text.match_indices('\n').map(|(i, _)| i).collect();
    for (at, n) in noise {
        if matches!(n, Noise::Join) && !newlines.is_empty() {
            joined.replace_range(*at.get(&newlines)..=*at.get(&newlines), " ");
        }
    }
    let text = joined.as_str();
    let spaces: Vec<usize> = text.match_indices([' ', '\n']).map(|(i, _)| i).collect();
    let newlines: Vec<usize> = text.match_indices('\n').map(|(i, _)| i).collect();
    // At one place, the last insert comes first: a line comment must stay last on its line.
    let mut edits: Vec<(usize, u8, String)> = Vec::new();
    for (at, n) in noise {
        let (places, rank, insert) = match n {
            Noise::BlankLine => (&newlines, 0, "\n".to_string()),
            Noise::Line(c) => (&newlines, 1, format!(" {c}")),
            Noise::Break(c) => (&spaces, 2, format!(" {c}\n")),
            Noise::Block(c) => (&spaces, 3, format!(" {c}")),
            Noise::Join => continue,
        };
        if !places.is_empty() {
            edits.push((*at.get(places), rank, insert));
        }
    }
    edits.sort_by(|a, b| (b.0, a.1).cmp(&(a.0, b.1)));
    let mut out = text.to_string();
    for (pos, _, s) in edits {
        out.insert_str(pos, &s);
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    /// A random tree prints with the parentheses its precedence needs and no others.
    #[test]
    fn expressions_print_as_they_parse(e in fmt_gen::expr::raw()) {
        let shown = format_expr(&e);
        let back = parse_expr(0, &shown).map_err(|d| TestCaseError::fail(format!("{shown}: {d:?}")))?;
        prop_assert_eq!(fmt_gen::expr::strip(&back), fmt_gen::expr::strip(&e), "{}", shown);
        prop_assert_eq!(format_expr(&back), shown);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Random programs print, parse back to the same tree and print the same again; with
    /// comments and blank lines sprinkled in, the comments survive in order.
    #[test]
    fn programs_round_trip(
        decls in prop::collection::vec(fmt_gen::decl::decl(), 0..6),
        noise in prop::collection::vec((any::<Index>(), noise()), 0..10),
    ) {
        let tree = File { decls, comments: Vec::new() };
        let text = format_file(&tree, "");
        let parsed = parse(0, &text).map_err(|d| TestCaseError::fail(format!("{text}\n{d:?}")))?;
        prop_assert_eq!(&parsed.decls, &tree.decls, "{}", text);
        prop_assert_eq!(format_file(&parsed, &text), text.clone());

        let noisy = insert_noise(&text, &noise);
        let with_comments = parse(0, &noisy).map_err(|d| TestCaseError::fail(format!("{noisy}\n{d:?}")))?;
        prop_assert_eq!(&with_comments.decls, &tree.decls, "{}", noisy);
        check_round_trip(&noisy).map_err(|e| TestCaseError::fail(format!("{noisy}\n{e}")))?;
    }
}
