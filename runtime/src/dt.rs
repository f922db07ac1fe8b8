//! `solve`: decision-theoretic planning (DTGolog values, READYLOG policies).
//!
//! V(n, s, h) = R(s) + Q(n, s, h), where Q is the value of what follows: 0 at a leaf (final,
//! horizon 0, or no legal step), the best alternative among the configuration's
//! transitions (any alternative with success probability P > 0 beats one with P = 0, then
//! the higher value, ties to the first), an action's `g * V(after)` (a stochastic action's
//! `g * sum p_i V_i` over its possible outcomes, without renormalising), `prob`'s weighted
//! branches, and the plain remainder for silent steps. Only actions count against `h`.

use crate::error::RunError;
use crate::eval::Ctx;
use crate::ir::*;
use crate::node::NodeId;
use crate::state::State;
use crate::trans::{Semantics, Step, Tr};
use crate::value::Value;
use rustc_hash::{FxHashMap as HashMap, FxHashSet as HashSet};
use std::sync::Arc;

/// A node of a policy, by index in [`Policies`].
pub type PolicyId = u32;

/// What a policy does next.
#[derive(Clone, Debug, PartialEq)]
pub enum PolicyNode {
    /// The plan ends here (final, or the horizon is used up).
    Stop,
    /// No legal step: the branch fails (success probability 0).
    Fail,
    /// Do an action, then follow the branch whose expected state the world matches.
    Act {
        /// The action.
        action: ActionId,
        /// Its arguments.
        args: Arc<[Value]>,
        /// One branch per possible outcome: outcome, its probability, expected state, the
        /// program remainder, and the policy that follows.
        branches: Vec<Branch>,
    },
    /// A silent step (`test`): a marker in the policy, re-checked when executed.
    Marker(PolicyId),
    /// `prob p`: nature takes the first branch with probability `p`.
    Chance {
        /// The probability of the first branch.
        p: f64,
        /// The first branch.
        heads: PolicyId,
        /// The second branch.
        tails: PolicyId,
    },
    /// `wait_for`: time advances in the model to the state given.
    Wait {
        /// The wait step (its condition).
        step: Step,
        /// The state after waiting.
        after: State,
        /// The program remainder.
        node: NodeId,
        /// What follows.
        next: PolicyId,
    },
}

/// One branch of an action in a policy.
#[derive(Clone, Debug, PartialEq)]
pub struct Branch {
    /// The outcome's index, for stochastic actions.
    pub outcome: Option<usize>,
    /// Its probability.
    pub prob: f64,
    /// The state the model expects after it.
    pub after: State,
    /// The program remainder after the action.
    pub node: NodeId,
    /// What follows.
    pub next: PolicyId,
}

/// The arena of policy nodes (shared between memoised subtrees).
#[derive(Clone, Debug, Default)]
pub struct Policies {
    /// The nodes.
    pub nodes: Vec<PolicyNode>,
}

impl Policies {
    fn add(&mut self, p: PolicyNode) -> PolicyId {
        self.nodes.push(p);
        (self.nodes.len() - 1) as PolicyId
    }
}

/// The options of one `solve`.
#[derive(Clone, Debug)]
pub struct SolveConfig {
    /// The horizon: agent actions to plan over.
    pub horizon: u32,
    /// The reward expression (the program's unless overridden).
    pub reward: Option<Ex>,
    /// Collect the reward at leaves only.
    pub leaves: bool,
    /// The discount of each later step.
    pub discount: f64,
    /// The most configurations to expand.
    pub budget: u64,
    /// Memoise on (remainder, state, horizon).
    pub memo: bool,
}

/// The result of planning.
#[derive(Clone, Debug)]
pub struct Solution {
    /// The expected value.
    pub value: f64,
    /// The success probability.
    pub success: f64,
    /// The policy's root.
    pub policy: PolicyId,
    /// Statistics.
    pub stats: SolveStats,
}

/// Statistics of one plan.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SolveStats {
    /// Configurations expanded.
    pub nodes: u64,
    /// Transposition-table hits.
    pub cache_hits: u64,
    /// Reward evaluations.
    pub rewards: u64,
    /// The largest size of the transposition table.
    pub peak_table: usize,
}

/// A configuration's value: Q (excluding the reward of its own state), success, policy.
#[derive(Clone, Copy, Debug)]
struct Res {
    q: f64,
    p: f64,
    policy: PolicyId,
}

