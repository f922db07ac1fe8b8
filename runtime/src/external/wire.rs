//! Messages over a [`Link`]: JSON out, parsed messages in, and every failure as a run
//! error that quotes the offending line and names the rule it broke.

use super::link::{Awaiting, Link, LinkError, MAX_LINE_BYTES};
use super::message::{Msg, Violation, cut, parse};
use crate::error::RunError;
use serde_json::Value as Json;

/// The engine's end of the protocol's lines.
pub struct Wire {
    link: Box<dyn Link>,
    /// Lines received so far.
    lines: u64,
    /// The last line received, to quote.
    last: String,
}

/// A run error about the environment, pointing to the protocol's page.
pub(crate) fn fail(msg: impl Into<String>) -> RunError {
    RunError::new(msg).with_hint("see docs/protocol.md for what an environment sends")
}

impl Wire {
    /// The protocol over `link`.
    #[must_use]
    pub fn new(link: Box<dyn Link>) -> Self {
        Wire {
            link,
            lines: 0,
            last: String::new(),
        }
    }

    /// Sends one message.
    pub(crate) fn send(&mut self, msg: &Json) -> Result<(), RunError> {
        self.link.send(&msg.to_string()).map_err(|e| match e {
            LinkError::Io(e) => fail(format!("the environment process stopped reading ({e})")),
            other => fail(format!("cannot send to the environment: {other:?}")),
        })
    }

    /// The next message; `what` names the message the engine awaits, for a silence.
    pub(crate) fn recv(&mut self, awaiting: Awaiting, what: &str) -> Result<Msg, RunError> {
        let line = self
            .link
            .recv(awaiting)
            .map_err(|e| lost(&e, what, awaiting))?;
        self.lines += 1;
        self.last = line;
        parse(self.last.trim()).map_err(|v| self.broken(&v))
    }

    /// The run error for a violation by the last line received.
    pub(crate) fn broken(&self, v: &Violation) -> RunError {
        quoted(v, self.lines, &self.last)
    }

    /// The number and text of the last line received.
    pub(crate) fn last(&self) -> (u64, &str) {
        (self.lines, &self.last)
    }
}

/// The run error for a violation by line `n`, `text`.
pub(crate) fn quoted(v: &Violation, n: u64, text: &str) -> RunError {
    RunError::new(format!(
        "the environment broke the protocol: {}\n  line {n} from the environment: {}",
        v.what,
        cut(text.trim(), 200)
    ))
    .with_hint(format!("docs/protocol.md, rule {}", v.rule))
}

/// The run error for a line that never came.
fn lost(e: &LinkError, what: &str, awaiting: Awaiting) -> RunError {
    let rule = match awaiting {
        Awaiting::Hello => "T5",
        Awaiting::Advance => "T6",
    };
    match e {
        LinkError::Closed(how) => fail(format!(
            "the environment process closed its output ({how}) while the engine awaited {what}"
        )),
        LinkError::Silent(s) => RunError::new(format!(
            "the environment sent nothing for {s} s while the engine awaited {what}"
        ))
        .with_hint(format!(
            "docs/protocol.md, rule {rule}: raise the limit with `--env-timeout SECONDS` (`inf` \
             waits forever); during a long action an environment sends `time` messages to show \
             it is alive"
        )),
        LinkError::TooLong => RunError::new(format!(
            "the environment sent a line longer than {MAX_LINE_BYTES} bytes while the engine \
             awaited {what}"
        ))
        .with_hint("docs/protocol.md, rule T1"),
        LinkError::NotUtf8 => RunError::new(format!(
            "the environment sent a line that is not UTF-8 while the engine awaited {what}"
        ))
        .with_hint("docs/protocol.md, rule T1"),
        LinkError::Io(e) => fail(format!("cannot read from the environment: {e}")),
    }
}
