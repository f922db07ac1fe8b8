//! Statements and blocks: one builder per grammar rule.

use super::{Builder, Rule, children, opening, span};
use crate::ast::*;
use pest::iterators::Pair;

impl Builder {
    /// Builds a `block` pair.
    pub(super) fn block(&mut self, p: Pair<'_, Rule>) -> Block {
        let s = span(&p);
        let at = opening(&p);
        let stmts = self.nested(at, "block", |b| children(p).map(|c| b.stmt(c)).collect());
        Block::new(stmts.unwrap_or_default(), s)
    }

    /// Builds a `stmt` pair.
    pub(super) fn stmt(&mut self, p: Pair<'_, Rule>) -> Stmt {
        let Some(st) = children(p).next() else {
            return Stmt::new(StmtKind::Nil, Span::default());
        };
        self.stmt_inner(st)
    }

    fn stmt_inner(&mut self, p: Pair<'_, Rule>) -> Stmt {
        let s = span(&p);
        let rule = p.as_rule();
        let kind = match rule {
            Rule::call_stmt => self.call_stmt(p),
            Rule::test_stmt => StmtKind::Test(self.one_expr(p)),
            Rule::wait_for_stmt => StmtKind::WaitFor(self.one_expr(p)),
            Rule::if_stmt => self.if_stmt(p),
            Rule::while_stmt => {
                let (cond, body) = self.cond_block(p);
                StmtKind::While { cond, body }
            }
            Rule::whenever_stmt => {
                let (cond, body) = self.cond_block(p);
                StmtKind::Whenever { cond, body }
            }
            Rule::with_ctrl_stmt => {
                let (cond, body) = self.cond_block(p);
                StmtKind::WithCtrl { cond, body }
            }
            Rule::loop_stmt => StmtKind::Loop(self.blocks(p).pop().unwrap_or_default()),
            Rule::star_stmt => StmtKind::Star(self.blocks(p).pop().unwrap_or_default()),
            Rule::choose_stmt => StmtKind::Choose(self.blocks(p)),
            Rule::conc_stmt => StmtKind::Conc(self.blocks(p)),
            Rule::pconc_stmt => StmtKind::PConc(self.blocks(p)),
            Rule::pick_stmt => self.pick_stmt(p),
            Rule::prob_stmt => self.prob_stmt(p),
            Rule::solve_stmt | Rule::search_stmt => self.plan_stmt(p, rule == Rule::solve_stmt),
            Rule::let_stmt => self.let_stmt(p),
            Rule::report_stmt => StmtKind::Report(self.exprs(p)),
            Rule::fail_stmt => StmtKind::Fail,
            _ => StmtKind::Nil,
        };
        Stmt::new(kind, s)
    }

    fn call_stmt(&mut self, p: Pair<'_, Rule>) -> StmtKind {
        let mut it = children(p);
        let name = it.next().map(|n| self.ident(n)).unwrap_or_default();
        let args = it.next();
        let has_parens = args.is_some();
        let args = args.map(|a| self.exprs(a)).unwrap_or_default();
        StmtKind::Call {
            name,
            args,
            has_parens,
        }
    }

    fn one_expr(&mut self, p: Pair<'_, Rule>) -> Expr {
        self.exprs(p).pop().unwrap_or_default()
    }

    fn blocks(&mut self, p: Pair<'_, Rule>) -> Vec<Block> {
        children(p)
            .filter(|c| c.as_rule() == Rule::block)
            .map(|c| self.block(c))
            .collect()
    }

    fn cond_block(&mut self, p: Pair<'_, Rule>) -> (Expr, Block) {
        let mut cond = Expr::default();
        let mut body = Block::default();
        for c in children(p) {
            match c.as_rule() {
                Rule::expr => cond = self.expr(c),
                _ => body = self.block(c),
            }
        }
        (cond, body)
    }

    fn if_stmt(&mut self, p: Pair<'_, Rule>) -> StmtKind {
        let mut cond = Expr::default();
        let mut then = None;
        let mut otherwise = None;
        for c in children(p) {
            match c.as_rule() {
                Rule::expr => cond = self.expr(c),
                Rule::block if then.is_none() => then = Some(self.block(c)),
                Rule::block => otherwise = Some(Else::Block(self.block(c))),
                _ => {
                    let at = opening(&c);
                    let inner = self.nested(at, "`else if`", |b| b.stmt_inner(c));
                    otherwise = inner.map(|s| Else::If(Box::new(s)));
                }
            }
        }
        StmtKind::If {
            cond,
            then: then.unwrap_or_default(),
            otherwise,
        }
    }

    fn pick_stmt(&mut self, p: Pair<'_, Rule>) -> StmtKind {
        let mut var = Ident::default();
        let mut exprs = Vec::new();
        let mut body = Block::default();
        for c in children(p) {
            match c.as_rule() {
                Rule::ident => var = self.ident(c),
                Rule::expr => exprs.push(self.expr(c)),
                _ => body = self.block(c),
            }
        }
        let mut exprs = exprs.into_iter();
        let domain = exprs.next().unwrap_or_default();
        StmtKind::Pick {
            var,
            domain,
            cond: exprs.next(),
            body,
        }
    }

    fn prob_stmt(&mut self, p: Pair<'_, Rule>) -> StmtKind {
        let mut prob = Expr::default();
        let mut blocks = Vec::new();
        for c in children(p) {
            match c.as_rule() {
                Rule::expr => prob = self.expr(c),
                _ => blocks.push(self.block(c)),
            }
        }
        let mut blocks = blocks.into_iter();
        let then = blocks.next().unwrap_or_default();
        StmtKind::Prob {
            p: prob,
            then,
            otherwise: blocks.next(),
        }
    }

    fn plan_stmt(&mut self, p: Pair<'_, Rule>, is_solve: bool) -> StmtKind {
        let mut opts = Vec::new();
        let mut has_parens = false;
        let mut body = Block::default();
        for c in children(p) {
            match c.as_rule() {
                Rule::plan_opts => {
                    has_parens = true;
                    opts = children(c).map(|o| self.plan_opt(o)).collect();
                }
                _ => body = self.block(c),
            }
        }
        if is_solve {
            StmtKind::Solve { opts, body }
        } else {
            StmtKind::Search {
                opts,
                has_parens,
                body,
            }
        }
    }

    fn plan_opt(&mut self, p: Pair<'_, Rule>) -> PlanOpt {
        let mut it = children(p);
        let key = it
            .next()
            .map(|k| Spanned::new(k.as_str().to_string(), span(&k)))
            .unwrap_or_default();
        let value = it.next().map(|v| self.expr(v)).unwrap_or_default();
        PlanOpt { key, value }
    }

    fn let_stmt(&mut self, p: Pair<'_, Rule>) -> StmtKind {
        let mut it = children(p);
        let name = it.next().map(|n| self.ident(n)).unwrap_or_default();
        let value = it.next().map(|v| self.expr(v)).unwrap_or_default();
        StmtKind::Let { name, value }
    }
}
