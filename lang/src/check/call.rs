//! Calls in expressions: declared functions, parameterised fluents and the built-ins.

use super::Checker;
use super::env::NameKind;
use super::expr::plural;
use super::types::Ty;
use crate::ast::Expr;
use crate::code::Code;
use crate::span::Span;

/// Whether the built-in function `name` takes `n` arguments.
pub fn builtin_takes(name: &str, n: usize) -> bool {
    match name {
        "abs" | "sqrt" | "floor" | "ceil" | "round" | "sin" | "cos" | "exp" | "log" | "norm"
        | "len" => n == 1,
        "min" | "max" | "atan2" | "dist" | "dot" | "vec2" | "linear" => n == 2,
        "clamp" | "vec3" | "pose" | "toward" => n == 3,
        "angle" => n == 1 || n == 2,
        "now" => n == 0,
        _ => false,
    }
}

/// Whether a call of a declared name with `params` parameters means the built-in of the same
/// name instead: it does when the argument count fits the built-in but not the declaration
/// (`pose(x, y, th)` beside a world's `sensed fluent pose: pose`).
pub fn builtin_instead(name: &str, params: usize, n: usize) -> bool {
    params != n && builtin_takes(name, n)
}

impl Checker {
    pub(crate) fn call_expr(
        &mut self,
        name: &str,
        name_span: Span,
        args: &[Expr],
        span: Span,
    ) -> Ty {
        if self.local(name).is_some() {
            self.error(
                Code::WrongKind,
                name_span,
                format!("`{name}` is a local value, not a function"),
            );
            return Ty::Error;
        }
        let lookup = match self.env.lookup(name) {
            Some(NameKind::Fn(i))
                if builtin_instead(name, self.env.fns[i].params.len(), args.len()) =>
            {
                None
            }
            Some(NameKind::Fluent(i))
                if builtin_instead(name, self.env.fluents[i].params.len(), args.len()) =>
            {
                None
            }
            other => other,
        };
        match lookup {
            Some(NameKind::Fn(i)) => {
                let sig = self.env.fns[i].clone();
                self.args(name, "function", &sig.params, args, span);
                sig.ret
            }
            Some(NameKind::Fluent(i)) => {
                let f = self.env.fluents[i].clone();
                self.args(name, "fluent", &f.params, args, span);
                f.ty
            }
            Some(kind) => {
                let hint = match kind {
                    NameKind::Action(_) | NameKind::Proc(_) => {
                        "actions and procedures are statements: write them on their own, ending with `;`"
                    }
                    _ => "only functions and fluents can be called in an expression",
                };
                self.error(
                    Code::WrongKind,
                    name_span,
                    format!("`{name}` is {}, not a function", kind.describe()),
                )
                .hint(hint);
                for a in args {
                    self.infer(a, None);
                }
                Ty::Error
            }
            None => self.builtin(name, name_span, args, span),
        }
    }

    /// Checks the arguments of a call against parameter types.
    pub(crate) fn args(
        &mut self,
        name: &str,
        what: &str,
        params: &[(String, Ty)],
        args: &[Expr],
        span: Span,
    ) {
        if params.len() != args.len() {
            let k = params.len();
            let names: Vec<String> = params.iter().map(|(n, t)| format!("{n}: {t}")).collect();
            self.error(
                Code::Arity,
                span,
                format!(
                    "{what} `{name}` takes {k} argument{}, but {} {} given",
                    plural(k),
                    args.len(),
                    if args.len() == 1 { "was" } else { "were" }
                ),
            )
            .hint(format!("`{name}({})`", names.join(", ")));
            for a in args {
                self.infer(a, None);
            }
            return;
        }
        for ((pname, pty), a) in params.iter().zip(args) {
            self.expect(a, pty, &format!("argument `{pname}` of `{name}`"));
        }
    }

