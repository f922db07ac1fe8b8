//! Finds the comments of a file (pest skips them), so the formatter can keep them.

use crate::span::{Span, Spanned};

/// Every `//` and `/* */` comment outside text literals, in order.
pub(crate) fn scan(text: &str) -> Vec<Spanned<String>> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'"' => i = skip_text(bytes, i),
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                let end = text[i..].find('\n').map_or(text.len(), |n| i + n);
                out.push(comment(text, i, end));
                i = end;
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let end = text[i + 2..]
                    .find("*/")
                    .map_or(text.len(), |n| i + 2 + n + 2);
                out.push(comment(text, i, end));
                i = end;
            }
            _ => i += 1,
        }
    }
    out
}

fn comment(text: &str, start: usize, end: usize) -> Spanned<String> {
    Spanned::new(
        text[start..end].trim_end().to_string(),
        Span::new(start, end),
    )
}

fn skip_text(bytes: &[u8], start: usize) -> usize {
    let mut i = start + 1;
    while i < bytes.len() && bytes[i] != b'"' && bytes[i] != b'\n' {
        i += if bytes[i] == b'\\' { 2 } else { 1 };
    }
    (i + 1).min(bytes.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_line_and_block_comments_but_not_inside_text() {
        let c = scan("a // one\n\"// no\" /* two\n */ b");
        let texts: Vec<_> = c.iter().map(|c| c.node.as_str()).collect();
        assert_eq!(texts, ["// one", "/* two\n */"]);
    }
}
