//! Scenario TOML mutants loaded, checked and their worlds built: every problem in the
//! scenario file is at a line and column inside it, never a panic.

use super::Depth;
use crate::corpus::Corpus;
use crate::mutate::edit;
use rand::Rng;
use rand::seq::IndexedRandom;
use rand_chacha::ChaCha8Rng;
use readylog_world::bind::LoadError;
use readylog_world::scenario::{PrepareError, Scenario, ScenarioErrors};
use std::path::Path;

/// Values at the edges of what TOML and the scenario ranges hold.
const EDGE: &[&str] = &[
    "9223372036854775807",
    "-9223372036854775808",
    "1e308",
    "1e400",
    "-0.0",
    "nan",
    "inf",
    "-inf",
    "0",
    "-1",
    "0.0",
    "1e-320",
    "\"\"",
    "true",
    "[]",
    "{}",
    "100000000",
];

/// Pieces of TOML, to insert.
const PIECES: &[&str] = &[
    "[[robots]]\n",
    "[office]\n",
    "[soccer]\n",
    "[office.people]\n",
    "=",
    "\"",
    "[",
    "]",
    "{",
    "}",
    ",",
    "\n",
    "#",
    "'''",
    "\"\"\"",
    "name = \"r\"\n",
    "start = [1.0, 1.0, 0.0]\n",
    "program = \"/dev/zero\"\n",
    "program = \"../../target\"\n",
    "map = \"office.map\"\n",
    "duration = 1e9\n",
    "max_steps = 0\n",
    "dt = 0.0\n",
    "seed = -1\n",
];

/// The first line of every scenario input: the folder its paths resolve from.
const DIR: &str = "# dir: ";

/// A mutant of one of the repository's scenarios, its folder on the first line.
#[must_use]
pub fn generate(corpus: &Corpus, rng: &mut ChaCha8Rng) -> Vec<u8> {
    let Some((dir, text)) = corpus.scenarios.choose(rng) else {
        return Vec::new();
    };
    let rel = dir.strip_prefix(&corpus.root).unwrap_or(dir);
    let mut t = text.clone().into_bytes();
    for _ in 0..rng.random_range(1..=4) {
        mutate(&mut t, rng);
    }
    let mut out = format!("{DIR}{}\n", rel.display()).into_bytes();
    out.extend(t);
    out
}

fn mutate(t: &mut Vec<u8>, rng: &mut ChaCha8Rng) {
    match rng.random_range(0..8) {
        0 | 1 => edit::replace_literal(t, rng, EDGE),
        2 => edit::delete_token(t, rng),
        3 => edit::duplicate_line(t, rng),
        4 => edit::swap_tokens(t, rng),
        5 => {
            let p = PIECES.choose(rng).copied().unwrap_or("=");
            edit::insert_at_random(t, p.as_bytes(), rng);
        }
        6 => edit::delete_range(t, rng),
        _ => {
            let d = *[10usize, 127, 1000, 100_000].choose(rng).unwrap_or(&10);
            let deep = format!("deep = {}\n", crate::mutate::big::wrap("[", "1", "]", d));
            edit::insert_at_random(t, deep.as_bytes(), rng);
        }
    }
}

/// The scenario oracle.
///
/// # Errors
/// A problem of the scenario file without a line and column inside it.
pub fn check(input: &str, root: &Path) -> Result<Depth, String> {
    let path = root.join(folder(input)).join("fuzz.toml");
    let file = path.display().to_string();
    let s = match Scenario::parse(&path, input.to_string()) {
        Ok(s) => s,
        Err(e) => return located(&e, &file, input).map(|()| Depth::Refused),
    };
    match s.prepare(3) {
        Ok(_) => Ok(Depth::Deep),
        Err(PrepareError::Scenario(e)) => located(&e, &file, input).map(|()| Depth::Deep),
        Err(PrepareError::Program(robot, LoadError::Message(m))) if m.trim().is_empty() => {
            Err(format!("robot `{robot}`: a load error without a message"))
        }
        Err(PrepareError::Program(..)) => Ok(Depth::Deep),
    }
}

/// The folder a scenario input's first line names, relative to the repository.
#[must_use]
pub fn folder(input: &str) -> &str {
    input
        .lines()
        .next()
        .and_then(|l| l.strip_prefix(DIR))
        .unwrap_or("programs/delivery")
}

/// Every error in `file` is at a line and column of `text`.
fn located(errors: &ScenarioErrors, file: &str, text: &str) -> Result<(), String> {
    let lines = text.lines().count() + 1;
    for e in &errors.0 {
        if e.message.trim().is_empty() {
            return Err(format!("an error without a message: {e:?}"));
        }
        if e.file != file {
            continue;
        }
        match e.at {
            Some((l, c)) if (1..=lines).contains(&l) && c >= 1 => {}
            at => {
                return Err(format!(
                    "error `{}` at {at:?}, not a line of the {lines} lines",
                    e.message
                ));
            }
        }
    }
    Ok(())
}
