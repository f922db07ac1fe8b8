//! Parse, check and format: every diagnostic inside its text on character boundaries, and
//! for a file that parses, `fmt` idempotent and meaning-preserving.

use super::Depth;
use readylog_lang::check::{self as checker, Program, load, read_from_disk};
use readylog_lang::fmt::format_file;
use readylog_lang::{Diagnostic, Severity, SourceMap, Span, parse};
use std::path::{Path, PathBuf};

/// Where a mutant is taken to be: beside the soccer programs, so that its `import
/// "common.rlg"` loads.
#[must_use]
pub fn virtual_path(root: &Path) -> PathBuf {
    root.join("programs/soccer/fuzz.rlg")
}

/// Loads and checks `text`; the program and its diagnostics (the loader's, or the
/// checker's when the loader found none).
#[must_use]
pub fn load_and_check(text: &str, root: &Path) -> (Program, Vec<Diagnostic>) {
    let path = virtual_path(root).display().to_string();
    let (program, mut diags) = load(&path, text.to_string(), &mut read_from_disk);
    if diags.is_empty() {
        diags = checker::check(&program).1;
    }
    (program, diags)
}

/// The lang oracle.
///
/// # Errors
/// A diagnostic outside its text, or `fmt` changing what a file says or failing to be
/// idempotent.
pub fn check(text: &str, root: &Path) -> Result<Depth, String> {
    let (program, diags) = load_and_check(text, root);
    located(&diags, &program.sources)?;
    let Ok(file) = parse(0, text) else {
        return Ok(Depth::Refused);
    };
    formats(&file, text)?;
    Ok(Depth::Deep)
}

/// Whether `diags` has an error (warnings do not stop a run).
#[must_use]
pub fn has_errors(diags: &[Diagnostic]) -> bool {
    diags.iter().any(|d| d.severity == Severity::Error)
}

/// Every diagnostic's span, and its related spans, inside its file on char boundaries;
/// every message non-empty and renderable.
fn located(diags: &[Diagnostic], sources: &SourceMap) -> Result<(), String> {
    for d in diags {
        inside(sources, d.file, d.span, &d.message)?;
        for (file, span, note) in &d.related {
            inside(sources, *file, *span, note)?;
        }
        if d.message.is_empty() {
            return Err(format!("{}: empty message", d.code.as_str()));
        }
        let _ = d.render(sources, false);
    }
    Ok(())
}

fn inside(sources: &SourceMap, file: usize, span: Span, what: &str) -> Result<(), String> {
    let text = &sources.get(file).text;
    let ok = span.start <= span.end
        && span.end <= text.len()
        && text.is_char_boundary(span.start)
        && text.is_char_boundary(span.end);
    if ok {
        Ok(())
    } else {
        Err(format!(
            "span {}..{} of `{what}` outside the {} bytes of its text or not on a character boundary",
            span.start,
            span.end,
            text.len()
        ))
    }
}

/// `fmt(x)` parses to `x`, and `fmt(fmt(x)) == fmt(x)`.
fn formats(file: &readylog_lang::ast::File, text: &str) -> Result<(), String> {
    let once = format_file(file, text);
    let again = parse(0, &once).map_err(|d| {
        format!(
            "the formatted text does not parse: {}\n--- formatted ---\n{once}",
            d.first().map_or("", |d| d.message.as_str())
        )
    })?;
    if &again != file {
        return Err(format!(
            "fmt changed the meaning\n--- formatted ---\n{once}"
        ));
    }
    let twice = format_file(&again, &once);
    if twice != once {
        return Err(format!(
            "fmt is not idempotent\n--- once ---\n{once}\n--- twice ---\n{twice}"
        ));
    }
    Ok(())
}
