//! Expressions, with parentheses where the AST has `Paren` and wherever the precedence of
//! `parser/expr.rs` needs them to read back the same tree.
//!
//! Binding powers follow pest's Pratt parser: an infix operator at level `p` parses its
//! right operand absorbing operators above `p` (right associative `??`: at `p` and above), a
//! prefix operator absorbs operators at its own level and above, and `if ... else e` or a
//! quantifier's body absorbs everything after it.
//!
//! The printer keeps what is left to print on an explicit stack, so a long chain of
//! operators or a deep tree prints without deepening the call stack.

use super::literal;
use crate::ast::{BinOp, Expr, ExprKind, UnOp};
use std::collections::HashMap;

const NOT: u8 = 30;
const NEG: u8 = 80;
const POSTFIX: u8 = 90;
/// The floor of an expression that absorbs nothing after it.
const CLOSED: u8 = u8::MAX;

/// The precedence level of a binary operator.
fn prec(op: BinOp) -> u8 {
    match op {
        BinOp::Or => 10,
        BinOp::And => 20,
        BinOp::Eq | BinOp::Ne | BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge | BinOp::In => 40,
        BinOp::Coalesce => 50,
        BinOp::Add | BinOp::Sub => 60,
        BinOp::Mul | BinOp::Div | BinOp::IntDiv | BinOp::Rem => 70,
    }
}

/// The binding power with which an operator parses its right operand.
fn right_bp(op: BinOp) -> u8 {
    match op {
        BinOp::Coalesce => prec(op) - 1,
        _ => prec(op),
    }
}

fn prefix_bp(op: UnOp) -> u8 {
    match op {
        UnOp::Not => NOT - 1,
        UnOp::Neg => NEG - 1,
    }
}

/// A negative number literal prints as `-n`, so it parses like a negation.
fn is_negative_literal(e: &ExprKind) -> bool {
    match e {
        ExprKind::Int(v) => *v < 0,
        ExprKind::Real(v) => v.is_sign_negative() && !v.is_nan(),
        _ => false,
    }
}

/// Whether `e`, printed bare after an operator with right binding power `left`, would lose
/// its top operator to that operator.
fn left_bad(e: &Expr, left: u8) -> bool {
    match &e.node {
        ExprKind::Binary { op, .. } => prec(*op) <= left,
        ExprKind::Field { .. } | ExprKind::Index { .. } | ExprKind::Unwrap(_) => POSTFIX <= left,
        _ => false,
    }
}

/// The lowest binding power still waiting for an operand on the right edge of `e` printed
/// bare: an operator after `e` with a higher level would be absorbed into `e`. Walks the
/// right edge in a loop; `memo` keeps what it found for each node on the way, so printing
/// a chain `a ?? b ?? ...` looks at each node once.
fn floor(e: &Expr, memo: &mut HashMap<*const Expr, u8>) -> u8 {
    let mut path: Vec<(*const Expr, u8)> = Vec::new();
    let mut node = e;
    let mut found = loop {
        if let Some(&f) = memo.get(&(node as *const Expr)) {
            break f;
        }
        let (bp, rhs) = match &node.node {
            ExprKind::Binary { op, rhs, .. } => (right_bp(*op), rhs),
            ExprKind::Unary { op, expr } => (prefix_bp(*op), expr),
            ExprKind::If { .. } | ExprKind::Quant { .. } => break 0,
            k if is_negative_literal(k) => break NEG - 1,
            _ => break CLOSED,
        };
        path.push((node, bp));
        if left_bad(rhs, bp) {
            break CLOSED;
        }
        node = rhs;
    };
    while let Some((n, bp)) = path.pop() {
        found = found.min(bp);
        memo.insert(n, found);
    }
    found
}

/// Prints `e` on one line.
pub(super) fn expr(e: &Expr) -> String {
    let mut p = ExprPrinter {
        out: String::new(),
        memo: HashMap::new(),
    };
    p.print(e);
    p.out
}

/// Prints expressions separated by `, `.
pub(super) fn list(es: &[Expr]) -> String {
    es.iter().map(expr).collect::<Vec<_>>().join(", ")
}

