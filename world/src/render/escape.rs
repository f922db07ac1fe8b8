//! Escaping text for the two places it is written: XML/HTML text and attributes, and JSON
//! inside an HTML `<script>` element.

/// `text` safe inside XML or HTML text and inside a quoted attribute: `&`, `<`, `>`, `"` and
/// `'` become entities.
#[must_use]
pub(crate) fn xml(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            _ => out.push(c),
        }
    }
    out
}

/// JSON text `json` safe inside an HTML `<script>` element: `<`, `>` and `&` (which JSON only
/// has inside strings) become `\u003c`, `\u003e` and `\u0026`, so no `</script>` or `<!--` can
/// end the element early; U+2028 and U+2029 are escaped too. The result is the same JSON value.
#[must_use]
pub fn json_for_script(json: &str) -> String {
    let mut out = String::with_capacity(json.len());
    for c in json.chars() {
        match c {
            '<' => out.push_str("\\u003c"),
            '>' => out.push_str("\\u003e"),
            '&' => out.push_str("\\u0026"),
            '\u{2028}' => out.push_str("\\u2028"),
            '\u{2029}' => out.push_str("\\u2029"),
            _ => out.push(c),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xml_escapes_markup_and_quotes() {
        assert_eq!(
            xml(r#"a<b & "c" 'd'>"#),
            "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;"
        );
        assert_eq!(xml("room 1.2 (café)"), "room 1.2 (café)");
    }

    #[test]
    fn json_for_script_cannot_close_the_script() {
        let text = "done </script><script>alert(1)</script> <!-- & \u{2028}";
        let json = serde_json::to_string(text).unwrap();
        let safe = json_for_script(&json);
        assert!(!safe.contains('<'), "{safe}");
        assert!(!safe.contains('>'), "{safe}");
        assert!(!safe.contains('&'), "{safe}");
        assert!(!safe.contains('\u{2028}'), "{safe}");
        let back: String = serde_json::from_str(&safe).unwrap();
        assert_eq!(back, text);
    }

    #[test]
    fn json_for_script_keeps_other_text() {
        let json = r#"{"a":[1,2.5],"b":"x\"y\\z é"}"#;
        assert_eq!(json_for_script(json), json);
    }
}
