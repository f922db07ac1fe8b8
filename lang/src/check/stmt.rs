//! Statements: calls, conditions, nondeterminism, concurrency and the plan options.

use super::Checker;
use super::consts::{Num, fold};
use super::env::NameKind;
use super::types::Ty;
use crate::ast::{Block, Else, PlanOpt, Stmt, StmtKind};
use crate::code::Code;
use crate::span::{Ident, Span};

impl Checker {
    /// Checks a block; `let` bindings end with it.
    pub(crate) fn block(&mut self, b: &Block) {
        let depth = self.scope.len();
        for s in &b.node {
            self.stmt(s);
        }
        self.scope.truncate(depth);
    }

    fn stmt(&mut self, s: &Stmt) {
        match &s.node {
            StmtKind::Call { name, args, .. } => self.call_stmt(name, args, s.span),
            StmtKind::Test(c) => self.expect_bool(c, "the condition of `test`"),
            StmtKind::WaitFor(c) => self.expect_bool(c, "the condition of `wait_for`"),
            StmtKind::If {
                cond,
                then,
                otherwise,
            } => {
                self.expect_bool(cond, "the condition of `if`");
                self.block(then);
                match otherwise {
                    Some(Else::Block(b)) => self.block(b),
                    Some(Else::If(s)) => self.stmt(s),
                    None => {}
                }
            }
            StmtKind::While { cond, body } => {
                self.expect_bool(cond, "the condition of `while`");
                self.block(body);
            }
            StmtKind::Whenever { cond, body } => {
                self.expect_bool(cond, "the condition of `whenever`");
                self.block(body);
            }
            StmtKind::WithCtrl { cond, body } => {
                self.expect_bool(cond, "the condition of `with_ctrl`");
                self.block(body);
            }
            StmtKind::Loop(b) | StmtKind::Star(b) => self.block(b),
            StmtKind::Choose(bs) | StmtKind::Conc(bs) | StmtKind::PConc(bs) => {
                bs.iter().for_each(|b| self.block(b))
            }
            StmtKind::Pick {
                var,
                domain,
                cond,
                body,
            } => {
                let elem = self.range_elem(domain);
                self.scope.push((var.node.clone(), elem));
                if let Some(c) = cond {
                    self.expect_bool(c, "the condition of `pick ... where`");
                }
                self.block(body);
                self.scope.pop();
            }
            StmtKind::Prob { p, then, otherwise } => {
                self.probability(p, "the probability of `prob`");
                self.block(then);
                if let Some(b) = otherwise {
                    self.block(b);
                }
            }
            StmtKind::Solve { opts, body } => {
                self.plan_opts(opts, s.span, true);
                self.block(body);
            }
            StmtKind::Search { opts, body, .. } => {
                self.plan_opts(opts, s.span, false);
                self.block(body);
            }
            StmtKind::Let { name, value } => {
                let t = self.infer(value, None);
                self.scope.push((name.node.clone(), t));
            }
            StmtKind::Report(es) => es.iter().for_each(|e| {
                self.infer(e, None);
            }),
            StmtKind::Fail | StmtKind::Nil => {}
        }
    }

    fn call_stmt(&mut self, name: &Ident, args: &[crate::ast::Expr], span: Span) {
        let n = &name.node;
        match self.env.lookup(n) {
            Some(NameKind::Action(i)) => {
                let sig = self.env.actions[i].clone();
                if sig.is_exogenous {
                    self.error(
                        Code::WrongKind,
                        name.span,
                        format!("`{n}` is an exogenous action: only the environment causes it"),
                    )
                    .hint("declare it without `exogenous` if the program should do it");
                }
                self.args(n, "action", &sig.params, args, span);
            }
            Some(NameKind::Proc(i)) => {
                let sig = self.env.procs[i].clone();
                self.args(n, "procedure", &sig.params, args, span);
            }
            Some(kind) => {
                let hint = match kind {
                    NameKind::Fluent(_) | NameKind::Fn(_) => {
                        "to check a condition write `test c;`; to change a fluent, call an action whose effect assigns it"
                    }
                    _ => "a statement calls an action or a procedure",
                };
                self.error(
                    Code::WrongKind,
                    name.span,
                    format!("`{n}` is {}, not an action or procedure", kind.describe()),
                )
                .hint(hint);
            }
            None if self.local(n).is_some() => {
                self.error(
                    Code::WrongKind,
                    name.span,
                    format!("`{n}` is a local value, not an action or procedure"),
                );
            }
            None => self.unknown_name(n, name.span),
        }
    }

