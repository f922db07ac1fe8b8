//! Collecting what an online run can no longer reach. Remainders, frames, `search` plans and
//! `solve` policies are interned in tables that only grow; a run that loops for hours (a
//! courier serving requests all day, a soccer match) would grow them without bound. Between
//! two steps, [`Semantics::collect`] keeps what the current configuration reaches (its
//! remainder, the frames, plans and policies that remainder and those policies name) and
//! drops the rest, renumbering what stays in its old order. Nothing a run computes depends
//! on the numbers themselves, so a run with collection makes the same trace as one without
//! (tested in `runtime/tests/collect.rs`).

use crate::dt::{PolicyId, PolicyNode};
use crate::node::{EnvId, Node, NodeId, PolicyPos};
use crate::trans::{Semantics, Step};

/// What stays, per table (indexed by the old id).
struct Live {
    nodes: Vec<bool>,
    envs: Vec<bool>,
    pols: Vec<bool>,
    plans: Vec<bool>,
}

/// Old id to new id, per table (`u32::MAX` for what is dropped).
pub(crate) struct Renumber {
    nodes: Vec<u32>,
    envs: Vec<u32>,
    pols: Vec<u32>,
    plans: Vec<u32>,
}

/// New ids in old order: the rank of each kept entry among the kept ones.
fn ranks(live: &[bool]) -> Vec<u32> {
    let mut next = 0;
    live.iter()
        .map(|&l| {
            let id = if l { next } else { u32::MAX };
            next += u32::from(l);
            id
        })
        .collect()
}

impl Renumber {
    /// The new id of a kept remainder.
    pub(crate) fn node(&self, n: NodeId) -> NodeId {
        self.nodes[n as usize]
    }

    /// The new id of a kept frame, or `None` when it is dropped.
    pub(crate) fn env(&self, e: EnvId) -> Option<EnvId> {
        Some(self.envs[e as usize]).filter(|&e| e != u32::MAX)
    }

    fn kept_env(&self, e: EnvId) -> EnvId {
        self.envs[e as usize]
    }

    fn pol(&self, p: PolicyId) -> PolicyId {
        self.pols[p as usize]
    }

    /// A node with every id in it renumbered.
    pub(crate) fn in_node(&self, n: Node) -> Node {
        match n {
            Node::Nil => Node::Nil,
            Node::List { list, pos, env } => Node::List {
                list,
                pos,
                env: self.kept_env(env),
            },
            Node::Stmt { stmt, env } => Node::Stmt {
                stmt,
                env: self.kept_env(env),
            },
            Node::Seq(a, b) => Node::Seq(self.node(a), self.node(b)),
            Node::Conc(a, b) => Node::Conc(self.node(a), self.node(b)),
            Node::PConc(a, b) => Node::PConc(self.node(a), self.node(b)),
            Node::WithCtrl { stmt, env, body } => Node::WithCtrl {
                stmt,
                env: self.kept_env(env),
                body: self.node(body),
            },
            Node::Policy(p) => Node::Policy(PolicyPos {
                env: self.kept_env(p.env),
                pol: self.pol(p.pol),
                ..p
            }),
            Node::Planned {
                stmt,
                env,
                plan,
                pos,
            } => Node::Planned {
                stmt,
                env: self.kept_env(env),
                plan: self.plans[plan as usize],
                pos,
            },
        }
    }

    /// A step with its frame renumbered.
    pub(crate) fn in_step(&self, s: &Step) -> Step {
        match s {
            Step::Wait(stmt, env) => Step::Wait(*stmt, self.kept_env(*env)),
            other => other.clone(),
        }
    }

    /// A policy node with every id in it renumbered.
    pub(crate) fn in_policy(&self, p: &PolicyNode) -> PolicyNode {
        let mut p = p.clone();
        match &mut p {
            PolicyNode::Stop | PolicyNode::Horizon | PolicyNode::Fail => {}
            PolicyNode::Act { branches, .. } => {
                for b in branches {
                    b.node = self.node(b.node);
                    b.next = self.pol(b.next);
                }
            }
            PolicyNode::Marker(n) => *n = self.pol(*n),
            PolicyNode::Chance { heads, tails, .. } => {
                *heads = self.pol(*heads);
                *tails = self.pol(*tails);
            }
            PolicyNode::Wait {
                step, node, next, ..
            } => {
                *step = self.in_step(step);
                *node = self.node(*node);
                *next = self.pol(*next);
            }
        }
        p
    }
}

