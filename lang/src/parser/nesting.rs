//! The limits on how deeply a program may nest, which keep every pass over it (the parser,
//! the checker, the formatter, the runtime's compiler) within its stack.
//!
//! Two measures. *Nesting* counts blocks, brackets, nested expressions (a call's arguments,
//! parentheses, lists, `if ... then ... else`, quantifiers), `else if`, type arguments and
//! each prefix or postfix operator of an operand; it is checked on the brackets of the text
//! before pest runs, then by the builders. The *depth of an expression* counts the operators
//! and brackets nested on the deepest path of its tree, so a flat chain `a + b + ...` of n
//! operators is n deep: lang's passes walk such chains without recursion, but the runtime's
//! compiler and evaluator recurse on the tree, and the tree's depth is bounded for them.

use crate::code::Code;
use crate::diag::Diagnostic;
use crate::source::FileId;
use crate::span::Span;

/// The most levels of nesting a program may have (blocks, brackets, nested expressions).
pub const MAX_NESTING: usize = 128;

/// The most operators and brackets an expression may nest: a flat chain of 10,000
/// operators fits.
pub const MAX_EXPR_DEPTH: usize = 10_000;

const HINT: &str = "move the inner part into a procedure or a function of its own";

/// The first bracket of `text` that opens a level past [`MAX_NESTING`], skipping comments
/// and text literals, as a diagnostic.
pub(super) fn scan_brackets(file: FileId, text: &str) -> Option<Diagnostic> {
    let bytes = text.as_bytes();
    let (mut depth, mut i) = (0usize, 0);
    while i < bytes.len() {
        match bytes[i] {
            b'"' => i = skip_text(bytes, i),
            b'/' if bytes.get(i + 1) == Some(&b'/') => i = find(text, i, "\n"),
            b'/' if bytes.get(i + 1) == Some(&b'*') => i = find(text, i + 2, "*/") + 2,
            b'(' | b'[' | b'{' => {
                depth += 1;
                if depth > MAX_NESTING {
                    let c = char::from(bytes[i]);
                    return Some(too_deep_bracket(file, Span::new(i, i + 1), c));
                }
                i += 1;
            }
            b')' | b']' | b'}' => {
                depth = depth.saturating_sub(1);
                i += 1;
            }
            _ => i += 1,
        }
    }
    None
}

/// The offset of `pat` in `text` from `from`, or the end of the text.
fn find(text: &str, from: usize, pat: &str) -> usize {
    let from = from.min(text.len());
    text[from..].find(pat).map_or(text.len(), |n| from + n)
}

/// The offset after the text literal that starts at `start` (it ends at `"` or a line end).
fn skip_text(bytes: &[u8], start: usize) -> usize {
    let mut i = start + 1;
    while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
        i += if bytes[i] == b'\\' { 2 } else { 1 };
    }
    i + 1
}

fn too_deep_bracket(file: FileId, span: Span, bracket: char) -> Diagnostic {
    Diagnostic::error(
        Code::TooDeep,
        file,
        span,
        format!(
            "`{bracket}` opens level {} of nesting; at most {MAX_NESTING} levels are allowed",
            MAX_NESTING + 1
        ),
    )
    .with_label("too deep")
    .with_hint(HINT)
}

/// A construct (`what`: a block, an expression...) nested past [`MAX_NESTING`].
pub(super) fn too_deep(file: FileId, span: Span, what: &str) -> Diagnostic {
    Diagnostic::error(
        Code::TooDeep,
        file,
        span,
        format!(
            "this {what} is nested more than {MAX_NESTING} levels deep (blocks, brackets, \
             nested expressions and operators count)"
        ),
    )
    .with_label("too deep")
    .with_hint(HINT)
}

/// An expression whose tree would be deeper than [`MAX_EXPR_DEPTH`], at the operator that
/// crosses the limit.
pub(super) fn too_long(file: FileId, span: Span) -> Diagnostic {
    Diagnostic::error(
        Code::TooDeep,
        file,
        span,
        format!("this expression nests more than {MAX_EXPR_DEPTH} operators"),
    )
    .with_label("the limit is crossed here")
    .with_hint(
        "each operator of a chain such as `a + b + c` nests one more; split the expression \
         into functions or `let` bindings",
    )
}

/// pest ran out of stack: the text nests deeper than the parser can follow.
pub(super) fn parser_stack(file: FileId, pos: usize) -> Diagnostic {
    Diagnostic::error(
        Code::TooDeep,
        file,
        Span::new(pos, pos),
        "the program nests too deeply for the parser",
    )
    .with_hint(format!(
        "at most {MAX_NESTING} levels of blocks, brackets and nested expressions are \
         allowed; {HINT}"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deepest(text: &str) -> Option<usize> {
        scan_brackets(0, text).map(|d| d.span.start)
    }

    #[test]
    fn brackets_past_the_limit_are_found_where_they_open() {
        let ok = "(".repeat(MAX_NESTING) + &")".repeat(MAX_NESTING);
        assert_eq!(deepest(&ok), None);
        let deep = format!("x {}", "{".repeat(MAX_NESTING + 5));
        assert_eq!(deepest(&deep), Some(2 + MAX_NESTING));
        let flat = "(a) ".repeat(10 * MAX_NESTING);
        assert_eq!(deepest(&flat), None);
    }

    #[test]
    fn brackets_in_comments_and_texts_do_not_count() {
        let many = "(".repeat(MAX_NESTING + 1);
        for text in [
            format!("// {many}\nx"),
            format!("/* {many} */ x"),
            format!("\"{many}\" x"),
            format!("\"a\\\"{many}\" x"),
        ] {
            assert_eq!(deepest(&text), None, "{text}");
        }
        assert!(deepest(&format!("\"a\"{many}")).is_some());
    }
}
