//! Random expressions, raw (any tree) or normalised (as the parser builds it).

use super::{ident, sp};
use proptest::prelude::*;
use readylog_lang::ast::{BinOp, Expr, ExprKind, QuantKind, UnOp};
use readylog_lang::fmt::format_expr;
use readylog_lang::parse_expr;

const BIN_OPS: [BinOp; 16] = [
    BinOp::Or,
    BinOp::And,
    BinOp::Eq,
    BinOp::Ne,
    BinOp::Lt,
    BinOp::Le,
    BinOp::Gt,
    BinOp::Ge,
    BinOp::In,
    BinOp::Coalesce,
    BinOp::Add,
    BinOp::Sub,
    BinOp::Mul,
    BinOp::Div,
    BinOp::IntDiv,
    BinOp::Rem,
];

const QUANTS: [QuantKind; 8] = [
    QuantKind::Exists,
    QuantKind::Forall,
    QuantKind::Count,
    QuantKind::Sum,
    QuantKind::Min,
    QuantKind::Max,
    QuantKind::Argmin,
    QuantKind::Argmax,
];

fn real() -> impl Strategy<Value = f64> {
    prop_oneof![
        (0u32..1000).prop_map(|n| f64::from(n) / 10.0),
        any::<f64>()
            .prop_map(f64::abs)
            .prop_filter("a number", |v| !v.is_nan()),
    ]
}

fn text() -> impl Strategy<Value = String> {
    let chars = vec!['a', 'Z', '\\', '"', '\n', '\t', '/', '*', 'é', '{', ';'];
    prop::collection::vec(prop::sample::select(chars), 0..6).prop_map(|cs| cs.into_iter().collect())
}

fn leaf() -> impl Strategy<Value = Expr> {
    prop_oneof![
        any::<bool>().prop_map(ExprKind::Bool),
        prop_oneof![0i64..10, 0i64..=i64::MAX].prop_map(ExprKind::Int),
        real().prop_map(ExprKind::Real),
        text().prop_map(ExprKind::Text),
        Just(ExprKind::None),
        Just(ExprKind::SelfRef),
        ident().prop_map(|i| ExprKind::Name(i.node)),
    ]
    .prop_map(sp)
}

/// Any expression tree, with or without the parentheses its precedence needs.
pub fn raw() -> impl Strategy<Value = Expr> {
    leaf().prop_recursive(5, 48, 3, |inner| {
        let b = || inner.clone().prop_map(Box::new);
        // Weighted towards operators, so that they meet each other often.
        prop_oneof![
            8 => (prop::sample::select(BIN_OPS.to_vec()), b(), b())
                .prop_map(|(op, lhs, rhs)| ExprKind::Binary { op, lhs, rhs }),
            3 => (prop::sample::select(vec![UnOp::Neg, UnOp::Not]), b())
                .prop_map(|(op, expr)| ExprKind::Unary { op, expr }),
            1 => (b(), ident()).prop_map(|(base, field)| ExprKind::Field { base, field }),
            1 => (b(), b()).prop_map(|(base, index)| ExprKind::Index { base, index }),
            1 => b().prop_map(ExprKind::Unwrap),
            1 => (ident(), prop::collection::vec(inner.clone(), 0..3))
                .prop_map(|(name, args)| ExprKind::Call { name, args }),
            1 => (b(), b(), b()).prop_map(|(cond, then, otherwise)| ExprKind::If {
                cond,
                then,
                otherwise
            }),
            1 => (prop::sample::select(QUANTS.to_vec()), ident(), b(), b()).prop_map(
                |(kind, var, domain, body)| ExprKind::Quant {
                    kind,
                    var,
                    domain,
                    body
                }
            ),
            1 => prop::collection::vec(inner.clone(), 0..3).prop_map(ExprKind::List),
            1 => b().prop_map(ExprKind::Paren),
        ]
        .prop_map(sp)
    })
}

/// An expression as the parser builds it: a raw tree printed and parsed back. (If that
/// failed, the tree is kept as it is and the property using it fails.)
pub fn normal() -> impl Strategy<Value = Expr> {
    raw().prop_map(|e| parse_expr(0, &format_expr(&e)).unwrap_or(e))
}

/// `e` without its `Paren` nodes: the tree that says the same thing.
pub fn strip(e: &Expr) -> Expr {
    let b = |e: &Expr| Box::new(strip(e));
    let kind = match &e.node {
        ExprKind::Paren(inner) => return strip(inner),
        ExprKind::Call { name, args } => ExprKind::Call {
            name: name.clone(),
            args: args.iter().map(strip).collect(),
        },
        ExprKind::Field { base, field } => ExprKind::Field {
            base: b(base),
            field: field.clone(),
        },
        ExprKind::Index { base, index } => ExprKind::Index {
            base: b(base),
            index: b(index),
        },
        ExprKind::Unwrap(x) => ExprKind::Unwrap(b(x)),
        ExprKind::Unary { op, expr } => ExprKind::Unary {
            op: *op,
            expr: b(expr),
        },
        ExprKind::Binary { op, lhs, rhs } => ExprKind::Binary {
            op: *op,
            lhs: b(lhs),
            rhs: b(rhs),
        },
        ExprKind::If {
            cond,
            then,
            otherwise,
        } => ExprKind::If {
            cond: b(cond),
            then: b(then),
            otherwise: b(otherwise),
        },
        ExprKind::Quant {
            kind,
            var,
            domain,
            body,
        } => ExprKind::Quant {
            kind: *kind,
            var: var.clone(),
            domain: b(domain),
            body: b(body),
        },
        ExprKind::List(items) => ExprKind::List(items.iter().map(strip).collect()),
        other => other.clone(),
    };
    sp(kind)
}
