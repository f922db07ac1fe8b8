//! `readylog solve`: plan a procedure offline with decision-theoretic `solve` semantics.

use clap::Args;
use readylog_runtime::dt::{Policies, PolicyId, PolicyNode, SolveConfig, Solver, policy_size};
use readylog_runtime::event::call_text;
use readylog_runtime::ir::Program;
use readylog_runtime::trans::Semantics;
use readylog_runtime::{act, value::real};
use serde_json::{Value as Json, json};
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

const MAX_LINES: usize = 2_000;

/// Runs `readylog solve`.
pub fn run(args: &SolveArgs) -> ExitCode {
    let (sources, _env, prog, proc) = match super::run::load_proc(&args.file, &args.proc, "solve") {
        Ok(loaded) => loaded,
        Err(code) => return code,
    };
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
    let size = policy_size(&policies, sol.policy);
    if args.json {
        let obj = json!({
            "value": sol.value,
            "success_prob": sol.success,
            "policy": policy_json(&prog, &policies, sol.policy),
            "nodes": sol.stats.nodes,
            "cache_hits": sol.stats.cache_hits,
            "time_ms": time_ms,
            "policy_size": size,
            "peak_table": sol.stats.peak_table,
            "rewards": sol.stats.rewards,
        });
        println!("{obj}");
        return ExitCode::from(super::EXIT_OK);
    }
    println!("value:        {}", real(sol.value));
    println!("success prob: {}", real(sol.success));
    println!("policy:");
    let mut lines = Vec::new();
    policy_lines(&prog, &policies, sol.policy, 1, &mut lines);
    for l in lines.iter().take(MAX_LINES) {
        println!("{l}");
    }
    if lines.len() > MAX_LINES {
        println!(
            "  ... ({} more lines; --json prints the whole policy)",
            lines.len() - MAX_LINES
        );
    }
    let time = if args.timings {
        format!(", {time_ms:.3} ms")
    } else {
        String::new()
    };
    println!(
        "stats:        {} nodes, {} cache hits, {} reward evaluations, peak table {}, policy of {size} nodes{time}",
        sol.stats.nodes, sol.stats.cache_hits, sol.stats.rewards, sol.stats.peak_table
    );
    ExitCode::from(super::EXIT_OK)
}

/// The policy as indented lines, as `readylog solve` prints it (also `:solve` in the REPL).
pub(crate) fn policy_lines(
    prog: &Program,
    ps: &Policies,
    p: PolicyId,
    depth: usize,
    out: &mut Vec<String>,
) {
    if out.len() > MAX_LINES {
        return;
    }
    let pad = "  ".repeat(depth);
    match &ps.nodes[p as usize] {
        PolicyNode::Stop => out.push(format!("{pad}stop")),
        PolicyNode::Fail => out.push(format!("{pad}fail")),
        PolicyNode::Marker(n) => {
            out.push(format!("{pad}test"));
            policy_lines(prog, ps, *n, depth, out);
        }
        PolicyNode::Wait { next, .. } => {
            out.push(format!("{pad}wait"));
            policy_lines(prog, ps, *next, depth, out);
        }
        PolicyNode::Chance {
            p: prob,
            heads,
            tails,
        } => {
            out.push(format!("{pad}prob {prob}:"));
            policy_lines(prog, ps, *heads, depth + 1, out);
            out.push(format!("{pad}else:"));
            policy_lines(prog, ps, *tails, depth + 1, out);
        }
        PolicyNode::Act {
            action,
            args,
            branches,
        } => {
            let a = &prog.actions[*action as usize];
            out.push(format!("{pad}{}", call_text(&a.name, args, prog)));
            if branches.len() == 1 && branches[0].outcome.is_none() {
                policy_lines(prog, ps, branches[0].next, depth, out);
                return;
            }
            for b in branches {
                let name = b.outcome.map_or("done", |o| a.outcomes[o].name.as_str());
                out.push(format!("{pad}  {name} ({}):", b.prob));
                policy_lines(prog, ps, b.next, depth + 2, out);
            }
        }
    }
}

fn policy_json(prog: &Program, ps: &Policies, p: PolicyId) -> Json {
    match &ps.nodes[p as usize] {
        PolicyNode::Stop => json!("stop"),
        PolicyNode::Fail => json!("fail"),
        PolicyNode::Marker(n) => json!({"test": policy_json(prog, ps, *n)}),
        PolicyNode::Wait { next, .. } => json!({"wait": policy_json(prog, ps, *next)}),
        PolicyNode::Chance {
            p: prob,
            heads,
            tails,
        } => {
            json!({"prob": prob, "then": policy_json(prog, ps, *heads), "else": policy_json(prog, ps, *tails)})
        }
        PolicyNode::Act {
            action,
            args,
            branches,
        } => {
            let a = &prog.actions[*action as usize];
            let bs: Vec<Json> = branches
                .iter()
                .map(|b| {
                    json!({
                        "outcome": b.outcome.map(|o| a.outcomes[o].name.clone()),
                        "prob": b.prob,
                        "then": policy_json(prog, ps, b.next),
                    })
                })
                .collect();
            json!({"action": call_text(&a.name, args, prog), "branches": bs})
        }
    }
}
