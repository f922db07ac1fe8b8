//! Constant folding of literal arithmetic, for the checks that need a value statically.

use crate::ast::{BinOp, Expr, ExprKind, UnOp};

/// A constant number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Num {
    /// An integer.
    Int(i64),
    /// A real.
    Real(f64),
}

impl Num {
    /// The value as a real.
    #[must_use]
    pub(crate) fn as_f64(self) -> f64 {
        match self {
            Num::Int(i) => i as f64,
            Num::Real(r) => r,
        }
    }
}

/// The value of `e` when it is built from number literals and `+ - * /` alone.
///
/// The tree is walked with an explicit stack (a chain of ten thousand `+` is as flat as it
/// looks); any other operand, an overflow or a division by zero gives `None` at once.
#[must_use]
pub(crate) fn fold(e: &Expr) -> Option<Num> {
    enum Step<'a> {
        Visit(&'a Expr),
        Neg,
        Apply(BinOp),
    }
    let mut steps = vec![Step::Visit(e)];
    let mut values: Vec<Num> = Vec::new();
    while let Some(step) = steps.pop() {
        let value = match step {
            Step::Visit(e) => match &e.node {
                ExprKind::Int(i) => Num::Int(*i),
                ExprKind::Real(r) => Num::Real(*r),
                ExprKind::Paren(inner) => {
                    steps.push(Step::Visit(inner));
                    continue;
                }
                ExprKind::Unary {
                    op: UnOp::Neg,
                    expr,
                } => {
                    steps.extend([Step::Neg, Step::Visit(expr)]);
                    continue;
                }
                ExprKind::Binary { op, lhs, rhs } => {
                    steps.extend([Step::Apply(*op), Step::Visit(rhs), Step::Visit(lhs)]);
                    continue;
                }
                _ => return None,
            },
            Step::Neg => match values.pop()? {
                Num::Int(i) => Num::Int(i.checked_neg()?),
                Num::Real(r) => Num::Real(-r),
            },
            Step::Apply(op) => {
                let b = values.pop()?;
                let a = values.pop()?;
                binary(op, a, b)?
            }
        };
        values.push(value);
    }
    values.pop()
}

fn binary(op: BinOp, a: Num, b: Num) -> Option<Num> {
    if let (Num::Int(x), Num::Int(y)) = (a, b) {
        return match op {
            BinOp::Add => x.checked_add(y).map(Num::Int),
            BinOp::Sub => x.checked_sub(y).map(Num::Int),
            BinOp::Mul => x.checked_mul(y).map(Num::Int),
            BinOp::Div if y != 0 => Some(Num::Real(x as f64 / y as f64)),
            BinOp::IntDiv if y != 0 => x.checked_div(y).map(Num::Int),
            BinOp::Rem if y != 0 => x.checked_rem(y).map(Num::Int),
            _ => None,
        };
    }
    let (x, y) = (a.as_f64(), b.as_f64());
    match op {
        BinOp::Add => Some(Num::Real(x + y)),
        BinOp::Sub => Some(Num::Real(x - y)),
        BinOp::Mul => Some(Num::Real(x * y)),
        BinOp::Div if y != 0.0 => Some(Num::Real(x / y)),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folds_literal_arithmetic_only() {
        let e = crate::parser::parse_expr(0, "1 - 0.25 * 2").unwrap();
        assert_eq!(fold(&e), Some(Num::Real(0.5)));
        let e = crate::parser::parse_expr(0, "-(3 + 4)").unwrap();
        assert_eq!(fold(&e), Some(Num::Int(-7)));
        let e = crate::parser::parse_expr(0, "1 - x").unwrap();
        assert_eq!(fold(&e), None);
        let e = crate::parser::parse_expr(0, "9223372036854775807 + 1").unwrap();
        assert_eq!(fold(&e), None);
    }

    #[test]
    fn folds_a_long_chain_without_recursion() {
        let text = vec!["1"; 10_001].join(" + ");
        let e = crate::parser::parse_expr(0, &text).unwrap();
        assert_eq!(fold(&e), Some(Num::Int(10_001)));
    }
}
