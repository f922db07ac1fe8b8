//! Run-time failures: what went wrong, where, and the procedure backtrace.

use crate::ir::Loc;
use std::fmt;

/// A run-time failure of a program (exit code 1) or of an environment.
#[derive(Clone, Debug, PartialEq)]
pub struct RunError {
    /// What went wrong.
    pub message: String,
    /// Where, when known.
    pub loc: Option<Loc>,
    /// The procedures being executed, innermost last.
    pub backtrace: Vec<String>,
    /// How to fix it, when known.
    pub hint: Option<String>,
}

impl RunError {
    /// An error with a message.
    pub fn new(message: impl Into<String>) -> Self {
        RunError {
            message: message.into(),
            loc: None,
            backtrace: Vec::new(),
            hint: None,
        }
    }

    /// Sets the place, if none is set yet.
    #[must_use]
    pub fn at(mut self, loc: Loc) -> Self {
        self.loc.get_or_insert(loc);
        self
    }

    /// Sets the hint.
    #[must_use]
    pub fn with_hint(mut self, hint: impl Into<String>) -> Self {
        self.hint = Some(hint.into());
        self
    }
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for RunError {}
