//! What an input is: a command, declarations, statements or an expression; and whether its
//! braces are still open (the input goes on on the next line).

/// Words that start a declaration (and no statement or expression).
const DECL_WORDS: [&str; 13] = [
    "import",
    "domain",
    "extern",
    "fluent",
    "sensed",
    "shared",
    "continuous",
    "init",
    "fn",
    "action",
    "exogenous",
    "reward",
    "proc",
];

/// The kinds of input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `:name args`
    Command,
    /// One or more declarations.
    Decls,
    /// Statements or an expression: decided by parsing.
    Code,
}

/// The kind of `text` (not blank).
pub fn kind(text: &str) -> Kind {
    let t = text.trim_start();
    if t.starts_with(':') {
        return Kind::Command;
    }
    let word: String = t
        .chars()
        .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
        .collect();
    if DECL_WORDS.contains(&word.as_str()) {
        Kind::Decls
    } else {
        Kind::Code
    }
}

/// `{` minus `}` outside strings and comments (negative when more close than open).
pub fn open_braces(text: &str) -> i64 {
    let mut depth = 0;
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '"' => {
                while let Some(d) = chars.next() {
                    match d {
                        '\\' => {
                            chars.next();
                        }
                        '"' | '\n' => break,
                        _ => {}
                    }
                }
            }
            '/' if chars.peek() == Some(&'/') => {
                for d in chars.by_ref() {
                    if d == '\n' {
                        break;
                    }
                }
            }
            '/' if chars.peek() == Some(&'*') => {
                chars.next();
                let mut star = false;
                for d in chars.by_ref() {
                    if star && d == '/' {
                        break;
                    }
                    star = d == '*';
                }
            }
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
    }
    depth
}

/// Whether `text` holds nothing but white space and `//` comments.
pub fn is_blank(text: &str) -> bool {
    text.lines().all(|l| {
        let l = l.trim();
        l.is_empty() || l.starts_with("//")
    })
}

/// The word (a name or a `:command`) that ends at byte `pos` of `line`: its start and text.
pub fn word_before(line: &str, pos: usize) -> (usize, &str) {
    let head = &line[..pos];
    let start = head
        .char_indices()
        .rev()
        .find(|(_, c)| !(c.is_ascii_alphanumeric() || *c == '_'))
        .map_or(0, |(i, c)| {
            if c == ':' && i == 0 {
                0
            } else {
                i + c.len_utf8()
            }
        });
    (start, &head[start..])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_are_told_apart_by_their_first_word() {
        assert_eq!(kind(":state x"), Kind::Command);
        assert_eq!(kind("  fluent x: int = 0"), Kind::Decls);
        assert_eq!(kind("exogenous action e {}"), Kind::Decls);
        assert_eq!(kind("fluent_count + 1"), Kind::Code);
        assert_eq!(kind("move(north);"), Kind::Code);
    }

    #[test]
    fn braces_in_strings_and_comments_do_not_count() {
        assert_eq!(open_braces("proc p() {\n  report \"}\"; // }\n"), 1);
        assert_eq!(open_braces("proc p() { /* { */ nil; }"), 0);
        assert_eq!(open_braces("}"), -1);
    }

    #[test]
    fn the_word_before_the_cursor_includes_a_leading_colon() {
        assert_eq!(word_before(":sta", 4), (0, ":sta"));
        assert_eq!(word_before("move(nor", 8), (5, "nor"));
        assert_eq!(word_before("x + ", 4), (4, ""));
    }
}