    fn builtin(&mut self, name: &str, name_span: Span, args: &[Expr], span: Span) -> Ty {
        let n = args.len();
        let want = |k: usize| k == n;
        let sig: Option<(usize, Ty)> = match name {
            "abs" if want(1) => return self.numeric_same(&args[0], "the argument of `abs`"),
            "min" | "max" if want(2) => {
                let a = self.expect_numeric(&args[0], &format!("the argument of `{name}`"));
                let b = self.expect_numeric(&args[1], &format!("the argument of `{name}`"));
                return if matches!(a, Ty::Int) && matches!(b, Ty::Int) {
                    Ty::Int
                } else {
                    Ty::Real
                };
            }
            "clamp" if want(3) => {
                let ts: Vec<Ty> = args
                    .iter()
                    .map(|a| self.expect_numeric(a, "an argument of `clamp`"))
                    .collect();
                return if ts.iter().all(|t| matches!(t, Ty::Int)) {
                    Ty::Int
                } else {
                    Ty::Real
                };
            }
            "sqrt" | "sin" | "cos" | "exp" | "log" => Some((1, Ty::Real)),
            "floor" | "ceil" | "round" => Some((1, Ty::Int)),
            "atan2" => Some((2, Ty::Real)),
            "vec2" => Some((2, Ty::Vec2)),
            "vec3" => Some((3, Ty::Vec3)),
            "pose" => Some((3, Ty::Pose)),
            "now" if want(0) => return Ty::Real,
            "dist" | "dot" | "angle" | "norm" | "len" | "linear" | "toward" => {
                return self.vector_builtin(name, args, span);
            }
            _ => None,
        };
        match sig {
            Some((k, ret)) if k == n => {
                for a in args {
                    self.expect_numeric(a, &format!("an argument of `{name}`"));
                }
                ret
            }
            Some((k, _)) => self.builtin_arity(name, k, n, span, args),
            None if super::expr::BUILTIN_FNS.contains(&name) => {
                let k = match name {
                    "abs" => 1,
                    "min" | "max" => 2,
                    "clamp" => 3,
                    _ => 0,
                };
                self.builtin_arity(name, k, n, span, args)
            }
            None => {
                self.unknown_name(name, name_span);
                for a in args {
                    self.infer(a, None);
                }
                Ty::Error
            }
        }
    }

    fn builtin_arity(&mut self, name: &str, k: usize, n: usize, span: Span, args: &[Expr]) -> Ty {
        self.error(
            Code::Arity,
            span,
            format!(
                "`{name}` takes {k} argument{}, but {n} {} given",
                plural(k),
                if n == 1 { "was" } else { "were" }
            ),
        );
        for a in args {
            self.infer(a, None);
        }
        Ty::Error
    }

    fn numeric_same(&mut self, e: &Expr, what: &str) -> Ty {
        match self.expect_numeric(e, what) {
            Ty::Domain(..) => Ty::Int,
            t => t,
        }
    }

    fn vector_builtin(&mut self, name: &str, args: &[Expr], span: Span) -> Ty {
        let types: Vec<Ty> = args.iter().map(|a| self.infer(a, None)).collect();
        let is_vec = |t: &Ty| matches!(t, Ty::Vec2 | Ty::Vec3 | Ty::Error);
        let ok = match (name, types.as_slice()) {
            ("dist" | "dot", [a, b]) => is_vec(a) && (a == b || b.is_error() || a.is_error()),
            ("norm", [a]) => is_vec(a),
            ("angle", [a]) => matches!(a, Ty::Vec2 | Ty::Error),
            ("angle", [a, b]) => {
                matches!(a, Ty::Vec2 | Ty::Error) && matches!(b, Ty::Vec2 | Ty::Error)
            }
            ("len", [t]) => matches!(t, Ty::List(_) | Ty::Text | Ty::Error),
            ("linear", [_, _]) | ("toward", [_, _, _]) => {
                self.error(Code::Misplaced, span, format!("`{name}(...)` describes a trajectory and is only valid as the value assigned to a continuous fluent"))
                    .hint("assign it in an effect: `f := linear(start, rate);` where `f` is a `continuous fluent`");
                return Ty::Error;
            }
            _ => false,
        };
        if !ok {
            let shown: Vec<String> = types.iter().map(ToString::to_string).collect();
            let usage = match name {
                "dist" | "dot" => "two vectors of the same kind",
                "norm" => "one vector",
                "angle" => "a vec2, or two vec2",
                "len" => "a list or a text",
                "linear" => "a start value and a rate",
                _ => "a start value, a target value and a speed",
            };
            self.error(
                Code::TypeMismatch,
                span,
                format!("`{name}` takes {usage}, found ({})", shown.join(", ")),
            );
            return Ty::Error;
        }
        if name == "len" { Ty::Int } else { Ty::Real }
    }
}
