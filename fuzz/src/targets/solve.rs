//! Clean mutants planned offline with `solve` semantics, a small horizon and node budget.

use super::Depth;
use super::run::{Clean, compile_clean, entry_procs, well_formed};
use readylog_runtime::RunError;
use readylog_runtime::act;
use readylog_runtime::dt::{Policies, PolicyDag, SolveConfig, Solver};
use readylog_runtime::ir::ProcId;
use readylog_runtime::trans::Semantics;
use std::path::Path;

/// The node budget of one plan.
pub const BUDGET: u64 = 5_000;

/// The solve oracle: every entry procedure is planned at horizons 1 to 3, with and without
/// memo, to a solution or a `RunError`.
///
/// # Errors
/// A run error without a message, or a value that is not a number where a solution exists.
pub fn check(text: &str, root: &Path) -> Result<Depth, String> {
    let Some(c) = compile_clean(text, root) else {
        return Ok(Depth::Refused);
    };
    for p in entry_procs(&c.prog, 2) {
        for (horizon, memo) in [(1, false), (3, true), (3, false)] {
            match plan(&c, p, horizon, memo) {
                Ok(success) if !(0.0..=1.0 + 1e-9).contains(&success) => {
                    return Err(format!("success probability {success} outside [0, 1]"));
                }
                Ok(_) => {}
                Err(e) => well_formed(&e)?,
            }
        }
    }
    Ok(Depth::Deep)
}

/// Plans `p` as the body of a `solve` at `horizon`; the success probability.
fn plan(c: &Clean, p: ProcId, horizon: u32, memo: bool) -> Result<f64, RunError> {
    let state = act::initial_state(&c.prog)?;
    let mut sem = Semantics::new(&c.prog);
    let node = sem.call_node(p, Vec::new());
    let cfg = SolveConfig {
        budget: BUDGET,
        memo,
        ..SolveConfig::for_program(&c.prog, horizon)
    };
    let mut policies = Policies::default();
    let sol = Solver::new(&mut sem, &mut policies, cfg).solve(node, &state)?;
    let dag = PolicyDag::new(&policies, sol.policy);
    let _ = dag.tree_size();
    Ok(sol.success)
}