    /// Checks a probability: a number, and within [0, 1] when constant.
    pub(crate) fn probability(&mut self, p: &crate::ast::Expr, what: &str) -> Option<f64> {
        self.expect_numeric(p, what);
        let v = fold(p)?.as_f64();
        if !(0.0..=1.0).contains(&v) {
            self.error(
                Code::ProbRange,
                p.span,
                format!("{what} is {v}, outside [0, 1]"),
            )
            .hint("a probability lies between 0 and 1");
        }
        Some(v)
    }

    fn plan_opts(&mut self, opts: &[PlanOpt], span: Span, is_solve: bool) {
        let allowed: &[&str] = if is_solve {
            &["horizon", "reward", "discount", "budget", "replans"]
        } else {
            &["budget", "shortest"]
        };
        let stmt = if is_solve { "solve" } else { "search" };
        let mut seen: Vec<&str> = Vec::new();
        for o in opts {
            let k = o.key.node.as_str();
            if !allowed.contains(&k) {
                let hint = super::suggest::did_you_mean(k, allowed.iter().copied()).map_or_else(
                    || format!("`{stmt}` takes {}", allowed.join(", ")),
                    |s| format!("did you mean `{s}`?"),
                );
                self.error(
                    Code::PlanOption,
                    o.key.span,
                    format!("`{stmt}` has no option `{k}`"),
                )
                .hint(hint);
                self.infer(&o.value, None);
                continue;
            }
            if seen.contains(&k) {
                self.error(
                    Code::PlanOption,
                    o.key.span,
                    format!("option `{k}` is given twice"),
                );
            }
            seen.push(k);
            self.plan_opt(k, &o.value);
        }
        if is_solve && !seen.contains(&"horizon") {
            self.error(
                Code::PlanOption,
                Span::new(span.start, span.start + 5),
                "`solve` needs a horizon",
            )
            .hint("write `solve (horizon: 3) { ... }`: the number of agent actions to plan over");
        }
    }

    fn plan_opt(&mut self, key: &str, value: &crate::ast::Expr) {
        match key {
            "reward" => {
                self.expect_numeric(value, "the reward");
            }
            "shortest" => self.expect_bool(value, "the `shortest` option of `search`"),
            "discount" => {
                self.expect_numeric(value, "the discount");
                if let Some(v) = fold(value).map(Num::as_f64) {
                    if !(v > 0.0 && v <= 1.0) {
                        self.error(Code::PlanOption, value.span, format!("the discount is {v}, outside (0, 1]"))
                            .hint("a discount multiplies each later step's value: use a number such as 0.95");
                    }
                }
            }
            _ => {
                let what = match key {
                    "horizon" => "the horizon",
                    "replans" => "the replanning budget",
                    _ => "the budget",
                };
                if !matches!(fold(value), Some(Num::Real(_))) {
                    self.expect(value, &Ty::Int, what);
                }
                // `replans: 0` is allowed: the `solve` fails as soon as its policy breaks.
                let least = i64::from(key != "replans");
                let bad = match fold(value) {
                    Some(Num::Int(v)) => v < least,
                    Some(Num::Real(_)) => true,
                    None => false,
                };
                if bad {
                    let code = if key == "horizon" {
                        Code::BadHorizon
                    } else {
                        Code::PlanOption
                    };
                    let (kind, hint) = match key {
                        "horizon" => ("a positive", "the horizon counts agent actions: 1 or more"),
                        "replans" => (
                            "a non-negative",
                            "the replanning budget counts how often a broken policy is planned again: 0 or more",
                        ),
                        _ => ("a positive", "the budget counts nodes: 1 or more"),
                    };
                    self.error(code, value.span, format!("{what} must be {kind} integer"))
                        .hint(hint);
                }
            }
        }
    }
}
