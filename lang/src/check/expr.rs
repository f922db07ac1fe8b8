//! Typing expressions: names, calls, operators, quantifiers, and how a value fits a place.

use super::Checker;
use super::env::NameKind;
use super::suggest::did_you_mean;
use super::types::{Fit, Ty};
use crate::ast::{Expr, ExprKind, QuantKind, UnOp};
use crate::code::Code;
use crate::span::Span;

impl Checker {
    /// The type of `e`, with symbols resolved against `expected` where given.
    pub(crate) fn infer(&mut self, e: &Expr, expected: Option<&Ty>) -> Ty {
        match &e.node {
            ExprKind::Bool(_) => Ty::Bool,
            ExprKind::Int(_) => Ty::Int,
            ExprKind::Real(v) => {
                if v.is_infinite() {
                    self.real_too_large(e.span);
                }
                Ty::Real
            }
            ExprKind::Text(_) => Ty::Text,
            ExprKind::None => Ty::None,
            ExprKind::SelfRef => self.self_type(expected),
            ExprKind::Paren(inner) => self.infer(inner, expected),
            ExprKind::Name(n) => self.name(n, e.span, expected),
            ExprKind::Call { name, args } => self.call_expr(&name.node, name.span, args, e.span),
            ExprKind::Field { base, field } => {
                let t = self.infer(base, None);
                self.field(&t, &field.node, field.span)
            }
            ExprKind::Index { base, index } => {
                let t = self.infer(base, None);
                self.expect(index, &Ty::Int, "a list index");
                match t {
                    Ty::List(elem) => *elem,
                    Ty::Error => Ty::Error,
                    other => self.mismatch(base.span, &format!("a list to index, found `{other}`")),
                }
            }
            ExprKind::Unwrap(inner) => match self.infer(inner, None) {
                Ty::Opt(t) => *t,
                Ty::Error => Ty::Error,
                other => {
                    self.error(
                        Code::TypeMismatch,
                        e.span,
                        format!("`!` unwraps an optional, but this is `{other}`"),
                    )
                    .hint("remove the `!`: the value is never `none`");
                    other
                }
            },
            ExprKind::Unary { op, expr } => self.unary(*op, expr),
            ExprKind::Binary { .. } => self.binary_expr(e),
            ExprKind::If {
                cond,
                then,
                otherwise,
            } => {
                self.expect_bool(cond, "the condition of `if`");
                let a = self.infer(then, expected);
                let b = self.infer(otherwise, expected.or(Some(&a)));
                self.join(&a, &b, otherwise.span)
            }
            ExprKind::Quant {
                kind,
                var,
                domain,
                body,
            } => self.quant(*kind, var, domain, body),
            ExprKind::List(items) => self.list(items, expected),
        }
    }

    /// `self` is a `Robot`, and may also belong to any `extern domain` whose members the
    /// environment provides (a team's `Player`s, say).
    fn self_type(&self, expected: Option<&Ty>) -> Ty {
        let base = match expected {
            Some(Ty::Opt(inner)) => Some(inner.as_ref()),
            other => other,
        };
        if let Some(Ty::Domain(d, name)) = base {
            let info = &self.env.domains[*d];
            // A world binds its robots' names into its extern domains (listed members or
            // not); `self` is one of them there.
            if info.is_extern {
                return Ty::Domain(*d, name.clone());
            }
        }
        self.env
            .robot
            .map_or(Ty::Error, |d| Ty::Domain(d, "Robot".into()))
    }

    fn list(&mut self, items: &[Expr], expected: Option<&Ty>) -> Ty {
        let want = match expected {
            Some(Ty::List(t)) => Some((**t).clone()),
            _ => None,
        };
        let mut elem: Option<Ty> = want.clone();
        for it in items {
            let t = self.infer(it, elem.as_ref());
            elem = Some(match elem {
                None => t,
                Some(prev) => self.join(&prev, &t, it.span),
            });
        }
        Ty::List(Box::new(elem.unwrap_or(Ty::Error)))
    }

