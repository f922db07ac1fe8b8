//! Every ```readylog block in `docs/*.md` must check clean, and every ```readylog-error
//! block must produce at least one diagnostic, so the documentation cannot rot.

use std::fs;
use std::path::{Path, PathBuf};

use readylog_lang::check::check_source;

/// One fenced code block taken from a Markdown file.
struct Block {
    /// `FILE.md:LINE`, the line of the opening fence.
    name: String,
    /// The info string after the opening fence (`readylog`, `readylog-error`, ...).
    lang: String,
    text: String,
}

/// Every `.md` file under `dir`, recursively, sorted.
fn markdown_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let Ok(entries) = fs::read_dir(&d) else {
            continue;
        };
        for entry in entries.flatten() {
            let path = entry.path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "md") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// The fenced code blocks of one Markdown text.
fn blocks(file: &str, text: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut open: Option<Block> = None;
    for (i, line) in text.lines().enumerate() {
        let trimmed = line.trim_start();
        match open.take() {
            None => {
                if let Some(info) = trimmed.strip_prefix("```") {
                    open = Some(Block {
                        name: format!("{file}:{}", i + 1),
                        lang: info.trim().to_string(),
                        text: String::new(),
                    });
                }
            }
            Some(mut b) => {
                if trimmed.starts_with("```") {
                    out.push(b);
                } else {
                    b.text.push_str(line);
                    b.text.push('\n');
                    open = Some(b);
                }
            }
        }
    }
    assert!(open.is_none(), "{file}: a code block is never closed");
    out
}

/// The rendered diagnostics of checking `text` as `name`; empty when clean.
fn diagnostics(name: &str, text: &str) -> Vec<String> {
    let (program, diags) = check_source(name, text.to_string());
    diags
        .iter()
        .map(|d| d.render(&program.sources, false))
        .collect()
}

fn doc_blocks() -> Vec<Block> {
    let docs = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs");
    let mut out = Vec::new();
    for path in markdown_files(&docs) {
        let text = fs::read_to_string(&path).unwrap();
        let rel = path
            .strip_prefix(env!("CARGO_MANIFEST_DIR"))
            .unwrap_or(&path);
        out.extend(blocks(&rel.display().to_string(), &text));
    }
    out
}

#[test]
fn every_readylog_block_in_docs_checks_clean() {
    let all = doc_blocks();
    let examples: Vec<&Block> = all.iter().filter(|b| b.lang == "readylog").collect();
    assert!(
        !examples.is_empty(),
        "no ```readylog blocks found under docs/"
    );
    let mut failures = Vec::new();
    for b in &examples {
        let diags = diagnostics(&b.name, &b.text);
        if !diags.is_empty() {
            failures.push(format!("{}:\n{}", b.name, diags.join("\n")));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} doc examples do not check clean:\n\n{}",
        failures.len(),
        examples.len(),
        failures.join("\n\n")
    );
}

#[test]
fn every_readylog_error_block_in_docs_is_rejected() {
    for b in doc_blocks().iter().filter(|b| b.lang == "readylog-error") {
        assert!(
            !diagnostics(&b.name, &b.text).is_empty(),
            "{}: a ```readylog-error block checks clean, but it is meant to show an error:\n{}",
            b.name,
            b.text
        );
    }
}

#[test]
fn a_broken_block_is_reported() {
    let md = "Text.\n\n```readylog\nfluent x: int = 1\nproc main() { y := 2; }\n```\n";
    let found = blocks("broken.md", md);
    assert_eq!(found.len(), 1);
    assert_eq!(found[0].lang, "readylog");
    assert_eq!(found[0].name, "broken.md:3");
    let diags = diagnostics(&found[0].name, &found[0].text);
    assert!(!diags.is_empty(), "a broken example was accepted");
}

#[test]
fn a_missing_semicolon_is_reported() {
    let diags = diagnostics("semi.md:1", "proc main() { nil }\n");
    assert!(!diags.is_empty(), "a missing `;` was accepted");
}
