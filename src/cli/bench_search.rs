//! `readylog bench search`: Reiter's elevator with IndiGolog's smart controller in 20 floors
//! (`programs/classic/elevator20.rlg`), serving the first k of its lit floors, planned by
//! `search` as `readylog run` plans it. Each case is checked (the plan serves every floor and
//! parks at floor 1) and timed in CPU time; the figures are nodes, nodes per second, the
//! visited table's bytes per configuration, the plan's actions and the CPU seconds (median).

use clap::Args;
use readylog_lang::check::{check, load};
use readylog_runtime::ir::{Program, Stmt};
use readylog_runtime::plan::{Plan, SearchConfig};
use readylog_runtime::trans::{Semantics, Step};
use readylog_runtime::{State, Value, act, compile};
use std::process::ExitCode;

/// The benchmark program, with all ten floors lit.
const ELEVATOR20: &str = include_str!("../../programs/classic/elevator20.rlg");

/// Arguments of `readylog bench search`.
#[derive(Args, Debug)]
pub struct BenchSearchArgs {
    /// How many of the ten lit floors to serve, one case each (the first k lights of
    /// `elevator20.rlg`, in the order written).
    #[arg(long, value_delimiter = ',', default_value = "3,4,5,6,7,9,10")]
    lit: Vec<usize>,
    /// Timed runs per case; the median is reported.
    #[arg(long, default_value_t = 3)]
    runs: usize,
    /// Search for the fewest actions (`shortest: true`) instead of depth-first.
    #[arg(long)]
    shortest: bool,
    /// Print one JSON object a case instead of text.
    #[arg(long)]
    json: bool,
}

/// The elevator with only the first `k` of its `init light(...)` lines.
fn program_text(k: usize) -> String {
    let mut seen = 0;
    ELEVATOR20
        .lines()
        .filter(|l| {
            if !l.starts_with("init light(") {
                return true;
            }
            seen += 1;
            seen <= k
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn compile_text(text: &str) -> Result<Program, String> {
    let (loaded, diags) = load("elevator20.rlg", text.to_string(), &mut |_| {
        Err("no imports".into())
    });
    let (env, more) = check(&loaded);
    if !diags.is_empty() || !more.is_empty() {
        return Err(format!(
            "the benchmark program does not check: {diags:?} {more:?}"
        ));
    }
    Ok(compile(&loaded, &env))
}

/// CPU time of this thread in seconds (Linux's schedstat), or `None` elsewhere.
fn cpu_seconds() -> Option<f64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = text.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// One case's figures.
struct Case {
    lit: usize,
    plan: Plan,
    cpu: f64,
}

/// Plans `main`'s `search` body once from the initial state; the plan and its CPU seconds.
fn plan_once(prog: &Program, shortest: bool) -> Result<(Plan, f64), String> {
    let main = prog.proc_named("main").ok_or("no `main`")?;
    let head = prog.lists[prog.procs[main as usize].body as usize][0];
    let Stmt::Search(_, body) = &prog.stmts[head as usize].0 else {
        return Err("`main` does not start with a `search`".into());
    };
    let s0 = act::initial_state(prog).map_err(|e| e.message)?;
    let mut sem = Semantics::new(prog);
    let node = sem.list(*body, 0, 0);
    let cfg = SearchConfig {
        shortest,
        ..SearchConfig::default()
    };
    let t0 = cpu_seconds().unwrap_or(0.0);
    let plan = sem.search(node, &s0, cfg).map_err(|e| e.message)?;
    let mut cpu = cpu_seconds().unwrap_or(0.0) - t0;
    // The thread's CPU clock moves in scheduler ticks: a search shorter than a few ticks is
    // repeated (each time from a fresh `Semantics`) and its mean taken.
    let mut reps = 1u32;
    while cpu < MIN_TIMED && reps < 1000 {
        let mut sem = Semantics::new(prog);
        let node = sem.list(*body, 0, 0);
        let t = cpu_seconds().unwrap_or(0.0);
        sem.search(node, &s0, cfg).map_err(|e| e.message)?;
        cpu += cpu_seconds().unwrap_or(0.0) - t;
        reps += 1;
    }
    Ok((plan.ok_or("no plan")?, cpu / f64::from(reps)))
}

/// A case is timed over at least this many CPU seconds.
const MIN_TIMED: f64 = 0.05;

/// Whether the plan's last state has every light off and the elevator at floor 1.
fn served(prog: &Program, plan: &Plan) -> bool {
    let last = plan.steps.last().map_or(&plan.start, |s| &s.after);
    let fluent = |name: &str| match prog.names.get(name) {
        Some(readylog_runtime::ir::Named::Fluent(f)) => Some(*f),
        _ => None,
    };
    let (Some(floor), Some(light)) = (fluent("floor"), fluent("light")) else {
        return false;
    };
    let value = |s: &State, f, args: &[Value]| s.get(prog, f, args).cloned();
    let dark = (1..=20).all(|n| value(last, light, &[Value::Int(n)]) != Some(Value::Bool(true)));
    dark && value(last, floor, &[]) == Some(Value::Int(1))
}

fn run_case(lit: usize, args: &BenchSearchArgs) -> Result<Case, String> {
    let prog = compile_text(&program_text(lit))?;
    let mut runs = Vec::new();
    for _ in 0..args.runs.max(1) {
        runs.push(plan_once(&prog, args.shortest)?);
    }
    if !served(&prog, &runs[0].0) {
        return Err(format!("{lit} lit: the plan does not serve every floor"));
    }
    runs.sort_by(|a, b| a.1.total_cmp(&b.1));
    let (plan, cpu) = runs.swap_remove(runs.len() / 2);
    Ok(Case { lit, plan, cpu })
}

fn print(c: &Case, json: bool) {
    let nodes = c.plan.stats.nodes;
    let actions = c
        .plan
        .steps
        .iter()
        .filter(|s| matches!(s.step, Step::Action(..)))
        .count();
    let per_s = nodes as f64 / c.cpu.max(1e-9);
    let bytes = c.plan.stats.table_bytes as f64 / nodes.max(1) as f64;
    if json {
        println!(
            "{}",
            serde_json::json!({"lit": c.lit, "nodes": nodes, "actions": actions,
                "cpu_s": c.cpu, "nodes_per_s": per_s, "table_bytes_per_node": bytes})
        );
    } else {
        println!(
            "{:>3} lit  {nodes:>9} nodes  {actions:>3} actions  {:>8.3} s CPU  {:>6.2} M nodes/s  {bytes:>5.1} table bytes/node",
            c.lit,
            c.cpu,
            per_s / 1e6
        );
    }
}

/// Runs `readylog bench search`.
pub fn run(args: &BenchSearchArgs) -> ExitCode {
    for &k in &args.lit {
        if !(1..=10).contains(&k) {
            return super::bad_input(format!("--lit {k}: the building has 1 to 10 lit floors"));
        }
    }
    for &k in &args.lit {
        match run_case(k, args) {
            Ok(c) => print(&c, args.json),
            Err(e) => return super::failed(e),
        }
    }
    ExitCode::SUCCESS
}
