//! Binary operators. A chain of them is typed in a loop: the left spine of `a + b - c`
//! (any operators but `??`) from its leftmost operand up, the right spine of `a ?? b ?? c`
//! from the top down and back, so a long chain never deepens the call stack.

use super::Checker;
use super::types::{Fit, Ty};
use crate::ast::{BinOp, Expr, ExprKind};
use crate::code::Code;
use crate::span::Span;

/// Whether `e` continues a left spine: a binary operator other than `??`.
fn is_spine(e: &Expr) -> bool {
    matches!(&e.node, ExprKind::Binary { op, .. } if *op != BinOp::Coalesce)
}

/// What the leftmost operand of `op` is inferred against.
fn left_expected(op: BinOp) -> Option<&'static Ty> {
    match op {
        BinOp::And | BinOp::Or => Some(&Ty::Bool),
        BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => Some(&Ty::Real),
        _ => None,
    }
}

impl Checker {
    /// The type of the binary expression `e`.
    pub(crate) fn binary_expr(&mut self, e: &Expr) -> Ty {
        if let ExprKind::Binary {
            op: BinOp::Coalesce,
            ..
        } = e.node
        {
            return self.coalesce_chain(e);
        }
        if let ExprKind::Binary { op, lhs, rhs } = &e.node {
            if !is_spine(lhs) {
                let lt = self.infer(lhs, left_expected(*op));
                return self.binary(*op, lhs, lt, rhs);
            }
        }
        let mut spine: Vec<(BinOp, &Expr, &Expr)> = Vec::new();
        let mut leftmost = e;
        while let (true, ExprKind::Binary { op, lhs, rhs }) = (is_spine(leftmost), &leftmost.node) {
            spine.push((*op, lhs, rhs));
            leftmost = lhs;
        }
        let expected = spine.last().and_then(|(op, _, _)| left_expected(*op));
        let mut ty = self.infer(leftmost, expected);
        for (op, l, r) in spine.into_iter().rev() {
            ty = self.binary(op, l, ty, r);
        }
        ty
    }

    /// The type of the `??` chain `e` (`a ?? b ?? c` is `a ?? (b ?? c)`): each left operand
    /// must be optional, and each default must fit the value it stands in for.
    fn coalesce_chain(&mut self, e: &Expr) -> Ty {
        // The nodes whose left operand is optional, with its value type, from the top down.
        let mut open: Vec<(&Expr, Ty)> = Vec::new();
        let mut node = e;
        let mut ty = loop {
            let ExprKind::Binary {
                op: BinOp::Coalesce,
                lhs,
                rhs,
            } = &node.node
            else {
                // The last default: it must fit the value of the last optional.
                let (_, t) = open.pop().unwrap_or((node, Ty::Error));
                self.expect(node, &t, "the default after `??`");
                break t;
            };
            let lt = self.infer(lhs, None);
            match self.coalesce_lhs(lhs, lt) {
                Ok(t) => open.push((node, t)),
                Err(t) => break t,
            }
            node = rhs;
        };
        // Back up: the value of each inner `??` is the default of the one above it.
        while let Some((above, t)) = open.pop() {
            if let ExprKind::Binary { rhs, .. } = &above.node {
                self.fit(rhs, &ty, &t, "the default after `??`");
            }
            ty = t;
        }
        ty
    }

    /// The value type of the optional left operand `l` of `??`, of type `lt`; otherwise (a
    /// value that is never `none` is reported) the type of the whole `??`, as `Err`.
    fn coalesce_lhs(&mut self, l: &Expr, lt: Ty) -> Result<Ty, Ty> {
        match lt {
            Ty::Opt(t) => Ok(*t),
            Ty::Error => Err(Ty::Error),
            t => {
                self.error(
                    Code::TypeMismatch,
                    l.span,
                    format!("`??` gives a default for an optional, but this is `{t}`"),
                )
                .hint("remove `?? ...`: the value is never `none`");
                Err(t)
            }
        }
    }

