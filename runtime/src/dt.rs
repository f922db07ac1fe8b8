//! `solve`: decision-theoretic planning (DTGolog values, READYLOG policies).
//!
//! V(n, s, h) = R(s) + Q(n, s, h), where Q is the value of what follows: 0 at a leaf
//! (horizon 0, or no legal step), the best alternative among stopping (when the
//! configuration may stop: Q = 0, P = 1) and the configuration's transitions (any
//! alternative with success probability P > 0 beats one with P = 0, then the higher value;
//! ties to the first, stopping first, as in DTGolog's `nil # (δ; δ*)`), an action's
//! `g * V(after)` (a stochastic action's `g * sum p_i V_i` over its possible outcomes,
//! without renormalising), `prob`'s weighted branches, and the plain remainder for silent
//! steps. Only actions count against `h`. A silent step back to a configuration still being
//! expanded at the same horizon (a loop without an action) is valued as stopping there: it
//! cannot do better than stopping, and it fails (P = 0) where stopping is not allowed.

use crate::error::RunError;
use crate::ir::*;
use crate::node::NodeId;
use crate::state::State;
use crate::trans::{Semantics, Step};
use crate::value::Value;
use expansion::{Alt, Expansion};
use rustc_hash::FxHashMap as HashMap;
use std::rc::Rc;
use std::sync::Arc;

mod dag;
mod expansion;
mod nan;
pub(crate) mod recipe;
mod reuse;
mod reward;
pub(crate) mod tape;

pub use dag::{DagBranch, DagNode, PolicyDag};

/// A wall clock in milliseconds from any origin, supplied by an embedder that wants
/// planning times (`readylog run --timings`); the runtime itself never reads the time of day.
pub type Clock = fn() -> f64;

/// A node of a policy, by index in [`Policies`].
pub type PolicyId = u32;

/// What a policy does next.
#[derive(Clone, Debug, PartialEq)]
pub enum PolicyNode {
    /// The plan ends here: the body may stop, and stopping is worth the most.
    Stop,
    /// The horizon is used up: the plan ends here, whether or not the body could stop.
    Horizon,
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
    /// Beside each node: for a marker, the remainder it was planned at and the remainder
    /// after its silent step, so that executing it can check that the step is still legal.
    marks: Vec<Option<(NodeId, NodeId)>>,
}

impl Policies {
    fn add(&mut self, p: PolicyNode) -> PolicyId {
        self.add_marked(p, None)
    }

    fn add_marked(&mut self, p: PolicyNode, mark: Option<(NodeId, NodeId)>) -> PolicyId {
        self.nodes.push(p);
        self.marks.resize(self.nodes.len() - 1, None);
        self.marks.push(mark);
        (self.nodes.len() - 1) as PolicyId
    }

    /// Keeps the nodes marked live, in their order, rewritten by `map` (which renumbers the
    /// ids in them), with their markers' remainders renumbered by `mark`; used by
    /// [`crate::trans::Semantics::collect`].
    pub(crate) fn retain(
        &mut self,
        live: &[bool],
        map: impl Fn(&PolicyNode) -> PolicyNode,
        mark: impl Fn((NodeId, NodeId)) -> (NodeId, NodeId),
    ) {
        let marks = std::mem::take(&mut self.marks);
        let nodes = std::mem::take(&mut self.nodes);
        for (i, node) in nodes.iter().enumerate().filter(|(i, _)| live[*i]) {
            self.nodes.push(map(node));
            self.marks.push(marks.get(i).copied().flatten().map(&mark));
        }
    }

