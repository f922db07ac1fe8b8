//! Which statements and procedures may finish without taking a step (*Final* before any
//! *Trans*), as the check of recursion without a step needs it.
//!
//! The steps are actions, `test`, `let`, `report`, `wait_for` and `prob`'s coin; `fail` and
//! `whenever` never finish by themselves. `nil`, `star`, `while` and an `if` without `else`
//! may finish at once; the other statements finish when their parts do, and a call when the
//! procedure's body does. The procedures are solved together as a monotone system of
//! and/or conditions by propagation from what finishes at once: each condition is decided at
//! most once, so the work is linear in the size of the program.

use crate::ast::{Block, Else, Stmt, StmtKind};

/// How a statement may finish without a step.
pub(crate) enum Shape<'a> {
    /// It may finish at once.
    Finishes,
    /// It takes a step first, or never finishes.
    Steps,
    /// A call of the procedure with this name (or of an action, which steps).
    Call(&'a str),
    /// It finishes when one of its parts does (`choose`, `if ... else`).
    Any(Vec<Part<'a>>),
    /// It finishes when all of its parts do (`conc`, `pconc`, `loop`, `pick`, `with_ctrl`,
    /// `search`, `solve`).
    All(Vec<Part<'a>>),
}

/// A part of a statement.
pub(crate) enum Part<'a> {
    /// A block: it finishes when each of its statements does.
    Block(&'a Block),
    /// A statement (an `else if`).
    Stmt(&'a Stmt),
    /// A part that counts as finished (a `whenever` branch of a `pconc`).
    Finished,
}

/// The shape of `s`.
pub(crate) fn shape(s: &Stmt) -> Shape<'_> {
    match &s.node {
        StmtKind::Call { name, .. } => Shape::Call(&name.node),
        StmtKind::Nil | StmtKind::Star(_) | StmtKind::While { .. } => Shape::Finishes,
        StmtKind::If {
            otherwise: None, ..
        } => Shape::Finishes,
        StmtKind::If {
            then,
            otherwise: Some(other),
            ..
        } => Shape::Any(vec![Part::Block(then), else_part(other)]),
        StmtKind::Choose(bs) => Shape::Any(bs.iter().map(Part::Block).collect()),
        StmtKind::Conc(bs) => Shape::All(bs.iter().map(Part::Block).collect()),
        StmtKind::PConc(bs) => Shape::All(bs.iter().map(pconc_branch).collect()),
        StmtKind::Loop(b)
        | StmtKind::Pick { body: b, .. }
        | StmtKind::WithCtrl { body: b, .. }
        | StmtKind::Search { body: b, .. }
        | StmtKind::Solve { body: b, .. } => Shape::All(vec![Part::Block(b)]),
        StmtKind::Test(_)
        | StmtKind::WaitFor(_)
        | StmtKind::Let { .. }
        | StmtKind::Report(_)
        | StmtKind::Prob { .. }
        | StmtKind::Fail
        | StmtKind::Whenever { .. } => Shape::Steps,
    }
}

fn else_part(e: &Else) -> Part<'_> {
    match e {
        Else::Block(b) => Part::Block(b),
        Else::If(s) => Part::Stmt(s),
    }
}

/// A `pconc` ends when each branch has ended or is a `whenever`.
pub(crate) fn pconc_branch(b: &Block) -> Part<'_> {
    match b.node.as_slice() {
        [only] if matches!(only.node, StmtKind::Whenever { .. }) => Part::Finished,
        _ => Part::Block(b),
    }
}

/// Whether `b` may finish without a step; `procs` tells, for a name, whether that procedure
/// may (`None` for actions and unknown names, which step).
pub(crate) fn block_finishes(b: &Block, procs: &dyn Fn(&str) -> Option<bool>) -> bool {
    b.node.iter().all(|s| stmt_finishes(s, procs))
}