    /// The type of `l op r`, where `lt` is the type of `l` (already inferred).
    fn binary(&mut self, op: BinOp, l: &Expr, lt: Ty, r: &Expr) -> Ty {
        match op {
            BinOp::And | BinOp::Or => {
                let what = format!("the operand of `{}`", op.symbol());
                self.bool_type(&lt, l.span, &what);
                self.expect_bool(r, &what);
                Ty::Bool
            }
            BinOp::Eq | BinOp::Ne => {
                let a = lt;
                let b = self.infer(r, Some(&a));
                let ranges = |d| self.env.is_range(d);
                let ok = |x: &Ty, y: &Ty| x.fits(y, &ranges) != Fit::No;
                if !ok(&a, &b) && !ok(&b, &a) && a != Ty::None && b != Ty::None {
                    self.error(
                        Code::TypeMismatch,
                        l.span.to(r.span),
                        format!("cannot compare `{a}` with `{b}`"),
                    );
                }
                Ty::Bool
            }
            BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge => {
                let what = format!("the operand of `{}`", op.symbol());
                self.numeric_type(lt, l.span, &what);
                self.expect_numeric(r, &what);
                Ty::Bool
            }
            BinOp::In => {
                let elem = lt;
                match self.infer(r, None) {
                    Ty::List(t) => {
                        self.check_fit(&elem, &t, l.span, "the element");
                    }
                    Ty::Error => {}
                    t => {
                        self.mismatch(r.span, &format!("a list after `in`, found `{t}`"));
                    }
                }
                Ty::Bool
            }
            BinOp::Coalesce => match self.coalesce_lhs(l, lt) {
                Ok(t) => {
                    self.expect(r, &t, "the default after `??`");
                    t
                }
                Err(t) => t,
            },
            _ => self.arith(op, l, lt, r),
        }
    }

    fn check_fit(&mut self, t: &Ty, expected: &Ty, span: Span, what: &str) {
        if t.fits(expected, &|d| self.env.is_range(d)) == Fit::No {
            self.error(
                Code::TypeMismatch,
                span,
                format!("{what} must be `{expected}`, found `{t}`"),
            );
        }
    }

    fn arith(&mut self, op: BinOp, l: &Expr, lt: Ty, r: &Expr) -> Ty {
        let a = lt;
        let b = self.infer(r, None);
        let num = |t: &Ty| t.is_numeric(&|d| self.env.is_range(d));
        let int = |t: &Ty| {
            matches!(t, Ty::Int | Ty::Error)
                || matches!(t, Ty::Domain(d, _) if self.env.is_range(*d))
        };
        let sym = op.symbol();
        match (op, &a, &b) {
            (_, Ty::Error, _) | (_, _, Ty::Error) => Ty::Error,
            (BinOp::Add, Ty::Text, Ty::Text) => Ty::Text,
            (BinOp::Add | BinOp::Sub, Ty::Vec2, Ty::Vec2) => Ty::Vec2,
            (BinOp::Add | BinOp::Sub, Ty::Vec3, Ty::Vec3) => Ty::Vec3,
            (BinOp::Mul, v @ (Ty::Vec2 | Ty::Vec3), s)
            | (BinOp::Mul, s, v @ (Ty::Vec2 | Ty::Vec3))
                if num(s) =>
            {
                v.clone()
            }
            (BinOp::Div, v @ (Ty::Vec2 | Ty::Vec3), s) if num(s) => v.clone(),
            (BinOp::IntDiv | BinOp::Rem, x, y) if int(x) && int(y) => Ty::Int,
            (BinOp::IntDiv | BinOp::Rem, _, _) => {
                self.error(
                    Code::TypeMismatch,
                    l.span.to(r.span),
                    format!("`{sym}` needs two integers, found `{a}` and `{b}`"),
                )
                .hint("use `/` for real division");
                Ty::Error
            }
            (BinOp::Div, x, y) if num(x) && num(y) => Ty::Real,
            (_, x, y) if int(x) && int(y) => Ty::Int,
            (_, x, y) if num(x) && num(y) => Ty::Real,
            (_, Ty::Opt(_), _) | (_, _, Ty::Opt(_)) => {
                let span = if matches!(a, Ty::Opt(_)) {
                    l.span
                } else {
                    r.span
                };
                self.error(
                    Code::OptionalUse,
                    span,
                    format!("`{sym}` on an optional value"),
                )
                .hint("unwrap it with `!` or give a default with `??`");
                Ty::Error
            }
            _ => {
                self.error(
                    Code::TypeMismatch,
                    l.span.to(r.span),
                    format!("`{sym}` cannot combine `{a}` and `{b}`"),
                );
                Ty::Error
            }
        }
    }
}