    /// The type of two branches together (`int` and `real` make `real`).
    fn join(&mut self, a: &Ty, b: &Ty, span: Span) -> Ty {
        let ranges = |d| self.env.is_range(d);
        match (a, b) {
            _ if b.fits(a, &ranges) == Fit::Yes => a.clone(),
            _ if a.fits(b, &ranges) == Fit::Yes => b.clone(),
            (Ty::None, t) | (t, Ty::None) => Ty::Opt(Box::new(t.clone())),
            _ => self.mismatch(span, &format!("`{a}` like the other branch, found `{b}`")),
        }
    }

    fn name(&mut self, n: &str, span: Span, expected: Option<&Ty>) -> Ty {
        if let Some(t) = self.local(n) {
            return t.clone();
        }
        if n == "now" && self.env.lookup(n).is_none() {
            return Ty::Real;
        }
        match self.env.lookup(n) {
            Some(NameKind::Fluent(i)) => {
                let f = &self.env.fluents[i];
                if !f.params.is_empty() {
                    let k = f.params.len();
                    self.error(
                        Code::Arity,
                        span,
                        format!("fluent `{n}` takes {k} argument{}", plural(k)),
                    )
                    .hint(format!("write `{n}(...)` with {k} argument{}", plural(k)));
                    return Ty::Error;
                }
                f.ty.clone()
            }
            Some(NameKind::Fn(i)) => {
                let sig = &self.env.fns[i];
                if !sig.params.is_empty() {
                    let k = sig.params.len();
                    self.error(
                        Code::Arity,
                        span,
                        format!("function `{n}` takes {k} argument{}", plural(k)),
                    );
                    return Ty::Error;
                }
                sig.ret.clone()
            }
            Some(kind @ NameKind::Domain(_))
            | Some(kind @ (NameKind::Action(_) | NameKind::Proc(_))) => {
                let hint = match kind {
                    NameKind::Domain(_) => {
                        "a domain names a set: range over it with `pick`, `exists` or `for`"
                    }
                    _ => {
                        "actions and procedures are statements: write them on their own, ending with `;`"
                    }
                };
                self.error(
                    Code::WrongKind,
                    span,
                    format!("`{n}` is {}, not a value", kind.describe()),
                )
                .hint(hint);
                Ty::Error
            }
            None => self.symbol(n, span, expected),
        }
    }

    fn symbol(&mut self, n: &str, span: Span, expected: Option<&Ty>) -> Ty {
        let Some(domains) = self.env.symbols.get(n) else {
            self.unknown_name(n, span);
            return Ty::Error;
        };
        let wanted = match expected {
            Some(Ty::Domain(d, _)) => Some(*d),
            Some(Ty::Opt(inner)) => match inner.as_ref() {
                Ty::Domain(d, _) => Some(*d),
                _ => None,
            },
            _ => None,
        };
        let d = wanted.filter(|w| domains.contains(w)).unwrap_or(domains[0]);
        Ty::Domain(d, self.env.domains[d].name.clone())
    }

    pub(crate) fn unknown_name(&mut self, n: &str, span: Span) {
        let locals: Vec<String> = self.scope.iter().map(|(s, _)| s.clone()).collect();
        let mut candidates: Vec<&str> = self.env.all_names().collect();
        candidates.extend(locals.iter().map(String::as_str));
        candidates.extend(BUILTIN_FNS);
        let hint = did_you_mean(n, candidates).map(|s| format!("did you mean `{s}`?"));
        let d = self.error(Code::UnknownName, span, format!("unknown name `{n}`"));
        d.label("not declared");
        if let Some(h) = hint {
            d.hint(h);
        }
    }

