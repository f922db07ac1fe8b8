//! Compiling statements into the program's statement arena.

use super::Compiler;
use crate::ir::*;
use readylog_lang::ast::{Block, Else, StmtKind};

impl Compiler<'_> {
    /// Compiles a block; returns its list id. `let` bindings end with the block.
    pub(crate) fn block(&mut self, b: &Block) -> ListId {
        let depth = self.scope.len();
        let ids: Vec<StmtId> = b.node.iter().map(|s| self.stmt(s)).collect();
        self.scope.truncate(depth);
        self.list(ids)
    }

    fn list(&mut self, ids: Vec<StmtId>) -> ListId {
        self.prog.lists.push(ids);
        self.prog.list_owner.push(self.proc);
        (self.prog.lists.len() - 1) as ListId
    }

    fn push(&mut self, s: Stmt, loc: Loc) -> StmtId {
        self.prog.stmts.push((s, loc));
        (self.prog.stmts.len() - 1) as StmtId
    }

    fn stmt(&mut self, s: &readylog_lang::ast::Stmt) -> StmtId {
        let loc = self.loc(s.span);
        let ir = match &s.node {
            StmtKind::Call { name, args, .. } => {
                let args = args.iter().map(|a| self.expr(a)).collect();
                match self.prog.names.get(&name.node).copied() {
                    Some(Named::Action(a)) => Stmt::Action(a, args),
                    Some(Named::Proc(p)) => Stmt::Call(p, args),
                    _ => Stmt::Fail,
                }
            }
            StmtKind::Test(c) => Stmt::Test(self.expr(c)),
            StmtKind::WaitFor(c) => Stmt::WaitFor(self.expr(c)),
            StmtKind::If {
                cond,
                then,
                otherwise,
            } => {
                let c = self.expr(cond);
                let t = self.block(then);
                let e = match otherwise {
                    None => None,
                    Some(Else::Block(b)) => Some(self.block(b)),
                    Some(Else::If(inner)) => {
                        let id = self.stmt(inner);
                        Some(self.list(vec![id]))
                    }
                };
                Stmt::If(c, t, e)
            }
            StmtKind::While { cond, body } => Stmt::While(self.expr(cond), self.block(body)),
            StmtKind::Loop(b) => Stmt::Loop(self.block(b)),
            StmtKind::Star(b) => Stmt::Star(self.block(b)),
            StmtKind::Choose(bs) => Stmt::Choose(bs.iter().map(|b| self.block(b)).collect()),
            StmtKind::Conc(bs) => Stmt::Conc(bs.iter().map(|b| self.block(b)).collect()),
            StmtKind::PConc(bs) => Stmt::PConc(bs.iter().map(|b| self.block(b)).collect()),
            StmtKind::Whenever { cond, body } => Stmt::Whenever(self.expr(cond), self.block(body)),
            StmtKind::WithCtrl { cond, body } => Stmt::WithCtrl(self.expr(cond), self.block(body)),
            StmtKind::Pick {
                var,
                domain,
                cond,
                body,
            } => {
                let range = self.range(domain);
                let depth = self.scope.len();
                let slot = self.bind(&var.node);
                let cond = cond.as_ref().map(|c| self.expr(c));
                let body = self.block(body);
                self.scope.truncate(depth);
                Stmt::Pick(slot, range, cond, body)
            }
            StmtKind::Prob { p, then, otherwise } => {
                let p = self.expr(p);
                Stmt::Prob(
                    p,
                    self.block(then),
                    otherwise.as_ref().map(|b| self.block(b)),
                )
            }
            StmtKind::Search { opts, body, .. } => {
                let mut so = SearchOpts::default();
                for o in opts {
                    let v = Some(self.expr(&o.value));
                    match o.key.node.as_str() {
                        "shortest" => so.shortest = v,
                        _ => so.budget = v,
                    }
                }
                Stmt::Search(so, self.block(body))
            }
            StmtKind::Solve { opts, body } => {
                let mut so = SolveOpts::default();
                for o in opts {
                    let v = Some(self.expr(&o.value));
                    match o.key.node.as_str() {
                        "horizon" => so.horizon = v,
                        "reward" => so.reward = v,
                        "discount" => so.discount = v,
                        "replans" => so.replans = v,
                        _ => so.budget = v,
                    }
                }
                Stmt::Solve(so, self.block(body))
            }
            StmtKind::Let { name, value } => {
                let v = self.expr(value);
                Stmt::Let(self.bind(&name.node), v)
            }
            StmtKind::Report(es) => Stmt::Report(es.iter().map(|e| self.expr(e)).collect()),
            StmtKind::Fail => Stmt::Fail,
            StmtKind::Nil => Stmt::Nil,
        };
        self.push(ir, loc)
    }
}
