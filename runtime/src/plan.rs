//! `search`: look-ahead over the configurations of a body to a final one (depth-first, or
//! fewest actions first by iterative deepening), then execution of the plan with monitoring.
//!
//! The configurations already expanded are kept as 64-bit fingerprints, not as
//! configurations ([`visited`]); a plan is checked against what it relies on: every fluent,
//! and the clock only when the body reads the time (`plan/monitor.rs`, `plan/timed.rs`).

mod dfs;
mod monitor;
pub(crate) mod never_final;
mod timed;
pub mod visited;

use crate::error::RunError;
use crate::ir::*;
use crate::node::NodeId;
use crate::state::State;
use crate::trans::{Semantics, Step, Tr};

/// The default node budget of `search`: 10 M expansions. The visited table then holds at most
/// 10 M fingerprints, about 160 to 320 MB (8 bytes a slot, a table at most half empty after it
/// grows, and twice that while it grows); the search's other memory is proportional to its
/// depth, not to the configurations it visited.
pub const DEFAULT_SEARCH_BUDGET: u64 = 10_000_000;

/// How a `search` looks for its plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SearchConfig {
    /// The most configurations it may expand.
    pub budget: u64,
    /// Whether the plan must have the fewest actions (iterative deepening on the number of
    /// actions) rather than be the first found depth-first.
    pub shortest: bool,
}

impl Default for SearchConfig {
    fn default() -> Self {
        SearchConfig {
            budget: DEFAULT_SEARCH_BUDGET,
            shortest: false,
        }
    }
}

/// One step of a plan and what the world should look like after it.
#[derive(Clone, Debug)]
pub struct PlanStep {
    /// The step.
    pub step: Step,
    /// The outcome the plan expects, for stochastic actions.
    pub outcome: Option<usize>,
    /// The remainder of the searched body after the step.
    pub next: NodeId,
    /// The state the plan expects after the step.
    pub after: State,
}

/// A plan found by `search`.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The state the plan starts from.
    pub start: State,
    /// The steps.
    pub steps: Vec<PlanStep>,
    /// What finding it cost.
    pub stats: SearchStats,
    /// Whether the plan depends on the time (the body reads `now` or a continuous fluent, or
    /// waits): then executing it checks the clock too, not only the fluents.
    pub timed: bool,
}

/// Statistics of one search.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SearchStats {
    /// Configurations expanded (over all rounds of iterative deepening).
    pub nodes: u64,
    /// Rounds of iterative deepening (1 for depth-first search).
    pub rounds: u32,
    /// The largest the visited table grew, in bytes.
    pub table_bytes: usize,
}

impl Semantics<'_> {
    /// The states a transition can lead to in the model, with the outcome taken.
    pub fn successors(
        &mut self,
        t: &Tr,
        s: &State,
    ) -> Result<Vec<(Option<usize>, State)>, RunError> {
        let mut v = Vec::new();
        self.each_successor(t, s, |o, after| v.push((o, after)))?;
        Ok(v)
    }

    /// Gives `k` each state a transition can lead to in the model, with the outcome taken.
    pub(crate) fn each_successor(
        &mut self,
        t: &Tr,
        s: &State,
        mut k: impl FnMut(Option<usize>, State),
    ) -> Result<(), RunError> {
        match &t.step {
            Step::Action(a, args) if self.prog.actions[*a as usize].outcomes.is_empty() => {
                k(None, crate::act::apply(self.prog, s, *a, args, None)?);
            }
            Step::Action(a, args) => {
                for (i, _) in crate::act::outcomes(self.prog, s, *a, args)? {
                    k(Some(i), crate::act::apply(self.prog, s, *a, args, Some(i))?);
                }
            }
            Step::Wait(stmt, env) => {
                if let Some(next) = self.waited(*stmt, *env, s)? {
                    k(None, next);
                }
            }
            Step::Tau | Step::Report(_) | Step::Cut(_) | Step::Chance { .. } => k(None, s.clone()),
        }
        Ok(())
    }

    /// The state at the earliest time after `s` at which `wait_for` statement `stmt` holds.
    fn waited(&self, stmt: StmtId, env: u32, s: &State) -> Result<Option<State>, RunError> {
        let Stmt::WaitFor(c) = &self.prog.stmts[stmt as usize].0 else {
            return Ok(None);
        };
        let frame = self.frame(env);
        Ok(
            match crate::wait::earliest(self.prog, s, c, &frame, self.time_limit)? {
                Some(t) if t > s.time => {
                    let mut next = s.clone();
                    next.time = t;
                    Some(next)
                }
                _ => None,
            },
        )
    }

    /// Searches from `(start, s)` for a final configuration, never expanding the same
    /// configuration twice (for `shortest`, twice with as many actions), within the budget.
    pub fn search(
        &mut self,
        start: NodeId,
        s: &State,
        cfg: SearchConfig,
    ) -> Result<Option<Plan>, RunError> {
        let was = std::mem::replace(&mut self.searching, true);
        let r = if cfg.shortest {
            self.search_shortest(start, s, cfg.budget)
        } else {
            self.search_dfs(start, s, cfg.budget)
        };
        self.searching = was;
        r
    }

    /// The configuration of `search` statement `sid` in frame `env`: its options evaluated
    /// in `s`, or the defaults.
    fn search_config(&self, sid: StmtId, env: u32, s: &State) -> Result<SearchConfig, RunError> {
        let Stmt::Search(opts, _) = &self.prog.stmts[sid as usize].0 else {
            return Ok(SearchConfig::default());
        };
        let ctx = crate::eval::Ctx::new(self.prog, s);
        let mut cfg = SearchConfig::default();
        if let Some(b) = &opts.budget {
            cfg.budget = ctx.eval(b, &mut self.frame(env))?.as_f64().unwrap_or(0.0) as u64;
        }
        if let Some(b) = &opts.shortest {
            cfg.shortest = ctx.truth(b, &mut self.frame(env))?;
        }
        Ok(cfg)
    }

    pub(crate) fn trans_search(
        &mut self,
        sid: StmtId,
        body: ListId,
        env: u32,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let body_node = self.list(body, 0, env);
        if self.searching {
            return self.trans(body_node, s, out);
        }
        self.plan_from(sid, env, body_node, s, out)
    }
}

/// The error for a search that used up its budget.
fn budget_error(budget: u64) -> RunError {
    RunError::new(format!("`search` used up its budget of {budget} nodes"))
        .with_hint("raise it with `search (budget: N) { ... }`, or constrain the body")
}
