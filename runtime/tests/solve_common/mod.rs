//! Shared helpers of the `solve` tests: compile a program, plan a procedure as the body of a
//! `solve`, and compare policies.

#![allow(
    dead_code,
    reason = "each test file uses a different subset of the helpers"
)]

use readylog_lang::check::{check, load};
use readylog_runtime::dt::{Policies, PolicyId, PolicyNode, SolveConfig, Solver};
use readylog_runtime::ir::Program;
use readylog_runtime::trans::Semantics;
use readylog_runtime::{act, compile};

/// Loads, checks (asserting no diagnostics) and compiles `text`.
pub fn compiled(text: &str) -> Program {
    compiled_with_sources(text).0
}

/// [`compiled`], with the sources a `Runner` reports lines from.
pub fn compiled_with_sources(text: &str) -> (Program, readylog_lang::SourceMap) {
    let (loaded, d) = load("test.rlg", text.to_string(), &mut |_| Err("none".into()));
    assert!(d.is_empty(), "{d:?}");
    let (env, d) = check(&loaded);
    assert!(d.is_empty(), "{d:?}\n{text}");
    (compile(&loaded, &env), loaded.sources)
}

/// A plan: its value, success probability, policy and statistics.
pub struct Plan {
    /// The value.
    pub value: f64,
    /// The success probability.
    pub success: f64,
    /// The arena.
    pub policies: Policies,
    /// The policy's root.
    pub root: PolicyId,
    /// Configurations expanded.
    pub nodes: u64,
    /// The name of the policy's first action, if it starts with one.
    pub first: Option<String>,
}

impl Plan {
    /// The name of the first action of the policy.
    pub fn first_action(&self) -> Option<String> {
        self.first.clone()
    }
}

/// The options of a plan over the program's reward.
pub fn config(prog: &Program, h: u32, memo: bool, discount: f64) -> SolveConfig {
    let (leaves, reward) = match &prog.reward {
        Some((leaves, r)) => (*leaves, Some(r.clone())),
        None => (false, None),
    };
    SolveConfig {
        horizon: h,
        reward,
        leaves,
        discount,
        budget: 50_000_000,
        memo,
    }
}

/// Plans `proc` with `cfg` on the node tables of `sem`.
pub fn solve(
    prog: &Program,
    sem: &mut Semantics<'_>,
    proc: &str,
    cfg: SolveConfig,
) -> Result<Plan, String> {
    let s0 = act::initial_state(prog).unwrap();
    let node = sem.call_node(prog.proc_named(proc).expect("the procedure"), Vec::new());
    let mut policies = Policies::default();
    let sol = Solver::new(sem, &mut policies, cfg)
        .solve(node, &s0)
        .map_err(|e| e.message)?;
    let first = match &policies.nodes[sol.policy as usize] {
        PolicyNode::Act { action, .. } => Some(prog.actions[*action as usize].name.clone()),
        _ => None,
    };
    Ok(Plan {
        value: sol.value,
        success: sol.success,
        policies,
        root: sol.policy,
        nodes: sol.stats.nodes,
        first,
    })
}

/// Plans `proc` with horizon `h`.
pub fn plan(text: &str, proc: &str, h: u32, memo: bool) -> Plan {
    let prog = compiled(text);
    let mut sem = Semantics::new(&prog);
    solve(&prog, &mut sem, proc, config(&prog, h, memo, 1.0)).unwrap()
}

/// Plans `proc` with memo, then without, sharing one set of node tables (so the remainders
/// in the two policies are comparable).
pub fn plan_both(text: &str, proc: &str, h: u32, discount: f64) -> (Plan, Plan) {
    let prog = compiled(text);
    let mut sem = Semantics::new(&prog);
    let a = solve(&prog, &mut sem, proc, config(&prog, h, true, discount)).unwrap();
    let b = solve(&prog, &mut sem, proc, config(&prog, h, false, discount)).unwrap();
    (a, b)
}

/// The error message of planning `proc`, which must fail (with and without memo alike).
pub fn plan_err(text: &str, proc: &str, h: u32) -> String {
    let prog = compiled(text);
    let mut sem = Semantics::new(&prog);
    let a = solve(&prog, &mut sem, proc, config(&prog, h, true, 1.0)).err();
    let b = solve(&prog, &mut sem, proc, config(&prog, h, false, 1.0)).err();
    assert_eq!(a, b, "memo and no-memo fail alike");
    a.expect("planning fails")
}

/// Whether two policies are the same tree: the same actions with the same arguments, the
/// same outcomes, probabilities, expected states and remainders, the same markers (an
/// explicit stack: policies may be thousands of actions deep).
pub fn same_policy(pa: &Policies, a: PolicyId, pb: &Policies, b: PolicyId) -> bool {
    let mut todo = vec![(a, b)];
    while let Some((a, b)) = todo.pop() {
        match same_node(&pa.nodes[a as usize], &pb.nodes[b as usize]) {
            Some(kids) => todo.extend(kids),
            None => return false,
        }
    }
    true
}

/// Whether two nodes agree, apart from their children: the pairs of children to compare.
fn same_node(x: &PolicyNode, y: &PolicyNode) -> Option<Vec<(PolicyId, PolicyId)>> {
    use PolicyNode::*;
    match (x, y) {
        (Stop, Stop) | (Fail, Fail) | (Horizon, Horizon) => Some(Vec::new()),
        (Marker(x), Marker(y)) => Some(vec![(*x, *y)]),
        (
            Chance {
                p: p1,
                heads: h1,
                tails: t1,
            },
            Chance {
                p: p2,
                heads: h2,
                tails: t2,
            },
        ) => (p1.to_bits() == p2.to_bits()).then(|| vec![(*h1, *h2), (*t1, *t2)]),
        (
            Wait {
                step: s1,
                after: a1,
                node: n1,
                next: x1,
            },
            Wait {
                step: s2,
                after: a2,
                node: n2,
                next: x2,
            },
        ) => (s1 == s2 && a1 == a2 && n1 == n2).then(|| vec![(*x1, *x2)]),
        (
            Act {
                action: c1,
                args: g1,
                branches: b1,
            },
            Act {
                action: c2,
                args: g2,
                branches: b2,
            },
        ) => {
            let same = c1 == c2
                && g1 == g2
                && b1.len() == b2.len()
                && b1.iter().zip(b2).all(|(x, y)| {
                    x.outcome == y.outcome
                        && x.prob.to_bits() == y.prob.to_bits()
                        && x.after == y.after
                        && x.node == y.node
                });
            same.then(|| b1.iter().zip(b2).map(|(x, y)| (x.next, y.next)).collect())
        }
        _ => None,
    }
}