impl Semantics<'_> {
    /// How many entries the tables hold (remainders, frames, policy nodes and plans): what
    /// [`Semantics::collect`] can shrink.
    #[must_use]
    pub fn table_size(&self) -> usize {
        self.nodes.len() + self.nodes.env_count() + self.policies.nodes.len() + self.plans.len()
    }

    /// Drops every remainder, frame, plan and policy node that `roots` cannot reach and
    /// renumbers the rest in order; `roots` are renumbered in place. Call it only between
    /// steps, with every remainder still in use among `roots`.
    pub fn collect(&mut self, roots: &mut [NodeId]) {
        let live = self.mark(roots);
        let r = Renumber {
            nodes: ranks(&live.nodes),
            envs: ranks(&live.envs),
            pols: ranks(&live.pols),
            plans: ranks(&live.plans),
        };
        self.nodes.retain(&live.nodes, &live.envs, |n| r.in_node(n));
        self.policies.retain(
            &live.pols,
            |p| r.in_policy(p),
            |(a, b)| (r.node(a), r.node(b)),
        );
        let mut kept = live.plans.iter();
        self.plans.retain(|_| kept.next().copied().unwrap_or(false));
        for plan in &mut self.plans {
            for s in &mut plan.steps {
                s.step = r.in_step(&s.step);
                s.next = r.node(s.next);
            }
        }
        self.renumbered(&r);
        for n in roots {
            *n = r.node(*n);
        }
    }

    /// What `roots` reach, through remainders and the policies they execute (whose
    /// branches and markers name remainders again) until nothing new is found.
    fn mark(&self, roots: &[NodeId]) -> Live {
        let mut live = Live {
            nodes: vec![false; self.nodes.len()],
            envs: vec![false; self.nodes.env_count()],
            pols: vec![false; self.policies.nodes.len()],
            plans: vec![false; self.plans.len()],
        };
        // Nil and the empty frame are made first and always stay at 0.
        live.envs[0] = true;
        let mut nodes: Vec<NodeId> = roots.to_vec();
        nodes.push(0);
        let mut pols: Vec<PolicyId> = Vec::new();
        while !nodes.is_empty() || !pols.is_empty() {
            while let Some(n) = nodes.pop() {
                self.mark_node(n, &mut live, &mut nodes, &mut pols);
            }
            while let Some(p) = pols.pop() {
                self.mark_policy(p, &mut live, &mut nodes, &mut pols);
            }
        }
        live
    }

    fn mark_node(&self, n: NodeId, live: &mut Live, nodes: &mut Vec<NodeId>, pols: &mut Vec<u32>) {
        if std::mem::replace(&mut live.nodes[n as usize], true) {
            return;
        }
        match self.nodes.get(n) {
            Node::Nil => {}
            Node::List { env, .. } | Node::Stmt { env, .. } => live.envs[env as usize] = true,
            Node::Seq(a, b) | Node::Conc(a, b) | Node::PConc(a, b) => nodes.extend([a, b]),
            Node::WithCtrl { env, body, .. } => {
                live.envs[env as usize] = true;
                nodes.push(body);
            }
            Node::Policy(p) => {
                live.envs[p.env as usize] = true;
                pols.push(p.pol);
            }
            Node::Planned { env, plan, .. } => {
                live.envs[env as usize] = true;
                if !std::mem::replace(&mut live.plans[plan as usize], true) {
                    for s in &self.plans[plan as usize].steps {
                        mark_step(&s.step, live);
                        nodes.push(s.next);
                    }
                }
            }
        }
    }

    fn mark_policy(
        &self,
        p: PolicyId,
        live: &mut Live,
        nodes: &mut Vec<NodeId>,
        pols: &mut Vec<u32>,
    ) {
        if std::mem::replace(&mut live.pols[p as usize], true) {
            return;
        }
        if let Some((a, b)) = self.policies.mark(p) {
            nodes.extend([a, b]);
        }
        match &self.policies.nodes[p as usize] {
            PolicyNode::Stop | PolicyNode::Horizon | PolicyNode::Fail => {}
            PolicyNode::Act { branches, .. } => {
                for b in branches {
                    nodes.push(b.node);
                    pols.push(b.next);
                }
            }
            PolicyNode::Marker(n) => pols.push(*n),
            PolicyNode::Chance { heads, tails, .. } => pols.extend([*heads, *tails]),
            PolicyNode::Wait {
                step, node, next, ..
            } => {
                mark_step(step, live);
                nodes.push(*node);
                pols.push(*next);
            }
        }
    }
}

fn mark_step(s: &Step, live: &mut Live) {
    if let Step::Wait(_, env) = s {
        live.envs[*env as usize] = true;
    }
}
