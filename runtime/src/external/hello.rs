//! The handshake: the engine's `hello` and the environment's answer, read into what the
//! environment offers (rules H1 to H3 of docs/protocol.md).

use super::link::Awaiting;
use super::message::{Kind, Msg, Violation, broken, short};
use super::wire::{Wire, quoted};
use crate::env::Signature;
use crate::error::RunError;
use serde_json::{Value as Json, json};

/// The highest protocol version this engine speaks.
pub const PROTOCOL_VERSION: u64 = 2;

/// The protocol versions this engine speaks, offered in its `hello`.
pub const VERSIONS: [u64; 2] = [1, 2];

/// The environment's answer to the handshake.
#[derive(Clone, Debug, PartialEq)]
pub struct Hello {
    /// The protocol version it chose.
    pub version: u64,
    /// What it offers: actions, sensed fluents, functions.
    pub signature: Signature,
    /// The members of extern domains it declares, by domain name.
    pub domains: Vec<(String, Vec<String>)>,
    /// The line's number and text, to quote.
    line: (u64, String),
}

impl Hello {
    /// Sends the engine's `hello` over `wire` and reads the answer.
    pub fn exchange(wire: &mut Wire) -> Result<Hello, RunError> {
        wire.send(&json!({
            "type": "hello",
            "version": PROTOCOL_VERSION,
            "versions": VERSIONS,
        }))?;
        let msg = wire.recv(Awaiting::Hello, "the answer to `hello`")?;
        let (n, text) = wire.last();
        read(&msg, (n, text.to_string())).map_err(|v| wire.broken(&v))
    }

    /// The run error for a violation by this answer.
    pub(crate) fn broken(&self, v: &Violation) -> RunError {
        quoted(v, self.line.0, &self.line.1)
    }
}

fn read(msg: &Msg, line: (u64, String)) -> Result<Hello, Violation> {
    if msg.kind != Kind::Hello {
        return Err(broken(
            "H1",
            format!("the answer to `hello` is a `{}` message", msg.kind.name()),
        ));
    }
    let version = msg
        .opt_u64("version", "H2")?
        .ok_or_else(|| msg.missing("version", "an integer", "H2"))?;
    if !VERSIONS.contains(&version) {
        return Err(broken(
            "H2",
            format!(
                "the environment speaks protocol version {version}; this engine speaks \
                 versions 1 and 2"
            ),
        ));
    }
    Ok(Hello {
        version,
        signature: Signature {
            actions: entries(msg, "actions")?
                .into_iter()
                .map(|e| (e.name, e.params))
                .collect(),
            sensed: typed(msg, "sensed")?,
            functions: typed(msg, "functions")?,
        },
        domains: domains(msg)?,
        line,
    })
}

/// One entry of a signature list.
struct Entry {
    name: String,
    params: Vec<String>,
    ty: Option<String>,
}

fn entries(msg: &Msg, key: &'static str) -> Result<Vec<Entry>, Violation> {
    msg.list(key, "H3")?
        .iter()
        .map(|item| entry(key, item))
        .collect()
}

fn typed(msg: &Msg, key: &'static str) -> Result<Vec<(String, Vec<String>, String)>, Violation> {
    entries(msg, key)?
        .into_iter()
        .map(|e| match e.ty {
            Some(ty) => Ok((e.name, e.params, ty)),
            None => Err(broken(
                "H3",
                format!("the entry `{}` of `{key}` needs `type`, a string", e.name),
            )),
        })
        .collect()
}

fn entry(key: &str, item: &Json) -> Result<Entry, Violation> {
    let bad = |what: &str| broken("H3", format!("an entry of `{key}` {what}: {}", short(item)));
    let Json::Object(o) = item else {
        return Err(bad("is not an object"));
    };
    let name = o.get("name").and_then(Json::as_str);
    let name = name.ok_or_else(|| bad("needs `name`, a string"))?;
    let params = match o.get("params") {
        None | Some(Json::Null) => Vec::new(),
        Some(p) => strings(p).ok_or_else(|| bad("has `params` that are not type names"))?,
    };
    let ty = match o.get("type") {
        None | Some(Json::Null) => None,
        Some(Json::String(s)) => Some(s.clone()),
        Some(_) => return Err(bad("has a `type` that is not a string")),
    };
    Ok(Entry {
        name: name.to_string(),
        params,
        ty,
    })
}

fn strings(j: &Json) -> Option<Vec<String>> {
    j.as_array()?
        .iter()
        .map(|s| s.as_str().map(String::from))
        .collect()
}

fn domains(msg: &Msg) -> Result<Vec<(String, Vec<String>)>, Violation> {
    let mut out: Vec<(String, Vec<String>)> = Vec::new();
    for item in msg.list("domains", "H3")? {
        let bad = |what: &str| {
            broken(
                "H3",
                format!("an entry of `domains` {what}: {}", short(item)),
            )
        };
        let name = item["name"]
            .as_str()
            .ok_or_else(|| bad("needs `name`, a string"))?;
        let members =
            strings(&item["members"]).ok_or_else(|| bad("needs `members`, an array of strings"))?;
        if out.iter().any(|(n, _)| n == name) {
            return Err(bad("declares a domain a second time"));
        }
        out.push((name.to_string(), members));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::external::message::parse;

    fn hello(text: &str) -> Result<Hello, Violation> {
        read(&parse(text).unwrap(), (1, text.to_string()))
    }

    #[test]
    fn the_answer_gives_the_signature_and_domains() {
        let h = hello(
            r#"{"type":"hello","version":2,"actions":[{"name":"goto","params":["Room"]}],
            "sensed":[{"name":"here","type":"Room"}],
            "domains":[{"name":"Room","members":["hall","lab"]}]}"#,
        )
        .unwrap();
        assert_eq!(h.version, 2);
        assert_eq!(h.signature.actions, [("goto".into(), vec!["Room".into()])]);
        assert_eq!(h.signature.sensed, [("here".into(), vec![], "Room".into())]);
        assert_eq!(
            h.domains,
            [("Room".into(), vec!["hall".into(), "lab".into()])]
        );
    }

    #[test]
    fn a_wrong_answer_breaks_the_handshake_rules() {
        let rule = |t: &str| hello(t).unwrap_err().rule;
        assert_eq!(rule(r#"{"type":"time","t":1}"#), "H1");
        assert_eq!(rule(r#"{"type":"hello","version":0}"#), "H2");
        assert_eq!(rule(r#"{"type":"hello","version":"1"}"#), "H2");
        assert_eq!(rule(r#"{"type":"hello"}"#), "H2");
        assert_eq!(rule(r#"{"type":"hello","version":1,"actions":{}}"#), "H3");
        assert_eq!(
            rule(r#"{"type":"hello","version":1,"actions":[{"name":"g","params":"Room"}]}"#),
            "H3"
        );
        assert_eq!(
            rule(r#"{"type":"hello","version":1,"sensed":[{"name":"x"}]}"#),
            "H3"
        );
        assert_eq!(
            rule(r#"{"type":"hello","version":1,"domains":[{"name":"R","members":[1]}]}"#),
            "H3"
        );
    }
}
