//! Depth-first search over configurations, and iterative deepening on the number of actions
//! (Korf 1985, "Depth-first iterative-deepening: an optimal admissible tree search") built
//! on it.
//!
//! The search keeps one flat list of the children of every configuration on its path and,
//! per configuration on the path, where its children start and which is next: backtracking
//! truncates the list, and the plan is read off the path when a final configuration is found.

use super::visited::{Visited, fingerprint};
use super::{Plan, PlanStep, SearchStats, budget_error};
use crate::error::RunError;
use crate::node::NodeId;
use crate::state::State;
use crate::trans::{Semantics, Step, Tr};

/// A configuration on the search path.
#[derive(Clone, Copy)]
struct Frame {
    /// Where its children start in [`Dfs::kids`].
    first: usize,
    /// The child to try next.
    next: usize,
    /// Actions done from the start to this configuration.
    actions: u32,
}

/// How one depth-first pass ended.
enum Pass {
    /// A final configuration: the plan to it.
    Found(Vec<PlanStep>),
    /// Every configuration was expanded; `cut` tells whether the action bound left some out.
    Exhausted { cut: bool },
}

/// One depth-first pass.
struct Dfs {
    visited: Visited,
    kids: Vec<PlanStep>,
    path: Vec<Frame>,
    trs: Vec<Tr>,
    /// The most actions a plan may have (iterative deepening), or `u32::MAX`.
    bound: u32,
    cut: bool,
    nodes: u64,
    budget: u64,
}

impl Dfs {
    fn new(bound: Option<u32>, nodes: u64, budget: u64) -> Self {
        Dfs {
            visited: Visited::new(bound.is_some()),
            kids: Vec::new(),
            path: Vec::new(),
            trs: Vec::new(),
            bound: bound.unwrap_or(u32::MAX),
            cut: false,
            nodes,
            budget,
        }
    }

    /// Runs the pass from `(start, s)`.
    fn run(&mut self, sem: &mut Semantics, start: NodeId, s: &State) -> Result<Pass, RunError> {
        let (mut n, mut state, mut actions) = (start, s.clone(), 0);
        loop {
            if self.enter(sem, n, &state, actions)? {
                return Ok(Pass::Found(self.plan()));
            }
            match self.next() {
                Some(c) => (n, state, actions) = c,
                None => return Ok(Pass::Exhausted { cut: self.cut }),
            }
        }
    }

    /// Expands `(n, s)` unless it was expanded before: true when it is final, else its
    /// children go on the path.
    fn enter(
        &mut self,
        sem: &mut Semantics,
        n: NodeId,
        s: &State,
        actions: u32,
    ) -> Result<bool, RunError> {
        if !self.visited.first_visit(fingerprint(n, s), actions) {
            return Ok(false);
        }
        self.trs.clear();
        if !sem.never_final(n) && sem.is_final(n, s)? {
            return Ok(true);
        }
        sem.trans(n, s, &mut self.trs)?;
        self.nodes += 1;
        if self.nodes > self.budget {
            return Err(budget_error(self.budget));
        }
        let first = self.kids.len();
        for t in self.trs.drain(..) {
            let kids = &mut self.kids;
            sem.each_successor(&t, s, |outcome, after| {
                kids.push(PlanStep {
                    step: t.step.clone(),
                    outcome,
                    next: t.next,
                    after,
                });
            })?;
        }
        self.path.push(Frame {
            first,
            next: first,
            actions,
        });
        Ok(false)
    }

    /// The next configuration to enter, backtracking over configurations whose children
    /// are all tried; `None` when the whole space is.
    fn next(&mut self) -> Option<(NodeId, State, u32)> {
        loop {
            let f = self.path.last_mut()?;
            if f.next < self.kids.len() {
                let k = &self.kids[f.next];
                f.next += 1;
                let actions = f.actions + u32::from(matches!(k.step, Step::Action(..)));
                if actions > self.bound {
                    self.cut = true;
                    continue;
                }
                return Some((k.next, k.after.clone(), actions));
            }
            self.kids.truncate(f.first);
            self.path.pop();
        }
    }

    /// The steps from the start to the configuration entered last.
    fn plan(&self) -> Vec<PlanStep> {
        self.path
            .iter()
            .map(|f| self.kids[f.next - 1].clone())
            .collect()
    }

    fn stats(&self, rounds: u32) -> SearchStats {
        SearchStats {
            nodes: self.nodes,
            rounds,
            table_bytes: self.visited.bytes(),
        }
    }
}

impl Semantics<'_> {
    /// Depth-first search from `(start, s)` within `budget` expansions.
    pub(super) fn search_dfs(
        &mut self,
        start: NodeId,
        s: &State,
        budget: u64,
    ) -> Result<Option<Plan>, RunError> {
        let mut dfs = Dfs::new(None, 0, budget);
        Ok(match dfs.run(self, start, s)? {
            Pass::Found(steps) => Some(plan(s, steps, dfs.stats(1))),
            Pass::Exhausted { .. } => None,
        })
    }

    /// Iterative deepening from `(start, s)`: depth-first passes allowing 0, 1, 2... actions,
    /// until one finds a final configuration (whose plan then has the fewest actions) or
    /// one exhausts the space without cutting anything; `budget` bounds all passes together.
    pub(super) fn search_shortest(
        &mut self,
        start: NodeId,
        s: &State,
        budget: u64,
    ) -> Result<Option<Plan>, RunError> {
        let (mut nodes, mut bytes) = (0, 0);
        for bound in 0..=u32::MAX {
            let mut dfs = Dfs::new(Some(bound), nodes, budget);
            let pass = dfs.run(self, start, s)?;
            let mut stats = dfs.stats(bound + 1);
            bytes = bytes.max(stats.table_bytes);
            stats.table_bytes = bytes;
            nodes = stats.nodes;
            match pass {
                Pass::Found(steps) => return Ok(Some(plan(s, steps, stats))),
                Pass::Exhausted { cut: false } => return Ok(None),
                Pass::Exhausted { cut: true } => {}
            }
        }
        Ok(None)
    }
}

fn plan(s: &State, steps: Vec<PlanStep>, stats: SearchStats) -> Plan {
    Plan {
        start: s.clone(),
        steps,
        stats,
        timed: false,
    }
}
