//! Literals: reals that re-parse to the same `f64`, texts with their escapes.

/// A non-negative real in the grammar's form: digits on both sides of the dot and an
/// optional exponent (`1.0`, `0.8`, `1.0e20`, `2.5e-7`). Infinity prints as `1.0e999`,
/// which parses back to infinity.
pub(super) fn real(v: f64) -> String {
    if v.is_infinite() {
        return "1.0e999".to_string();
    }
    let shortest = format!("{v:?}");
    let (mantissa, exponent) = match shortest.split_once('e') {
        Some((m, e)) => (m, Some(e)),
        None => (shortest.as_str(), None),
    };
    let mut out = mantissa.to_string();
    if !out.contains('.') {
        out.push_str(".0");
    }
    if let Some(e) = exponent {
        out.push('e');
        out.push_str(e);
    }
    out
}

/// A text literal with its quotes; `\`, `"`, newline and tab are escaped.
pub(super) fn text(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\\\"),
            '"' => out.push_str("\\\""),
            '\n' => out.push_str("\\n"),
            '\t' => out.push_str("\\t"),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_have_digits_on_both_sides_of_the_dot() {
        assert_eq!(real(1.0), "1.0");
        assert_eq!(real(0.8), "0.8");
        assert_eq!(real(1e20), "1.0e20");
        assert_eq!(real(2.5e-7), "2.5e-7");
        assert_eq!(real(123.456), "123.456");
        assert_eq!(real(f64::INFINITY), "1.0e999");
    }

    #[test]
    fn reals_parse_back_to_the_same_value() {
        for v in [
            0.1,
            1.0 / 3.0,
            1e-300,
            1.7976931348623157e308,
            5e-324,
            0.0,
            1e16,
            1e17,
        ] {
            let shown = real(v);
            assert_eq!(shown.parse::<f64>().unwrap(), v, "{shown}");
            let (int, frac) = shown.split_once('.').unwrap();
            assert!(!int.is_empty() && frac.starts_with(|c: char| c.is_ascii_digit()));
        }
    }

    #[test]
    fn texts_are_reescaped() {
        assert_eq!(text("a\"b\\c\nd\te"), r#""a\"b\\c\nd\te""#);
        assert_eq!(text("// not a comment"), "\"// not a comment\"");
    }
}
