//! `readylog bench continuous WORLD.toml --algo A --runs N`: runs a continuous planner on
//! seeds `seed..seed+N`, checks every path, and reports median and p10/p90 time to a first
//! solution, path length before and after shortcut smoothing, and validity checks. For
//! `rrtstar` without `--budget`, each run is anytime with a 1 s deadline, reporting the
//! length over the visibility graph's optimum at 10 ms, 100 ms and 1 s.

use clap::Args;
use readylog_planner::continuous::smoothing::shortcut;
use readylog_planner::continuous::{
    Algorithm, Checker, KinoParams, MotionCheck, SamplingParams, Solution, VisGraphParams, World2d,
    load_world, plan_rrt_star_observed, plan_visgraph,
};
use readylog_planner::math::length_polyline2;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::{Duration, Instant};

/// Arguments of `readylog bench continuous`.
#[derive(Args, Debug)]
pub struct BenchContinuousArgs {
    /// The world file (`.toml`).
    pub world: PathBuf,
    /// The planner: prm, lazyprm, rrt, rrtconnect, rrtstar, visgraph, apf, harmonic, kinorrt.
    #[arg(long)]
    pub algo: String,
    /// Number of runs (seeds `seed` to `seed + runs - 1`).
    #[arg(long, default_value_t = 100)]
    pub runs: u64,
    /// The first seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Iteration budget per run (default: the planner's own; rrtstar: anytime to 1 s).
    #[arg(long)]
    pub budget: Option<u64>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
}

/// The deadlines at which an anytime RRT* run's best length is recorded.
const DEADLINES: [Duration; 3] = [
    Duration::from_millis(10),
    Duration::from_millis(100),
    Duration::from_millis(1000),
];

#[derive(Default)]
struct Figures {
    first_ms: Vec<f64>,
    length: Vec<f64>,
    smoothed: Vec<f64>,
    smooth_ms: Vec<f64>,
    states: Vec<f64>,
    motions: Vec<f64>,
    anytime: [Vec<f64>; 3],
    successes: u64,
    invalid: u64,
}

fn percentile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    s[((s.len() - 1) as f64 * q).round() as usize]
}

/// Runs `readylog bench continuous`: exit code 1 when no run found a path or a path failed
/// its re-check, 2 for bad input (`--runs 0`, seeds past 2^64).
pub fn run(args: &BenchContinuousArgs) -> ExitCode {
    if args.runs == 0 {
        return super::bad_input("--runs must be at least 1");
    }
    let Some(end) = args.seed.checked_add(args.runs) else {
        return super::bad_input("--seed + --runs must stay below 2^64");
    };
    let world = match load_world(&args.world) {
        Ok(w) => w,
        Err(e) => return super::bad_input(e),
    };
    let Some(algo) = Algorithm::from_name(&args.algo) else {
        return super::bad_input(format!("unknown continuous algorithm `{}`", args.algo));
    };
    if let Err(e) = world.workspace.check_endpoints(&world.start, &world.goal) {
        return super::bad_input(format!("{}: {e}", args.world.display()));
    }
    let anytime = algo == Algorithm::RrtStar && args.budget.is_none();
    let optimum = if anytime { optimum(&world) } else { f64::NAN };
    let mut f = Figures::default();
    for seed in args.seed..end {
        let t0 = Instant::now();
        let (result, first) = if anytime {
            run_anytime(&world, seed, optimum, &mut f.anytime)
        } else {
            let r = algo.plan(&world, seed, args.budget);
            (r, t0.elapsed())
        };
        let Ok(sol) = result else { continue };
        f.successes += 1;
        if !valid(&world, algo, &sol) {
            f.invalid += 1;
        }
        f.first_ms.push(first.as_secs_f64() * 1e3);
        f.length.push(sol.length());
        f.states.push(sol.stats.checks.points as f64);
        f.motions.push(sol.stats.checks.motions as f64);
        let t1 = Instant::now();
        let cut = shortcut(&world.workspace, &sol.path, seed);
        f.smooth_ms.push(t1.elapsed().as_secs_f64() * 1e3);
        f.smoothed.push(length_polyline2(&cut.path));
    }
    report(args, algo, &f, optimum, (world.goal - world.start).norm());
    if f.successes == 0 {
        return super::failed(format!(
            "{}: none of the {} runs found a path",
            algo.name(),
            args.runs
        ));
    }
    if f.invalid > 0 {
        return super::failed(format!(
            "{} of {} paths failed the validity re-check",
            f.invalid, f.successes
        ));
    }
    ExitCode::SUCCESS
}

fn optimum(w: &World2d) -> f64 {
    let mut exact = w.workspace.clone();
    exact.motion = MotionCheck::Exact;
    plan_visgraph(&exact, w.start, w.goal, &VisGraphParams::default())
        .map_or(f64::NAN, |s| s.length())
}

