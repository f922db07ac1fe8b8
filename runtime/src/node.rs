//! Program remainders: hash-consed nodes, so equal remainders are equal ids.

use crate::ir::{ListId, StmtId};
use crate::value::Value;
use rustc_hash::FxHashMap as HashMap;
use std::sync::Arc;

/// A hash-consed program remainder.
pub type NodeId = u32;
/// A hash-consed frame of local values.
pub type EnvId = u32;

/// What remains of a program.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// Nothing: final.
    Nil,
    /// The statements of a list from `pos` on, with a frame.
    List {
        /// The list.
        list: ListId,
        /// The first statement still to run.
        pos: u32,
        /// The frame.
        env: EnvId,
    },
    /// One statement with a frame.
    Stmt {
        /// The statement.
        stmt: StmtId,
        /// The frame.
        env: EnvId,
    },
    /// The first, then the second.
    Seq(NodeId, NodeId),
    /// Interleaving.
    Conc(NodeId, NodeId),
    /// The first has priority over the second.
    PConc(NodeId, NodeId),
    /// The body may step only while the condition of `with_ctrl` statement `stmt` holds.
    WithCtrl {
        /// The `with_ctrl` statement (for its condition).
        stmt: StmtId,
        /// The frame of the condition.
        env: EnvId,
        /// What remains of the body.
        body: NodeId,
    },
    /// A `solve` whose policy is being executed.
    Policy(PolicyPos),
    /// A `search` whose plan is being executed: plan `plan`, step `pos` next.
    Planned {
        /// The search statement (for its budget and place).
        stmt: StmtId,
        /// The frame of the statement.
        env: EnvId,
        /// The plan.
        plan: u32,
        /// The next step of the plan.
        pos: u32,
    },
}

/// Executing the policy of a `solve` (see `dt`): the statement, its frame, the policy node
/// and the horizon left; `after` is set once the node's action has been done and the branch
/// matching the observed state is still to be chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct PolicyPos {
    /// The `solve` statement.
    pub stmt: StmtId,
    /// Its frame.
    pub env: EnvId,
    /// The policy node.
    pub pol: u32,
    /// Agent actions left.
    pub h: u32,
    /// The node's action has been done.
    pub after: bool,
}

/// The tables of nodes and frames.
#[derive(Debug, Default)]
pub struct Nodes {
    nodes: Vec<Node>,
    ids: HashMap<Node, NodeId>,
    envs: Vec<Arc<[Value]>>,
    env_ids: HashMap<Arc<[Value]>, EnvId>,
}

impl Nodes {
    /// Empty tables.
    #[must_use]
    pub fn new() -> Self {
        let mut n = Nodes::default();
        n.intern(Node::Nil);
        n.env(Vec::new());
        n
    }

    /// The id of a node (the same id for equal nodes).
    pub fn intern(&mut self, node: Node) -> NodeId {
        if let Some(id) = self.ids.get(&node) {
            return *id;
        }
        let id = self.nodes.len() as NodeId;
        self.nodes.push(node);
        self.ids.insert(node, id);
        id
    }

    /// The node with this id.
    #[must_use]
    pub fn get(&self, id: NodeId) -> Node {
        self.nodes[id as usize]
    }

    /// The id of a frame.
    pub fn env(&mut self, values: Vec<Value>) -> EnvId {
        self.env_of(&values)
    }

    /// The id of a frame, from its values (copied only when the frame is new).
    pub fn env_of(&mut self, values: &[Value]) -> EnvId {
        if let Some(id) = self.env_ids.get(values) {
            return *id;
        }
        let values: Arc<[Value]> = Arc::from(values);
        let id = self.envs.len() as EnvId;
        self.envs.push(values.clone());
        self.env_ids.insert(values, id);
        id
    }

    /// The values of a frame.
    #[must_use]
    pub fn env_values(&self, id: EnvId) -> &Arc<[Value]> {
        &self.envs[id as usize]
    }

    /// `a` then `b`, simplified when either is `Nil`. Sequences nest to the right (the
    /// first part of a `Seq` is never a `Seq`), so a remainder a million calls deep is a
    /// spine that Trans and Final walk in a loop.
    pub fn seq(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.get(a), self.get(b)) {
            (Node::Nil, _) => b,
            (_, Node::Nil) => a,
            (Node::Seq(..), _) => self.seq_spine(a, b),
            _ => self.intern(Node::Seq(a, b)),
        }
    }

    /// `a; b` for a sequence `a`: the parts of `a` in front of `b` (`(x; y); b` is
    /// `x; (y; b)`, which has the same transitions in the same order).
    fn seq_spine(&mut self, a: NodeId, b: NodeId) -> NodeId {
        let mut parts = Vec::new();
        let mut last = a;
        while let Node::Seq(p, q) = self.get(last) {
            parts.push(p);
            last = q;
        }
        let mut acc = self.intern(Node::Seq(last, b));
        for p in parts.into_iter().rev() {
            acc = self.intern(Node::Seq(p, acc));
        }
        acc
    }

    /// How many frames exist.
    #[must_use]
    pub fn env_count(&self) -> usize {
        self.envs.len()
    }

    /// Keeps the nodes and frames marked live, in their order, each node rewritten by `map`
    /// (which renumbers the ids in it); used by [`crate::trans::Semantics::collect`].
    pub(crate) fn retain(&mut self, nodes: &[bool], envs: &[bool], map: impl Fn(Node) -> Node) {
        let old = std::mem::take(&mut self.nodes);
        self.ids.clear();
        for (node, _) in old.into_iter().zip(nodes).filter(|(_, l)| **l) {
            let node = map(node);
            self.ids.insert(node, self.nodes.len() as NodeId);
            self.nodes.push(node);
        }
        let old = std::mem::take(&mut self.envs);
        self.env_ids.clear();
        for (values, _) in old.into_iter().zip(envs).filter(|(_, l)| **l) {
            self.env_ids
                .insert(values.clone(), self.envs.len() as EnvId);
            self.envs.push(values);
        }
    }

    /// How many nodes exist (for statistics).
    #[must_use]
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when only `Nil` exists.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.nodes.len() <= 1
    }
}
