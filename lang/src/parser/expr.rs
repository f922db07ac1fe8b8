//! Expressions: the one place where operator precedence is declared (a Pratt parser).

use super::{Builder, Rule, children, span};
use crate::ast::{BinOp, Expr, ExprKind, QuantKind, UnOp};
use crate::code::Code;
use crate::diag::Diagnostic;
use crate::span::Spanned;
use pest::iterators::Pair;
use pest::pratt_parser::{Assoc, Op, PrattParser};
use std::sync::LazyLock;

/// Precedence, lowest first: `or`, `and`, `not`, comparisons and `in`, `??`, `+ -`,
/// `* / div %`, unary `-`, then the postfix forms `.f`, `[i]` and `!`.
static PRATT: LazyLock<PrattParser<Rule>> = LazyLock::new(|| {
    PrattParser::new()
        .op(Op::infix(Rule::or_op, Assoc::Left))
        .op(Op::infix(Rule::and_op, Assoc::Left))
        .op(Op::prefix(Rule::not_op))
        .op(Op::infix(Rule::eq, Assoc::Left)
            | Op::infix(Rule::ne, Assoc::Left)
            | Op::infix(Rule::lt, Assoc::Left)
            | Op::infix(Rule::le, Assoc::Left)
            | Op::infix(Rule::gt, Assoc::Left)
            | Op::infix(Rule::ge, Assoc::Left)
            | Op::infix(Rule::in_op, Assoc::Left))
        .op(Op::infix(Rule::coalesce, Assoc::Right))
        .op(Op::infix(Rule::add, Assoc::Left) | Op::infix(Rule::sub, Assoc::Left))
        .op(Op::infix(Rule::mul, Assoc::Left)
            | Op::infix(Rule::div_op, Assoc::Left)
            | Op::infix(Rule::intdiv, Assoc::Left)
            | Op::infix(Rule::rem, Assoc::Left))
        .op(Op::prefix(Rule::neg))
        .op(Op::postfix(Rule::field) | Op::postfix(Rule::index) | Op::postfix(Rule::unwrap))
});

/// The binary operator of an infix rule.
fn bin_op(rule: Rule) -> BinOp {
    match rule {
        Rule::or_op => BinOp::Or,
        Rule::and_op => BinOp::And,
        Rule::eq => BinOp::Eq,
        Rule::ne => BinOp::Ne,
        Rule::lt => BinOp::Lt,
        Rule::le => BinOp::Le,
        Rule::gt => BinOp::Gt,
        Rule::ge => BinOp::Ge,
        Rule::in_op => BinOp::In,
        Rule::coalesce => BinOp::Coalesce,
        Rule::add => BinOp::Add,
        Rule::sub => BinOp::Sub,
        Rule::mul => BinOp::Mul,
        Rule::div_op => BinOp::Div,
        Rule::intdiv => BinOp::IntDiv,
        _ => BinOp::Rem,
    }
}

impl Builder {
    /// Builds an `expr` pair.
    pub(super) fn expr(&mut self, p: Pair<'_, Rule>) -> Expr {
        let pairs = children(p);
        self.pratt(pairs)
    }

