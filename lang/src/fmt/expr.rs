//! Expressions, with parentheses where the AST has `Paren` and wherever the precedence of
//! `parser/expr.rs` needs them to read back the same tree.
//!
//! Binding powers follow pest's Pratt parser: an infix operator at level `p` parses its
//! right operand absorbing operators above `p` (right associative `??`: at `p` and above), a
//! prefix operator absorbs operators at its own level and above, and `if ... else e` or a
//! quantifier's body absorbs everything after it.

use super::literal;
use crate::ast::{BinOp, Expr, ExprKind, UnOp};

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
/// bare: an operator after `e` with a higher level would be absorbed into `e`.
fn floor(e: &Expr) -> u8 {
    let (bp, rhs) = match &e.node {
        ExprKind::Binary { op, rhs, .. } => (right_bp(*op), rhs),
        ExprKind::Unary { op, expr } => (prefix_bp(*op), expr),
        ExprKind::If { .. } | ExprKind::Quant { .. } => return 0,
        k if is_negative_literal(k) => return NEG - 1,
        _ => return CLOSED,
    };
    if left_bad(rhs, bp) {
        bp
    } else {
        bp.min(floor(rhs))
    }
}

/// Prints `e` on one line.
pub(super) fn expr(e: &Expr) -> String {
    let mut out = String::new();
    operand(&mut out, e, 0, 0);
    out
}

/// Prints expressions separated by `, `.
pub(super) fn list(es: &[Expr]) -> String {
    es.iter().map(expr).collect::<Vec<_>>().join(", ")
}

/// Prints `e` between an operator with right binding power `left` and one with level
/// `right` (0 for none), in parentheses when it would not read back as itself.
fn operand(out: &mut String, e: &Expr, left: u8, right: u8) {
    if left_bad(e, left) || floor(e) < right {
        out.push('(');
        bare(out, e, 0, 0);
        out.push(')');
    } else {
        bare(out, e, left, right);
    }
}

fn bare(out: &mut String, e: &Expr, left: u8, right: u8) {
    match &e.node {
        ExprKind::Binary { op, lhs, rhs } => {
            operand(out, lhs, left, prec(*op));
            out.push(' ');
            out.push_str(op.symbol());
            out.push(' ');
            operand(out, rhs, right_bp(*op), right);
        }
        ExprKind::Unary { op, expr } => unary(out, *op, expr, right),
        ExprKind::Field { base, field } => {
            operand(out, base, left, POSTFIX);
            out.push('.');
            out.push_str(&field.node);
        }
        ExprKind::Index { base, index } => {
            operand(out, base, left, POSTFIX);
            out.push('[');
            out.push_str(&expr(index));
            out.push(']');
        }
        ExprKind::Unwrap(base) => {
            operand(out, base, left, POSTFIX);
            out.push('!');
        }
        _ => primary(out, &e.node),
    }
}

fn unary(out: &mut String, op: UnOp, e: &Expr, right: u8) {
    let mut inner = String::new();
    operand(&mut inner, e, prefix_bp(op), right);
    match op {
        UnOp::Not => out.push_str("not "),
        UnOp::Neg if inner.starts_with('-') => out.push_str("- "),
        UnOp::Neg => out.push('-'),
    }
    out.push_str(&inner);
}

fn primary(out: &mut String, e: &ExprKind) {
    match e {
        ExprKind::Bool(b) => out.push_str(if *b { "true" } else { "false" }),
        ExprKind::Int(v) => out.push_str(&v.to_string()),
        ExprKind::Real(v) if v.is_nan() => out.push_str("(0.0 / 0.0)"),
        ExprKind::Real(v) if v.is_sign_negative() => {
            out.push('-');
            out.push_str(&literal::real(-v));
        }
        ExprKind::Real(v) => out.push_str(&literal::real(*v)),
        ExprKind::Text(s) => out.push_str(&literal::text(s)),
        ExprKind::None => out.push_str("none"),
        ExprKind::SelfRef => out.push_str("self"),
        ExprKind::Name(n) => out.push_str(n),
        ExprKind::Call { name, args } => {
            out.push_str(&name.node);
            out.push('(');
            out.push_str(&list(args));
            out.push(')');
        }
        ExprKind::If {
            cond,
            then,
            otherwise,
        } => {
            let (c, t, o) = (expr(cond), expr(then), expr(otherwise));
            out.push_str(&format!("if {c} then {t} else {o}"));
        }
        ExprKind::Quant {
            kind,
            var,
            domain,
            body,
        } => {
            let (d, b) = (expr(domain), expr(body));
            out.push_str(&format!("{} {} in {d}: {b}", kind.keyword(), var.node));
        }
        ExprKind::List(items) => {
            out.push('[');
            out.push_str(&list(items));
            out.push(']');
        }
        ExprKind::Paren(inner) => {
            out.push('(');
            out.push_str(&expr(inner));
            out.push(')');
        }
        // The remaining kinds are handled by `bare`.
        ExprKind::Binary { .. }
        | ExprKind::Unary { .. }
        | ExprKind::Field { .. }
        | ExprKind::Index { .. }
        | ExprKind::Unwrap(_) => {}
    }
}
