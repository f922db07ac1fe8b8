//! `readylog eval SCENARIO.toml --runs N`: the scenario over seeds 1..N in parallel, then each
//! metric's mean, standard deviation and 95% interval. Each run depends only on its seed, so
//! the table does not depend on the number of jobs.

use super::run_world::prepare_failed;
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use readylog_world::bind::{self, RunLimits};
use readylog_world::scenario::{PrepareError, Scenario};
use std::io::{IsTerminal, Write};
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `readylog eval`.
#[derive(Args, Debug)]
pub struct EvalArgs {
    /// The scenario to evaluate.
    pub scenario: PathBuf,
    /// How many runs (seeds 1..N).
    #[arg(long, default_value_t = 10)]
    pub runs: u64,
    /// How many runs at once (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Simulated seconds per run (default: the scenario's `duration`).
    #[arg(long, value_name = "T")]
    pub until: Option<f64>,
    /// Transitions each program may take per run (default: the scenario's `max_steps`).
    #[arg(long, value_name = "N")]
    pub max_steps: Option<u64>,
    /// Write every run's metrics to this CSV file (one row per seed).
    #[arg(long, value_name = "FILE")]
    pub csv: Option<PathBuf>,
    /// Print one JSON object: `runs` and `metrics` (name -> mean, std, ci95).
    #[arg(long)]
    pub json: bool,
}

/// One run's metrics, or why it failed.
type RunMetrics = Result<Vec<(String, f64)>, String>;

/// Runs `readylog eval`.
pub fn run(args: &EvalArgs) -> ExitCode {
    let sc = match Scenario::load(&args.scenario) {
        Ok(s) => s,
        Err(e) => return super::run_world::scenario_failed(&e),
    };
    if args.runs == 0 {
        return super::bad_input("--runs must be at least 1");
    }
    if args.jobs == Some(0) {
        return super::bad_input("--jobs must be at least 1");
    }
    if args.max_steps == Some(0) {
        return super::bad_input("--max-steps must be at least 1");
    }
    if let Some(u) = args.until {
        if let Err(m) = sc.check_until(u) {
            return super::bad_input(m);
        }
    }
    // Bad programs or world settings are found once, before any run; so is a --csv path
    // that cannot be written.
    if let Err(e) = sc.prepare(1) {
        return prepare_failed(e);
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
    let bar = progress(args.runs);
    let results: Vec<RunMetrics> = pool.install(|| {
        (1..=args.runs)
            .into_par_iter()
            .map(|seed| {
                let r = one(&sc, sc.limits(Some(seed), args.until, args.max_steps));
                bar.inc(1);
                r
            })
            .collect()
    });
    bar.finish_and_clear();
    let mut rows = Vec::new();
    for (i, r) in results.into_iter().enumerate() {
        match r {
            Ok(m) => rows.push(m),
            Err(e) => return super::failed(format!("run with seed {}: {e}", i + 1)),
        }
    }
    if let (Some(path), Some(file)) = (&args.csv, csv) {
        if let Err(e) = write_csv(file, &rows) {
            return super::bad_input(format!("cannot write `{}`: {e}", path.display()));
        }
    }
    let stats = summarise(&rows);
    if args.json {
        let metrics: serde_json::Map<String, serde_json::Value> = stats
            .iter()
            .map(|(k, s)| {
                (
                    k.clone(),
                    serde_json::json!({"mean": s.0, "std": s.1, "ci95": s.2}),
                )
            })
            .collect();
        let j = serde_json::json!({"scenario": sc.name, "runs": args.runs, "metrics": metrics});
        let _ = writeln!(std::io::stdout(), "{j}");
    } else {
        print_table(&sc, args.runs, &stats);
    }
    ExitCode::from(super::EXIT_OK)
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

/// Each metric's mean, sample standard deviation and the half-width of its 95% interval.
fn summarise(rows: &[Vec<(String, f64)>]) -> Vec<(String, (f64, f64, f64))> {
    let Some(first) = rows.first() else {
        return Vec::new();
    };
    let n = rows.len() as f64;
    first
        .iter()
        .enumerate()
        .map(|(j, (name, _))| {
            let xs: Vec<f64> = rows.iter().filter_map(|r| r.get(j).map(|x| x.1)).collect();
            let mean = xs.iter().sum::<f64>() / n;
            let var = if xs.len() > 1 {
                xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)
            } else {
                0.0
            };
            let std = var.sqrt();
            (name.clone(), (mean, std, 1.96 * std / n.sqrt()))
        })
        .collect()
}

fn print_table(sc: &Scenario, runs: u64, stats: &[(String, (f64, f64, f64))]) {
    let mut o = std::io::stdout().lock();
    let _ = writeln!(
        o,
        "{} scenario `{}`, {runs} runs (seeds 1..{runs})",
        sc.kind(),
        sc.name
    );
    let _ = writeln!(
        o,
        "{:<16} {:>12} {:>12} {:>12}",
        "metric", "mean", "std", "ci95 (+-)"
    );
    for (k, (m, s, c)) in stats {
        let _ = writeln!(o, "{k:<16} {m:>12.4} {s:>12.4} {c:>12.4}");
    }
}

fn write_csv(mut file: std::fs::File, rows: &[Vec<(String, f64)>]) -> std::io::Result<()> {
    let mut text = String::from("seed");
    for (k, _) in rows.first().map_or(&[][..], |r| r.as_slice()) {
        text.push(',');
        text.push_str(k);
    }
    text.push('\n');
    for (i, r) in rows.iter().enumerate() {
        text.push_str(&(i + 1).to_string());
        for (_, v) in r {
            text.push_str(&format!(",{v}"));
        }
        text.push('\n');
    }
    file.write_all(text.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_of_known_numbers() {
        let rows: Vec<Vec<(String, f64)>> = [1.0, 2.0, 3.0, 4.0]
            .iter()
            .map(|x| vec![("m".to_string(), *x)])
            .collect();
        let s = summarise(&rows);
        assert_eq!(s[0].0, "m");
        let (mean, std, ci) = s[0].1;
        assert!((mean - 2.5).abs() < 1e-12);
        assert!((std - (5.0f64 / 3.0).sqrt()).abs() < 1e-12);
        assert!((ci - 1.96 * std / 2.0).abs() < 1e-12);
    }
}
