//! The output buffer and the comment cursor: where comments and blank lines go.
//!
//! Comments are attached by position. Before a node (declaration, statement, action item,
//! effect) every comment that starts before it is printed on its own line; after the node,
//! the comments that start on the same source line as its end (and any left inside it) are
//! printed after it on its line. A blank line is kept before an element when the source had
//! one there, never more than one, and never right after an opening brace.

use crate::span::{Span, Spanned};

/// Builds the canonical text of one file.
pub(super) struct Printer<'a> {
    out: String,
    indent: usize,
    source: &'a str,
    comments: &'a [Spanned<String>],
    next: usize,
    prev_end: usize,
    first: bool,
}

impl<'a> Printer<'a> {
    /// A printer for `source` with its comments in source order.
    pub(super) fn new(source: &'a str, comments: &'a [Spanned<String>]) -> Self {
        Printer {
            out: String::new(),
            indent: 0,
            source,
            comments,
            next: 0,
            prev_end: 0,
            first: true,
        }
    }

    /// The text printed so far, ending with one newline unless it is empty.
    pub(super) fn finish(mut self) -> String {
        self.leading(usize::MAX);
        self.out
    }

    /// The number of characters on the current output line.
    pub(super) fn column(&self) -> usize {
        let start = self.out.rfind('\n').map_or(0, |i| i + 1);
        self.out[start..].chars().count()
    }

    /// Appends text to the current line.
    pub(super) fn push(&mut self, s: &str) {
        self.out.push_str(s);
    }

    /// Starts the inside of braces: one level deeper, no blank line before its first element.
    pub(super) fn open_seq(&mut self) {
        self.first = true;
        self.indent += 1;
    }

    /// Ends a sequence whose closing brace is at `close`: its remaining comments go inside.
    pub(super) fn close_seq(&mut self, close: usize) {
        self.leading(close);
        self.indent -= 1;
        self.line_start();
    }

    /// Prints ` { }` for an empty sequence without comments, otherwise ` {`, the items one
    /// per line and the closing brace, which is at `close` in the source.
    pub(super) fn braced<T>(&mut self, items: &[T], close: usize, item: fn(&mut Self, &T)) {
        if items.is_empty() && !self.has_comment_before(close) {
            self.push(" { }");
            return;
        }
        self.push(" {\n");
        self.open_seq();
        for i in items {
            item(self, i);
        }
        self.close_seq(close);
        self.push("}");
    }

    /// Whether any comment not yet printed starts before `pos`.
    pub(super) fn has_comment_before(&self, pos: usize) -> bool {
        self.comments
            .get(self.next)
            .is_some_and(|c| c.span.start < pos)
    }

    /// Starts a node at `span`: prints its leading comments and indents its first line.
    pub(super) fn begin(&mut self, span: Span) {
        self.leading(span.start);
        self.blank_line_before(span.start);
        self.line_start();
        self.first = false;
    }

    /// Ends a node at `span`: prints the comments left inside it and those trailing it on
    /// its last source line, then ends the line.
    pub(super) fn end(&mut self, span: Span) {
        let end = self.trim_end(span);
        let mut pos = end;
        let mut line_comment = false;
        while let Some(c) = self.comments.get(self.next) {
            let inside = c.span.start < end;
            if line_comment || !(inside || self.same_line(pos, c.span.start)) {
                break;
            }
            self.out.push(' ');
            self.out.push_str(&c.node);
            line_comment = c.node.starts_with("//");
            pos = pos.max(c.span.end);
            self.next += 1;
        }
        self.out.push('\n');
        self.prev_end = self.prev_end.max(pos);
        self.first = false;
    }

    /// Prints, each on its own line, the comments that start before `pos`.
    fn leading(&mut self, pos: usize) {
        while let Some(c) = self.comments.get(self.next) {
            if c.span.start >= pos {
                break;
            }
            self.blank_line_before(c.span.start);
            self.line_start();
            self.out.push_str(&c.node);
            self.out.push('\n');
            self.prev_end = c.span.end;
            self.first = false;
            self.next += 1;
        }
    }

    fn line_start(&mut self) {
        for _ in 0..self.indent {
            self.out.push_str("  ");
        }
    }

    fn blank_line_before(&mut self, start: usize) {
        if !self.first && self.blank_between(self.prev_end, start) {
            self.out.push('\n');
        }
    }

    /// Whether the source has an empty line between `from` and `to`.
    fn blank_between(&self, from: usize, to: usize) -> bool {
        let Some(gap) = self.source.get(from..to) else {
            return false;
        };
        let lines: Vec<&str> = gap.split('\n').collect();
        lines.len() > 2
            && lines[1..lines.len() - 1]
                .iter()
                .any(|l| l.trim().is_empty())
    }

    /// Whether only spaces separate `from` and `to` (so `to` is on the line of `from`).
    fn same_line(&self, from: usize, to: usize) -> bool {
        self.source
            .get(from..to)
            .is_some_and(|gap| gap.chars().all(|c| c == ' ' || c == '\t' || c == '\r'))
    }

    /// The end of `span` without trailing whitespace and comments (pest's spans of rules
    /// ending in an optional part include the skipped whitespace).
    pub(super) fn trim_end(&self, span: Span) -> usize {
        let bytes = self.source.as_bytes();
        let mut pos = span.end.min(bytes.len());
        loop {
            while pos > span.start && bytes[pos - 1].is_ascii_whitespace() {
                pos -= 1;
            }
            let i = self.comments.partition_point(|c| c.span.start < pos);
            match i.checked_sub(1).map(|i| self.comments[i].span) {
                Some(c) if c.start >= span.start && pos <= c.end => pos = c.start,
                _ => return pos,
            }
        }
    }

    /// The position of the first token at or after `pos`, skipping whitespace and comments.
    pub(super) fn next_token(&self, pos: usize) -> usize {
        let bytes = self.source.as_bytes();
        let mut pos = pos.min(bytes.len());
        loop {
            while pos < bytes.len() && bytes[pos].is_ascii_whitespace() {
                pos += 1;
            }
            let i = self.comments.partition_point(|c| c.span.start < pos);
            match self.comments.get(i) {
                Some(c) if c.span.start == pos && c.span.end > pos => pos = c.span.end,
                _ => return pos,
            }
        }
    }
}