/// The path starts at the start, ends at the goal (within the kinodynamic planner's goal
/// tolerance for `kinorrt`) and passes the world's own motion checks.
fn valid(w: &World2d, algo: Algorithm, sol: &Solution) -> bool {
    let ck = Checker::new(&w.workspace);
    let tolerance = if algo == Algorithm::KinoRrt {
        KinoParams::default().goal_tolerance
    } else {
        0.0
    };
    let ends = sol
        .path
        .last()
        .is_some_and(|p| (p - w.goal).norm() <= tolerance);
    sol.path.first() == Some(&w.start) && ends && ck.path_valid(&sol.path)
}

fn run_anytime(
    w: &World2d,
    seed: u64,
    optimum: f64,
    at: &mut [Vec<f64>; 3],
) -> (Result<Solution, readylog_planner::PlanError>, Duration) {
    let t0 = Instant::now();
    let mut first = None;
    let mut next = 0usize;
    let params = SamplingParams::new(seed, u64::MAX);
    let r = plan_rrt_star_observed(&w.workspace, w.start, w.goal, &params, &mut |p| {
        let now = t0.elapsed();
        if first.is_none() && p.best.is_some() {
            first = Some(now);
        }
        while next < DEADLINES.len() && now >= DEADLINES[next] {
            at[next].push(p.best.map_or(f64::INFINITY, |b| b / optimum));
            next += 1;
        }
        next < DEADLINES.len()
    });
    (r, first.unwrap_or(t0.elapsed()))
}

fn report(args: &BenchContinuousArgs, algo: Algorithm, f: &Figures, optimum: f64, straight: f64) {
    let m = |v: &[f64]| percentile(v, 0.5);
    if args.json {
        let mut v = serde_json::json!({
            "world": args.world.display().to_string(),
            "algo": algo.name(),
            "runs": args.runs,
            "successes": f.successes,
            "invalid": f.invalid,
            "first_solution_ms": {"median": m(&f.first_ms), "p10": percentile(&f.first_ms, 0.1), "p90": percentile(&f.first_ms, 0.9)},
            "length_median": m(&f.length),
            "smoothed_length_median": m(&f.smoothed),
            "smoothing_ms": {"median": m(&f.smooth_ms), "p10": percentile(&f.smooth_ms, 0.1), "p90": percentile(&f.smooth_ms, 0.9)},
            "state_checks_median": m(&f.states),
            "motion_checks_median": m(&f.motions),
        });
        if !f.anytime[0].is_empty() {
            v["optimum"] = serde_json::json!(optimum);
            v["length_over_optimum"] = serde_json::json!({
                "10ms": m(&f.anytime[0]), "100ms": m(&f.anytime[1]), "1s": m(&f.anytime[2]),
            });
            v["straight_line"] = serde_json::json!(straight);
        }
        println!("{v}");
        return;
    }
    println!(
        "{} on {}: {} of {} runs solved",
        algo.name(),
        args.world.display(),
        f.successes,
        args.runs
    );
    if f.successes == 0 {
        return;
    }
    println!(
        "  time to first solution: median {:.4} ms, p10 {:.4} ms, p90 {:.4} ms",
        m(&f.first_ms),
        percentile(&f.first_ms, 0.1),
        percentile(&f.first_ms, 0.9)
    );
    println!(
        "  path length: median {:.3} before smoothing, {:.3} after",
        m(&f.length),
        m(&f.smoothed)
    );
    println!(
        "  shortcut smoothing: median {:.4} ms, p10 {:.4} ms, p90 {:.4} ms",
        m(&f.smooth_ms),
        percentile(&f.smooth_ms, 0.1),
        percentile(&f.smooth_ms, 0.9)
    );
    println!(
        "  validity checks: median {:.0} states, {:.0} motions",
        m(&f.states),
        m(&f.motions)
    );
    if !f.anytime[0].is_empty() {
        println!(
            "  length / optimum ({optimum:.3}): {:.4} at 10 ms, {:.4} at 100 ms, {:.4} at 1 s (medians)",
            m(&f.anytime[0]),
            m(&f.anytime[1]),
            m(&f.anytime[2])
        );
        let k = optimum / straight;
        println!(
            "  length / straight line ({straight:.3}): {:.4} at 10 ms, {:.4} at 100 ms, {:.4} at 1 s",
            m(&f.anytime[0]) * k,
            m(&f.anytime[1]) * k,
            m(&f.anytime[2]) * k
        );
    }
    if f.invalid > 0 {
        println!("  {} paths FAILED the validity re-check", f.invalid);
    }
}
