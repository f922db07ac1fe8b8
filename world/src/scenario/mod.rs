//! Scenario files (TOML): which world, which robots running which programs, the world's
//! parameters and probabilities, the seed and the simulated duration. The schema and every
//! numeric key's range are in `docs/scenarios.md`; unknown keys, missing files and bad
//! values are errors with the file, line and column, all of them reported together where
//! the values allow (see [`Scenario::parse`]).

mod check;
mod error;

pub use error::{PrepareError, ScenarioError, ScenarioErrors};

use crate::bind::{self, Observer, Outcome, RobotProgram, RunLimits};
use crate::model::{RobotSpec, WorldModel};
use crate::office::{OfficeConfig, OfficeWorld};
use crate::params::SimParams;
use crate::problem::Problems;
use crate::soccer::{SoccerConfig, SoccerWorld};
use readylog_runtime::RunError;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// The top level of a scenario file.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Raw {
    world: String,
    #[serde(default)]
    name: Option<String>,
    #[serde(default)]
    description: Option<String>,
    #[serde(default = "default_seed")]
    seed: u64,
    duration: f64,
    #[serde(default = "default_max_steps")]
    max_steps: u64,
    #[serde(default)]
    params: SimParams,
    robots: Vec<RobotSpec>,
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

impl Scenario {
    /// Reads and checks the scenario at `path` (a regular file of at most
    /// [`readylog_input::TEXT_LIMIT`] bytes).
    ///
    /// # Errors
    /// See [`Scenario::parse`]; also a file that cannot be read.
    pub fn load(path: &Path) -> Result<Scenario, ScenarioErrors> {
        let file = path.display().to_string();
        let text = readylog_input::read_text(path, readylog_input::TEXT_LIMIT).map_err(|e| {
            ScenarioErrors::one(ScenarioError {
                file: file.clone(),
                at: None,
                message: format!("cannot read the scenario: {e}"),
                hint: Some("check the path".into()),
            })
        })?;
        Self::parse(path, text)
    }

    /// Parses scenario `text` as if read from `path` (relative paths are resolved from its
    /// folder).
    ///
    /// # Errors
    /// A syntax error or a value of the wrong type (the first, from the TOML reader); else
    /// every value out of its range, every bad robot count, name or heading, a missing or
    /// foreign world table and scheduled events after the duration, all together. What
    /// needs the map (rooms, doors, where robots start) is checked by
    /// [`Scenario::build_world`].
    pub fn parse(path: &Path, text: String) -> Result<Scenario, ScenarioErrors> {
        let file = path.display().to_string();
        let raw: Raw = toml::from_str(&text).map_err(|e| {
            ScenarioErrors::one(ScenarioError {
                file: file.clone(),
                at: e.span().map(|s| crate::spans::line_col(&text, s.start)),
                message: e.message().trim().to_string(),
                hint: None,
            })
        })?;
        let mut p = Problems::default();
        let world = check::raw(&raw, &mut p);
        let Some(world) = world.filter(|_| p.is_empty()) else {
            return Err(ScenarioErrors::of(&file, &text, p));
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
            duration: raw.duration,
            max_steps: raw.max_steps,
            params: raw.params,
            robots: raw.robots,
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
    ///
    /// # Errors
    /// Every problem the world finds (rooms, doors, where robots start, the map file), each
    /// at its line in the scenario or the file it is in.
    pub fn build_world(&self, seed: u64) -> Result<Box<dyn WorldModel>, ScenarioErrors> {
        let built: Result<Box<dyn WorldModel>, Problems> = match &self.world {
            WorldConfig::Office(cfg) => {
                OfficeWorld::new(cfg, &self.robots, self.base_dir(), self.params, seed)
                    .map(|w| Box::new(w) as Box<dyn WorldModel>)
            }
            WorldConfig::Soccer(cfg) => SoccerWorld::new(cfg, &self.robots, self.params, seed)
                .map(|w| Box::new(w) as Box<dyn WorldModel>),
        };
        built.map_err(|p| ScenarioErrors::of(&self.path.display().to_string(), &self.text, p))
    }

    /// The path of robot `r`'s program.
    #[must_use]
    pub fn program_path(&self, r: &RobotSpec) -> PathBuf {
        self.base_dir().join(&r.program)
    }

    /// Every robot's program file that is missing or not a regular file, at its line.
    fn check_programs(&self) -> Result<(), ScenarioErrors> {
        let mut p = Problems::default();
        for (i, r) in self.robots.iter().enumerate() {
            let path = self.program_path(r);
            if let Err(e) = readylog_input::check_file(&path, readylog_input::TEXT_LIMIT) {
                let message = format!(
                    "robot `{}`: no program file `{}`: {e}",
                    r.name,
                    path.display()
                );
                let hint = "`program` is a path relative to the scenario file".to_string();
                p.push(&format!("robots[{i}].program"), message, Some(hint));
            }
        }
        p.into_result()
            .map_err(|p| ScenarioErrors::of(&self.path.display().to_string(), &self.text, p))
    }

    /// Builds the world and loads every robot's program against it.
    ///
    /// # Errors
    /// The world's problems and the missing programs, or the first program that does not
    /// load.
    pub fn prepare(
        &self,
        seed: u64,
    ) -> Result<(Box<dyn WorldModel>, Vec<RobotProgram>), PrepareError> {
        let world = self.build_world(seed);
        let files = self.check_programs();
        let world = match (world, files) {
            (Ok(w), Ok(())) => w,
            (w, f) => {
                let mut all = w.err().map_or_else(Vec::new, |e| e.0);
                all.extend(f.err().map_or_else(Vec::new, |e| e.0));
                let file = self.path.display().to_string();
                return Err(PrepareError::Scenario(ScenarioErrors(all).sorted(&file)));
            }
        };
        let sig = world.signature();
        let mut programs = Vec::new();
        for r in &self.robots {
            let path = self.program_path(r);
            let p = bind::load_program(&path, &r.proc, &r.name, &r.team, &sig, self.kind())
                .map_err(|e| PrepareError::Program(r.name.clone(), e))?;
            programs.push(p);
        }
        Ok((world, programs))
    }

    /// Checks a run length given on the command line (`--until`) as the scenario's
    /// `duration` is checked: in its range, and at most 10^8 steps of the scenario's `dt`.
    ///
    /// # Errors
    /// What is wrong, with a hint.
    pub fn check_until(&self, until: f64) -> Result<(), String> {
        let mut p = Problems::default();
        check::duration("--until", until, self.params.dt, &mut p);
        p.into_result().map_err(|p| p.to_string())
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
            cancel: None,
        }
    }

    /// Runs the scenario with `seed` (the scenario's own when `None`) for `duration` seconds
    /// (the scenario's own when `None`), with the scenario's `max_steps`.
    ///
    /// # Errors
    /// See [`Scenario::prepare`]; the run's own failure is the inner `Err`.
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

#[cfg(test)]
mod tests;
