//! A policy as a DAG: each distinct sub-policy once, children referenced by index, so a
//! policy whose subtrees repeat (as memoised plans share them) is written in its distinct
//! size, not unrolled into a tree.

use super::{Policies, PolicyId, PolicyNode};
use crate::ir::ActionId;
use crate::value::Value;
use rustc_hash::FxHashMap as HashMap;
use std::hash::{Hash, Hasher};
use std::sync::Arc;

/// A node of a [`PolicyDag`]; children are indices into [`PolicyDag::nodes`].
#[derive(Clone, Debug, PartialEq)]
pub enum DagNode {
    /// The plan ends: the body may stop here.
    Stop,
    /// No legal step: the branch fails.
    Fail,
    /// The horizon is used up.
    Horizon,
    /// Do an action, then follow the branch of the outcome observed.
    Act {
        /// The action.
        action: ActionId,
        /// Its arguments.
        args: Arc<[Value]>,
        /// One branch per possible outcome.
        branches: Vec<DagBranch>,
    },
    /// A silent step (`test`, `report`) re-checked when executed.
    Test(u32),
    /// `wait_for`: time advances.
    Wait(u32),
    /// `prob p`: nature takes `heads` with probability `p`.
    Chance {
        /// The probability of `heads`.
        p: f64,
        /// The first branch.
        heads: u32,
        /// The second branch.
        tails: u32,
    },
}

/// One branch of an action in a [`PolicyDag`].
#[derive(Clone, Debug, PartialEq)]
pub struct DagBranch {
    /// The outcome's index, for stochastic actions.
    pub outcome: Option<usize>,
    /// Its probability.
    pub prob: f64,
    /// What follows.
    pub next: u32,
}

impl Eq for DagNode {}

impl Hash for DagNode {
    fn hash<H: Hasher>(&self, h: &mut H) {
        std::mem::discriminant(self).hash(h);
        match self {
            DagNode::Stop | DagNode::Fail | DagNode::Horizon => {}
            DagNode::Act {
                action,
                args,
                branches,
            } => {
                (action, args).hash(h);
                for b in branches {
                    (b.outcome, b.prob.to_bits(), b.next).hash(h);
                }
            }
            DagNode::Test(n) | DagNode::Wait(n) => n.hash(h),
            DagNode::Chance { p, heads, tails } => (p.to_bits(), heads, tails).hash(h),
        }
    }
}

/// A policy with every distinct sub-policy once. The root is node 0 and every node comes
/// before its children, so the DAG can be read top down.
#[derive(Clone, Debug, Default)]
pub struct PolicyDag {
    /// The distinct nodes, the root first.
    pub nodes: Vec<DagNode>,
}

impl PolicyDag {
    /// The DAG of the policy at `root` in `ps`: structurally equal sub-policies become one
    /// node (whether or not the planner shared them).
    #[must_use]
    pub fn new(ps: &Policies, root: PolicyId) -> Self {
        let (canon, top) = intern_all(ps, root);
        PolicyDag {
            nodes: preorder(&canon, top),
        }
    }