/// What is left to print, in order: the printer works through a stack of these, so no tree,
/// however deep, deepens the call stack.
enum Job<'a> {
    /// Text as it is.
    Text(&'a str),
    /// `e` between an operator of right binding power `left` and one of level `right`
    /// (0 for none), in parentheses when it would not read back as itself.
    Operand(&'a Expr, u8, u8),
    /// `e` without parentheses of its own.
    Bare(&'a Expr, u8, u8),
    /// A unary minus before the text printed since `at`: `- ` when that text starts with
    /// `-` (so `- -x` does not read as a comment or a decrement), `-` otherwise.
    Minus(usize),
    /// Items separated by `, `, each a whole expression.
    Items(&'a [Expr]),
}

/// The text so far, and [`floor`]'s findings for the nodes of the tree being printed.
struct ExprPrinter {
    out: String,
    memo: HashMap<*const Expr, u8>,
}

impl ExprPrinter {
    fn print(&mut self, e: &Expr) {
        let mut jobs = vec![Job::Operand(e, 0, 0)];
        while let Some(job) = jobs.pop() {
            match job {
                Job::Text(t) => self.out.push_str(t),
                Job::Operand(e, left, right) => {
                    if left_bad(e, left) || floor(e, &mut self.memo) < right {
                        jobs.extend([Job::Text(")"), Job::Bare(e, 0, 0), Job::Text("(")]);
                    } else {
                        jobs.push(Job::Bare(e, left, right));
                    }
                }
                Job::Bare(e, left, right) => self.bare(e, left, right, &mut jobs),
                Job::Minus(at) => {
                    let minus = if self.out[at..].starts_with('-') {
                        "- "
                    } else {
                        "-"
                    };
                    self.out.insert_str(at, minus);
                }
                Job::Items(items) => {
                    for (i, item) in items.iter().enumerate().rev() {
                        jobs.push(Job::Operand(item, 0, 0));
                        if i > 0 {
                            jobs.push(Job::Text(", "));
                        }
                    }
                }
            }
        }
    }

    /// Schedules `e` printed without parentheses of its own (the jobs run last pushed first).
    fn bare<'a>(&mut self, e: &'a Expr, left: u8, right: u8, jobs: &mut Vec<Job<'a>>) {
        match &e.node {
            ExprKind::Binary { op, lhs, rhs } => jobs.extend([
                Job::Operand(rhs, right_bp(*op), right),
                Job::Text(" "),
                Job::Text(op.symbol()),
                Job::Text(" "),
                Job::Operand(lhs, left, prec(*op)),
            ]),
            ExprKind::Unary {
                op: UnOp::Not,
                expr,
            } => {
                jobs.extend([
                    Job::Operand(expr, prefix_bp(UnOp::Not), right),
                    Job::Text("not "),
                ]);
            }
            ExprKind::Unary {
                op: UnOp::Neg,
                expr,
            } => jobs.extend([
                Job::Minus(self.out.len()),
                Job::Operand(expr, prefix_bp(UnOp::Neg), right),
            ]),
            ExprKind::Field { base, field } => jobs.extend([
                Job::Text(&field.node),
                Job::Text("."),
                Job::Operand(base, left, POSTFIX),
            ]),
            ExprKind::Index { base, index } => jobs.extend([
                Job::Text("]"),
                Job::Operand(index, 0, 0),
                Job::Text("["),
                Job::Operand(base, left, POSTFIX),
            ]),
            ExprKind::Unwrap(base) => {
                jobs.extend([Job::Text("!"), Job::Operand(base, left, POSTFIX)])
            }
            _ => self.primary(e, jobs),
        }
    }

    fn primary<'a>(&mut self, e: &'a Expr, jobs: &mut Vec<Job<'a>>) {
        match &e.node {
            ExprKind::Bool(b) => self.out.push_str(if *b { "true" } else { "false" }),
            ExprKind::Int(v) => self.out.push_str(&v.to_string()),
            ExprKind::Real(v) if v.is_nan() => self.out.push_str("(0.0 / 0.0)"),
            ExprKind::Real(v) if v.is_sign_negative() => {
                self.out.push('-');
                self.out.push_str(&literal::real(-v));
            }
            ExprKind::Real(v) => self.out.push_str(&literal::real(*v)),
            ExprKind::Text(s) => self.out.push_str(&literal::text(s)),
            ExprKind::None => self.out.push_str("none"),
            ExprKind::SelfRef => self.out.push_str("self"),
            ExprKind::Name(n) => self.out.push_str(n),
            ExprKind::Call { name, args } => jobs.extend([
                Job::Text(")"),
                Job::Items(args),
                Job::Text("("),
                Job::Text(&name.node),
            ]),
            ExprKind::If {
                cond,
                then,
                otherwise,
            } => jobs.extend([
                Job::Operand(otherwise, 0, 0),
                Job::Text(" else "),
                Job::Operand(then, 0, 0),
                Job::Text(" then "),
                Job::Operand(cond, 0, 0),
                Job::Text("if "),
            ]),
            ExprKind::Quant {
                kind,
                var,
                domain,
                body,
            } => jobs.extend([
                Job::Operand(body, 0, 0),
                Job::Text(": "),
                Job::Operand(domain, 0, 0),
                Job::Text(" in "),
                Job::Text(&var.node),
                Job::Text(" "),
                Job::Text(kind.keyword()),
            ]),
            ExprKind::List(items) => {
                jobs.extend([Job::Text("]"), Job::Items(items), Job::Text("[")]);
            }
            ExprKind::Paren(inner) => {
                jobs.extend([Job::Text(")"), Job::Operand(inner, 0, 0), Job::Text("(")]);
            }
            // The remaining kinds are scheduled by `bare`.
            ExprKind::Binary { .. }
            | ExprKind::Unary { .. }
            | ExprKind::Field { .. }
            | ExprKind::Index { .. }
            | ExprKind::Unwrap(_) => {}
        }
    }
}
