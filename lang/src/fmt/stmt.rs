//! Statements and blocks: one statement per line, blocks opened on the statement's line.

use super::expr::{expr, list};
use super::printer::Printer;
use crate::ast::{Block, Else, Expr, PlanOpt, Stmt, StmtKind};

impl Printer<'_> {
    /// Prints a statement on its own line(s), with its comments.
    pub(super) fn stmt(&mut self, s: &Stmt) {
        self.begin(s.span);
        self.stmt_kind(&s.node);
        self.end(s.span);
    }

    /// Prints a block: ` { }` or one statement per line between braces.
    pub(super) fn block(&mut self, b: &Block) {
        self.braced(&b.node, b.span.end.saturating_sub(1), Self::stmt);
    }

    fn stmt_kind(&mut self, s: &StmtKind) {
        match s {
            StmtKind::Call {
                name,
                args,
                has_parens,
            } => {
                self.push(&name.node);
                if *has_parens || !args.is_empty() {
                    self.push(&format!("({})", list(args)));
                }
                self.push(";");
            }
            StmtKind::Test(e) => self.keyword_expr("test", e, ";"),
            StmtKind::WaitFor(e) => self.keyword_expr("wait_for", e, ";"),
            StmtKind::If {
                cond,
                then,
                otherwise,
            } => self.if_chain(cond, then, otherwise.as_ref()),
            StmtKind::While { cond, body } => self.cond_block("while", cond, body),
            StmtKind::Whenever { cond, body } => self.cond_block("whenever", cond, body),
            StmtKind::WithCtrl { cond, body } => self.cond_block("with_ctrl", cond, body),
            StmtKind::Loop(b) => self.keyword_block("loop", b),
            StmtKind::Star(b) => self.keyword_block("star", b),
            StmtKind::Choose(bs) => self.branches("choose", "or", bs),
            StmtKind::Conc(bs) => self.branches("conc", "and", bs),
            StmtKind::PConc(bs) => self.branches("pconc", "then", bs),
            StmtKind::Pick {
                var,
                domain,
                cond,
                body,
            } => {
                self.push(&format!("pick {} in {}", var.node, expr(domain)));
                if let Some(c) = cond {
                    self.push(&format!(" where {}", expr(c)));
                }
                self.block(body);
            }
            StmtKind::Prob { p, then, otherwise } => {
                self.cond_block("prob", p, then);
                if let Some(b) = otherwise {
                    self.keyword_block(" else", b);
                }
            }
            StmtKind::Solve { opts, body } => {
                self.push(&format!("solve ({})", plan_opts(opts)));
                self.block(body);
            }
            StmtKind::Search {
                opts,
                has_parens,
                body,
            } => {
                self.push("search");
                if *has_parens || !opts.is_empty() {
                    self.push(&format!(" ({})", plan_opts(opts)));
                }
                self.block(body);
            }
            StmtKind::Let { name, value } => {
                self.push(&format!("let {} = {};", name.node, expr(value)));
            }
            StmtKind::Report(es) => self.push(&format!("report {};", list(es))),
            StmtKind::Fail => self.push("fail;"),
            StmtKind::Nil => self.push("nil;"),
        }
    }

    fn keyword_expr(&mut self, keyword: &str, e: &Expr, after: &str) {
        self.push(&format!("{keyword} {}{after}", expr(e)));
    }

    fn keyword_block(&mut self, keyword: &str, b: &Block) {
        self.push(keyword);
        self.block(b);
    }

    fn cond_block(&mut self, keyword: &str, cond: &Expr, b: &Block) {
        self.keyword_expr(keyword, cond, "");
        self.block(b);
    }

    /// `choose { } or { } ...` and its relatives: the branches joined on the brace lines.
    fn branches(&mut self, first: &str, sep: &str, bs: &[Block]) {
        self.push(first);
        let Some((head, rest)) = bs.split_first() else {
            self.push(" { }");
            return;
        };
        self.block(head);
        for b in rest {
            self.push(" ");
            self.keyword_block(sep, b);
        }
    }

    /// `if c { } else if d { } else { }`, the chain joined on the brace lines.
    fn if_chain(&mut self, cond: &Expr, then: &Block, otherwise: Option<&Else>) {
        self.cond_block("if", cond, then);
        match otherwise {
            None => {}
            Some(Else::Block(b)) => self.keyword_block(" else", b),
            Some(Else::If(s)) => match &s.node {
                StmtKind::If {
                    cond,
                    then,
                    otherwise,
                } => {
                    self.push(" else ");
                    self.if_chain(cond, then, otherwise.as_ref());
                }
                // The parser puts only an `if` here; anything else prints as a block.
                _ => {
                    let b = Block::new(vec![(**s).clone()], s.span);
                    self.keyword_block(" else", &b);
                }
            },
        }
    }
}

fn plan_opts(opts: &[PlanOpt]) -> String {
    let shown: Vec<String> = opts
        .iter()
        .map(|o| format!("{}: {}", o.key.node, expr(&o.value)))
        .collect();
    shown.join(", ")
}
