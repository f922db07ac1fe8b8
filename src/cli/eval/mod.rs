//! `readylog eval SCENARIO.toml --runs N` (or `--seeds A..B`): the scenario over seeds 1..N
//! (A..B) in parallel, then each metric's mean, standard deviation and 95% interval (Student's
//! t). Each run depends only on its seed, so the table does not depend on the number of jobs.
//! With two scenarios, both run on the same seeds and the table adds each metric's paired
//! difference (second minus first) with its interval.

mod seeds;
mod stats;
mod table;

use super::run_world::prepare_failed;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use readylog_world::bind::{self, RunLimits};
use readylog_world::scenario::{PrepareError, Scenario};
use std::io::IsTerminal;
use std::ops::RangeInclusive;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `readylog eval`.
#[derive(Args, Debug)]
pub struct EvalArgs {
    /// The scenario to evaluate; with a second, both are compared on the same seeds.
    #[arg(required = true, num_args = 1..=2, value_name = "SCENARIO")]
    pub scenarios: Vec<PathBuf>,
    /// How many runs (seeds 1..N; default 10).
    #[arg(long, conflicts_with = "seeds")]
    pub runs: Option<u64>,
    /// The seeds to run, both ends included (`51..100`), instead of `--runs`.
    #[arg(long, value_name = "A..B")]
    pub seeds: Option<String>,
    /// How many runs at once (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Simulated seconds per run (default: the scenario's `duration`).
    #[arg(long, value_name = "T")]
    pub until: Option<f64>,
    /// Transitions each program may take per run (default: the scenario's `max_steps`).
    #[arg(long, value_name = "N")]
    pub max_steps: Option<u64>,
    /// Write every run's metrics to this CSV file (one row per seed, and scenario when two
    /// are compared).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print one JSON object: `runs`, `seeds` and `metrics` (name -> mean, std, ci95; when
    /// comparing, name -> `a`, `b` and `diff`, each with mean, std, ci95).
    #[arg(long)]
    pub json: bool,
}

/// One run's metrics, or why it failed.
type RunMetrics = Result<Vec<(String, f64)>, String>;

/// Every run's metrics of one scenario, by seed.
pub type Rows = Vec<Vec<(String, f64)>>;

/// Runs `readylog eval`.
pub fn run(args: &EvalArgs) -> ExitCode {
    let mut scenarios = Vec::new();
    for path in &args.scenarios {
        match load(path, args) {
            Ok(sc) => scenarios.push(sc),
            Err(code) => return code,
        }
    }
    let seeds = match seeds::range(args.seeds.as_deref(), args.runs) {
        Ok(s) => s,
        Err(m) => return super::bad_input(m),
    };
    if args.jobs == Some(0) {
        return super::bad_input("--jobs must be at least 1");
    }
    if args.max_steps == Some(0) {
        return super::bad_input("--max-steps must be at least 1");
    }
    let csv = match args
        .csv
        .as_deref()
        .map(|p| super::output::create("--csv", p))
    {
        None => None,
        Some(Ok(file)) => Some(file),
        Some(Err(code)) => return code,
    };
    let pool = match rayon::ThreadPoolBuilder::new()
        .num_threads(args.jobs.unwrap_or(0))
        .build()
    {
        Ok(p) => p,
        Err(e) => return super::failed(format!("cannot start the worker threads: {e}")),
    };
    let mut all = Vec::new();
    for sc in &scenarios {
        match pool.install(|| runs(sc, &seeds, args)) {
            Ok(rows) => all.push(rows),
            Err(msg) => return super::failed(msg),
        }
    }
    if let (Some(path), Some(file)) = (&args.csv, csv) {
        if let Err(e) = table::write_csv(file, &scenarios, *seeds.start(), &all) {
            return super::bad_input(format!("cannot write `{}`: {e}", path.display()));
        }
    }
    table::print(&scenarios, &seeds, &all, args.json);
    ExitCode::from(super::EXIT_OK)
}

/// The scenario at `path`, checked (its programs and world load, `--until` fits) before any
/// run; the exit code of the first problem.
fn load(path: &std::path::Path, args: &EvalArgs) -> Result<Scenario, ExitCode> {
    if super::kind::of(path) == super::kind::Kind::Program {
        return Err(super::bad_input(format!(
            "`{}` is a program; eval runs a scenario (.toml) over many seeds (run a program \
             with `readylog run {}`)",
            path.display(),
            path.display()
        )));
    }
    let sc = Scenario::load(path).map_err(|e| super::run_world::scenario_failed(&e))?;
    if let Some(u) = args.until {
        sc.check_until(u).map_err(super::bad_input)?;
    }
    sc.prepare(1).map_err(prepare_failed)?;
    Ok(sc)
}

/// The scenario's runs over `seeds`, in parallel; the first failure by seed.
fn runs(sc: &Scenario, seeds: &RangeInclusive<u64>, args: &EvalArgs) -> Result<Rows, String> {
    let bar = progress(seeds.end() - seeds.start() + 1);
    let results: Vec<RunMetrics> = seeds
        .clone()
        .into_par_iter()
        .map(|seed| {
            let r = one(sc, sc.limits(Some(seed), args.until, args.max_steps));
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();
    seeds
        .clone()
        .zip(results)
        .map(|(seed, r)| r.map_err(|e| format!("`{}`, run with seed {seed}: {e}", sc.name)))
        .collect()
}

fn progress(n: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(n);
    if let Ok(style) =
        ProgressStyle::with_template("{bar:40} {pos}/{len} runs  {elapsed} (eta {eta})")
    {
        bar.set_style(style);
    }
    bar
}

/// One run with `limits`: its metrics, or the first robot's error.
fn one(sc: &Scenario, limits: RunLimits) -> RunMetrics {
    let (world, programs) = sc.prepare(limits.seed).map_err(|e| match e {
        PrepareError::Scenario(e) => e.to_string(),
        PrepareError::Program(r, _) => format!("robot `{r}`'s program does not load"),
    })?;
    let out = bind::run(world, programs, sc.params, limits, &mut ()).map_err(|e| e.message)?;
    for (robot, end) in &out.ends {
        if let Err(e) = end {
            return Err(format!("robot `{robot}` failed: {}", e.message));
        }
    }
    Ok(out.metrics)
}
