//! Which remainders can never be final, whatever the state: a statement list is not final
//! while a primitive action, `test`, `wait_for`, `prob`, `report`, `fail` or `whenever` is
//! still ahead of it (Final is false for each of them in every state, [`crate::final_`]).
//! The search asks Final only of the others, and Trans does not ask whether the first part of
//! a sequence (or the statement at the head of a list) has ended when it cannot have: that
//! saves evaluating the conditions, `pick` filters and call arguments Final would look at.
//!
//! The answer is an over-approximation of finality: `false` ("never final") only when the
//! structure rules it out; loops, conditionals, concurrency and executing plans or policies
//! are "maybe" and get the full Final.

use crate::ir::*;
use crate::node::{Node, NodeId, Nodes};

/// What is known of each remainder (of one node table) and each statement list.
#[derive(Debug, Default)]
pub(crate) struct NeverFinal {
    /// By node id: 0 not yet known, 1 never final, 2 maybe final.
    nodes: Vec<u8>,
    /// By list id, from its first statement: the same code.
    lists: Vec<u8>,
}

const UNKNOWN: u8 = 0;
const NEVER: u8 = 1;
const MAYBE: u8 = 2;
/// A list whose answer is being worked out (a procedure that calls itself): maybe.
const BUSY: u8 = 3;

impl NeverFinal {
    /// Whether remainder `n` is final in no state.
    pub(crate) fn never(&mut self, prog: &Program, nodes: &Nodes, n: NodeId) -> bool {
        let i = n as usize;
        if let Some(&k) = self.nodes.get(i) {
            if k != UNKNOWN {
                return k == NEVER;
            }
        }
        let never = self.node(prog, nodes, n);
        if self.nodes.len() <= i {
            self.nodes.resize(i + 1, UNKNOWN);
        }
        self.nodes[i] = if never { NEVER } else { MAYBE };
        never
    }

    fn node(&mut self, prog: &Program, nodes: &Nodes, n: NodeId) -> bool {
        match nodes.get(n) {
            Node::List { list, pos, .. } => self.from(prog, list, pos as usize),
            Node::Stmt { stmt, .. } => self.stmt(prog, stmt),
            Node::Seq(a, b) | Node::Conc(a, b) => {
                self.never(prog, nodes, a) || self.never(prog, nodes, b)
            }
            Node::WithCtrl { body, .. } => self.never(prog, nodes, body),
            Node::Nil | Node::PConc(..) | Node::Policy(_) | Node::Planned { .. } => false,
        }
    }

    /// Whether the statements of `list` from `pos` are final in no state.
    fn from(&mut self, prog: &Program, list: ListId, pos: usize) -> bool {
        let stmts = &prog.lists[list as usize];
        stmts[pos.min(stmts.len())..]
            .iter()
            .any(|s| self.stmt(prog, *s))
    }

    /// Whether `list` from its start is final in no state (memoised: procedure bodies).
    fn list(&mut self, prog: &Program, list: ListId) -> bool {
        let i = list as usize;
        if self.lists.len() <= i {
            self.lists.resize(prog.lists.len().max(i + 1), UNKNOWN);
        }
        match self.lists[i] {
            NEVER => return true,
            MAYBE | BUSY => return false,
            _ => {}
        }
        self.lists[i] = BUSY;
        let never = self.from(prog, list, 0);
        self.lists[i] = if never { NEVER } else { MAYBE };
        never
    }

    /// Whether statement `sid` is final in no state.
    pub(crate) fn stmt(&mut self, prog: &Program, sid: StmtId) -> bool {
        match &prog.stmts[sid as usize].0 {
            Stmt::Action(..)
            | Stmt::Test(_)
            | Stmt::WaitFor(_)
            | Stmt::Prob(..)
            | Stmt::Report(_)
            | Stmt::Fail
            | Stmt::Whenever(..) => true,
            Stmt::Call(p, _) => self.list(prog, prog.procs[*p as usize].body),
            Stmt::Choose(bs) => bs.iter().all(|b| self.list(prog, *b)),
            Stmt::Pick(_, _, _, body) | Stmt::Search(_, body) => self.list(prog, *body),
            Stmt::If(_, t, Some(e)) => self.list(prog, *t) && self.list(prog, *e),
            Stmt::If(_, _, None)
            | Stmt::While(..)
            | Stmt::Loop(_)
            | Stmt::Star(_)
            | Stmt::Conc(_)
            | Stmt::PConc(_)
            | Stmt::WithCtrl(..)
            | Stmt::Solve(..)
            | Stmt::Let(..)
            | Stmt::Nil => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trans::Semantics;

    /// Whether `main`'s body, from its first statement, is never final.
    fn never(text: &str) -> bool {
        let prog = crate::test_program(text);
        let mut sem = Semantics::new(&prog);
        let main = sem.call_node(prog.proc_named("main").unwrap(), Vec::new());
        NeverFinal::default().never(&prog, &sem.nodes, main)
    }

    #[test]
    fn a_body_with_an_action_ahead_is_never_final() {
        let m = "fluent n: int = 0\naction inc { effect { n := n + 1; } }\n";
        assert!(never(&format!("{m}proc main() {{ let k = 1; inc; }}")));
        assert!(never(&format!(
            "{m}proc two() {{ inc; }}\nproc main() {{ two(); }}"
        )));
        assert!(never(&format!(
            "{m}proc r(k: int) {{ choose {{ test k > 0; }} or {{ inc; r(k - 1); }} }}\nproc main() {{ r(3); }}"
        )));
        assert!(never(&format!(
            "{m}proc main() {{ if n > 0 {{ inc; }} else {{ test true; }} }}"
        )));
    }

    #[test]
    fn loops_conditionals_and_stars_may_be_final() {
        let m = "fluent n: int = 0\naction inc { effect { n := n + 1; } }\n";
        for body in [
            "while n < 3 { inc; }",
            "if n > 0 { inc; }",
            "star { inc; }",
            "choose { inc; } or { nil; }",
            "conc { inc; } and { inc; }",
        ] {
            assert!(!never(&format!("{m}proc main() {{ {body} }}")), "{body}");
        }
        // A procedure that may return at once, calling itself.
        assert!(!never(&format!(
            "{m}proc r(k: int) {{ if k > 0 {{ inc; r(k - 1); }} }}\nproc main() {{ r(3); }}"
        )));
    }
}
