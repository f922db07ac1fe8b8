//! `readylog solve`: plan a procedure offline with decision-theoretic `solve` semantics.

use clap::Args;
use readylog_runtime::dt::{Policies, PolicyDag, SolveConfig, Solver};
use readylog_runtime::trans::Semantics;
use readylog_runtime::{act, value::real};
use serde_json::json;
use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `readylog solve`.
#[derive(Args, Debug)]
pub struct SolveArgs {
    /// The `.rlg` program.
    pub file: PathBuf,
    /// The procedure to plan, as the body of a `solve` (without parameters).
    #[arg(long)]
    pub proc: String,
    /// The horizon: how many agent actions to plan over.
    #[arg(long)]
    pub horizon: u32,
    /// Print one JSON object: value, success_prob, policy, nodes, cache_hits, time_ms.
    #[arg(long)]
    pub json: bool,
    /// Turn off the transposition table (to measure what it saves).
    #[arg(long)]
    pub no_memo: bool,
    /// The most configurations to expand.
    #[arg(long, default_value_t = 50_000_000)]
    pub budget: u64,
    /// Show the wall-clock planning time in the statistics (`--json` always has `time_ms`).
    #[arg(long)]
    pub timings: bool,
    /// The limits that protect the machine.
    #[command(flatten)]
    pub limits: super::limits::LimitArgs,
}

/// Milliseconds of wall-clock time since the first call: the clock `--timings` gives the
/// runtime, which never reads the time itself.
pub(crate) fn wall_ms() -> f64 {
    static START: std::sync::OnceLock<std::time::Instant> = std::sync::OnceLock::new();
    START
        .get_or_init(std::time::Instant::now)
        .elapsed()
        .as_secs_f64()
        * 1000.0
}

/// Runs `readylog solve`.
pub fn run(args: &SolveArgs) -> ExitCode {
    let (sources, _env, mut prog, proc) =
        match super::run::load_proc(&args.file, &args.proc, "solve") {
            Ok(loaded) => loaded,
            Err(code) => return code,
        };
    args.limits.apply(&mut prog);
    if args.horizon == 0 {
        return super::bad_input("--horizon must be a positive integer");
    }
    let state = match act::initial_state(&prog) {
        Ok(s) => s,
        Err(e) => return super::run::report_failure(&e, &sources, &[]),
    };
    let mut sem = Semantics::new(&prog);
    let node = sem.call_node(proc, Vec::new());
    let (reward, leaves) = match &prog.reward {
        Some((leaves, r)) => (Some(r.clone()), *leaves),
        None => (None, false),
    };
    let cfg = SolveConfig {
        horizon: args.horizon,
        reward,
        leaves,
        discount: 1.0,
        budget: args.budget,
        memo: !args.no_memo,
    };
    let mut policies = Policies::default();
    let started = std::time::Instant::now();
    let sol = Solver::new(&mut sem, &mut policies, cfg).solve(node, &state);
    let time_ms = started.elapsed().as_secs_f64() * 1000.0;
    let sol = match sol {
        Ok(s) => s,
        Err(e) => return super::run::report_failure(&e, &sources, &e.backtrace),
    };
    let dag = PolicyDag::new(&policies, sol.policy);
    if args.json {
        let obj = json!({
            "value": sol.value,
            "success_prob": sol.success,
            "policy": super::policy::json(&prog, &dag),
            "nodes": sol.stats.nodes,
            "cache_hits": sol.stats.cache_hits,
            "time_ms": time_ms,
            "policy_size": dag.len(),
            "policy_tree_size": dag.tree_size(),
            "peak_table": sol.stats.peak_table,
            "rewards": sol.stats.rewards,
        });
        println!("{obj}");
        return ExitCode::from(super::EXIT_OK);
    }
    println!("value:        {}", real(sol.value));
    println!("success prob: {}", real(sol.success));
    println!("policy:");
    for l in super::policy::lines(&prog, &dag, 1, 2_000) {
        println!("{l}");
    }
    let time = if args.timings {
        format!(", {time_ms:.3} ms")
    } else {
        String::new()
    };
    println!(
        "stats:        {} nodes, {} cache hits, {} reward evaluations, peak table {}, policy of {} distinct nodes ({} as a tree){time}",
        sol.stats.nodes,
        sol.stats.cache_hits,
        sol.stats.rewards,
        sol.stats.peak_table,
        dag.len(),
        dag.tree_size()
    );
    ExitCode::from(super::EXIT_OK)
}
