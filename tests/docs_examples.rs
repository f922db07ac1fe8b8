//! Every ```readylog block in `docs/*.md` must check clean and is **run**: its `//>` lines
//! are what it must print, in order (each matches an output line, with or without the
//! line's leading time); `//! exit N` gives the expected exit code (0 by default),
//! `//! exog T EVENT` adds `--exog "T EVENT"`, `//! until T` adds `--until T`, `//! solve PROC H` runs `readylog solve FILE
//! --proc PROC --horizon H` instead of `readylog run FILE`. A block that only illustrates
//! syntax is a ```readylog-syntax block: checked clean, not run. Every ```readylog-error
//! block must produce at least one diagnostic. So the documentation cannot rot.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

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
    let examples: Vec<&Block> = all
        .iter()
        .filter(|b| b.lang == "readylog" || b.lang == "readylog-syntax")
        .collect();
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

/// What a ```readylog block says it does when run.
#[derive(Debug, Default, PartialEq)]
struct Expect {
    /// The lines it prints, in order.
    lines: Vec<String>,
    /// The exit code.
    exit: i32,
    /// Extra arguments of the command.
    args: Vec<String>,
    /// `readylog solve --proc P --horizon H` instead of `readylog run`.
    solve: Option<(String, String)>,
}

/// The `//>` and `//!` annotations of a block.
fn expectations(text: &str) -> Result<Expect, String> {
    let mut e = Expect::default();
    for line in text.lines().map(str::trim) {
        if let Some(want) = line.strip_prefix("//>") {
            e.lines.push(want.trim().to_string());
        } else if let Some(d) = line.strip_prefix("//!") {
            let words: Vec<&str> = d.split_whitespace().collect();
            match words.as_slice() {
                ["exit", n] => e.exit = n.parse().map_err(|_| format!("bad exit code `{n}`"))?,
                ["exog", rest @ ..] if !rest.is_empty() => {
                    e.args.extend(["--exog".to_string(), rest.join(" ")]);
                }
                ["solve", proc, h] => e.solve = Some((proc.to_string(), h.to_string())),
                ["until", t] => e.args.extend(["--until".to_string(), t.to_string()]),
                _ => return Err(format!("unknown annotation `{line}`")),
            }
        }
    }
    Ok(e)
}

/// Whether output line `got` is the expected `want`: the same text, or the same after the
/// leading time of a trace line.
fn matches(got: &str, want: &str) -> bool {
    let got = got.trim();
    if got == want {
        return true;
    }
    got.split_once(char::is_whitespace)
        .is_some_and(|(time, rest)| time.parse::<f64>().is_ok() && rest.trim() == want)
}

/// Runs a block as its annotations say; `Err` describes a mismatch.
fn run_block(b: &Block, dir: &Path) -> Result<(), String> {
    let e = expectations(&b.text)?;
    if e.lines.is_empty() {
        return Err(
            "no `//>` line says what it prints: add them, or mark the block ```readylog-syntax"
                .into(),
        );
    }
    let file = dir.join(format!("{}.rlg", b.name.replace(['/', ':', '.'], "_")));
    fs::write(&file, &b.text).map_err(|e| e.to_string())?;
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_readylog"));
    match &e.solve {
        Some((proc, h)) => {
            cmd.args(["solve".as_ref(), file.as_os_str()])
                .args(["--proc", proc, "--horizon", h])
        }
        None => cmd.args(["run".as_ref(), file.as_os_str()]),
    };
    let out = cmd.args(&e.args).output().map_err(|e| e.to_string())?;
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let code = out.status.code().unwrap_or(-1);
    let mut lines = text.lines();
    for want in &e.lines {
        if !lines.any(|l| matches(l, want)) {
            return Err(format!(
                "`{want}` is not printed (in order); the output was:\n{text}"
            ));
        }
    }
    if code != e.exit {
        return Err(format!(
            "exit code {code}, expected {}; the output was:\n{text}",
            e.exit
        ));
    }
    Ok(())
}

#[test]
fn every_readylog_block_in_docs_runs_as_it_says() {
    let dir = std::env::temp_dir().join(format!("readylog-docs-{}", std::process::id()));
    fs::create_dir_all(&dir).unwrap();
    let mut failures = Vec::new();
    let all = doc_blocks();
    let runnable: Vec<&Block> = all.iter().filter(|b| b.lang == "readylog").collect();
    assert!(
        runnable.len() >= 30,
        "only {} runnable doc examples",
        runnable.len()
    );
    for b in &runnable {
        if let Err(e) = run_block(b, &dir) {
            failures.push(format!("{}: {e}", b.name));
        }
    }
    let _ = fs::remove_dir_all(&dir);
    assert!(
        failures.is_empty(),
        "{} of {} doc examples do not run as they say:\n\n{}",
        failures.len(),
        runnable.len(),
        failures.join("\n\n")
    );
}

#[test]
fn annotations_are_read_and_a_wrong_expectation_fails() {
    let e = expectations(
        "proc main() { }\n//> end: 0 actions, 0 steps\n//! exit 0\n//! exog 2.0 bell\n",
    )
    .unwrap();
    assert_eq!(e.lines, ["end: 0 actions, 0 steps"]);
    assert_eq!(e.args, ["--exog", "2.0 bell"]);
    assert!(expectations("//! nonsense").is_err());
    assert!(matches(
        "     0.0  end: 0 actions, 0 steps",
        "end: 0 actions, 0 steps"
    ));
    assert!(!matches(
        "     0.0  end: 1 actions, 1 steps",
        "end: 0 actions, 0 steps"
    ));
    let dir = std::env::temp_dir().join(format!("readylog-docs-wrong-{}", std::process::id()));
    fs::create_dir_all(&dir).unwrap();
    let wrong = Block {
        name: "wrong.md:1".into(),
        lang: "readylog".into(),
        text: "proc main() { report 1; }\n//> report: 2\n".into(),
    };
    assert!(
        run_block(&wrong, &dir).is_err(),
        "a wrong expectation passed"
    );
    let right = Block {
        text: "proc main() { report 1; }\n//> report: 1\n".into(),
        ..wrong
    };
    assert_eq!(run_block(&right, &dir), Ok(()));
    let _ = fs::remove_dir_all(&dir);
}
