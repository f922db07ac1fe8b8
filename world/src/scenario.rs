//! Scenario files (TOML): which world, which robots running which programs, the world's
//! parameters and probabilities, the seed and the simulated duration. The schema is in
//! `docs/scenarios.md`; unknown keys, missing files and bad values are errors with the file
//! and, where it can be found, the line.

use crate::bind::{self, LoadError, Observer, Outcome, RobotProgram, RunLimits};
use crate::model::{RobotSpec, WorldModel};
use crate::office::{OfficeConfig, OfficeWorld};
use crate::params::SimParams;
use crate::soccer::{SoccerConfig, SoccerWorld};
use readylog_runtime::RunError;
use serde::Deserialize;
use std::fmt;
use std::path::{Path, PathBuf};

/// The top level of a scenario file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    world: toml::Spanned<String>,
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    description: Option<String>,
    #[serde(default = "default_seed")]
    seed: u64,
    duration: toml::Spanned<f64>,
    #[serde(default = "default_max_steps")]
    max_steps: u64,
    #[serde(default)]
    params: SimParams,
    robots: Vec<toml::Spanned<RobotSpec>>,
    #[serde(default)]
    office: Option<OfficeConfig>,
    #[serde(default)]
    soccer: Option<SoccerConfig>,
}

fn default_seed() -> u64 {
    1
}

fn default_max_steps() -> u64 {
    10_000_000
}

/// The world a scenario runs in, with its configuration.
#[derive(Clone, Debug)]
pub enum WorldConfig {
    /// The office floor.
    Office(Box<OfficeConfig>),
    /// The soccer field.
    Soccer(Box<SoccerConfig>),
}

/// A loaded scenario.
#[derive(Clone, Debug)]
pub struct Scenario {
    /// The file it came from.
    pub path: PathBuf,
    /// Its name (the file stem when not given).
    pub name: String,
    /// One line saying what it is.
    pub description: String,
    /// The world and its configuration.
    pub world: WorldConfig,
    /// The seed of a run when none is given.
    pub seed: u64,
    /// Simulated seconds.
    pub duration: f64,
    /// Transitions each program may take.
    pub max_steps: u64,
    /// The simulation's parameters.
    pub params: SimParams,
    /// The robots, in order.
    pub robots: Vec<RobotSpec>,
    text: String,
}

/// A problem with a scenario: the file, the line when known, what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioError {
    /// The scenario file.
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

/// Why a scenario could not run.
#[derive(Debug)]
pub enum PrepareError {
    /// The scenario file is wrong.
    Scenario(ScenarioError),
    /// A robot's program is wrong (or does not fit the world): robot name and the problem.
    Program(String, LoadError),
}

