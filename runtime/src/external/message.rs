//! One line from the environment as a message: its kind and typed access to its fields,
//! each failure a [`Violation`] of a rule of docs/protocol.md.

use serde_json::{Map, Value as Json};

/// A broken rule of the protocol: its name in docs/protocol.md and what was wrong.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Violation {
    /// The rule, as docs/protocol.md numbers it (`M7`).
    pub rule: &'static str,
    /// What was wrong, in the protocol's words.
    pub what: String,
}

/// A violation of `rule`.
pub(crate) fn broken(rule: &'static str, what: impl Into<String>) -> Violation {
    Violation {
        rule,
        what: what.into(),
    }
}

/// The kinds of message an environment sends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// The answer to the handshake.
    Hello,
    /// A sensed fluent's new value.
    Sensed,
    /// The action in flight completed.
    Done,
    /// An exogenous event.
    Exog,
    /// Time passed and nothing happened.
    Time,
}

impl Kind {
    /// The message's `type`.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Kind::Hello => "hello",
            Kind::Sensed => "sensed",
            Kind::Done => "done",
            Kind::Exog => "exog",
            Kind::Time => "time",
        }
    }
}

/// A message: a JSON object with a known `type`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Msg {
    /// Its `type`.
    pub kind: Kind,
    fields: Map<String, Json>,
}

/// The message on a line (rules T2 and T3).
pub(crate) fn parse(line: &str) -> Result<Msg, Violation> {
    let json: Json = serde_json::from_str(line)
        .map_err(|e| broken("T2", format!("the line is not JSON ({e})")))?;
    let Json::Object(fields) = json else {
        return Err(broken("T2", "the line is JSON but not an object"));
    };
    let kind = match fields.get("type") {
        None => return Err(broken("T3", "the message has no `type`")),
        Some(Json::String(s)) => match s.as_str() {
            "hello" => Kind::Hello,
            "sensed" => Kind::Sensed,
            "done" => Kind::Done,
            "exog" => Kind::Exog,
            "time" => Kind::Time,
            other => return Err(broken("T3", format!("unknown message type `{other}`"))),
        },
        Some(other) => return Err(broken("T3", format!("`type` is {other}, not a string"))),
    };
    Ok(Msg { kind, fields })
}

impl Msg {
    /// A field as it is, `None` when absent or `null`.
    pub(crate) fn get(&self, key: &str) -> Option<&Json> {
        self.fields.get(key).filter(|j| !j.is_null())
    }

    /// A field as it is, `null` included; `None` when absent.
    pub(crate) fn raw(&self, key: &str) -> Option<&Json> {
        self.fields.get(key)
    }

    /// A field that must be a string when present.
    pub(crate) fn opt_str(&self, key: &str, rule: &'static str) -> Result<Option<&str>, Violation> {
        match self.get(key) {
            None => Ok(None),
            Some(Json::String(s)) => Ok(Some(s)),
            Some(j) => Err(self.wrong(key, "a string", j, rule)),
        }
    }

    /// A field that must be a string.
    pub(crate) fn str(&self, key: &str, rule: &'static str) -> Result<&str, Violation> {
        self.opt_str(key, rule)?
            .ok_or_else(|| self.missing(key, "a string", rule))
    }

    /// A field that must be a number when present.
    pub(crate) fn opt_f64(&self, key: &str, rule: &'static str) -> Result<Option<f64>, Violation> {
        match self.get(key) {
            None => Ok(None),
            Some(Json::Number(n)) => Ok(n.as_f64()),
            Some(j) => Err(self.wrong(key, "a number", j, rule)),
        }
    }

    /// A field that must be a non-negative integer when present.
    pub(crate) fn opt_u64(&self, key: &str, rule: &'static str) -> Result<Option<u64>, Violation> {
        match self.get(key) {
            None => Ok(None),
            Some(j) => j
                .as_u64()
                .map(Some)
                .ok_or_else(|| self.wrong(key, "a non-negative integer", j, rule)),
        }
    }

    /// A field that must be an array when present (absent: empty).
    pub(crate) fn list(&self, key: &str, rule: &'static str) -> Result<&[Json], Violation> {
        match self.get(key) {
            None => Ok(&[]),
            Some(Json::Array(items)) => Ok(items),
            Some(j) => Err(self.wrong(key, "an array", j, rule)),
        }
    }

    fn wrong(&self, key: &str, want: &str, got: &Json, rule: &'static str) -> Violation {
        broken(
            rule,
            format!(
                "`{key}` of `{}` must be {want}, not {}",
                self.kind.name(),
                short(got)
            ),
        )
    }

    /// The violation of a missing field.
    pub(crate) fn missing(&self, key: &str, want: &str, rule: &'static str) -> Violation {
        broken(
            rule,
            format!("`{}` needs `{key}`, {want}", self.kind.name()),
        )
    }
}

/// A JSON value for a message, cut short past 80 characters.
pub(crate) fn short(j: &Json) -> String {
    cut(&j.to_string(), 80)
}

/// `text` cut to at most `max` characters, with `...` when cut.
pub(crate) fn cut(text: &str, max: usize) -> String {
    match text.char_indices().nth(max) {
        Some((i, _)) => format!("{}...", &text[..i]),
        None => text.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rule(line: &str) -> &'static str {
        parse(line).unwrap_err().rule
    }

    #[test]
    fn a_line_must_be_an_object_with_a_known_type() {
        assert_eq!(rule("this is not json"), "T2");
        assert_eq!(rule("[1, 2]"), "T2");
        assert_eq!(rule("{\"t\": 1}"), "T3");
        assert_eq!(rule("{\"type\": 3}"), "T3");
        assert_eq!(rule("{\"type\": \"teleport\"}"), "T3");
        assert_eq!(
            parse("{\"type\": \"time\", \"t\": 1}").unwrap().kind,
            Kind::Time
        );
    }

    #[test]
    fn fields_are_read_by_their_type() {
        let m = parse(r#"{"type":"time","t":"soon","re":-1,"args":{},"s":null}"#).unwrap();
        let e = m.opt_f64("t", "M2").unwrap_err();
        assert_eq!(e.rule, "M2");
        assert_eq!(e.what, "`t` of `time` must be a number, not \"soon\"");
        assert!(m.opt_u64("re", "I2").is_err());
        assert!(m.list("args", "M6").is_err());
        assert_eq!(m.opt_str("s", "M4"), Ok(None));
        assert_eq!(m.list("none", "M6"), Ok(&[][..]));
        assert_eq!(
            m.str("s", "M4").unwrap_err().what,
            "`time` needs `s`, a string"
        );
    }

    #[test]
    fn long_values_are_cut_in_messages() {
        assert_eq!(cut("abcdef", 3), "abc...");
        assert_eq!(cut("abc", 3), "abc");
        assert_eq!(cut("ééé", 2), "éé...");
    }
}
