//! Why a scenario cannot run: its problems, each with the file, line and column and a hint,
//! or a robot's program that does not load.

use crate::bind::LoadError;
use crate::problem::{Problem, Problems};
use crate::spans::locate_key;
use std::fmt;

/// One problem with a scenario: the file, the line when known, what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioError {
    /// The file it is in: the scenario, or a file it names (a layout, a map).
    pub file: String,
    /// Line and column (1-based), when known.
    pub at: Option<(usize, usize)>,
    /// What is wrong.
    pub message: String,
    /// How to fix it.
    pub hint: Option<String>,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.at {
            Some((l, c)) => write!(f, "{}:{l}:{c}: {}", self.file, self.message)?,
            None => write!(f, "{}: {}", self.file, self.message)?,
        }
        if let Some(h) = &self.hint {
            write!(f, "\n  hint: {h}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ScenarioError {}

impl ScenarioError {
    /// `problem` in the scenario `file` of text `text`: at its key's line and column, or
    /// in the file it names.
    #[must_use]
    pub fn of(file: &str, text: &str, problem: Problem) -> Self {
        let (file, at) = match &problem.place {
            Some(p) => (
                p.file.clone(),
                (p.line > 0).then_some((p.line, p.column.max(1))),
            ),
            None => (file.to_string(), locate_key(text, &problem.key)),
        };
        ScenarioError {
            file,
            at,
            message: problem.message,
            hint: problem.hint,
        }
    }
}

/// Every problem found in a scenario, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioErrors(pub Vec<ScenarioError>);

impl ScenarioErrors {
    /// The scenario's `problems`, placed in its `file` of text `text` and sorted by place:
    /// the scenario's first, in line order, then those of the files it names.
    #[must_use]
    pub fn of(file: &str, text: &str, problems: Problems) -> Self {
        let all = problems
            .0
            .into_iter()
            .map(|p| ScenarioError::of(file, text, p));
        ScenarioErrors(all.collect()).sorted(file)
    }

    /// The same errors sorted by place, those in `file` (the scenario) first.
    #[must_use]
    pub fn sorted(mut self, file: &str) -> Self {
        self.0.sort_by_key(|e| {
            let at = e.at.unwrap_or((usize::MAX, 0));
            (e.file != file, e.file.clone(), at)
        });
        self
    }

    /// One problem.
    #[must_use]
    pub fn one(e: ScenarioError) -> Self {
        ScenarioErrors(vec![e])
    }
}

impl fmt::Display for ScenarioErrors {
    /// One problem a line (with its hint on the next).
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ScenarioErrors {}

/// Why a scenario could not run.
#[derive(Debug)]
pub enum PrepareError {
    /// The scenario file (or a file it names) is wrong.
    Scenario(ScenarioErrors),
    /// A robot's program is wrong (or does not fit the world): robot name and the problem.
    Program(String, LoadError),
}
