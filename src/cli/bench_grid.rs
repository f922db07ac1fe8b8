//! `readylog bench grid`: runs a Moving AI scenario's queries with one grid planner, times
//! each, re-walks every path independently and compares its length with the file's optimum.
//!
//! Exact planners (astar, dijkstra, jps, dstar, pathfinding) must match the optimum to a
//! relative 1e-4 and walk legal 8-connected moves. Any-angle and approximate planners
//! (theta, fmm, aco) must keep every segment in line of sight; a mismatch is only a path
//! longer than the optimum, and the mean length ratio and success rate are reported too.
//! Exit code 1 when a path is illegal, or when an exact planner or theta mismatches or
//! fails a query; fmm and aco are approximate, so their mismatches are reported only.
//! Exit code 2 for `--last 0` or a scenario without queries.
//! With several planners (`--algo astar,jps,pathfinding`) each query is run by each in
//! turn, each planner's figures are printed (JSON: one object a line, with an `algo` key)
//! and the text adds each one's speedup over the first.

use clap::Args;
use readylog_planner::PlanError;
use readylog_planner::grid::{
    self, Algo, Grid, GridPath, PlanOptions, Query, SearchSpace, baseline,
};
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

/// Arguments of `readylog bench grid`.
#[derive(Args, Debug)]
pub struct BenchGridArgs {
    /// The Moving AI map (`.map`).
    #[arg(long)]
    map: PathBuf,
    /// The scenario (`.map.scen`) whose queries to run.
    #[arg(long)]
    scen: PathBuf,
    /// The planner: astar, dijkstra, jps, theta, dstar, fmm, aco, or pathfinding (the
    /// `pathfinding` crate's A* under the same move rules, as a baseline). Several,
    /// separated by commas, run side by side: each query by each planner in turn.
    #[arg(long)]
    algo: String,
    /// Run only the last N queries of the scenario (default: all).
    #[arg(long, value_name = "N")]
    last: Option<usize>,
    /// Seed for aco.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Planner {
    Ours(Algo),
    Pathfinding,
}

