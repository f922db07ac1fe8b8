//! The canonical formatter: prints a parsed file in one fixed style, keeping its comments.
//!
//! The style (also in `docs/formatting.md`): two-space indentation, one statement, action
//! item or effect per line, blocks opened on their statement's line (`} or {`, `} else {`),
//! an empty block as `{ }`, spaces around binary operators, parentheses only where the
//! source had them or the precedence needs them, and at most one blank line where the source
//! had blank lines. `parse(format_file(f))` equals `f` apart from spans, and formatting a
//! formatted file changes nothing.

mod action;
mod decl;
mod expr;
mod literal;
mod printer;
mod stmt;

#[cfg(test)]
mod tests;

use crate::ast::{Expr, File};
use printer::Printer;

/// Prints `file` in canonical form. `source` is the text `file` was parsed from: the spans
/// of the AST and of its comments point into it, and it tells where the blank lines were.
/// For a tree built without source, pass `""` (it has no comments).
///
/// ```
/// use readylog_lang::{fmt::format_file, parse};
///
/// let src = "proc main() { a; // first\n  b; }";
/// let file = parse(0, src).unwrap();
/// let out = format_file(&file, src);
/// assert_eq!(out, "proc main() {\n  a; // first\n  b;\n}\n");
/// assert_eq!(parse(0, &out).unwrap(), file);
/// ```
#[must_use]
pub fn format_file(file: &File, source: &str) -> String {
    let mut p = Printer::new(source, &file.comments);
    for d in &file.decls {
        p.decl(d);
    }
    p.finish()
}

/// Prints one expression on one line, with the parentheses its tree needs.
#[must_use]
pub fn format_expr(e: &Expr) -> String {
    expr::expr(e)
}
