//! Whether a `search` body depends on the time: it reads `now` or a continuous fluent, assigns
//! a trajectory, or waits (`wait_for`), anywhere it can reach: its statements, the procedures
//! it calls, the actions it does (preconditions, effects, outcomes, sensing) and the functions
//! any of those call.
//!
//! A plan of a body that does not depend on the time stays valid whatever the clock says, so
//! its execution compares fluents only ([`super::monitor`]).

use crate::ir::*;
use crate::trans::Semantics;
use readylog_lang::ast::FluentKind;

/// A walk over the IR that visits each list, procedure, action and function once.
struct Walk<'p> {
    prog: &'p Program,
    lists: Vec<bool>,
    actions: Vec<bool>,
    fns: Vec<bool>,
}

impl<'p> Walk<'p> {
    fn new(prog: &'p Program) -> Self {
        Walk {
            prog,
            lists: vec![false; prog.lists.len()],
            actions: vec![false; prog.actions.len()],
            fns: vec![false; prog.fns.len()],
        }
    }

    fn list(&mut self, l: ListId) -> bool {
        if std::mem::replace(&mut self.lists[l as usize], true) {
            return false;
        }
        let prog = self.prog;
        prog.lists[l as usize].iter().any(|s| self.stmt(*s))
    }

    fn lists(&mut self, ls: impl IntoIterator<Item = ListId>) -> bool {
        ls.into_iter().any(|l| self.list(l))
    }

    fn stmt(&mut self, sid: StmtId) -> bool {
        let prog = self.prog;
        match &prog.stmts[sid as usize].0 {
            Stmt::WaitFor(_) => true,
            Stmt::Action(a, args) => self.exs(args) || self.action(*a),
            Stmt::Call(p, args) => self.exs(args) || self.list(prog.procs[*p as usize].body),
            Stmt::Test(c) => self.ex(c),
            Stmt::If(c, t, e) => self.ex(c) || self.lists(std::iter::once(*t).chain(*e)),
            Stmt::While(c, b) | Stmt::Whenever(c, b) | Stmt::WithCtrl(c, b) => {
                self.ex(c) || self.list(*b)
            }
            Stmt::Loop(b) | Stmt::Star(b) => self.list(*b),
            Stmt::Choose(bs) | Stmt::Conc(bs) | Stmt::PConc(bs) => self.lists(bs.iter().copied()),
            Stmt::Pick(_, r, c, b) => self.range(r) || self.opt(c.as_ref()) || self.list(*b),
            Stmt::Prob(p, t, e) => self.ex(p) || self.lists(std::iter::once(*t).chain(*e)),
            Stmt::Search(o, b) => {
                self.opt(o.budget.as_ref()) || self.opt(o.shortest.as_ref()) || self.list(*b)
            }
            Stmt::Solve(o, b) => {
                let opts = [&o.horizon, &o.reward, &o.discount, &o.budget, &o.replans];
                opts.iter().any(|e| self.opt(e.as_ref())) || self.list(*b)
            }
            Stmt::Let(_, e) => self.ex(e),
            Stmt::Report(es) => self.exs(es),
            Stmt::Fail | Stmt::Nil => false,
        }
    }

    fn action(&mut self, a: ActionId) -> bool {
        if std::mem::replace(&mut self.actions[a as usize], true) {
            return false;
        }
        let act = &self.prog.actions[a as usize];
        self.opt(act.requires.as_ref())
            || self.effs(&act.effects)
            || act.senses.as_ref().is_some_and(|(_, args)| self.exs(args))
            || act.outcomes.iter().any(|o| {
                self.ex(&o.prob)
                    || self.opt(o.requires.as_ref())
                    || self.opt(o.observe.as_ref())
                    || self.effs(&o.effects)
            })
    }

