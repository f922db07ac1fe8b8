//! `:solve H STMT`: decision-theoretic planning from the current state, printed as
//! `readylog solve` prints it; nothing is executed.

use super::session::Session;
use readylog_runtime::dt::{Policies, PolicyDag, SolveConfig, Solver};
use readylog_runtime::ir::ProcId;
use readylog_runtime::trans::Semantics;
use readylog_runtime::value::real;

/// The most configurations one `:solve` expands.
const BUDGET: u64 = 5_000_000;

/// The most policy lines printed.
const MAX_LINES: usize = 200;

/// Plans procedure `p` (the statements typed) over `horizon` actions and prints the value,
/// the success probability and the policy.
pub fn print(s: &mut Session, p: ProcId, horizon: u32) {
    let prog = &s.compiled.prog;
    let mut sem = Semantics::new(prog);
    let node = sem.call_node(p, Vec::new());
    let (reward, leaves) = match &prog.reward {
        Some((leaves, r)) => (Some(r.clone()), *leaves),
        None => (None, false),
    };
    let cfg = SolveConfig {
        horizon,
        reward,
        leaves,
        discount: 1.0,
        budget: BUDGET,
        memo: true,
    };
    let mut policies = Policies::default();
    let sol = match Solver::new(&mut sem, &mut policies, cfg).solve(node, &s.state) {
        Ok(sol) => sol,
        Err(e) => {
            super::show::failure(&e, &s.compiled.sources);
            s.failed = true;
            return;
        }
    };
    println!("value:        {}", real(sol.value));
    println!("success prob: {}", real(sol.success));
    println!("policy:");
    let dag = PolicyDag::new(&policies, sol.policy);
    for l in super::super::policy::lines(prog, &dag, 1, MAX_LINES) {
        println!("{l}");
    }
    println!(
        "stats:        {} nodes, policy of {} distinct nodes",
        sol.stats.nodes,
        dag.len()
    );
}
