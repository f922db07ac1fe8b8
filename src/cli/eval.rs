//! `readylog eval SCENARIO.toml --runs N` (or `--seeds A..B`): the scenario over seeds 1..N
//! (A..B) in parallel, then each metric's mean, standard deviation and 95% interval (Student's
//! t). Each run depends only on its seed, so the table does not depend on the number of jobs.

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
    if super::kind::of(&args.scenario) == super::kind::Kind::Program {
        return super::bad_input(format!(
            "`{}` is a program; eval runs a scenario (.toml) over many seeds (run a program \
             with `readylog run {}`)",
            args.scenario.display(),
            args.scenario.display()
        ));
    }
    let sc = match Scenario::load(&args.scenario) {
        Ok(s) => s,
        Err(e) => return super::run_world::scenario_failed(&e),
    };
    let seeds = match seed_range(args) {
        Ok(s) => s,
        Err(m) => return super::bad_input(m),
    };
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
    let runs = seeds.end() - seeds.start() + 1;
    let bar = progress(runs);
    let results: Vec<RunMetrics> = pool.install(|| {
        seeds
            .clone()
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
    for (seed, r) in seeds.clone().zip(results) {
        match r {
            Ok(m) => rows.push(m),
            Err(e) => return super::failed(format!("run with seed {seed}: {e}")),
        }
    }
    if let (Some(path), Some(file)) = (&args.csv, csv) {
        if let Err(e) = write_csv(file, *seeds.start(), &rows) {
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
        let j = serde_json::json!({
            "scenario": sc.name,
            "runs": runs,
            "seeds": [seeds.start(), seeds.end()],
            "metrics": metrics,
        });
        let _ = writeln!(std::io::stdout(), "{j}");
    } else {
        print_table(&sc, &seeds, &stats);
    }
    ExitCode::from(super::EXIT_OK)
}

/// The most runs one `eval` makes.
const MAX_RUNS: u64 = 1_000_000;

/// The seeds `--runs N` (1..N) or `--seeds A..B` name; an error for an empty, reversed or
/// malformed range.
fn seed_range(args: &EvalArgs) -> Result<std::ops::RangeInclusive<u64>, String> {
    let r = match (&args.seeds, args.runs) {
        (Some(text), _) => parse_seeds(text)?,
        (None, Some(0)) => return Err("--runs must be at least 1".into()),
        (None, n) => 1..=n.unwrap_or(10),
    };
    if r.end() - r.start() >= MAX_RUNS {
        return Err(format!("at most {MAX_RUNS} runs at once (split the seeds)"));
    }
    Ok(r)
}

/// `A..B`, both ends included, A <= B.
fn parse_seeds(text: &str) -> Result<std::ops::RangeInclusive<u64>, String> {
    let bad = || {
        format!("--seeds `{text}` is not a range of seeds: write A..B with 0 <= A <= B (`51..100`)")
    };
    let (a, b) = text.split_once("..").ok_or_else(bad)?;
    let (a, b): (u64, u64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if a > b {
        return Err(bad());
    }
    Ok(a..=b)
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
            (name.clone(), (mean, std, t95(xs.len()) * std / n.sqrt()))
        })
        .collect()
}

/// The two-sided 95% quantile of Student's t with n - 1 degrees of freedom (0 for one run,
/// whose interval is not defined and whose deviation is 0): the table below to 30 degrees,
/// then the Cornish-Fisher expansion around the normal quantile (error below 1e-4).
fn t95(n: usize) -> f64 {
    const T: [f64; 30] = [
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160,
        2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056,
        2.052, 2.048, 2.045, 2.042,
    ];
    let df = n.saturating_sub(1);
    if df == 0 {
        return 0.0;
    }
    if let Some(t) = T.get(df - 1) {
        return *t;
    }
    let (z, d) = (1.959_963_984_540_054_f64, df as f64);
    z + (z.powi(3) + z) / (4.0 * d)
        + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * d * d)
}

fn print_table(
    sc: &Scenario,
    seeds: &std::ops::RangeInclusive<u64>,
    stats: &[(String, (f64, f64, f64))],
) {
    let mut o = std::io::stdout().lock();
    let runs = seeds.end() - seeds.start() + 1;
    let _ = writeln!(
        o,
        "{} scenario `{}`, {runs} runs (seeds {}..{})",
        sc.kind(),
        sc.name,
        seeds.start(),
        seeds.end()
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

fn write_csv(
    mut file: std::fs::File,
    first: u64,
    rows: &[Vec<(String, f64)>],
) -> std::io::Result<()> {
    let mut text = String::from("seed");
    for (k, _) in rows.first().map_or(&[][..], |r| r.as_slice()) {
        text.push(',');
        text.push_str(k);
    }
    text.push('\n');
    for (seed, r) in (first..).zip(rows) {
        text.push_str(&seed.to_string());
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
        // Student's t with 3 degrees of freedom, not the normal 1.96.
        assert!((ci - 3.182 * std / 2.0).abs() < 1e-12);
    }

    #[test]
    fn t_quantiles_match_the_table_and_tend_to_the_normal() {
        assert_eq!(t95(1), 0.0);
        assert_eq!(t95(2), 12.706);
        assert_eq!(t95(31), 2.042);
        // Published values: df 40 2.0211, 60 2.0003, 120 1.9799.
        for (n, t) in [(41, 2.0211), (61, 2.0003), (121, 1.9799)] {
            assert!((t95(n) - t).abs() < 2e-4, "df {}: {}", n - 1, t95(n));
        }
        assert!((t95(1_000_001) - 1.959_964).abs() < 1e-5);
    }

    #[test]
    fn seed_ranges_include_both_ends_and_refuse_nonsense() {
        assert_eq!(parse_seeds("51..100"), Ok(51..=100));
        assert_eq!(parse_seeds("7..7"), Ok(7..=7));
        for bad in [
            "",
            "5",
            "9..3",
            "a..b",
            "-1..4",
            "1...4",
            "1..18446744073709551616",
        ] {
            assert!(parse_seeds(bad).is_err(), "{bad}");
        }
    }
}
