//! Clean mutants compiled and run online on the symbolic environment with tight limits:
//! a failure is a `RunError` with a message, never a panic or a hang.

use super::Depth;
use super::lang::{has_errors, load_and_check};
use readylog_lang::check::Env;
use readylog_runtime::ir::{Builtin, Ex, ProcId, Program, Stmt};
use readylog_runtime::symbolic::Symbolic;
use readylog_runtime::{RunError, RunOptions, Runner, Value, act, compile};
use std::path::Path;

/// The most transitions of one run.
pub const MAX_STEPS: u64 = 300;

/// The node budget every `search` and `solve` of a fuzzed program is given.
pub const BUDGET: i64 = 2_000;

/// The largest horizon of a fuzzed program's `solve`.
pub const HORIZON: i64 = 3;

/// A clean mutant compiled, with its checker's table and sources.
pub struct Clean {
    /// The IR, its budgets clamped.
    pub prog: Program,
    /// The checker's name table.
    pub env: Env,
    /// The file texts.
    pub sources: readylog_lang::SourceMap,
}

/// The program of `text` compiled, if it checks clean.
#[must_use]
pub fn compile_clean(text: &str, root: &Path) -> Option<Clean> {
    let (loaded, diags) = load_and_check(text, root);
    if has_errors(&diags) {
        return None;
    }
    let (env, _) = readylog_lang::check::check(&loaded);
    let mut prog = compile(&loaded, &env);
    clamp(&mut prog);
    Some(Clean {
        prog,
        env,
        sources: loaded.sources,
    })
}

/// Gives every `search` and `solve` at most [`BUDGET`] nodes and every `solve` at most
/// [`HORIZON`] steps, so that a case takes milliseconds whatever the mutant asks for.
pub fn clamp(prog: &mut Program) {
    let small = |n: i64| Some(Ex::Const(Value::Int(n)));
    for (stmt, _) in &mut prog.stmts {
        match stmt {
            Stmt::Search(opts, _) => opts.budget = small(BUDGET),
            Stmt::Solve(opts, _) => {
                opts.budget = small(BUDGET);
                opts.horizon = opts.horizon.take().map(|h| at_most(h, HORIZON));
            }
            _ => {}
        }
    }
}

/// `min(e, n)`: the expression still runs (its errors are found), its value is bounded.
fn at_most(e: Ex, n: i64) -> Ex {
    Ex::Builtin(Builtin::Min, vec![e, Ex::Const(Value::Int(n))])
}

/// The procedures without parameters, `main` first, at most `n`.
#[must_use]
pub fn entry_procs(prog: &Program, n: usize) -> Vec<ProcId> {
    let mut ids: Vec<usize> = (0..prog.procs.len())
        .filter(|&i| prog.procs[i].arity == 0)
        .collect();
    ids.sort_by_key(|&i| prog.procs[i].name != "main");
    let mut ids: Vec<ProcId> = ids
        .into_iter()
        .filter_map(|i| ProcId::try_from(i).ok())
        .collect();
    ids.truncate(n);
    ids
}

/// The run oracle: every entry procedure runs to an end or a `RunError`.
///
/// # Errors
/// A run error without a message.
pub fn check(text: &str, root: &Path) -> Result<Depth, String> {
    let Some(c) = compile_clean(text, root) else {
        return Ok(Depth::Refused);
    };
    for p in entry_procs(&c.prog, 2) {
        if let Err(e) = run_proc(&c, p) {
            well_formed(&e)?;
        }
    }
    Ok(Depth::Deep)
}

/// Runs `p` online with seed 7 and [`MAX_STEPS`], rendering every event as the trace would.
fn run_proc(c: &Clean, p: ProcId) -> Result<(), RunError> {
    let state = act::initial_state(&c.prog)?;
    let opts = RunOptions {
        until: 100.0,
        max_steps: MAX_STEPS,
        seed: 7,
    };
    let mut world = Symbolic::new(state.clone(), 7, Vec::new());
    let mut runner = Runner::new(&c.prog, &c.sources, p, state, opts);
    runner.run(&mut world, &mut |e| drop(e.to_json()))?;
    Ok(())
}

/// A run error says what went wrong.
///
/// # Errors
/// When its message is empty.
pub fn well_formed(e: &RunError) -> Result<(), String> {
    if e.message.trim().is_empty() {
        return Err(format!("a run error without a message: {e:?}"));
    }
    Ok(())
}
