//! `search`: depth-first search to a final configuration, then execution with monitoring.

use crate::error::RunError;
use crate::eval::Ctx;
use crate::ir::*;
use crate::node::{EnvId, Node, NodeId};
use crate::state::State;
use crate::trans::{Note, Semantics, Step, Tr};
use rustc_hash::FxHashSet as HashSet;

/// The default node budget of `search`.
pub const DEFAULT_SEARCH_BUDGET: u64 = 1_000_000;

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
    /// Nodes expanded to find it.
    pub nodes: u64,
}

/// Statistics of one search.
#[derive(Clone, Copy, Debug, Default)]
pub struct SearchStats {
    /// Configurations expanded.
    pub nodes: u64,
}

impl Semantics<'_> {
    /// The states a transition can lead to in the model, with the outcome taken.
    pub fn successors(
        &mut self,
        t: &Tr,
        s: &State,
    ) -> Result<Vec<(Option<usize>, State)>, RunError> {
        Ok(match &t.step {
            Step::Action(a, args) => {
                if self.prog.actions[*a as usize].outcomes.is_empty() {
                    vec![(None, crate::act::apply(self.prog, s, *a, args, None)?)]
                } else {
                    let mut v = Vec::new();
                    for (i, _) in crate::act::outcomes(self.prog, s, *a, args)? {
                        v.push((Some(i), crate::act::apply(self.prog, s, *a, args, Some(i))?));
                    }
                    v
                }
            }
            Step::Wait(stmt, env) => {
                let Stmt::WaitFor(c) = &self.prog.stmts[*stmt as usize].0 else {
                    return Ok(Vec::new());
                };
                let frame = self.frame(*env);
                match crate::wait::earliest(self.prog, s, c, &frame, self.time_limit)? {
                    Some(t) if t > s.time => {
                        let mut next = s.clone();
                        next.time = t;
                        vec![(None, next)]
                    }
                    _ => Vec::new(),
                }
            }
            Step::Tau | Step::Report(_) | Step::Cut(_) | Step::Chance { .. } => {
                vec![(None, s.clone())]
            }
        })
    }

    /// Depth-first search from `(start, s)` to a final configuration, never expanding the
    /// same configuration twice, within `budget` expansions.
    pub fn search(
        &mut self,
        start: NodeId,
        s: &State,
        budget: u64,
    ) -> Result<Option<Plan>, RunError> {
        let was = std::mem::replace(&mut self.searching, true);
        let r = self.dfs(start, s, budget);
        self.searching = was;
        r
    }

    fn dfs(&mut self, start: NodeId, s: &State, budget: u64) -> Result<Option<Plan>, RunError> {
        let mut visited: HashSet<(NodeId, State)> = HashSet::default();
        let mut path: Vec<PlanStep> = Vec::new();
        let mut stack: Vec<(Vec<PlanStep>, usize)> = Vec::new();
        let mut nodes = 0u64;
        let mut cur = (start, s.clone());
        loop {
            if self.is_final(cur.0, &cur.1)? {
                return Ok(Some(Plan {
                    start: s.clone(),
                    steps: path,
                    nodes,
                }));
            }
            let mut children = Vec::new();
            if visited.insert(cur.clone()) {
                nodes += 1;
                if nodes > budget {
                    return Err(RunError::new(format!(
                        "`search` used up its budget of {budget} nodes"
                    ))
                    .with_hint(
                        "raise it with `search (budget: N) { ... }`, or constrain the body",
                    ));
                }
                let mut trs = Vec::new();
                self.trans(cur.0, &cur.1, &mut trs)?;
                for t in trs {
                    for (outcome, after) in self.successors(&t, &cur.1)? {
                        children.push(PlanStep {
                            step: t.step.clone(),
                            outcome,
                            next: t.next,
                            after,
                        });
                    }
                }
            }
            stack.push((children, 0));
            // Take the next untried child, backtracking over exhausted frames.
            loop {
                let Some((children, i)) = stack.last_mut() else {
                    return Ok(None);
                };
                if *i < children.len() {
                    let child = children[*i].clone();
                    *i += 1;
                    cur = (child.next, child.after.clone());
                    path.push(child);
                    break;
                }
                stack.pop();
                if path.pop().is_none() {
                    return Ok(None);
                }
            }
        }
    }

    /// The node budget of a `search`: its `budget` option, or the default.
    fn search_budget(&self, budget: Option<&Ex>, env: EnvId, s: &State) -> Result<u64, RunError> {
        match budget {
            Some(b) => Ok(Ctx::new(self.prog, s)
                .eval(b, &mut self.frame(env))?
                .as_f64()
                .unwrap_or(0.0) as u64),
            None => Ok(DEFAULT_SEARCH_BUDGET),
        }
    }

    pub(crate) fn trans_search(
        &mut self,
        sid: StmtId,
        budget: Option<&Ex>,
        body: ListId,
        env: EnvId,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let loc = self.prog.stmts[sid as usize].1;
        let body_node = self.list(body, 0, env);
        if self.searching {
            return self.trans(body_node, s, out);
        }
        let budget = self.search_budget(budget, env, s).map_err(|e| e.at(loc))?;
        self.plan_from(sid, env, body_node, s, budget, out)
    }

    fn plan_from(
        &mut self,
        sid: StmtId,
        env: EnvId,
        body: NodeId,
        s: &State,
        budget: u64,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let loc = self.prog.stmts[sid as usize].1;
        let Some(plan) = self.search(body, s, budget).map_err(|e| e.at(loc))? else {
            return Ok(());
        };
        self.notes.push(Note::Planned {
            loc,
            steps: plan.steps.len(),
            nodes: plan.nodes,
        });
        if plan.steps.is_empty() {
            return Ok(());
        }
        let step = plan.steps[0].step.clone();
        self.plans.push(plan);
        let id = (self.plans.len() - 1) as u32;
        let next = self.nodes.intern(Node::Planned {
            stmt: sid,
            env,
            plan: id,
            pos: 1,
        });
        out.push(Tr { step, next });
        Ok(())
    }

    pub(crate) fn trans_planned(
        &mut self,
        sid: StmtId,
        env: EnvId,
        plan: u32,
        pos: u32,
        s: &State,
        out: &mut Vec<Tr>,
    ) -> Result<(), RunError> {
        let p = &self.plans[plan as usize];
        let prev = &p.steps[pos as usize - 1];
        if pos as usize >= p.steps.len() && prev.after == *s {
            return Ok(());
        }
        if prev.after == *s {
            let step = p.steps[pos as usize].step.clone();
            let next = self.nodes.intern(Node::Planned {
                stmt: sid,
                env,
                plan,
                pos: pos + 1,
            });
            out.push(Tr { step, next });
            return Ok(());
        }
        let body = prev.next;
        let reason =
            if prev.after.time.to_bits() != s.time.to_bits() && prev.after.digest() == s.digest() {
                "time differs from the plan".to_string()
            } else {
                format!("the world differs from what the plan expected after step {pos}")
            };
        let loc = self.prog.stmts[sid as usize].1;
        self.notes.push(Note::Replan { loc, reason });
        let prog = self.prog;
        let budget = match &prog.stmts[sid as usize].0 {
            Stmt::Search(b, _) => self
                .search_budget(b.as_ref(), env, s)
                .map_err(|e| e.at(loc))?,
            _ => DEFAULT_SEARCH_BUDGET,
        };
        if self.is_final(body, s)? {
            return Ok(());
        }
        self.plan_from(sid, env, body, s, budget, out)
    }
}
