//! Unit tests of expression printing: precedence, negative numbers, reals and texts.

use super::fmt;
use crate::ast::{BinOp, Expr, ExprKind, UnOp};
use crate::fmt::format_expr;
use crate::parser::parse_expr;

/// Formats the expression of `fn f(): int = <src>`.
fn fmt_expr(src: &str) -> String {
    let out = fmt(&format!("fn f(): int = {src}\n"));
    out.strip_prefix("fn f(): int = ")
        .and_then(|s| s.strip_suffix('\n'))
        .unwrap()
        .to_string()
}

fn e(kind: ExprKind) -> Box<Expr> {
    Box::new(Expr::new(kind, Default::default()))
}

fn bin(op: BinOp, lhs: ExprKind, rhs: ExprKind) -> ExprKind {
    ExprKind::Binary {
        op,
        lhs: e(lhs),
        rhs: e(rhs),
    }
}

fn name(n: &str) -> ExprKind {
    ExprKind::Name(n.to_string())
}

#[test]
fn user_parentheses_are_kept_and_none_are_added() {
    assert_eq!(fmt_expr("(a+b)*c"), "(a + b) * c");
    assert_eq!(fmt_expr("a+b*c"), "a + b * c");
    assert_eq!(fmt_expr("a + (b * c)"), "a + (b * c)");
    assert_eq!(fmt_expr("a-(b-c)"), "a - (b - c)");
    assert_eq!(fmt_expr("a ?? b ?? c"), "a ?? b ?? c");
    assert_eq!(fmt_expr("(a ?? b) ?? c"), "(a ?? b) ?? c");
    assert_eq!(fmt_expr("not a == b and c or d"), "not a == b and c or d");
    assert_eq!(fmt_expr("x.pos.x+l[i+1]!"), "x.pos.x + l[i + 1]!");
    assert_eq!(
        fmt_expr("(if a then b else c) + 1"),
        "(if a then b else c) + 1"
    );
}

#[test]
fn precedence_adds_the_parentheses_a_built_tree_needs() {
    let sum = bin(BinOp::Add, name("a"), name("b"));
    let cases = [
        (bin(BinOp::Mul, sum.clone(), name("c")), "(a + b) * c"),
        (bin(BinOp::Sub, name("c"), sum.clone()), "c - (a + b)"),
        (bin(BinOp::Add, sum.clone(), name("c")), "a + b + c"),
        (
            bin(
                BinOp::Coalesce,
                bin(BinOp::Coalesce, name("a"), name("b")),
                name("c"),
            ),
            "(a ?? b) ?? c",
        ),
        (
            bin(
                BinOp::Eq,
                bin(BinOp::Eq, name("a"), unary(UnOp::Not, name("b"))),
                name("c"),
            ),
            "(a == not b) == c",
        ),
        (
            unary(UnOp::Not, bin(BinOp::And, name("a"), name("b"))),
            "not (a and b)",
        ),
        (unary(UnOp::Neg, sum.clone()), "-(a + b)"),
        (field(unary(UnOp::Neg, name("a"))), "(-a).x"),
        (field(ExprKind::Int(-1)), "(-1).x"),
        (
            bin(BinOp::Add, if_expr(), name("d")),
            "(if a then b else c) + d",
        ),
        (
            bin(BinOp::Add, name("d"), if_expr()),
            "d + if a then b else c",
        ),
    ];
    for (kind, want) in cases {
        let tree = Expr::new(kind, Default::default());
        let shown = format_expr(&tree);
        assert_eq!(shown, want);
        let back = parse_expr(0, &shown).unwrap();
        assert_eq!(format_expr(&back), shown);
    }
}

fn unary(op: UnOp, x: ExprKind) -> ExprKind {
    ExprKind::Unary { op, expr: e(x) }
}

fn field(base: ExprKind) -> ExprKind {
    ExprKind::Field {
        base: e(base),
        field: crate::span::Spanned::new("x".to_string(), Default::default()),
    }
}

fn if_expr() -> ExprKind {
    ExprKind::If {
        cond: e(name("a")),
        then: e(name("b")),
        otherwise: e(name("c")),
    }
}

#[test]
fn negative_numbers() {
    assert_eq!(fmt_expr("a--1"), "a - -1");
    assert_eq!(fmt_expr("--x"), "- -x");
    assert_eq!(fmt_expr("-1.5*-2"), "-1.5 * -2");
    assert_eq!(fmt_expr("-(1)"), "-(1)");
    assert_eq!(fmt("domain D = -3..-1"), "domain D = -3..-1\n");
}

#[test]
fn reals_and_texts() {
    assert_eq!(fmt_expr("1.0E20"), "1.0e20");
    assert_eq!(fmt_expr("1.50"), "1.5");
    assert_eq!(fmt_expr("100.0e-2"), "1.0");
    assert_eq!(fmt_expr("0.000001"), "1.0e-6");
    assert_eq!(fmt_expr("1.0e999"), "1.0e999");
    assert_eq!(fmt_expr(r#""a\"b\\ // c""#), r#""a\"b\\ // c""#);
}
