//! How a value fits its place: the expected type, a condition's `bool`, a number, an
//! integer range; and literals that cannot be represented.

use super::Checker;
use super::consts::{Num, fold};
use super::env::Members;
use super::types::{Fit, Ty};
use crate::ast::{Expr, ExprKind};
use crate::code::Code;
use crate::span::Span;

impl Checker {
    pub(crate) fn mismatch(&mut self, span: Span, what: &str) -> Ty {
        self.error(Code::TypeMismatch, span, format!("expected {what}"));
        Ty::Error
    }

    /// Checks that `e` fits `expected`; returns its type.
    pub(crate) fn expect(&mut self, e: &Expr, expected: &Ty, what: &str) -> Ty {
        let t = self.infer(e, Some(expected));
        self.fit(e, &t, expected, what);
        t
    }

    /// Checks that `e`, of type `t`, fits `expected`.
    pub(crate) fn fit(&mut self, e: &Expr, t: &Ty, expected: &Ty, what: &str) {
        match t.fits(expected, &|d| self.env.is_range(d)) {
            Fit::Yes => self.check_range(e, expected),
            Fit::Optional => {
                self.error(Code::OptionalUse, e.span, format!("{what} needs a `{expected}`, but this is an optional `{t}`"))
                    .label("may be `none`")
                    .hint("unwrap it with `!` (an error when it is `none`) or give a default with `?? value`");
            }
            Fit::No => self.not_fitting(e, t, expected, what),
        }
    }

    fn not_fitting(&mut self, e: &Expr, t: &Ty, expected: &Ty, what: &str) {
        let base = match expected {
            Ty::Opt(inner) => inner.as_ref(),
            other => other,
        };
        if let (ExprKind::Name(n), Ty::Domain(_, dname)) = (&e.node, base) {
            if self.env.symbols.contains_key(n) && self.local(n).is_none() {
                let members = self.members_text(base);
                self.error(
                    Code::NotInDomain,
                    e.span,
                    format!("`{n}` is not a member of domain `{dname}`"),
                )
                .hint(format!("{what} is a `{dname}`: {members}"));
                return;
            }
        }
        self.error(
            Code::TypeMismatch,
            e.span,
            format!("{what} must be `{expected}`, found `{t}`"),
        )
        .label(format!("this is `{t}`"));
    }

    fn members_text(&self, t: &Ty) -> String {
        let Ty::Domain(d, _) = t else {
            return String::new();
        };
        match &self.env.domains[*d].members {
            Members::Symbols(s) if s.len() <= 8 => format!("one of {}", s.join(", ")),
            Members::Symbols(s) => {
                format!("one of {}, ... ({} members)", s[..8].join(", "), s.len())
            }
            Members::Range(lo, hi) => format!("an integer from {lo} to {hi}"),
            Members::Unknown => "a member the environment provides".into(),
        }
    }

    /// Constants passed where an integer-range domain is expected must lie in the range.
    fn check_range(&mut self, e: &Expr, expected: &Ty) {
        let base = match expected {
            Ty::Opt(inner) => inner.as_ref(),
            other => other,
        };
        let Ty::Domain(d, name) = base else { return };
        let Members::Range(lo, hi) = self.env.domains[*d].members else {
            return;
        };
        if let Some(Num::Int(v)) = fold(e) {
            if v < lo || v > hi {
                self.error(
                    Code::OutOfRange,
                    e.span,
                    format!("{v} is outside domain `{name}` ({lo}..{hi})"),
                )
                .hint(format!("a `{name}` is an integer from {lo} to {hi}"));
            }
        }
    }

    /// Checks a condition (`test`, `while`, `requires`...): it must be `bool`.
    pub(crate) fn expect_bool(&mut self, e: &Expr, what: &str) {
        let t = self.infer(e, Some(&Ty::Bool));
        self.bool_type(&t, e.span, what);
    }

    /// Checks that a condition's type `t` (of the text at `span`) is `bool`.
    pub(crate) fn bool_type(&mut self, t: &Ty, span: Span, what: &str) {
        match t.fits(&Ty::Bool, &|d| self.env.is_range(d)) {
            Fit::Yes => {}
            Fit::Optional => {
                self.error(
                    Code::OptionalUse,
                    span,
                    format!("{what} is an optional `{t}`, not `bool`"),
                )
                .hint("compare it (`x != none`) or give a default (`x ?? false`)");
            }
            Fit::No => {
                self.error(
                    Code::NonBoolCondition,
                    span,
                    format!("{what} must be `bool`, found `{t}`"),
                )
                .label(format!("this is `{t}`"))
                .hint("write a comparison such as `x > 0` or `x == y`");
            }
        }
    }

    /// Checks that `e` is a number; returns its type.
    pub(crate) fn expect_numeric(&mut self, e: &Expr, what: &str) -> Ty {
        let t = self.infer(e, Some(&Ty::Real));
        self.numeric_type(t, e.span, what)
    }

    /// Checks that `t` (the type of the text at `span`) is a number; returns it, or
    /// [`Ty::Error`] when it is not.
    pub(crate) fn numeric_type(&mut self, t: Ty, span: Span, what: &str) -> Ty {
        if t.is_numeric(&|d| self.env.is_range(d)) {
            return t;
        }
        if let Ty::Opt(_) = t {
            self.error(
                Code::OptionalUse,
                span,
                format!("{what} is an optional `{t}`, not a number"),
            )
            .hint("unwrap it with `!` or give a default with `??`");
        } else {
            self.error(
                Code::TypeMismatch,
                span,
                format!("{what} must be a number, found `{t}`"),
            );
        }
        Ty::Error
    }

    /// Reports a real literal too large for a 64-bit float (it would be infinite).
    pub(crate) fn real_too_large(&mut self, span: Span) {
        self.error(Code::BadLiteral, span, "real literal is too large")
            .label("this is beyond the largest real")
            .hint(format!(
                "reals are 64-bit floating point numbers, at most about {:e}",
                f64::MAX
            ));
    }
}