/// The planner for one `solve`.
pub struct Solver<'a, 'p> {
    sem: &'a mut Semantics<'p>,
    cfg: SolveConfig,
    /// The policy arena.
    pub policies: &'a mut Policies,
    memo: HashMap<(NodeId, State, u32), Res>,
    open: HashSet<(NodeId, State, u32)>,
    stats: SolveStats,
    depth: u32,
}

const MAX_DEPTH: u32 = 20_000;

impl<'a, 'p> Solver<'a, 'p> {
    /// A solver over `sem`'s program, writing policies into `policies`.
    pub fn new(sem: &'a mut Semantics<'p>, policies: &'a mut Policies, cfg: SolveConfig) -> Self {
        Solver {
            sem,
            cfg,
            policies,
            memo: HashMap::default(),
            open: HashSet::default(),
            stats: SolveStats::default(),
            depth: 0,
        }
    }

    /// Plans for `(node, s)` with the configured horizon.
    pub fn solve(mut self, node: NodeId, s: &State) -> Result<Solution, RunError> {
        let was = std::mem::replace(&mut self.sem.searching, true);
        let r = self.value(node, s, self.cfg.horizon);
        self.sem.searching = was;
        let r = r?;
        let value = self.inner_reward(s)? + r.q;
        Ok(Solution {
            value,
            success: r.p,
            policy: r.policy,
            stats: self.stats,
        })
    }

    /// The reward a state reached by an action adds: R(s), or 0 with `reward leaves`
    /// (then the leaves count it, in `expand`).
    fn inner_reward(&mut self, s: &State) -> Result<f64, RunError> {
        if self.cfg.leaves {
            Ok(0.0)
        } else {
            self.reward(s)
        }
    }

    /// R(s).
    fn reward(&mut self, s: &State) -> Result<f64, RunError> {
        let Some(r) = &self.cfg.reward else {
            return Ok(0.0);
        };
        self.stats.rewards += 1;
        Ctx::new(self.sem.prog, s)
            .eval(r, &mut Vec::new())?
            .as_f64()
            .ok_or_else(|| RunError::new("the reward is not a number"))
    }

    /// V of a configuration reached by an action: its state's reward plus what follows.
    fn v(&mut self, n: NodeId, s: &State, h: u32) -> Result<(f64, f64, PolicyId), RunError> {
        let r = self.value(n, s, h)?;
        Ok((self.inner_reward(s)? + r.q, r.p, r.policy))
    }

    fn value(&mut self, n: NodeId, s: &State, h: u32) -> Result<Res, RunError> {
        let key = (n, s.clone(), h);
        if self.cfg.memo {
            if let Some(r) = self.memo.get(&key) {
                self.stats.cache_hits += 1;
                return Ok(*r);
            }
        }
        if !self.open.insert(key.clone()) {
            return Err(RunError::new(
                "a loop inside `solve` takes no action, so the plan never ends",
            )
            .with_hint("make every loop in the body do an action, or bound it with a test"));
        }
        self.depth += 1;
        let r = self.expand(n, s, h);
        self.depth -= 1;
        self.open.remove(&key);
        let r = r?;
        if self.cfg.memo {
            self.memo.insert(key, r);
            self.stats.peak_table = self.stats.peak_table.max(self.memo.len());
        }
        Ok(r)
    }

    fn expand(&mut self, n: NodeId, s: &State, h: u32) -> Result<Res, RunError> {
        self.stats.nodes += 1;
        if self.stats.nodes > self.cfg.budget || self.depth > MAX_DEPTH {
            return Err(RunError::new(format!("`solve` used up its budget of {} nodes", self.cfg.budget))
                .with_hint("raise it with `solve (horizon: H, budget: N)`, lower the horizon, or constrain the body"));
        }
        let leaf_q = if self.cfg.leaves {
            self.reward(s)?
        } else {
            0.0
        };
        if h == 0 || self.sem.is_final(n, s)? {
            return Ok(Res {
                q: leaf_q,
                p: 1.0,
                policy: self.policies.add(PolicyNode::Stop),
            });
        }
        let mut trs = Vec::new();
        self.sem.trans(n, s, &mut trs)?;
        let mut best: Option<Res> = None;
        let mut i = 0;
        while i < trs.len() {
            let (r, used) = self.alternative(&trs, i, s, h)?;
            i += used;
            let Some(r) = r else { continue };
            best = Some(match best {
                None => r,
                Some(b) if better(&r, &b) => r,
                Some(b) => b,
            });
        }
        match best {
            Some(b) => Ok(b),
            None => Ok(Res {
                q: leaf_q,
                p: 0.0,
                policy: self.policies.add(PolicyNode::Fail),
            }),
        }
    }

