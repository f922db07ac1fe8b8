//! What is wrong with a world's configuration: every problem found, each with the dotted key
//! it is about (`office.people.speed`, `robots[1].start`), so that a scenario can point at
//! the key's line and column. Numeric keys are checked against their documented ranges in
//! [`crate::ranges`].

use crate::model::RobotSpec;
use crate::ranges::{self, KeyRange};
use std::fmt;

/// A place in a file other than the scenario (a layout file, a map).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Place {
    /// The file, as shown to the user.
    pub file: String,
    /// The 1-based line, 0 when unknown.
    pub line: usize,
    /// The 1-based column, 0 when unknown.
    pub column: usize,
}

/// One thing wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct Problem {
    /// The dotted key it is about, from the scenario's top (`office.rooms[2].goal`); empty
    /// when it is about no key.
    pub key: String,
    /// What is wrong, naming the key and the value.
    pub message: String,
    /// How to fix it (for a number: its meaning, and why its range is what it is).
    pub hint: Option<String>,
    /// Where it is, when not in the scenario itself.
    pub place: Option<Place>,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(p) = &self.place {
            match (p.line, p.column) {
                (0, _) => write!(f, "{}: ", p.file)?,
                (l, 0) => write!(f, "{}:{l}: ", p.file)?,
                (l, c) => write!(f, "{}:{l}:{c}: ", p.file)?,
            }
        }
        f.write_str(&self.message)?;
        if let Some(h) = &self.hint {
            write!(f, "\n  hint: {h}")?;
        }
        Ok(())
    }
}

/// Every problem found, in the order found.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Problems(pub Vec<Problem>);

impl Problems {
    /// Adds a problem about `key`.
    pub fn push(&mut self, key: &str, message: impl Into<String>, hint: Option<String>) {
        self.0.push(Problem {
            key: key.to_string(),
            message: message.into(),
            hint,
            place: None,
        });
    }

    /// Checks number `v` of `key` (indices written out: `office.doors[3].close_rate`)
    /// against the key's documented range.
    pub fn range(&mut self, key: &str, v: f64) {
        match ranges::find(key) {
            Some(r) => self.within(key, v, r),
            None => {
                debug_assert!(false, "`{key}` has no documented range");
                if !v.is_finite() {
                    self.push(key, format!("`{key}` must be a number, not {v}"), None);
                }
            }
        }
    }

    fn within(&mut self, key: &str, v: f64, r: &KeyRange) {
        self.between(key, v, (r.lo, r.hi), &r.hint());
    }

    /// Checks number `v` of `key` against a range not in the table (one that depends on
    /// other values, or an element of a point); `hint` says why.
    pub fn between(&mut self, key: &str, v: f64, (lo, hi): (f64, f64), hint: &str) {
        if !(v.is_finite() && v >= lo && v <= hi) {
            let range = format!("[{}, {}]", ranges::number(lo), ranges::number(hi));
            let message = format!("`{key}` must be in {range}, not {}", value(v));
            self.push(key, message, Some(hint.to_string()));
        }
    }

    /// Adds every problem of `other`.
    pub fn extend(&mut self, other: Problems) {
        self.0.extend(other.0);
    }

    /// True when nothing is wrong.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// `Ok` when nothing is wrong, the problems otherwise.
    ///
    /// # Errors
    /// The problems, when there are any.
    pub fn into_result(self) -> Result<(), Problems> {
        if self.0.is_empty() { Ok(()) } else { Err(self) }
    }
}

impl fmt::Display for Problems {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, p) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{p}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Problems {}

impl From<String> for Problems {
    /// One problem whose key is the dotted key the message starts with, if any
    /// (`` `office.rooms[2].goal` = ... ``).
    fn from(message: String) -> Self {
        let key = key_of(&message).unwrap_or_default().to_string();
        Problems(vec![Problem {
            key,
            message,
            hint: None,
            place: None,
        }])
    }
}

/// A value as a person reads it: `0.5`, `10000`, `1e9`, `1e-9`.
fn value(v: f64) -> String {
    let tiny = v != 0.0 && v.abs() < 1e-4;
    if v.is_finite() && (tiny || v.abs() >= 1e7) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// The largest start heading written (rad): a full turn either way, with room for a
/// rounded 6.2832.
const HEADING: f64 = ranges::FULL_TURN;

/// Checks what every world asks of its robots: how many (see [`crate::ranges`]), names
/// unique, a start heading in [-6.2833, 6.2833] rad. Where a start may stand is the world's
/// to check.
pub fn check_robots(robots: &[RobotSpec], p: &mut Problems) {
    p.range("robots", robots.len() as f64);
    for (i, r) in robots.iter().enumerate() {
        if robots[..i].iter().any(|o| o.name == r.name) {
            let message = format!("`robots[{i}].name`: two robots are named `{}`", r.name);
            p.push(
                &format!("robots[{i}].name"),
                message,
                Some("give every robot its own name".into()),
            );
        }
        let hint = "the heading (rad) of the start `[x, y, heading]`; any heading can be written \
                    within a turn either way";
        p.between(
            &format!("robots[{i}].start[2]"),
            r.start[2],
            (-HEADING, HEADING),
            hint,
        );
    }
}

/// The dotted key a message starts with (`` `office.doors[2].rect` ... ``).
fn key_of(message: &str) -> Option<&str> {
    let k = message.strip_prefix('`')?.split('`').next()?;
    let word = |c: char| c.is_alphanumeric() || "_.[]".contains(c);
    (!k.is_empty() && k.chars().all(word)).then_some(k)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_number_out_of_range_names_the_key_the_range_and_why() {
        let mut p = Problems::default();
        p.range("params.dt", 1e-9);
        p.range("params.dt", 0.01);
        p.range("office.doors[3].close_rate", f64::NAN);
        assert_eq!(p.0.len(), 2, "{p}");
        assert_eq!(p.0[0].key, "params.dt");
        assert_eq!(
            p.0[0].message,
            "`params.dt` must be in [0.0001, 0.1], not 1e-9"
        );
        assert!(
            p.0[0]
                .hint
                .as_deref()
                .is_some_and(|h| h.contains("physics step"))
        );
        assert_eq!(p.0[1].key, "office.doors[3].close_rate");
    }

    #[test]
    fn a_message_starting_with_a_key_gives_the_key() {
        let p = Problems::from("`office.rooms[2].goal` = [1, 2] lies outside".to_string());
        assert_eq!(p.0[0].key, "office.rooms[2].goal");
        let p = Problems::from("soccer needs 1 to 5 robots".to_string());
        assert_eq!(p.0[0].key, "");
    }
}