impl Scenario {
    /// Reads and checks the scenario at `path`.
    pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
        let file = path.display().to_string();
        let text = readylog_input::read_text(path, readylog_input::TEXT_LIMIT).map_err(|e| {
            ScenarioError {
                file: file.clone(),
                at: None,
                message: format!("cannot read the scenario: {e}"),
                hint: Some("check the path".into()),
            }
        })?;
        Self::parse(path, text)
    }

    /// Parses scenario `text` as if read from `path` (relative paths are resolved from its
    /// folder).
    pub fn parse(path: &Path, text: String) -> Result<Scenario, ScenarioError> {
        let file = path.display().to_string();
        let err = |at: Option<(usize, usize)>, message: String, hint: Option<&str>| ScenarioError {
            file: file.clone(),
            at,
            message,
            hint: hint.map(str::to_string),
        };
        let raw: Raw = toml::from_str(&text).map_err(|e| {
            let at = e.span().map(|s| line_col(&text, s.start));
            err(at, e.message().trim().to_string(), None)
        })?;
        let at = |s: std::ops::Range<usize>| Some(line_col(&text, s.start));
        let duration = *raw.duration.get_ref();
        if !(duration.is_finite() && duration > 0.0) {
            return Err(err(
                at(raw.duration.span()),
                format!("`duration` must be a positive number of seconds, not {duration}"),
                None,
            ));
        }
        raw.params
            .validate()
            .map_err(|m| err(locate(&text, "params"), format!("[params]: {m}"), None))?;
        if raw.robots.is_empty() {
            return Err(err(
                None,
                "the scenario has no `[[robots]]`".into(),
                Some("add at least one `[[robots]]` table with `name`, `start` and `program`"),
            ));
        }
        let mut robots = Vec::new();
        for r in &raw.robots {
            let spec = r.get_ref().clone();
            if robots.iter().any(|x: &RobotSpec| x.name == spec.name) {
                return Err(err(
                    at(r.span()),
                    format!("two robots are named `{}`", spec.name),
                    Some("give every robot its own name"),
                ));
            }
            robots.push(spec);
        }
        let kind = raw.world.get_ref().as_str();
        let world = match (kind, raw.office, raw.soccer) {
            ("office", Some(o), None) => WorldConfig::Office(Box::new(o)),
            ("office", None, _) => {
                return Err(err(
                    at(raw.world.span()),
                    "an office scenario needs an `[office]` table".into(),
                    Some("see docs/scenarios.md"),
                ));
            }
            ("soccer", None, Some(c)) => WorldConfig::Soccer(Box::new(c)),
            ("soccer", _, None) => {
                return Err(err(
                    at(raw.world.span()),
                    "a soccer scenario needs a `[soccer]` table (it may be empty)".into(),
                    Some("add `[soccer]`; its keys are in docs/worlds.md"),
                ));
            }
            (k @ ("office" | "soccer"), ..) => {
                return Err(err(
                    at(raw.world.span()),
                    format!("a `{k}` scenario has a table of another world"),
                    Some("keep only the table of the scenario's world"),
                ));
            }
            (other, ..) => {
                return Err(err(
                    at(raw.world.span()),
                    format!("unknown world `{other}`"),
                    Some("the worlds are `office` and `soccer`"),
                ));
            }
        };
        let name = raw.name.unwrap_or_else(|| {
            path.file_stem()
                .map_or("scenario".into(), |s| s.to_string_lossy().into_owned())
        });
        Ok(Scenario {
            path: path.to_path_buf(),
            name,
            description: raw.description.unwrap_or_default(),
            world,
            seed: raw.seed,
            duration,
            max_steps: raw.max_steps,
            params: raw.params,
            robots,
            text,
        })
    }

    /// The world's kind: `office` or `soccer`.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self.world {
            WorldConfig::Office(_) => "office",
            WorldConfig::Soccer(_) => "soccer",
        }
    }

    /// The folder relative paths are resolved from.
    #[must_use]
    pub fn base_dir(&self) -> &Path {
        self.path.parent().unwrap_or(Path::new("."))
    }

    /// Builds the world with `seed`.
    pub fn build_world(&self, seed: u64) -> Result<Box<dyn WorldModel>, ScenarioError> {
        let built: Result<Box<dyn WorldModel>, String> = match &self.world {
            WorldConfig::Office(cfg) => {
                OfficeWorld::new(cfg, &self.robots, self.base_dir(), self.params, seed)
                    .map(|w| Box::new(w) as Box<dyn WorldModel>)
            }
            WorldConfig::Soccer(cfg) => SoccerWorld::new(cfg, &self.robots, self.params, seed)
                .map(|w| Box::new(w) as Box<dyn WorldModel>),
        };
        built.map_err(|m| ScenarioError {
            file: self.path.display().to_string(),
            at: key_of(&m).and_then(|k| locate(&self.text, k)),
            message: m,
            hint: None,
        })
    }

    /// The path of robot `r`'s program.
    #[must_use]
    pub fn program_path(&self, r: &RobotSpec) -> PathBuf {
        self.base_dir().join(&r.program)
    }

    /// Builds the world and loads every robot's program against it.
    pub fn prepare(
        &self,
        seed: u64,
    ) -> Result<(Box<dyn WorldModel>, Vec<RobotProgram>), PrepareError> {
        let world = self.build_world(seed).map_err(PrepareError::Scenario)?;
        let sig = world.signature();
        let mut programs = Vec::new();
        for r in &self.robots {
            let path = self.program_path(r);
            if let Err(e) = readylog_input::check_file(&path, readylog_input::TEXT_LIMIT) {
                return Err(PrepareError::Scenario(ScenarioError {
                    file: self.path.display().to_string(),
                    at: locate(&self.text, &r.program),
                    message: format!(
                        "robot `{}`: no program file `{}`: {e}",
                        r.name,
                        path.display()
                    ),
                    hint: Some("`program` is a path relative to the scenario file".into()),
                }));
            }
            let p = bind::load_program(&path, &r.proc, &r.name, &r.team, &sig, self.kind())
                .map_err(|e| PrepareError::Program(r.name.clone(), e))?;
            programs.push(p);
        }
        Ok((world, programs))
    }

    /// The limits of a run: each value given (on the command line) overrides the
    /// scenario's `seed`, `duration` and `max_steps`; the scenario's own holds otherwise.
    #[must_use]
    pub fn limits(
        &self,
        seed: Option<u64>,
        duration: Option<f64>,
        max_steps: Option<u64>,
    ) -> RunLimits {
        RunLimits {
            duration: duration.unwrap_or(self.duration),
            seed: seed.unwrap_or(self.seed),
            max_steps: max_steps.unwrap_or(self.max_steps),
            clock: None,
        }
    }

    /// Runs the scenario with `seed` (the scenario's own when `None`) for `duration` seconds
    /// (the scenario's own when `None`), with the scenario's `max_steps`.
    pub fn run(
        &self,
        seed: Option<u64>,
        duration: Option<f64>,
        observer: &mut dyn Observer,
    ) -> Result<Result<Outcome, RunError>, PrepareError> {
        let limits = self.limits(seed, duration, None);
        let (world, programs) = self.prepare(limits.seed)?;
        Ok(bind::run(world, programs, self.params, limits, observer))
    }
}