    /// The value of the alternative starting at `trs[i]`, and how many transitions it used
    /// (a `prob` uses both of its sides).
    fn alternative(
        &mut self,
        trs: &[Tr],
        i: usize,
        s: &State,
        h: u32,
    ) -> Result<(Option<Res>, usize), RunError> {
        let t = &trs[i];
        match &t.step {
            Step::Action(a, args) => Ok((self.action(*a, args, t.next, s, h)?, 1)),
            Step::Tau | Step::Report(_) => {
                let r = self.value(t.next, s, h)?;
                Ok((
                    Some(Res {
                        policy: self.policies.add(PolicyNode::Marker(r.policy)),
                        ..r
                    }),
                    1,
                ))
            }
            Step::Wait(..) => {
                let succ = self.sem.successors(t, s)?;
                let Some((_, after)) = succ.into_iter().next() else {
                    return Ok((None, 1));
                };
                let r = self.value(t.next, &after, h)?;
                let policy = self.policies.add(PolicyNode::Wait {
                    step: t.step.clone(),
                    after,
                    node: t.next,
                    next: r.policy,
                });
                Ok((Some(Res { policy, ..r }), 1))
            }
            Step::Chance { p, .. } => {
                let p = *p;
                let heads = self.value(t.next, s, h)?;
                let tails = match trs.get(i + 1) {
                    Some(u) => self.value(u.next, s, h)?,
                    None => heads,
                };
                let policy = self.policies.add(PolicyNode::Chance {
                    p,
                    heads: heads.policy,
                    tails: tails.policy,
                });
                let q = p * heads.q + (1.0 - p) * tails.q;
                Ok((
                    Some(Res {
                        q,
                        p: p * heads.p + (1.0 - p) * tails.p,
                        policy,
                    }),
                    2,
                ))
            }
        }
    }

    fn action(
        &mut self,
        a: ActionId,
        args: &Arc<[Value]>,
        next: NodeId,
        s: &State,
        h: u32,
    ) -> Result<Option<Res>, RunError> {
        let prog = self.sem.prog;
        let outcomes: Vec<(Option<usize>, f64)> = if prog.actions[a as usize].outcomes.is_empty() {
            vec![(None, 1.0)]
        } else {
            crate::act::outcomes(prog, s, a, args)
                .map_err(|e| RunError::new(format!("{} (state at t = {})", e.message, s.time)))?
                .into_iter()
                .map(|(i, p)| (Some(i), p))
                .collect()
        };
        if outcomes.is_empty() {
            return Ok(None);
        }
        let g = self.cfg.discount;
        let (mut q, mut p) = (0.0, 0.0);
        let mut branches = Vec::new();
        for (o, prob) in outcomes {
            let after = crate::act::apply(prog, s, a, args, o)?;
            let (v, succ, policy) = self.v(next, &after, h - 1)?;
            q += prob * g * v;
            p += prob * succ;
            branches.push(Branch {
                outcome: o,
                prob,
                after,
                node: next,
                next: policy,
            });
        }
        let policy = self.policies.add(PolicyNode::Act {
            action: a,
            args: args.clone(),
            branches,
        });
        Ok(Some(Res { q, p, policy }))
    }
}

/// READYLOG's order: positive success probability first, then value; ties keep the first.
fn better(a: &Res, b: &Res) -> bool {
    match (a.p > 0.0, b.p > 0.0) {
        (true, false) => true,
        (false, true) => false,
        _ => a.q > b.q,
    }
}

/// The number of distinct policy nodes reachable from `root`.
#[must_use]
pub fn policy_size(policies: &Policies, root: PolicyId) -> usize {
    let mut seen = HashSet::default();
    let mut stack = vec![root];
    while let Some(p) = stack.pop() {
        if !seen.insert(p) {
            continue;
        }
        match &policies.nodes[p as usize] {
            PolicyNode::Act { branches, .. } => stack.extend(branches.iter().map(|b| b.next)),
            PolicyNode::Marker(n) => stack.push(*n),
            PolicyNode::Wait { next, .. } => stack.push(*next),
            PolicyNode::Chance { heads, tails, .. } => stack.extend([*heads, *tails]),
            PolicyNode::Stop | PolicyNode::Fail => {}
        }
    }
    seen.len()
}