    fn effs(&mut self, effs: &[Eff]) -> bool {
        effs.iter().any(|e| match e {
            Eff::Assign(_, args, v) => self.exs(args) || self.ex(v),
            Eff::If(c, t, e) => self.ex(c) || self.effs(t) || self.effs(e),
            Eff::For(_, r, c, b) => self.range(r) || self.opt(c.as_ref()) || self.effs(b),
        })
    }

    fn range(&mut self, r: &Range) -> bool {
        match r {
            Range::Domain(_) => false,
            Range::List(e) => self.ex(e),
        }
    }

    fn opt(&mut self, e: Option<&Ex>) -> bool {
        e.is_some_and(|e| self.ex(e))
    }

    fn exs(&mut self, es: &[Ex]) -> bool {
        es.iter().any(|e| self.ex(e))
    }

    fn ex(&mut self, e: &Ex) -> bool {
        match e {
            Ex::Now | Ex::Traj(..) => true,
            Ex::Fluent(f, args) => {
                self.prog.fluents[*f as usize].kind == FluentKind::Continuous || self.exs(args)
            }
            Ex::Fn(f, args) => self.exs(args) || self.func(*f),
            Ex::Builtin(_, args) | Ex::List(args) => self.exs(args),
            Ex::Not(a) | Ex::Neg(a) | Ex::Field(a, _) | Ex::Unwrap(a, _) => self.ex(a),
            Ex::And(a, b) | Ex::Or(a, b) | Ex::Bin(_, a, b) | Ex::Index(a, b) => {
                self.ex(a) || self.ex(b)
            }
            Ex::Coalesce(a, b) => self.ex(a) || self.ex(b),
            Ex::If(c, a, b) => self.ex(c) || self.ex(a) || self.ex(b),
            Ex::Quant(_, _, r, b) => self.range(r) || self.ex(b),
            Ex::Const(_) | Ex::Local(_) | Ex::SelfRef => false,
        }
    }

    fn func(&mut self, f: FnId) -> bool {
        if std::mem::replace(&mut self.fns[f as usize], true) {
            return false;
        }
        let prog = self.prog;
        prog.fns[f as usize]
            .body
            .as_ref()
            .is_some_and(|b| self.ex(b))
    }
}

impl Semantics<'_> {
    /// Whether the body of `search` statement `sid` depends on the time.
    pub(super) fn reads_time(&self, sid: StmtId) -> bool {
        match &self.prog.stmts[sid as usize].0 {
            Stmt::Search(_, body) => Walk::new(self.prog).list(*body),
            _ => true,
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::ir::Stmt;
    use crate::trans::Semantics;

    /// Whether the first `search` of `text` depends on the time.
    fn timed(text: &str) -> bool {
        let prog = crate::test_program(text);
        let sid = prog
            .stmts
            .iter()
            .position(|(s, _)| matches!(s, Stmt::Search(..)))
            .unwrap();
        Semantics::new(&prog).reads_time(sid as u32)
    }

    const MODEL: &str = "fluent n: int = 0
        continuous fluent x: real = 0.0
        fn late(): bool = now > 5.0
        action inc { effect { n := n + 1; } }
        action slow { requires not late(); effect { n := n + 1; } }
        action drive { effect { x := linear(x, 1.0); } }";

    #[test]
    fn a_body_of_plain_fluents_does_not_depend_on_the_time() {
        let p = format!(
            "{MODEL}\nproc two() {{ inc; inc; }}\nproc main() {{ search {{ two(); test n == 2; }} }}"
        );
        assert!(!timed(&p));
    }

    #[test]
    fn now_continuous_fluents_waits_and_trajectories_make_a_body_timed() {
        for body in [
            "test now < 3.0;",
            "slow;",
            "test x < 1.0;",
            "drive;",
            "wait_for n > 0;",
            "if late() { inc; }",
        ] {
            let p = format!(
                "{MODEL}\nproc step() {{ {body} }}\nproc main() {{ search {{ inc; step(); }} }}"
            );
            assert!(timed(&p), "{body}");
        }
    }
}
