//! Expressions: the one place where operator precedence is declared, and the Pratt parser
//! that applies it.
//!
//! The parser keeps its pending operators on an explicit stack, so a long chain of operators
//! (`a + b + ...`, `a ?? b ?? ...`) never deepens the call stack; the depth of the tree it
//! builds is counted as it goes and bounded by [`MAX_EXPR_DEPTH`](super::MAX_EXPR_DEPTH).

use super::nesting::{MAX_EXPR_DEPTH, MAX_NESTING};
use super::{Builder, Rule, children, nesting, span};
use crate::ast::{BinOp, Expr, ExprKind, UnOp};
use crate::span::{Span, Spanned};
use pest::iterators::Pair;

/// How an operator attaches, with its precedence (higher binds tighter).
#[derive(Clone, Copy)]
enum Affix {
    Prefix(u8),
    Infix(u8, bool),
    Postfix(u8),
}

/// Precedence, lowest first: `or`, `and`, `not`, comparisons and `in`, `??` (the one
/// right-associative operator), `+ -`, `* / div %`, unary `-`, then the postfix forms `.f`,
/// `[i]` and `!`. These are the levels of pest's Pratt parser, which the formatter mirrors.
fn affix(rule: Rule) -> Option<Affix> {
    Some(match rule {
        Rule::or_op => Affix::Infix(10, false),
        Rule::and_op => Affix::Infix(20, false),
        Rule::not_op => Affix::Prefix(30),
        Rule::eq | Rule::ne | Rule::lt | Rule::le | Rule::gt | Rule::ge | Rule::in_op => {
            Affix::Infix(40, false)
        }
        Rule::coalesce => Affix::Infix(50, true),
        Rule::add | Rule::sub => Affix::Infix(60, false),
        Rule::mul | Rule::div_op | Rule::intdiv | Rule::rem => Affix::Infix(70, false),
        Rule::neg => Affix::Prefix(80),
        Rule::field | Rule::index | Rule::unwrap => Affix::Postfix(90),
        _ => return None,
    })
}

/// The binding power with which an operator takes the operator after it (0: none).
fn left_power(rule: Option<Rule>) -> u8 {
    match rule.and_then(affix) {
        Some(Affix::Prefix(p) | Affix::Infix(p, _) | Affix::Postfix(p)) => p,
        None => 0,
    }
}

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

/// A built subtree and its depth: the operators and brackets nested on its deepest path (a
/// leaf is 0, `(a + b) * c` is 2).
pub(super) type Built = (Expr, usize);

/// An operator: its rule and where it is written.
#[derive(Clone, Copy)]
struct Op {
    rule: Rule,
    span: Span,
}

impl Op {
    fn of(p: &Pair<'_, Rule>) -> Self {
        Op {
            rule: p.as_rule(),
            span: span(p),
        }
    }
}

/// What an open level of the Pratt parser applies once its operand is complete.
enum Pending {
    /// The whole expression.
    Root,
    /// A prefix operator.
    Prefix(Op),
    /// An infix operator and its left operand.
    Infix(Built, Op),
}

/// One open level: the binding power below which it stops, and what it applies.
pub(super) struct Frame {
    power: u8,
    pending: Pending,
}

/// Why an expression was abandoned: it reached one of the limits (already reported).
struct TooDeep;

impl Builder {
    /// Builds an `expr` pair.
    pub(super) fn expr(&mut self, p: Pair<'_, Rule>) -> Expr {
        self.expr_d(p).0
    }

    /// Builds an `expr` pair; gives its depth too.
    pub(super) fn expr_d(&mut self, p: Pair<'_, Rule>) -> Built {
        let start = span(&p).start;
        let mut parts = children(p);
        let first = parts.next();
        let second = parts.next();
        match (first, second) {
            // A lone operand (most expressions): no operator to arrange.
            (Some(only), None)
                if affix(only.as_rule()).is_none() && !self.is_min_magnitude(&only) =>
            {
                self.primary(only)
            }
            (first, second) => self
                .pratt(first.into_iter().chain(second).chain(parts))
                .unwrap_or_else(|TooDeep| (Expr::new(ExprKind::None, Span::new(start, start)), 0)),
        }
    }

