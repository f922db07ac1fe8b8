//! Fluent, function and `init` declarations, and cycles among functions.

use super::env::NameKind;
use super::{Checker, scc};
use crate::ast::{Decl, DeclKind, Expr, ExprKind, FluentDecl, FluentKind, FnDecl, InitDecl};
use crate::code::Code;
use crate::source::FileId;
use std::collections::HashMap;

impl Checker {
    pub(crate) fn fluent_body(&mut self, f: &FluentDecl) {
        self.bind_params(&f.params);
        let ty = self.env.resolve_type(&f.ty).unwrap_or(super::Ty::Error);
        match &f.init {
            Some(e) => {
                self.expect(e, &ty, &format!("the initial value of `{}`", f.name.node));
            }
            None if f.kind != FluentKind::Sensed && !f.is_extern => {
                self.error(Code::MissingDefinition, f.name.span, format!("fluent `{}` has no initial value", f.name.node))
                    .hint("write `= value` after the type, or declare it `sensed` if the environment writes it");
            }
            None => {}
        }
    }

    pub(crate) fn init_decl(&mut self, i: &InitDecl) {
        let n = &i.fluent.node;
        match self.env.lookup(n) {
            Some(NameKind::Fluent(idx)) => {
                let f = self.env.fluents[idx].clone();
                if f.params.is_empty() {
                    self.error(
                        Code::WrongKind,
                        i.fluent.span,
                        format!("`init` is for parameterised fluents; `{n}` has no parameters"),
                    )
                    .hint(format!("give `{n}` its initial value in its declaration"));
                } else {
                    self.args(
                        n,
                        "fluent",
                        &f.params,
                        &i.args,
                        i.fluent.span.to(i.value.span),
                    );
                    self.init_once(i);
                }
                self.expect(&i.value, &f.ty, &format!("the initial value of `{n}`"));
            }
            Some(kind) => {
                self.error(
                    Code::WrongKind,
                    i.fluent.span,
                    format!("`{n}` is {}, not a fluent", kind.describe()),
                );
            }
            None => self.unknown_name(n, i.fluent.span),
        }
    }

    fn init_once(&mut self, i: &InitDecl) {
        let prev = self
            .inits
            .iter()
            .find(|(f, a, _, _)| *f == i.fluent.node && *a == i.args)
            .map(|p| (p.2, p.3));
        if let Some((file, span)) = prev {
            self.error(
                Code::Duplicate,
                i.fluent.span,
                format!("this instance of `{}` is initialised twice", i.fluent.node),
            )
            .related(file, span, "first initialised here")
            .hint("each fluent instance gets one `init`");
            return;
        }
        self.inits.push((
            i.fluent.node.clone(),
            i.args.clone(),
            self.file,
            i.fluent.span,
        ));
    }

    pub(crate) fn fn_body(&mut self, f: &FnDecl) {
        self.bind_params(&f.params);
        let ret = self.env.resolve_type(&f.ret).unwrap_or(super::Ty::Error);
        match &f.body {
            Some(b) => {
                self.expect(b, &ret, &format!("the value of `{}`", f.name.node));
            }
            None if !f.is_extern => {
                self.error(Code::MissingDefinition, f.name.span, format!("function `{}` has no definition", f.name.node))
                    .hint("write `= expression`, or declare it `extern fn` if the environment provides it");
            }
            None => {}
        }
    }

    /// Functions are macros over the state: one that calls itself, directly or not, never ends.
    /// Each cycle is reported once, at the first-declared function on it.
    pub(crate) fn fn_cycles(&mut self, decls: &[(FileId, &Decl)]) {
        let fns: Vec<(FileId, &FnDecl)> = decls
            .iter()
            .filter_map(|(file, d)| match &d.node {
                DeclKind::Fn(f) => Some((*file, f)),
                _ => None,
            })
            .collect();
        let index: HashMap<&str, usize> = fns
            .iter()
            .enumerate()
            .rev()
            .map(|(i, (_, f))| (f.name.node.as_str(), i))
            .collect();
        let succ: Vec<Vec<usize>> = fns
            .iter()
            .map(|(_, f)| {
                let mut out = Vec::new();
                if let Some(b) = &f.body {
                    calls(b, &mut out);
                }
                out.iter().filter_map(|c| index.get(c).copied()).collect()
            })
            .collect();
        let mut in_comp = vec![false; fns.len()];
        for comp in scc::components(&succ) {
            let Some(&first) = comp.iter().min() else {
                continue;
            };
            comp.iter().for_each(|&v| in_comp[v] = true);
            let cycle = scc::cycle_through(&succ, &in_comp, first, true);
            comp.iter().for_each(|&v| in_comp[v] = false);
            let Some(cycle) = cycle else { continue };
            let (file, f) = fns[first];
            self.file = file;
            let chain = cycle
                .iter()
                .chain(std::iter::once(&first))
                .map(|&v| fns[v].1.name.node.as_str())
                .collect::<Vec<_>>()
                .join(" -> ");
            self.error(Code::RecursiveFn, f.name.span, format!("functions call each other in a cycle: {chain}"))
                .hint("a `fn` is expanded where it is used, so it cannot recurse; use a `proc`, or a quantifier over a domain");
        }
    }
}

/// The names called (or used bare) in an expression, walked with an explicit stack.
fn calls<'a>(e: &'a Expr, out: &mut Vec<&'a str>) {
    let mut todo = vec![e];
    while let Some(e) = todo.pop() {
        match &e.node {
            ExprKind::Call { name, args } => {
                out.push(&name.node);
                todo.extend(args.iter().rev());
            }
            ExprKind::Name(n) => out.push(n),
            ExprKind::Field { base, .. } | ExprKind::Unwrap(base) | ExprKind::Paren(base) => {
                todo.push(base)
            }
            ExprKind::Unary { expr, .. } => todo.push(expr),
            ExprKind::Index { base: a, index: b }
            | ExprKind::Binary { lhs: a, rhs: b, .. }
            | ExprKind::Quant {
                domain: a, body: b, ..
            } => todo.extend([&**b, &**a]),
            ExprKind::If {
                cond,
                then,
                otherwise,
            } => todo.extend([&**otherwise, &**then, &**cond]),
            ExprKind::List(items) => todo.extend(items.iter().rev()),
            _ => {}
        }
    }
}