/// Whether `s` may finish without a step (see [`block_finishes`]).
pub(crate) fn stmt_finishes(s: &Stmt, procs: &dyn Fn(&str) -> Option<bool>) -> bool {
    let part = |p: &Part<'_>| match p {
        Part::Block(b) => block_finishes(b, procs),
        Part::Stmt(s) => stmt_finishes(s, procs),
        Part::Finished => true,
    };
    match shape(s) {
        Shape::Finishes => true,
        Shape::Steps => false,
        Shape::Call(name) => procs(name).unwrap_or(false),
        Shape::Any(parts) => parts.iter().any(part),
        Shape::All(parts) => parts.iter().all(part),
    }
}

/// Which of the procedures with these bodies may finish without a step; `callee` gives the
/// index of the procedure a name calls (`None` for actions and unknown names).
pub(crate) fn procs_finishing(
    bodies: &[&Block],
    callee: &dyn Fn(&str) -> Option<usize>,
) -> Vec<bool> {
    let mut sys = System {
        gates: Vec::new(),
        users: vec![Vec::new(); bodies.len()],
        ready: Vec::new(),
        callee,
    };
    let roots: Vec<usize> = bodies.iter().map(|b| sys.block(b, None)).collect();
    let mut root_of = vec![None; sys.gates.len()];
    for (p, &g) in roots.iter().enumerate() {
        root_of[g] = Some(p);
    }
    sys.solve(&root_of)
}

/// One condition: all or any of its children, how many children it still waits for (for
/// "all"), the condition it is part of, and whether it holds yet.
struct Gate {
    any: bool,
    waiting: usize,
    parent: Option<usize>,
    holds: bool,
}

struct System<'c> {
    gates: Vec<Gate>,
    /// For each procedure, the conditions that a call of it is part of (one per call).
    users: Vec<Vec<usize>>,
    /// Conditions with a child that holds, one entry per such child.
    ready: Vec<usize>,
    callee: &'c dyn Fn(&str) -> Option<usize>,
}

impl System<'_> {
    fn gate(&mut self, any: bool, children: usize, parent: Option<usize>) -> usize {
        let g = self.gates.len();
        // An "all" of nothing holds: it waits for one child, given at once.
        let waiting = if !any && children == 0 { 1 } else { children };
        self.gates.push(Gate {
            any,
            waiting,
            parent,
            holds: false,
        });
        if !any && children == 0 {
            self.ready.push(g);
        }
        g
    }

    fn block(&mut self, b: &Block, parent: Option<usize>) -> usize {
        let g = self.gate(false, b.node.len(), parent);
        for s in &b.node {
            self.stmt(s, g);
        }
        g
    }

    fn stmt(&mut self, s: &Stmt, parent: usize) {
        match shape(s) {
            Shape::Finishes => self.ready.push(parent),
            Shape::Steps => {}
            Shape::Call(name) => {
                if let Some(p) = (self.callee)(name) {
                    self.users[p].push(parent);
                }
            }
            Shape::Any(parts) => self.parts(true, &parts, parent),
            Shape::All(parts) => self.parts(false, &parts, parent),
        }
    }

    fn parts(&mut self, any: bool, parts: &[Part<'_>], parent: usize) {
        let g = self.gate(any, parts.len(), Some(parent));
        for p in parts {
            match p {
                Part::Block(b) => {
                    self.block(b, Some(g));
                }
                Part::Stmt(s) => self.stmt(s, g),
                Part::Finished => self.ready.push(g),
            }
        }
    }

    /// Propagates from the conditions that hold at once; gives each procedure's result.
    fn solve(mut self, root_of: &[Option<usize>]) -> Vec<bool> {
        let mut finishes = vec![false; self.users.len()];
        while let Some(g) = self.ready.pop() {
            let gate = &mut self.gates[g];
            if gate.holds {
                continue;
            }
            gate.waiting = gate.waiting.saturating_sub(1);
            if !gate.any && gate.waiting > 0 {
                continue;
            }
            gate.holds = true;
            if let Some(parent) = gate.parent {
                self.ready.push(parent);
            }
            if let Some(p) = root_of[g] {
                finishes[p] = true;
                self.ready.extend(std::mem::take(&mut self.users[p]));
            }
        }
        finishes
    }
}