    /// Builds every `expr` child of `p`; gives the largest depth too (0 for none).
    pub(super) fn exprs_d(&mut self, p: Pair<'_, Rule>) -> (Vec<Expr>, usize) {
        let mut depth = 0;
        let exprs = children(p)
            .filter(|c| c.as_rule() == Rule::expr)
            .map(|c| {
                let (e, d) = self.expr_d(c);
                depth = depth.max(d);
                e
            })
            .collect();
        (exprs, depth)
    }

    /// Builds every `expr` child of `p`.
    pub(super) fn exprs(&mut self, p: Pair<'_, Rule>) -> Vec<Expr> {
        self.exprs_d(p).0
    }

    /// The Pratt parser over an expression's operands and operators, with an explicit stack
    /// (the builder's, reused from one expression to the next).
    fn pratt<'i>(&mut self, pairs: impl Iterator<Item = Pair<'i, Rule>>) -> Result<Built, TooDeep> {
        let mut stack = std::mem::take(&mut self.frames);
        stack.clear();
        stack.push(Frame {
            power: 0,
            pending: Pending::Root,
        });
        let built = self.pratt_on(&mut stack, pairs);
        stack.clear();
        self.frames = stack;
        built
    }

    fn pratt_on<'i>(
        &mut self,
        stack: &mut Vec<Frame>,
        pairs: impl Iterator<Item = Pair<'i, Rule>>,
    ) -> Result<Built, TooDeep> {
        let mut pairs = pairs.peekable();
        loop {
            let mut operand = self.operand_start(&mut pairs, stack)?;
            loop {
                let next = pairs.peek().map(Pair::as_rule);
                let power = stack.last().map_or(0, |f| f.power);
                if power < left_power(next) {
                    let Some(op) = pairs.next() else {
                        return Err(self.malformed(power));
                    };
                    match affix(op.as_rule()) {
                        Some(Affix::Infix(prec, right)) => {
                            operand.settle_literal(self);
                            self.check_levels(span(&op), stack.len())?;
                            let power = if right { prec - 1 } else { prec };
                            stack.push(Frame {
                                power,
                                pending: Pending::Infix(operand.take_built(), Op::of(&op)),
                            });
                            break;
                        }
                        _ => operand.postfix(self, op)?,
                    }
                    continue;
                }
                let Some(frame) = stack.pop() else {
                    return Err(self.malformed(power));
                };
                match frame.pending {
                    Pending::Root => return operand.finish(self),
                    Pending::Prefix(op) => operand.prefix(self, op)?,
                    Pending::Infix(lhs, op) => operand.infix(self, lhs, op)?,
                }
            }
        }
    }

    /// Reads an operand's prefix operators (pushing their levels) and its primary.
    fn operand_start<'i>(
        &mut self,
        pairs: &mut impl Iterator<Item = Pair<'i, Rule>>,
        stack: &mut Vec<Frame>,
    ) -> Result<Operand, TooDeep> {
        let mut prefixes = 0;
        loop {
            let Some(p) = pairs.next() else {
                return Err(self.malformed(prefixes));
            };
            if let Some(Affix::Prefix(prec)) = affix(p.as_rule()) {
                prefixes += 1;
                self.check_nesting(span(&p), prefixes)?;
                self.check_levels(span(&p), stack.len())?;
                stack.push(Frame {
                    power: prec - 1,
                    pending: Pending::Prefix(Op::of(&p)),
                });
                continue;
            }
            let min_literal = self.is_min_magnitude(&p).then(|| span(&p));
            let built = self.primary(p);
            return Ok(Operand {
                built: Some(built),
                ops: prefixes,
                min_literal,
            });
        }
    }

    /// Reports an operator that nests its operand past [`MAX_NESTING`] (counting the
    /// operand's prefix and postfix operators, `ops`, as levels).
    fn check_nesting(&mut self, at: Span, ops: usize) -> Result<(), TooDeep> {
        if self.depth + ops <= MAX_NESTING {
            return Ok(());
        }
        self.report_nesting(at, "operator");
        Err(TooDeep)
    }

    /// Reports an operator that would open a level past [`MAX_EXPR_DEPTH`]: each open level
    /// (`open` counts them, the whole expression's included) is an operator the tree will
    /// nest above what follows.
    fn check_levels(&mut self, at: Span, open: usize) -> Result<(), TooDeep> {
        if open <= MAX_EXPR_DEPTH {
            return Ok(());
        }
        self.errors.push(nesting::too_long(self.file, at));
        Err(TooDeep)
    }

    /// What the grammar rules out: an operator without its operand. Reported, never silent.
    fn malformed(&mut self, at: impl std::fmt::Debug) -> TooDeep {
        let d = crate::diag::Diagnostic::error(
            crate::code::Code::Syntax,
            self.file,
            Span::default(),
            format!("internal error: an expression ended early ({at:?})"),
        );
        self.errors.push(d);
        TooDeep
    }

    /// Makes a node of depth `depth`, or reports it past [`MAX_EXPR_DEPTH`] at `at`.
    fn node(&mut self, kind: ExprKind, s: Span, depth: usize, at: Span) -> Result<Built, TooDeep> {
        if depth > MAX_EXPR_DEPTH {
            self.errors.push(nesting::too_long(self.file, at));
            return Err(TooDeep);
        }
        Ok((Spanned::new(kind, s), depth))
    }
}

