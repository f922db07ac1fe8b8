//! Fluent, function and `init` declarations, and cycles among functions.

use super::Checker;
use super::env::NameKind;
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
    pub(crate) fn fn_cycles(&mut self, decls: &[(FileId, &Decl)]) {
        let fns: HashMap<&str, (FileId, &FnDecl)> = decls
            .iter()
            .filter_map(|(file, d)| match &d.node {
                DeclKind::Fn(f) => Some((f.name.node.as_str(), (*file, f))),
                _ => None,
            })
            .collect();
        let mut reported: Vec<&str> = Vec::new();
        let mut names: Vec<&str> = fns.keys().copied().collect();
        names.sort_unstable();
        for name in names {
            let mut path = vec![name];
            if let Some(cycle) = find_cycle(&fns, &mut path) {
                if cycle.iter().any(|c| reported.contains(c)) {
                    continue;
                }
                reported.extend(cycle.iter().copied());
                let (file, f) = fns[cycle[0]];
                self.file = file;
                let chain = cycle
                    .iter()
                    .chain(std::iter::once(&cycle[0]))
                    .copied()
                    .collect::<Vec<_>>()
                    .join(" -> ");
                self.error(Code::RecursiveFn, f.name.span, format!("functions call each other in a cycle: {chain}"))
                    .hint("a `fn` is expanded where it is used, so it cannot recurse; use a `proc`, or a quantifier over a domain");
            }
        }
    }
}

fn find_cycle<'a>(
    fns: &HashMap<&'a str, (FileId, &'a FnDecl)>,
    path: &mut Vec<&'a str>,
) -> Option<Vec<&'a str>> {
    let last = *path.last()?;
    let (_, f) = fns.get(last)?;
    let mut callees = Vec::new();
    if let Some(b) = &f.body {
        calls(b, &mut callees);
    }
    for c in callees {
        let Some((&key, _)) = fns.get_key_value(c) else {
            continue;
        };
        if let Some(pos) = path.iter().position(|p| *p == key) {
            return (pos == 0).then(|| path.clone());
        }
        path.push(key);
        if let Some(found) = find_cycle(fns, path) {
            return Some(found);
        }
        path.pop();
    }
    None
}

/// The names called (or used bare) in an expression.
fn calls<'a>(e: &'a Expr, out: &mut Vec<&'a str>) {
    match &e.node {
        ExprKind::Call { name, args } => {
            out.push(&name.node);
            args.iter().for_each(|a| calls(a, out));
        }
        ExprKind::Name(n) => out.push(n),
        ExprKind::Field { base, .. } | ExprKind::Unwrap(base) | ExprKind::Paren(base) => {
            calls(base, out)
        }
        ExprKind::Index { base, index } => {
            calls(base, out);
            calls(index, out);
        }
        ExprKind::Unary { expr, .. } => calls(expr, out),
        ExprKind::Binary { lhs, rhs, .. } => {
            calls(lhs, out);
            calls(rhs, out);
        }
        ExprKind::If {
            cond,
            then,
            otherwise,
        } => {
            calls(cond, out);
            calls(then, out);
            calls(otherwise, out);
        }
        ExprKind::Quant { domain, body, .. } => {
            calls(domain, out);
            calls(body, out);
        }
        ExprKind::List(items) => items.iter().for_each(|i| calls(i, out)),
        _ => {}
    }
}