    /// For a marker: the remainder it was planned at and the remainder its silent step
    /// (a `test`, a `wait_for` that held, a `report`) leads to.
    #[must_use]
    pub fn mark(&self, p: PolicyId) -> Option<(NodeId, NodeId)> {
        self.marks.get(p as usize).copied().flatten()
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

impl SolveConfig {
    /// Planning `prog` to `horizon` over the program's own reward (`reward leaves` collected
    /// at the leaves), undiscounted, memoised, with `solve`'s default node budget; set the
    /// other fields with struct update syntax.
    #[must_use]
    pub fn for_program(prog: &Program, horizon: u32) -> SolveConfig {
        let (leaves, reward) = match &prog.reward {
            Some((leaves, r)) => (*leaves, Some(r.clone())),
            None => (false, None),
        };
        SolveConfig {
            horizon,
            reward,
            leaves,
            discount: 1.0,
            budget: crate::solve_exec::DEFAULT_SOLVE_BUDGET,
            memo: true,
        }
    }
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

/// A configuration's value: Q (excluding the reward of its own state), success, policy, and
/// `low`: the smallest depth of a configuration still being expanded where a loop without
/// an action below was cut ([`NO_CUT`] when none), so a value that depends on a cut above it
/// is not memoised.
#[derive(Clone, Copy, Debug)]
struct Res {
    q: f64,
    p: f64,
    policy: PolicyId,
    low: u32,
}

/// `Res::low` of a value that depends on no cut loop.
const NO_CUT: u32 = u32::MAX;

type Key = (NodeId, State, u32);

/// The planner for one `solve`.
///
/// With memoisation, values are kept per (remainder, state, horizon), expansions (the
/// transitions with their outcomes and successor states) per (remainder, state), and rewards
/// per state; policy nodes are then shared. Without it nothing is kept: the policy nodes of
/// alternatives that lose are dropped as soon as they lose.
pub struct Solver<'a, 'p> {
    sem: &'a mut Semantics<'p>,
    cfg: SolveConfig,
    /// The policy arena.
    pub policies: &'a mut Policies,
    memo: HashMap<Key, Res>,
    expansions: HashMap<(NodeId, State), Rc<Expansion>>,
    rewards: HashMap<State, f64>,
    /// Configurations being expanded that took a silent step (a loop without an action
    /// comes back to one of them), with their depth and whether they may stop.
    open: HashMap<Key, (u32, bool)>,
    /// The policies of the children of the alternatives being compared, as a stack.
    kids: Vec<PolicyId>,
    stats: SolveStats,
    depth: u32,
    stop: PolicyId,
    fail: PolicyId,
    horizon: PolicyId,
    /// The frame the reward is evaluated in, kept to save an allocation per state.
    frame: Vec<Value>,
    /// A buffer for a configuration's transitions.
    trs: Vec<crate::trans::Tr>,
    /// Expansion buffers to reuse (without memo, an expansion lives only while its
    /// configuration is expanded).
    pool: Vec<Expansion>,
    /// The reward, compiled.
    reward: Option<crate::code::Code>,
    /// The reward compiled as a number, when it has that form (else `reward` runs).
    reward_num: Option<crate::code::Num>,
    /// Per remainder, its expansions by the answers to their questions.
    recipes: recipe::Recipes<'p>,
    /// Buffers for expansions: spare state vectors, an action frame.
    bufs: expansion::Bufs,
    /// Branch vectors of dropped policy nodes.
    branches: reuse::BranchPool,
}

/// The deepest `solve` recursion (configurations on one path of the plan, silent steps
/// included): the stack grows as needed (about 2.5 KB a level), so this bounds memory.
pub const MAX_DEPTH: u32 = 200_000;

/// Every this many levels of recursion, the stack is checked and grown when short.
const GROW_EVERY: u32 = 32;
/// The stack left that triggers growing: enough for [`GROW_EVERY`] levels.
const RED_ZONE: usize = 512 * 1024;
/// The size of each new stack segment.
const SEGMENT: usize = 8 * 1024 * 1024;

/// An expansion in use: shared with the table when memoising, else owned.
enum Held {
    Shared(Rc<Expansion>),
    Owned(Expansion),
}

impl std::ops::Deref for Held {
    type Target = Expansion;
    fn deref(&self) -> &Expansion {
        match self {
            Held::Shared(e) => e,
            Held::Owned(e) => e,
        }
    }
}

/// The best alternative so far of one expansion.
struct Best {
    res: Res,
    /// The alternative, or `None` for stopping.
    alt: Option<usize>,
    /// Where its policy nodes start in the arena.
    pol: usize,
}

impl<'a, 'p> Solver<'a, 'p> {
    /// A solver over `sem`'s program, writing policies into `policies`.
    pub fn new(sem: &'a mut Semantics<'p>, policies: &'a mut Policies, cfg: SolveConfig) -> Self {
        let stop = policies.add(PolicyNode::Stop);
        let fail = policies.add(PolicyNode::Fail);
        let horizon = policies.add(PolicyNode::Horizon);
        let prog = sem.prog;
        Solver {
            sem,
            reward: cfg
                .reward
                .as_ref()
                .map(|e| crate::code::code(prog, &crate::inline::inline(prog, e))),
            reward_num: cfg
                .reward
                .as_ref()
                .and_then(|e| crate::code::num(prog, &crate::inline::inline(prog, e))),
            cfg,
            policies,
            memo: HashMap::default(),
            expansions: HashMap::default(),
            rewards: HashMap::default(),
            open: HashMap::default(),
            kids: Vec::new(),
            stats: SolveStats::default(),
            depth: 0,
            stop,
            fail,
            horizon,
            frame: Vec::new(),
            trs: Vec::new(),
            pool: Vec::new(),
            recipes: recipe::Recipes::default(),
            bufs: expansion::Bufs::default(),
            branches: reuse::BranchPool::default(),
        }
    }

    /// Plans for `(node, s)` with the configured horizon.
    pub fn solve(mut self, node: NodeId, s: &State) -> Result<Solution, RunError> {
        let was = std::mem::replace(&mut self.sem.searching, true);
        let r = self.value(node, s, self.cfg.horizon, false);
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

    /// The value of `(n, s)` with `h` actions left; `silent` when it was reached by a step
    /// that took no action (so it may close a loop).
    fn value(&mut self, n: NodeId, s: &State, h: u32, silent: bool) -> Result<Res, RunError> {
        if self.cfg.memo {
            if let Some(r) = self.memo.get(&(n, s.clone(), h)) {
                self.stats.cache_hits += 1;
                return Ok(*r);
            }
        }
        if silent && !self.open.is_empty() {
            if let Some(&(depth, fin)) = self.open.get(&(n, s.clone(), h)) {
                return self.cut(s, depth, fin);
            }
        }
        self.depth += 1;
        let r = if self.depth % GROW_EVERY == 0 {
            stacker::maybe_grow(RED_ZONE, SEGMENT, || self.expand(n, s, h))
        } else {
            self.expand(n, s, h)
        };
        self.depth -= 1;
        let mut r = r?;
        if r.low > self.depth {
            r.low = NO_CUT;
            if self.cfg.memo {
                self.memo.insert((n, s.clone(), h), r);
                self.stats.peak_table = self.stats.peak_table.max(self.memo.len());
            }
        }
        Ok(r)
    }

    /// The value of a loop without an action back to a configuration being expanded at
    /// `depth`: stopping there (failure when it may not stop).
    fn cut(&mut self, s: &State, depth: u32, fin: bool) -> Result<Res, RunError> {
        let (p, policy) = if fin {
            (1.0, self.stop)
        } else {
            (0.0, self.fail)
        };
        Ok(Res {
            q: self.leaf_q(s)?,
            p,
            policy,
            low: depth,
        })
    }

    /// The expansion of `(n, s)`, from the table when memoising, else built in a buffer
    /// from the pool (given back by [`Solver::release`]).
    fn expansion(&mut self, n: NodeId, s: &State) -> Result<Held, RunError> {
        if self.cfg.memo {
            if let Some(e) = self.expansions.get(&(n, s.clone())) {
                return Ok(Held::Shared(e.clone()));
            }
        }
        let mut e = self.pool.pop().unwrap_or_default();
        let r = self.expand_into(n, s, &mut e);
        if !self.cfg.memo {
            return match r {
                Ok(()) => Ok(Held::Owned(e)),
                Err(err) => {
                    self.pool.push(e);
                    Err(err)
                }
            };
        }
        r?;
        let e = Rc::new(e);
        self.expansions.insert((n, s.clone()), e.clone());
        Ok(Held::Shared(e))
    }

    /// Writes the expansion of `(n, s)` into `e`, by its recipe when it has one.
    fn expand_into(&mut self, n: NodeId, s: &State, e: &mut Expansion) -> Result<(), RunError> {
        let frame = &mut self.bufs.frame;
        let got = self
            .recipes
            .stop_or_trans(self.sem, n, s, &mut self.trs, frame)?;
        let found = match got {
            recipe::Got::Leaf(i) => self.recipes.leaf(i),
            recipe::Got::Fresh(fin) => (fin, &self.trs[..], &[][..]),
        };
        expansion::expand(self.sem, found, s, e, &mut self.bufs)
    }

    /// Gives an owned expansion's buffers back to the pool.
    fn release(&mut self, ex: Held) {
        if let Held::Owned(e) = ex {
            self.pool.push(e);
        }
    }

    /// Counts a configuration expanded at the current depth: an error past the budget or
    /// the deepest recursion.
    fn count(&mut self) -> Result<(), RunError> {
        self.stats.nodes += 1;
        if self.stats.nodes > self.cfg.budget {
            return Err(RunError::new(format!("`solve` used up its budget of {} nodes", self.cfg.budget))
                .with_hint("raise it with `solve (horizon: H, budget: N)`, lower the horizon, or constrain the body"));
        }
        if self.depth > MAX_DEPTH {
            return Err(RunError::new(format!(
                "`solve` nests deeper than its limit of {MAX_DEPTH} steps on one path of the plan"
            ))
            .with_hint("lower the horizon, or split the body into several `solve` statements"));
        }
        Ok(())
    }

    /// What [`Solver::value`] gives for a configuration in state `s` with no action left,
    /// without memo (nothing to look up or keep): a leaf at the horizon, counted one level
    /// down, without the recursion.
    fn at_horizon(&mut self, s: &State) -> Result<Res, RunError> {
        self.depth += 1;
        let counted = self.count();
        self.depth -= 1;
        counted?;
        self.leaf(s, self.horizon, 1.0)
    }

    fn expand(&mut self, n: NodeId, s: &State, h: u32) -> Result<Res, RunError> {
        self.count()?;
        if h == 0 {
            return self.leaf(s, self.horizon, 1.0);
        }
        let ex = self.expansion(n, s)?;
        if ex.alts.is_empty() {
            let fin = ex.fin;
            self.release(ex);
            return match fin {
                true => self.leaf(s, self.stop, 1.0),
                false => self.leaf(s, self.fail, 0.0),
            };
        }
        let key = ex
            .alts
            .iter()
            .any(Alt::is_silent)
            .then(|| (n, s.clone(), h));
        let opened = match &key {
            Some(k) => self.open.insert(k.clone(), (self.depth, ex.fin)).is_none(),
            None => false,
        };
        let r = self.best(n, &ex, s, h);
        self.release(ex);
        if let (true, Some(k)) = (opened, &key) {
            self.open.remove(k);
        }
        r
    }

    /// A configuration that ends the plan with `policy` and success probability `p`.
    fn leaf(&mut self, s: &State, policy: PolicyId, p: f64) -> Result<Res, RunError> {
        Ok(Res {
            q: self.leaf_q(s)?,
            p,
            policy,
            low: NO_CUT,
        })
    }

    /// The best alternative of an expansion (which has at least one transition), stopping
    /// first when the configuration may stop, with its policy node.
    fn best(&mut self, n: NodeId, ex: &Expansion, s: &State, h: u32) -> Result<Res, RunError> {
        let kids0 = self.kids.len();
        let mut best = match ex.fin {
            true => Some(Best {
                res: self.leaf(s, self.stop, 1.0)?,
                alt: None,
                pol: self.policies.nodes.len(),
            }),
            false => None,
        };
        let mut low = NO_CUT;
        // R(s), once a successor that is `s` itself needed it.
        let mut here = None;
        for (i, alt) in ex.alts.iter().enumerate() {
            let pol = self.policies.nodes.len();
            let kids = self.kids.len();
            let r = match self.alternative(ex, alt, s, h, &mut here) {
                Ok(r) => r,
                Err(e) => {
                    self.kids.truncate(kids0);
                    return Err(e);
                }
            };
            low = low.min(r.low);
            match &best {
                Some(b) if !better(&r, &b.res) => {
                    // A loser: its children's policies go (nothing shares them without memo).
                    self.kids.truncate(kids);
                    if !self.cfg.memo {
                        let len = self.policies.nodes.len();
                        self.drop_policies(pol, len);
                    }
                }
                _ => {
                    let start = match best {
                        Some(b) => {
                            self.kids.drain(kids0..kids);
                            if !self.cfg.memo {
                                self.compact(b.pol, pol, kids0);
                            }
                            b.pol
                        }
                        None => pol,
                    };
                    best = Some(Best {
                        res: r,
                        alt: Some(i),
                        pol: start,
                    });
                }
            }
        }
        let b = best.expect("an expansion with a transition has a best alternative");
        let policy = match b.alt {
            Some(i) => self.policy_node(n, ex, &ex.alts[i], kids0),
            None => self.stop,
        };
        self.kids.truncate(kids0);
        Ok(Res {
            policy,
            low,
            ..b.res
        })
    }

    /// Drops the policy nodes in `to..from` and moves the later ones down, renumbering the
    /// references to them (in the arena and on the kids stack from `kids`).
    fn compact(&mut self, to: usize, from: usize, kids: usize) {
        if to == from {
            return;
        }
        let (from_id, d) = (from as PolicyId, (from - to) as PolicyId);
        let shift = |x: &mut PolicyId| {
            if *x >= from_id {
                *x -= d;
            }
        };
        self.drop_policies(to, from);
        for p in &mut self.policies.nodes[to..] {
            match p {
                PolicyNode::Act { branches, .. } => {
                    branches.iter_mut().for_each(|b| shift(&mut b.next));
                }
                PolicyNode::Marker(n) | PolicyNode::Wait { next: n, .. } => shift(n),
                PolicyNode::Chance { heads, tails, .. } => {
                    shift(heads);
                    shift(tails);
                }
                PolicyNode::Stop | PolicyNode::Fail | PolicyNode::Horizon => {}
            }
        }
        self.kids[kids..].iter_mut().for_each(shift);
    }

    /// Drops the policy nodes in `start..end`, keeping their buffers.
    fn drop_policies(&mut self, start: usize, end: usize) {
        let spare = &mut self.bufs.spare;
        self.policies
            .remove((start, end), spare, &mut self.branches);
    }

    /// The value of one alternative; its children's policies are pushed on `kids`; `here`
    /// is R(s) once worked out (see [`Solver::successor_reward`]).
    fn alternative(
        &mut self,
        ex: &Expansion,
        alt: &Alt,
        s: &State,
        h: u32,
        here: &mut Option<f64>,
    ) -> Result<Res, RunError> {
        match alt {
            Alt::Act { outs, next, .. } => {
                let g = self.cfg.discount;
                let (mut q, mut p, mut low) = (0.0, 0.0, NO_CUT);
                let last = h == 1 && !self.cfg.memo;
                for (_, prob, after) in ex.outs_of(*outs) {
                    let r = match last {
                        true => self.at_horizon(after)?,
                        false => self.value(*next, after, h - 1, false)?,
                    };
                    let v = self.successor_reward(after, s, here)? + r.q;
                    q += prob * g * v;
                    p += prob * r.p;
                    low = low.min(r.low);
                    self.kids.push(r.policy);
                }
                Ok(Res {
                    q,
                    p,
                    policy: 0,
                    low,
                })
            }
            Alt::Silent(next) => {
                let r = self.value(*next, s, h, true)?;
                self.kids.push(r.policy);
                Ok(r)
            }
            Alt::Wait { after, next, .. } => {
                let r = self.value(*next, after, h, true)?;
                self.kids.push(r.policy);
                Ok(r)
            }
            Alt::Chance { p, heads, tails } => {
                let a = self.value(*heads, s, h, true)?;
                self.kids.push(a.policy);
                let b = self.value(*tails, s, h, true)?;
                self.kids.push(b.policy);
                Ok(Res {
                    q: p * a.q + (1.0 - p) * b.q,
                    p: p * a.p + (1.0 - p) * b.p,
                    policy: 0,
                    low: a.low.min(b.low),
                })
            }
        }
    }

    /// The policy node of the winning alternative of `(n, _)`, whose children's policies
    /// are on `kids` from `k`.
    fn policy_node(&mut self, n: NodeId, ex: &Expansion, alt: &Alt, k: usize) -> PolicyId {
        let kids = &self.kids[k..];
        let node = match alt {
            Alt::Act {
                action,
                args,
                next,
                outs,
            } => PolicyNode::Act {
                action: *action,
                args: args.clone(),
                branches: {
                    let mut b = self.branches.take();
                    b.extend(ex.outs_of(*outs).iter().zip(kids).map(
                        |((outcome, prob, after), kid)| Branch {
                            outcome: *outcome,
                            prob: *prob,
                            after: after.clone(),
                            node: *next,
                            next: *kid,
                        },
                    ));
                    b
                },
            },
            Alt::Silent(_) => PolicyNode::Marker(kids[0]),
            Alt::Wait { step, after, next } => PolicyNode::Wait {
                step: step.clone(),
                after: after.clone(),
                node: *next,
                next: kids[0],
            },
            Alt::Chance { p, .. } => PolicyNode::Chance {
                p: *p,
                heads: kids[0],
                tails: kids[1],
            },
        };
        let mark = match alt {
            Alt::Silent(next) => Some((n, *next)),
            _ => None,
        };
        self.policies.add_marked(node, mark)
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

/// The number of distinct nodes of the policy at `root` ([`PolicyDag`]): the same policy
/// has the same size with and without memoisation.
#[must_use]
pub fn policy_size(policies: &Policies, root: PolicyId) -> usize {
    PolicyDag::new(policies, root).len()
}
