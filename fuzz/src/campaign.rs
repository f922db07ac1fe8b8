//! A campaign: cases `start..start + execs` of each target, counted, timed, and every
//! failure kept with its (minimised) input.

use crate::case;
use crate::corpus::Corpus;
use crate::targets::{Depth, Target};
use crate::watchdog::{Outcome, Watchdog};
use std::path::Path;
use std::time::{Duration, Instant};

/// One failing case.
#[derive(Clone, Debug)]
pub struct Failure {
    /// The target.
    pub target: Target,
    /// The case's index under the campaign's seed.
    pub index: u64,
    /// What went wrong.
    pub outcome: Outcome,
    /// The input, minimised when it could be.
    pub input: Vec<u8>,
}

/// What a campaign found for one target.
#[derive(Clone, Debug)]
pub struct Stats {
    /// The target.
    pub target: Target,
    /// Cases run.
    pub execs: u64,
    /// Cases that went all the way (formatted, ran, solved, built, exchanged).
    pub deep: u64,
    /// Wall-clock time taken.
    pub elapsed: Duration,
    /// Cases that broke the contract.
    pub failed: u64,
    /// The failures, in case order (those of this process).
    pub failures: Vec<Failure>,
}

impl Stats {
    /// Executions per second.
    #[must_use]
    pub fn rate(&self) -> f64 {
        self.execs as f64 / self.elapsed.as_secs_f64().max(1e-9)
    }

    /// One line: target, executions, deep ones, time, rate, failures.
    #[must_use]
    pub fn line(&self) -> String {
        format!(
            "{:<9} {:>9} execs ({:>9} deep) in {:>8.1} s = {:>8.0} execs/s, {} failures",
            self.target.name(),
            self.execs,
            self.deep,
            self.elapsed.as_secs_f64(),
            self.rate(),
            self.failed
        )
    }
}

/// What a campaign tells its caller as it goes: each case's index before it runs (the
/// supervisor's progress line), and each failure once minimised (saved at once, so that
/// nothing found is lost if a later case kills the process).
pub struct Hooks<'a> {
    /// Called with each index before its case runs.
    pub before: &'a mut dyn FnMut(u64),
    /// Called with each failure.
    pub failed: &'a mut dyn FnMut(&Failure),
}

/// Runs cases `start..start + execs` of `target` under `seed`.
pub fn run_target(
    corpus: &Corpus,
    dog: &mut Watchdog,
    (target, seed): (Target, u64),
    (start, execs): (u64, u64),
    hooks: Hooks<'_>,
) -> Stats {
    let began = Instant::now();
    let mut stats = Stats {
        target,
        execs: 0,
        deep: 0,
        elapsed: Duration::ZERO,
        failed: 0,
        failures: Vec::new(),
    };
    for index in start..start + execs {
        (hooks.before)(index);
        let input = case::input(corpus, seed, target, index);
        let outcome = dog.run(target, input.clone());
        stats.execs += 1;
        match outcome {
            Outcome::Pass(Depth::Deep) => stats.deep += 1,
            Outcome::Pass(Depth::Refused) => {}
            outcome => {
                stats.failed += 1;
                let f = found(dog, target, index, outcome, input);
                (hooks.failed)(&f);
                stats.failures.push(f);
            }
        }
    }
    stats.elapsed = began.elapsed();
    stats
}

fn found(
    dog: &mut Watchdog,
    target: Target,
    index: u64,
    outcome: Outcome,
    input: Vec<u8>,
) -> Failure {
    let input = if outcome == Outcome::Hang {
        input
    } else {
        minimise(dog, target, input, outcome.kind())
    };
    Failure {
        target,
        index,
        outcome,
        input,
    }
}

/// The input cut down by halving chunks (delta debugging, at most 400 runs) while it fails
/// the same way.
#[must_use]
pub fn minimise(dog: &mut Watchdog, target: Target, mut input: Vec<u8>, kind: &str) -> Vec<u8> {
    let mut runs = 0;
    let mut chunk = input.len().div_ceil(2).max(1);
    while chunk >= 1 && runs < 400 {
        let mut at = 0;
        let mut cut_any = false;
        while at < input.len() && runs < 400 {
            let end = (at + chunk).min(input.len());
            let mut candidate = input.clone();
            candidate.drain(at..end);
            runs += 1;
            if dog.run(target, candidate.clone()).kind() == kind {
                input = candidate;
                cut_any = true;
            } else {
                at = end;
            }
        }
        if !cut_any {
            if chunk == 1 {
                break;
            }
            chunk = chunk.div_ceil(2);
        }
    }
    input
}

/// Writes `f`'s input to `dir` as `TARGET-sSEED-INDEX.EXT`, with what went wrong beside it
/// in a `.txt` file; the input's path.
///
/// # Errors
/// When the folder cannot be written.
pub fn save(dir: &Path, seed: u64, f: &Failure) -> std::io::Result<std::path::PathBuf> {
    std::fs::create_dir_all(dir)?;
    let stem = format!("{}-s{seed}-{}", f.target.name(), f.index);
    let path = dir.join(format!("{stem}.{}", f.target.extension()));
    std::fs::write(&path, &f.input)?;
    let what = match &f.outcome {
        Outcome::Violation(m) | Outcome::Panic(m) => format!("{}: {m}\n", f.outcome.kind()),
        other => format!("{}\n", other.kind()),
    };
    std::fs::write(dir.join(format!("{stem}.txt")), what)?;
    Ok(path)
}