/// The operand being built: its tree so far, how many prefix and postfix operators it has
/// (each a level of nesting), and the place of `9223372036854775808` while that literal
/// waits for the `-` that makes it `i64::MIN`.
struct Operand {
    built: Option<Built>,
    ops: usize,
    min_literal: Option<Span>,
}

impl Operand {
    fn take_built(&mut self) -> Built {
        self.built.take().unwrap_or_default()
    }

    /// The literal is too large unless a `-` applies to it right away.
    fn settle_literal(&mut self, b: &mut Builder) {
        if let Some(s) = self.min_literal.take() {
            b.literal_too_large(s);
        }
    }

    fn finish(mut self, b: &mut Builder) -> Result<Built, TooDeep> {
        self.settle_literal(b);
        Ok(self.take_built())
    }

    fn postfix(&mut self, b: &mut Builder, op: Pair<'_, Rule>) -> Result<(), TooDeep> {
        self.settle_literal(b);
        self.ops += 1;
        b.check_nesting(span(&op), self.ops)?;
        let (e, depth) = self.take_built();
        let s = e.span.to(span(&op));
        let at = span(&op);
        let (kind, inner) = match op.as_rule() {
            Rule::field => {
                let field = children(op).next().map(|f| b.ident(f));
                let kind = ExprKind::Field {
                    base: Box::new(e),
                    field: field.unwrap_or_default(),
                };
                (kind, 0)
            }
            Rule::index => {
                let inner = children(op).next();
                let built = b.nested(at, "expression", |b| inner.map(|i| b.expr_d(i)));
                let (i, d) = built.ok_or(TooDeep)?.unwrap_or_default();
                let kind = ExprKind::Index {
                    base: Box::new(e),
                    index: Box::new(i),
                };
                (kind, d)
            }
            _ => (ExprKind::Unwrap(Box::new(e)), 0),
        };
        self.built = Some(b.node(kind, s, 1 + depth.max(inner), at)?);
        Ok(())
    }

    fn prefix(&mut self, b: &mut Builder, op: Op) -> Result<(), TooDeep> {
        let (e, depth) = self.take_built();
        let s = op.span.to(e.span);
        if op.rule == Rule::neg && self.min_literal.take().is_some() {
            self.built = Some((Spanned::new(ExprKind::Int(i64::MIN), s), 0));
            return Ok(());
        }
        self.settle_literal(b);
        let op = if op.rule == Rule::neg {
            UnOp::Neg
        } else {
            UnOp::Not
        };
        let kind = ExprKind::Unary {
            op,
            expr: Box::new(e),
        };
        self.built = Some(b.node(kind, s, depth + 1, s)?);
        Ok(())
    }

    fn infix(&mut self, b: &mut Builder, lhs: Built, op: Op) -> Result<(), TooDeep> {
        self.settle_literal(b);
        let (l, ld) = lhs;
        let (r, rd) = self.take_built();
        let s = l.span.to(r.span);
        let kind = ExprKind::Binary {
            op: bin_op(op.rule),
            lhs: Box::new(l),
            rhs: Box::new(r),
        };
        self.built = Some(b.node(kind, s, 1 + ld.max(rd), op.span)?);
        Ok(())
    }
}