/// What the benchmark measured.
#[derive(Default)]
struct Tally {
    queries: usize,
    mismatches: usize,
    illegal: usize,
    failed: usize,
    micros: Vec<f64>,
    expansions: u64,
    ratios: Vec<f64>,
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let rank = ((p * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted[rank - 1]
}

fn median(sorted: &[f64]) -> f64 {
    match sorted.len() {
        0 => 0.0,
        n if n % 2 == 1 => sorted[n / 2],
        n => (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0,
    }
}

fn run_one(
    planner: Planner,
    g: &Grid,
    space: &mut SearchSpace,
    q: &Query,
    seed: u64,
) -> Result<GridPath, PlanError> {
    match planner {
        Planner::Pathfinding => baseline::pathfinding_astar(g, q.start, q.goal),
        Planner::Ours(algo) => {
            let options = PlanOptions { budget: None, seed };
            grid::plan(algo, g, space, q.start, q.goal, options, false).map(|p| p.path)
        }
    }
}

fn check(planner: Planner, g: &Grid, q: &Query, path: &GridPath, t: &mut Tally) {
    let any_angle = matches!(planner, Planner::Ours(a) if a.is_any_angle());
    let legal = if any_angle {
        grid::check_any_angle_path(g, &path.cells, q.start, q.goal)
    } else {
        grid::check_grid_path(g, &path.cells, q.start, q.goal)
    };
    if legal.is_err() {
        t.illegal += 1;
    }
    // The length is recomputed from the cells here, not taken from the planner.
    let len = grid::path_length(&path.cells);
    let tol = 1e-4 * q.optimal + 1e-9;
    let mismatch = if any_angle {
        len > q.optimal + tol
    } else {
        (len - q.optimal).abs() > tol
    };
    if mismatch {
        t.mismatches += 1;
    }
    if q.optimal > 0.0 {
        t.ratios.push(len / q.optimal);
    } else {
        t.ratios.push(1.0);
    }
}

fn parse_planner(name: &str) -> Option<Planner> {
    match name {
        "pathfinding" => Some(Planner::Pathfinding),
        name => Algo::from_name(name).map(Planner::Ours),
    }
}

fn name_of(planner: Planner) -> &'static str {
    match planner {
        Planner::Pathfinding => "pathfinding",
        Planner::Ours(a) => a.name(),
    }
}

/// Runs `readylog bench grid`.
pub fn run(args: &BenchGridArgs) -> ExitCode {
    if args.last == Some(0) {
        return super::bad_input("--last must be at least 1 (it counts the queries to run)");
    }
    let mut planners = Vec::new();
    for name in args.algo.split(',').map(str::trim) {
        match parse_planner(name) {
            Some(p) if !planners.contains(&p) => planners.push(p),
            Some(_) => return super::bad_input(format!("`--algo`: `{name}` is listed twice")),
            None => {
                return super::bad_input(format!(
                    "unknown grid planner `{name}`; choose one of astar, dijkstra, jps, theta, \
                     dstar, fmm, aco, pathfinding (or several, separated by commas)"
                ));
            }
        }
    }
    let g = match grid::load_map(&args.map) {
        Ok(g) => g,
        Err(e) => return super::bad_input(e),
    };
    let mut queries = match grid::load_scen(&args.scen) {
        Ok(q) => q,
        Err(e) => return super::bad_input(e),
    };
    if let Some(q) = queries
        .iter()
        .find(|q| (q.width, q.height) != (g.width(), g.height()))
    {
        return super::bad_input(format!(
            "{}: the scenario is for a {} x {} map, {} is {} x {}",
            args.scen.display(),
            q.width,
            q.height,
            args.map.display(),
            g.width(),
            g.height()
        ));
    }
    if queries.is_empty() {
        return super::bad_input(format!(
            "{}: the scenario has no queries",
            args.scen.display()
        ));
    }
    if let Some(n) = args.last {
        let skip = queries.len().saturating_sub(n);
        queries.drain(..skip);
    }
    let mut spaces: Vec<SearchSpace> = planners.iter().map(|_| SearchSpace::new()).collect();
    let mut tallies: Vec<Tally> = planners.iter().map(|_| Tally::default()).collect();
    // Side by side: every query is run by each planner in turn, so load on the machine
    // affects them alike.
    for q in &queries {
        for (i, &planner) in planners.iter().enumerate() {
            let t = &mut tallies[i];
            let clock = Instant::now();
            let result = run_one(planner, &g, &mut spaces[i], q, args.seed);
            t.micros.push(clock.elapsed().as_secs_f64() * 1e6);
            t.queries += 1;
            match result {
                Ok(path) => {
                    t.expansions += path.expansions;
                    check(planner, &g, q, &path, t);
                }
                Err(e) if e.is_bad_input() => {
                    return super::bad_input(format!("{}: query {q:?}: {e}", args.scen.display()));
                }
                Err(_) => t.failed += 1,
            }
        }
    }
    let several = planners.len() > 1;
    let mut code = ExitCode::SUCCESS;
    let mut first_median = None;
    for (planner, t) in planners.into_iter().zip(&mut tallies) {
        let (ok, median_us) = report(args.json, several.then_some(planner), planner, t);
        if several && !args.json {
            let base = *first_median.get_or_insert(median_us);
            println!(
                "speedup:         {:.2} x (median of {} / median of {})",
                base / median_us.max(1e-9),
                args.algo.split(',').next().unwrap_or("").trim(),
                name_of(planner)
            );
            println!();
        }
        if !ok {
            code = ExitCode::from(super::EXIT_FAILED);
        }
    }
    code
}

/// Prints one planner's figures (with its name when several run side by side); returns
/// whether its answers passed and its median time per query.
fn report(json: bool, named: Option<Planner>, planner: Planner, t: &mut Tally) -> (bool, f64) {
    let approximate = matches!(planner, Planner::Ours(Algo::Fmm | Algo::Aco));
    let any_angle = matches!(planner, Planner::Ours(a) if a.is_any_angle());
    if !any_angle {
        // An exact planner that finds no path where the file has one is a mismatch.
        t.mismatches += t.failed;
    }
    t.micros.sort_by(f64::total_cmp);
    let n = t.queries.max(1) as f64;
    let mean_us = t.micros.iter().sum::<f64>() / n;
    let (median_us, p95_us) = (median(&t.micros), percentile(&t.micros, 0.95));
    let solved = t.queries - t.failed;
    let expansions_mean = t.expansions as f64 / (solved.max(1) as f64);
    let success_rate = solved as f64 / n;
    // None when no query was solved.
    let ratio =
        (!t.ratios.is_empty()).then(|| t.ratios.iter().sum::<f64>() / t.ratios.len() as f64);
    if json {
        let mut v = serde_json::json!({
            "queries": t.queries,
            "mismatches": t.mismatches,
            "illegal": t.illegal,
            "mean_us": mean_us,
            "median_us": median_us,
            "p95_us": p95_us,
            "expansions_mean": expansions_mean,
        });
        if any_angle {
            v["length_ratio_mean"] = serde_json::json!(ratio);
            v["success_rate"] = serde_json::json!(success_rate);
        }
        if let Some(p) = named {
            v["algo"] = serde_json::json!(name_of(p));
        }
        println!("{v}");
    } else {
        if let Some(p) = named {
            println!("== {}", name_of(p));
        }
        println!("queries:         {}", t.queries);
        println!("mismatches:      {}", t.mismatches);
        println!("illegal:         {}", t.illegal);
        println!("mean_us:         {mean_us:.2}");
        println!("median_us:       {median_us:.2}");
        println!("p95_us:          {p95_us:.2}");
        println!("expansions_mean: {expansions_mean:.1}");
        if any_angle {
            match ratio {
                Some(r) => {
                    println!("length_ratio:    {r:.5} (mean length / optimum, solved queries)")
                }
                None => println!("length_ratio:    none (no query solved)"),
            }
            println!("success_rate:    {success_rate:.4}");
        }
    }
    let bad = t.illegal > 0 || (!approximate && (t.mismatches > 0 || t.failed > 0));
    (!bad, median_us)
}
