//! Compiling expressions: locals to slots, fluents and functions to indices.

use super::Compiler;
use crate::ir::*;
use crate::value::Value;
use readylog_lang::ast::{BinOp, Expr, ExprKind, UnOp};
use readylog_lang::check::builtin_instead;
use std::sync::Arc;

impl Compiler<'_> {
    /// Compiles an expression of a program that checked clean (on a stack that grows: see
    /// [`crate::deep`]).
    pub(crate) fn expr(&mut self, e: &Expr) -> Ex {
        crate::deep::level(|| self.expr_node(e)).0
    }

    /// Compiles one node of an expression (its operands through [`Compiler::expr`]).
    fn expr_node(&mut self, e: &Expr) -> Ex {
        match &e.node {
            ExprKind::Bool(b) => Ex::Const(Value::Bool(*b)),
            ExprKind::Int(i) => Ex::Const(Value::Int(*i)),
            ExprKind::Real(r) => Ex::Const(Value::Real(*r)),
            ExprKind::Text(t) => Ex::Const(Value::Text(Arc::from(t.as_str()))),
            ExprKind::None => Ex::Const(Value::None),
            ExprKind::SelfRef => Ex::SelfRef,
            ExprKind::Paren(inner) => self.expr(inner),
            ExprKind::Name(n) => self.name(n),
            ExprKind::Call { name, args } => self.call(&name.node, args),
            ExprKind::Field { base, field } => {
                let f = match field.node.as_str() {
                    "x" => Field::X,
                    "y" => Field::Y,
                    "z" => Field::Z,
                    "theta" => Field::Theta,
                    _ => Field::Pos,
                };
                Ex::Field(Box::new(self.expr(base)), f)
            }
            ExprKind::Index { base, index } => {
                Ex::Index(Box::new(self.expr(base)), Box::new(self.expr(index)))
            }
            ExprKind::Unwrap(inner) => Ex::Unwrap(Box::new(self.expr(inner)), self.loc(e.span)),
            ExprKind::Unary {
                op: UnOp::Not,
                expr,
            } => Ex::Not(Box::new(self.expr(expr))),
            ExprKind::Unary {
                op: UnOp::Neg,
                expr,
            } => Ex::Neg(Box::new(self.expr(expr))),
            ExprKind::Binary { op, lhs, rhs } => {
                let (l, r) = (Box::new(self.expr(lhs)), Box::new(self.expr(rhs)));
                match op {
                    BinOp::And => Ex::And(l, r),
                    BinOp::Or => Ex::Or(l, r),
                    BinOp::Coalesce => Ex::Coalesce(l, r),
                    _ => Ex::Bin(*op, l, r),
                }
            }
            ExprKind::If {
                cond,
                then,
                otherwise,
            } => Ex::If(
                Box::new(self.expr(cond)),
                Box::new(self.expr(then)),
                Box::new(self.expr(otherwise)),
            ),
            ExprKind::Quant {
                kind,
                var,
                domain,
                body,
            } => {
                let range = self.range(domain);
                let depth = self.scope.len();
                let slot = self.bind(&var.node);
                let body = self.expr(body);
                self.scope.truncate(depth);
                Ex::Quant(*kind, slot, range, Box::new(body))
            }
            ExprKind::List(items) => Ex::List(items.iter().map(|i| self.expr(i)).collect()),
        }
    }

    /// Compiles the range of a `pick`, quantifier or `for`.
    pub(crate) fn range(&mut self, e: &Expr) -> Range {
        if let ExprKind::Name(n) = &e.node {
            if let Some(d) = self.domain_of(n) {
                return Range::Domain(d);
            }
        }
        Range::List(Box::new(self.expr(e)))
    }

    fn name(&mut self, n: &str) -> Ex {
        if let Some((_, slot)) = self.scope.iter().rev().find(|(s, _)| s == n) {
            return Ex::Local(*slot);
        }
        match self.prog.names.get(n).copied() {
            Some(Named::Fluent(f)) => Ex::Fluent(f, Vec::new()),
            Some(Named::Fn(f)) => Ex::Fn(f, Vec::new()),
            Some(Named::Symbol(s)) => Ex::Const(Value::Sym(s)),
            _ if n == "now" => Ex::Now,
            _ => Ex::Const(Value::None),
        }
    }

    fn call(&mut self, name: &str, args: &[Expr]) -> Ex {
        let args: Vec<Ex> = args.iter().map(|a| self.expr(a)).collect();
        let builtin = |arity: usize| builtin_instead(name, arity, args.len());
        match self.prog.names.get(name).copied() {
            Some(Named::Fluent(f)) if !builtin(self.prog.fluents[f as usize].arity) => {
                return Ex::Fluent(f, args);
            }
            Some(Named::Fn(f)) if !builtin(self.prog.fns[f as usize].arity) => {
                return Ex::Fn(f, args);
            }
            _ => {}
        }
        let b = match name {
            "abs" => Builtin::Abs,
            "sqrt" => Builtin::Sqrt,
            "min" => Builtin::Min,
            "max" => Builtin::Max,
            "floor" => Builtin::Floor,
            "ceil" => Builtin::Ceil,
            "round" => Builtin::Round,
            "clamp" => Builtin::Clamp,
            "sin" => Builtin::Sin,
            "cos" => Builtin::Cos,
            "exp" => Builtin::Exp,
            "log" => Builtin::Log,
            "atan2" => Builtin::Atan2,
            "dist" => Builtin::Dist,
            "norm" => Builtin::Norm,
            "angle" => Builtin::Angle,
            "dot" => Builtin::Dot,
            "len" => Builtin::Len,
            "vec2" => Builtin::Vec2,
            "vec3" => Builtin::Vec3,
            "pose" => Builtin::Pose,
            "linear" => return Ex::Traj(true, args),
            "toward" => return Ex::Traj(false, args),
            _ => return Ex::Now,
        };
        Ex::Builtin(b, args)
    }
}