    fn pratt<'i>(&mut self, pairs: impl Iterator<Item = Pair<'i, Rule>>) -> Expr {
        // The Pratt parser's callbacks cannot all borrow `self` mutably at once, so literal
        // errors go through a cell.
        let cell = std::cell::RefCell::new(&mut *self);
        PRATT
            .map_primary(|p| cell.borrow_mut().primary(p))
            .map_prefix(|op, e| {
                let s = span(&op).to(e.span);
                let op = if op.as_rule() == Rule::neg {
                    UnOp::Neg
                } else {
                    UnOp::Not
                };
                Spanned::new(
                    ExprKind::Unary {
                        op,
                        expr: Box::new(e),
                    },
                    s,
                )
            })
            .map_postfix(|e, op| {
                let s = e.span.to(span(&op));
                let kind = match op.as_rule() {
                    Rule::field => {
                        let field = children(op).next().map(|f| cell.borrow_mut().ident(f));
                        ExprKind::Field {
                            base: Box::new(e),
                            field: field.unwrap_or_default(),
                        }
                    }
                    Rule::index => {
                        let i = children(op).next().map(|i| cell.borrow_mut().expr(i));
                        ExprKind::Index {
                            base: Box::new(e),
                            index: Box::new(i.unwrap_or_default()),
                        }
                    }
                    _ => ExprKind::Unwrap(Box::new(e)),
                };
                Spanned::new(kind, s)
            })
            .map_infix(|l, op, r| {
                let s = l.span.to(r.span);
                Spanned::new(
                    ExprKind::Binary {
                        op: bin_op(op.as_rule()),
                        lhs: Box::new(l),
                        rhs: Box::new(r),
                    },
                    s,
                )
            })
            .parse(pairs)
    }

    fn primary(&mut self, p: Pair<'_, Rule>) -> Expr {
        let mut s = span(&p);
        if p.as_rule() == Rule::name_or_call {
            // The whitespace (or comment) pest skipped before a missing `( ... )` is not
            // part of a bare name.
            let mut inner = p.clone().into_inner();
            if let (Some(id), None) = (inner.next(), inner.next()) {
                s.end = id.as_span().end();
            }
        }
        let kind = match p.as_rule() {
            Rule::int_lit => self.int_lit(&p),
            Rule::real_lit => ExprKind::Real(p.as_str().parse().unwrap_or(0.0)),
            Rule::text_lit => self.text_lit(p),
            Rule::true_lit => ExprKind::Bool(true),
            Rule::false_lit => ExprKind::Bool(false),
            Rule::none_lit => ExprKind::None,
            Rule::self_lit => ExprKind::SelfRef,
            Rule::name_or_call => self.name_or_call(p),
            Rule::paren_expr => ExprKind::Paren(Box::new(self.first_expr(p))),
            Rule::list_expr => ExprKind::List(self.exprs(p)),
            Rule::if_expr => self.if_expr(p),
            _ => self.quant_expr(p),
        };
        Spanned::new(kind, s)
    }

    fn int_lit(&mut self, p: &Pair<'_, Rule>) -> ExprKind {
        match p.as_str().parse::<i64>() {
            Ok(v) => ExprKind::Int(v),
            Err(_) => {
                self.errors.push(
                    Diagnostic::error(
                        Code::BadLiteral,
                        self.file,
                        span(p),
                        "integer literal is too large",
                    )
                    .with_hint(format!(
                        "integers range from {} to {}",
                        i64::MIN,
                        i64::MAX
                    )),
                );
                ExprKind::Int(0)
            }
        }
    }

    fn text_lit(&mut self, p: Pair<'_, Rule>) -> ExprKind {
        let s = span(&p);
        let raw = children(p).next().map_or("", |i| i.as_str());
        let mut out = String::new();
        let mut chars = raw.chars();
        while let Some(c) = chars.next() {
            if c != '\\' {
                out.push(c);
                continue;
            }
            match chars.next() {
                Some('n') => out.push('\n'),
                Some('t') => out.push('\t'),
                Some('"') => out.push('"'),
                Some('\\') => out.push('\\'),
                other => {
                    let shown = other.map_or(String::new(), String::from);
                    self.errors.push(
                        Diagnostic::error(
                            Code::BadLiteral,
                            self.file,
                            s,
                            format!("unknown escape `\\{shown}` in text"),
                        )
                        .with_hint("the escapes are \\n, \\t, \\\" and \\\\"),
                    );
                }
            }
        }
        ExprKind::Text(out)
    }

    fn first_expr(&mut self, p: Pair<'_, Rule>) -> Expr {
        children(p).next().map(|e| self.expr(e)).unwrap_or_default()
    }

    /// Builds every `expr` child of `p`.
    pub(super) fn exprs(&mut self, p: Pair<'_, Rule>) -> Vec<Expr> {
        children(p)
            .filter(|c| c.as_rule() == Rule::expr)
            .map(|c| self.expr(c))
            .collect()
    }

    fn name_or_call(&mut self, p: Pair<'_, Rule>) -> ExprKind {
        let mut it = children(p);
        let name = it.next().map(|n| self.ident(n)).unwrap_or_default();
        match it.next() {
            Some(a) => ExprKind::Call {
                name,
                args: self.exprs(a),
            },
            None => ExprKind::Name(name.node),
        }
    }

    fn if_expr(&mut self, p: Pair<'_, Rule>) -> ExprKind {
        let mut es = self.exprs(p).into_iter();
        let mut next = || Box::new(es.next().unwrap_or_default());
        let (cond, then, otherwise) = (next(), next(), next());
        ExprKind::If {
            cond,
            then,
            otherwise,
        }
    }

    fn quant_expr(&mut self, p: Pair<'_, Rule>) -> ExprKind {
        let mut it = children(p);
        let kind = match it.next().map(|k| k.as_str().trim().to_string()).as_deref() {
            Some("exists") => QuantKind::Exists,
            Some("forall") => QuantKind::Forall,
            Some("argmin") => QuantKind::Argmin,
            Some("argmax") => QuantKind::Argmax,
            Some("count") => QuantKind::Count,
            Some("sum") => QuantKind::Sum,
            Some("min") => QuantKind::Min,
            _ => QuantKind::Max,
        };
        let var = it.next().map(|v| self.ident(v)).unwrap_or_default();
        let domain = Box::new(it.next().map(|e| self.expr(e)).unwrap_or_default());
        let body = Box::new(it.next().map(|e| self.expr(e)).unwrap_or_default());
        ExprKind::Quant {
            kind,
            var,
            domain,
            body,
        }
    }
}