/// Line and column (1-based) of byte offset `at` in `text`.
fn line_col(text: &str, at: usize) -> (usize, usize) {
    let before = &text[..at.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// The dotted key a world's message starts with (`office.doors[2].cells: ...`).
fn key_of(message: &str) -> Option<&str> {
    let k = message.split([':', ' ']).next()?;
    (k.contains('.') || k.contains('[')).then_some(k.trim_matches('`'))
}

/// The line of the one place `key`'s last part is assigned (or the text appears) in `text`.
fn locate(text: &str, key: &str) -> Option<(usize, usize)> {
    let last = key.rsplit('.').next()?.split('[').next()?.trim_matches('`');
    if last.is_empty() {
        return None;
    }
    let hits: Vec<usize> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| {
            let t = l.trim_start();
            t.starts_with(&format!("{last} "))
                || t.starts_with(&format!("{last}="))
                || t.starts_with(&format!("[{last}]"))
                || t.starts_with(&format!("[[{last}]]"))
                || t.contains(&format!("\"{last}\""))
        })
        .map(|(i, _)| i + 1)
        .collect();
    match hits.as_slice() {
        [only] => Some((*only, 1)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Scenario, ScenarioError> {
        Scenario::parse(Path::new("s.toml"), text.to_string())
    }

    #[test]
    fn an_unknown_key_is_an_error_with_its_line() {
        let e = parse("world = \"office\"\nduration = 10.0\ncolour = 3\n").unwrap_err();
        assert_eq!(e.at.map(|a| a.0), Some(3), "{e}");
        assert!(e.message.contains("colour"), "{e}");
    }

    #[test]
    fn a_bad_duration_is_an_error_with_its_line() {
        let e = parse("world = \"office\"\nduration = -1.0\nrobots = []\n").unwrap_err();
        assert_eq!(e.at.map(|a| a.0), Some(2), "{e}");
    }

    #[test]
    fn an_unknown_world_is_named() {
        let text = "world = \"moon\"\nduration = 1.0\n[[robots]]\nname = \"a\"\nstart = [0.0, 0.0, 0.0]\nprogram = \"p.rlg\"\n";
        let e = parse(text).unwrap_err();
        assert!(e.message.contains("unknown world `moon`"), "{e}");
        assert_eq!(e.at.map(|a| a.0), Some(1));
    }

    #[test]
    fn locate_finds_a_unique_key() {
        let text = "a = 1\n[office]\nmap = \"x.map\"\n";
        assert_eq!(locate(text, "office.map"), Some((3, 1)));
        assert_eq!(locate(text, "office.nothing"), None);
    }
}