    /// The number of distinct nodes.
    #[must_use]
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the DAG has no node (never, for a planned policy).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The size of the policy unrolled as a tree (every node counted once per path that
    /// reaches it); saturates at `usize::MAX`.
    #[must_use]
    pub fn tree_size(&self) -> usize {
        let mut size = vec![1usize; self.nodes.len()];
        // Children come after their parents, so a reverse sweep sees children first.
        for i in (0..self.nodes.len()).rev() {
            let kids: usize = children(&self.nodes[i])
                .iter()
                .fold(0usize, |acc, &c| acc.saturating_add(size[c as usize]));
            size[i] = size[i].saturating_add(kids);
        }
        size.first().copied().unwrap_or(0)
    }

    /// How many parents refer to each node (the root counts one, for its caller).
    #[must_use]
    pub fn references(&self) -> Vec<u32> {
        let mut refs = vec![0u32; self.nodes.len()];
        if let Some(r) = refs.first_mut() {
            *r = 1;
        }
        for n in &self.nodes {
            for c in children(n) {
                refs[c as usize] = refs[c as usize].saturating_add(1);
            }
        }
        refs
    }
}

/// The children of a node, in order.
#[must_use]
pub fn children(n: &DagNode) -> Vec<u32> {
    match n {
        DagNode::Stop | DagNode::Fail | DagNode::Horizon => Vec::new(),
        DagNode::Act { branches, .. } => branches.iter().map(|b| b.next).collect(),
        DagNode::Test(c) | DagNode::Wait(c) => vec![*c],
        DagNode::Chance { heads, tails, .. } => vec![*heads, *tails],
    }
}

/// The children of an arena node.
fn arena_children(p: &PolicyNode) -> Vec<PolicyId> {
    match p {
        PolicyNode::Stop | PolicyNode::Fail | PolicyNode::Horizon => Vec::new(),
        PolicyNode::Act { branches, .. } => branches.iter().map(|b| b.next).collect(),
        PolicyNode::Marker(c) | PolicyNode::Wait { next: c, .. } => vec![*c],
        PolicyNode::Chance { heads, tails, .. } => vec![*heads, *tails],
    }
}

/// Interns every node reachable from `root`, children first (an explicit stack, so a policy
/// a million actions deep is fine): the canonical nodes in interning order, and the root's
/// index among them.
fn intern_all(ps: &Policies, root: PolicyId) -> (Vec<DagNode>, u32) {
    let mut canon: Vec<DagNode> = Vec::new();
    let mut index: HashMap<DagNode, u32> = HashMap::default();
    let mut done: HashMap<PolicyId, u32> = HashMap::default();
    let mut stack = vec![(root, false)];
    while let Some((p, expanded)) = stack.pop() {
        if done.contains_key(&p) {
            continue;
        }
        let node = &ps.nodes[p as usize];
        if !expanded {
            stack.push((p, true));
            let kids = arena_children(node);
            stack.extend(kids.into_iter().rev().map(|c| (c, false)));
            continue;
        }
        let c = canonical(node, &done);
        let next = canon.len() as u32;
        let id = *index.entry(c.clone()).or_insert(next);
        if id == next {
            canon.push(c);
        }
        done.insert(p, id);
    }
    (canon, done[&root])
}

/// An arena node with its children replaced by their canonical indices.
fn canonical(p: &PolicyNode, done: &HashMap<PolicyId, u32>) -> DagNode {
    let c = |x: &PolicyId| done[x];
    match p {
        PolicyNode::Stop => DagNode::Stop,
        PolicyNode::Fail => DagNode::Fail,
        PolicyNode::Horizon => DagNode::Horizon,
        PolicyNode::Act {
            action,
            args,
            branches,
        } => DagNode::Act {
            action: *action,
            args: args.clone(),
            branches: branches
                .iter()
                .map(|b| DagBranch {
                    outcome: b.outcome,
                    prob: b.prob,
                    next: c(&b.next),
                })
                .collect(),
        },
        PolicyNode::Marker(n) => DagNode::Test(c(n)),
        PolicyNode::Wait { next, .. } => DagNode::Wait(c(next)),
        PolicyNode::Chance { p, heads, tails } => DagNode::Chance {
            p: *p,
            heads: c(heads),
            tails: c(tails),
        },
    }
}

/// The canonical nodes renumbered in topological order from `top`: the reverse of a
/// depth-first post-order that visits children last to first, so every node comes before
/// its children and a node's first child's subtree comes right after it.
fn preorder(canon: &[DagNode], top: u32) -> Vec<DagNode> {
    let mut post: Vec<u32> = Vec::with_capacity(canon.len());
    let mut seen = vec![false; canon.len()];
    let mut stack = vec![(top, false)];
    while let Some((n, expanded)) = stack.pop() {
        if expanded {
            post.push(n);
            continue;
        }
        if std::mem::replace(&mut seen[n as usize], true) {
            continue;
        }
        stack.push((n, true));
        stack.extend(children(&canon[n as usize]).into_iter().map(|c| (c, false)));
    }
    post.reverse();
    let mut new_id = vec![u32::MAX; canon.len()];
    for (i, &old) in post.iter().enumerate() {
        new_id[old as usize] = i as u32;
    }
    post.iter()
        .map(|&old| renumber(&canon[old as usize], &new_id))
        .collect()
}

/// A node with its children renumbered.
fn renumber(n: &DagNode, new_id: &[u32]) -> DagNode {
    let r = |x: u32| new_id[x as usize];
    match n {
        DagNode::Act {
            action,
            args,
            branches,
        } => DagNode::Act {
            action: *action,
            args: args.clone(),
            branches: branches
                .iter()
                .map(|b| DagBranch {
                    next: r(b.next),
                    ..*b
                })
                .collect(),
        },
        DagNode::Test(c) => DagNode::Test(r(*c)),
        DagNode::Wait(c) => DagNode::Wait(r(*c)),
        DagNode::Chance { p, heads, tails } => DagNode::Chance {
            p: *p,
            heads: r(*heads),
            tails: r(*tails),
        },
        leaf => leaf.clone(),
    }
}