    fn field(&mut self, t: &Ty, field: &str, span: Span) -> Ty {
        match (t, field) {
            (Ty::Error, _) => Ty::Error,
            (Ty::Vec2 | Ty::Vec3 | Ty::Pose, "x" | "y") | (Ty::Vec3, "z") | (Ty::Pose, "theta") => {
                Ty::Real
            }
            (Ty::Pose, "pos") => Ty::Vec2,
            (Ty::Opt(_), _) => {
                self.error(
                    Code::OptionalUse,
                    span,
                    format!("`.{field}` of an optional `{t}`"),
                )
                .hint("unwrap it first with `!`, or give a default with `??`");
                Ty::Error
            }
            _ => {
                let fields = match t {
                    Ty::Vec2 => "`.x` and `.y`",
                    Ty::Vec3 => "`.x`, `.y` and `.z`",
                    Ty::Pose => "`.pos`, `.theta`, `.x` and `.y`",
                    _ => "no fields",
                };
                self.error(
                    Code::UnknownField,
                    span,
                    format!("`{t}` has no field `{field}`"),
                )
                .hint(format!("`{t}` has {fields}"));
                Ty::Error
            }
        }
    }

    fn unary(&mut self, op: UnOp, e: &Expr) -> Ty {
        match op {
            UnOp::Not => {
                self.expect_bool(e, "the operand of `not`");
                Ty::Bool
            }
            UnOp::Neg => match self.infer(e, None) {
                Ty::Vec2 => Ty::Vec2,
                Ty::Vec3 => Ty::Vec3,
                Ty::Domain(d, _) if self.env.is_range(d) => Ty::Int,
                t @ (Ty::Int | Ty::Real | Ty::Error) => t,
                t => self.mismatch(
                    e.span,
                    &format!("a number or vector after `-`, found `{t}`"),
                ),
            },
        }
    }

    /// The type of the values a `pick`, quantifier or `for` ranges over.
    pub(crate) fn range_elem(&mut self, domain: &Expr) -> Ty {
        if let ExprKind::Name(n) = &domain.node {
            if self.local(n).is_none() {
                if let Some(NameKind::Domain(d)) = self.env.lookup(n) {
                    return Ty::Domain(d, n.clone());
                }
            }
        }
        match self.infer(domain, None) {
            Ty::List(t) => *t,
            Ty::Error => Ty::Error,
            t => {
                self.error(
                    Code::WrongKind,
                    domain.span,
                    format!("expected a domain or a list to range over, found `{t}`"),
                )
                .hint("write the name of a domain, such as `pick r in Room`, or a list");
                Ty::Error
            }
        }
    }

    fn quant(
        &mut self,
        kind: QuantKind,
        var: &crate::span::Ident,
        domain: &Expr,
        body: &Expr,
    ) -> Ty {
        let elem = self.range_elem(domain);
        self.scope.push((var.node.clone(), elem.clone()));
        let t = match kind {
            QuantKind::Exists | QuantKind::Forall => {
                self.expect_bool(body, &format!("the body of `{}`", kind.keyword()));
                Ty::Bool
            }
            QuantKind::Count => {
                self.expect_bool(body, "the body of `count`");
                Ty::Int
            }
            QuantKind::Sum | QuantKind::Min | QuantKind::Max => {
                let t = self.expect_numeric(body, &format!("the body of `{}`", kind.keyword()));
                if matches!(t, Ty::Domain(..)) {
                    Ty::Int
                } else {
                    t
                }
            }
            QuantKind::Argmin | QuantKind::Argmax => {
                self.expect_numeric(body, &format!("the body of `{}`", kind.keyword()));
                elem
            }
        };
        self.scope.pop();
        t
    }
}

pub(crate) fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// The built-in functions, for suggestions.
pub(crate) const BUILTIN_FNS: [&str; 22] = [
    "abs", "sqrt", "min", "max", "floor", "ceil", "clamp", "sin", "cos", "atan2", "dist", "norm",
    "angle", "dot", "len", "vec2", "vec3", "pose", "now", "linear", "toward", "round",
];
