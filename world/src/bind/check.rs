//! Checking a program's `extern` declarations against a world's signature (code E0123).

use crate::model::{Sig, WorldSignature};
use readylog_lang::ast::{ActionItemKind, DeclKind, DomainDef, FluentKind, Param, TypeExpr};
use readylog_lang::check::{Env, Program as Loaded, Ty};
use readylog_lang::{Code, Diagnostic, FileId, Span};

/// Every mismatch between the program's `extern` declarations and what world `world` (its
/// kind's name, for messages) offers.
#[must_use]
pub fn check_against(
    loaded: &Loaded,
    env: &Env,
    sig: &WorldSignature,
    world: &str,
) -> Vec<Diagnostic> {
    let mut c = Checker {
        env,
        sig,
        world,
        file: 0,
        diags: Vec::new(),
    };
    for (file, f) in &loaded.files {
        c.file = *file;
        for d in &f.decls {
            c.decl(&d.node);
        }
    }
    c.diags
}

struct Checker<'a> {
    env: &'a Env,
    sig: &'a WorldSignature,
    world: &'a str,
    file: FileId,
    diags: Vec<Diagnostic>,
}

impl Checker<'_> {
    fn error(&mut self, span: Span, message: String, hint: String) {
        self.diags
            .push(Diagnostic::error(Code::WorldMismatch, self.file, span, message).with_hint(hint));
    }

    fn decl(&mut self, d: &DeclKind) {
        match d {
            DeclKind::Domain(dom) if dom.is_extern => self.domain(dom),
            DeclKind::Fluent(f) if f.is_extern || f.kind == FluentKind::Sensed => {
                let found = self.sig.sensed.iter().find(|s| s.name == f.name.node);
                match found {
                    Some(s) => {
                        let what = format!("sensed fluent `{}`", f.name.node);
                        self.params(&what, f.name.span, &f.params, s);
                        self.value(&what, f.name.span, &f.ty, s);
                    }
                    None if f.is_extern => {
                        self.missing("sensed fluent", &f.name.node, f.name.span, &self.sig.sensed)
                    }
                    None => {}
                }
            }
            DeclKind::Fn(f) if f.is_extern => {
                match self.sig.functions.iter().find(|s| s.name == f.name.node) {
                    Some(s) => {
                        let what = format!("function `{}`", f.name.node);
                        self.params(&what, f.name.span, &f.params, s);
                        self.value(&what, f.name.span, &f.ret, s);
                    }
                    None => {
                        self.missing("function", &f.name.node, f.name.span, &self.sig.functions)
                    }
                }
            }
            DeclKind::Action(a) if a.is_extern => {
                let Some(s) = self.sig.actions.iter().find(|s| s.name == a.name.node) else {
                    return self.missing("skill", &a.name.node, a.name.span, &self.sig.actions);
                };
                let what = format!("skill `{}`", a.name.node);
                self.params(&what, a.name.span, &a.params, s);
                for item in &a.items {
                    if let ActionItemKind::Outcome(o) = &item.node {
                        if !s.outcomes.contains(&o.name.node) {
                            let msg = format!(
                                "the {} world never reports outcome `{}` of `{}`",
                                self.world, o.name.node, a.name.node
                            );
                            let hint = format!("its outcomes are {}", list(&s.outcomes));
                            self.error(o.name.span, msg, hint);
                        }
                    }
                }
            }
            DeclKind::Action(a) if a.is_exogenous => {
                if let Some(s) = self.sig.exogenous.iter().find(|s| s.name == a.name.node) {
                    let what = format!("exogenous event `{}`", a.name.node);
                    self.params(&what, a.name.span, &a.params, s);
                }
            }
            _ => {}
        }
    }

    fn domain(&mut self, dom: &readylog_lang::ast::DomainDecl) {
        let Some((_, members)) = self.sig.domains.iter().find(|(n, _)| *n == dom.name.node) else {
            let names: Vec<String> = self.sig.domains.iter().map(|(n, _)| n.clone()).collect();
            let msg = format!("the {} world has no domain `{}`", self.world, dom.name.node);
            return self.error(
                dom.name.span,
                msg,
                format!("its domains are {}", list(&names)),
            );
        };
        match &dom.def {
            Some(DomainDef::Symbols(syms)) => {
                for s in syms {
                    if !members.contains(&s.node) {
                        let msg = format!(
                            "the {} world's `{}` has no member `{}`",
                            self.world, dom.name.node, s.node
                        );
                        self.error(s.span, msg, format!("its members are {}", list(members)));
                    }
                }
            }
            Some(DomainDef::Range(lo, _)) => {
                let msg = format!(
                    "`{}` is a list of names in the {} world, not a range",
                    dom.name.node, self.world
                );
                self.error(lo.span, msg, format!("its members are {}", list(members)));
            }
            None => {}
        }
    }

    fn missing(&mut self, kind: &str, name: &str, span: Span, offered: &[Sig]) {
        let names: Vec<String> = offered.iter().map(show).collect();
        let msg = format!("the {} world offers no {kind} `{name}`", self.world);
        let hint = if names.is_empty() {
            format!("it offers no {kind} at all")
        } else {
            format!("it offers {}", list(&names))
        };
        self.error(span, msg, hint);
    }

    fn params(&mut self, what: &str, span: Span, params: &[Param], s: &Sig) {
        let ok = params.len() == s.params.len()
            && params
                .iter()
                .zip(&s.params)
                .all(|(p, w)| self.fits(&p.ty, w));
        if !ok {
            let msg = format!(
                "the {} world's {what} takes ({}), not ({})",
                self.world,
                s.params.join(", "),
                params
                    .iter()
                    .map(|p| self.shown(&p.ty))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            self.error(span, msg, format!("declare it as `{}`", show(s)));
        }
    }

    fn value(&mut self, what: &str, span: Span, ty: &TypeExpr, s: &Sig) {
        let Some(w) = &s.ty else { return };
        if !self.fits(ty, w) {
            let msg = format!(
                "the {} world's {what} is a `{w}`, not a `{}`",
                self.world,
                self.shown(ty)
            );
            self.error(span, msg, format!("declare it as `{}`", show(s)));
        }
    }

    fn shown(&self, t: &TypeExpr) -> String {
        self.env
            .resolve_type(t)
            .map_or_else(|| "?".to_string(), |t| t.to_string())
    }

    fn fits(&self, t: &TypeExpr, world: &str) -> bool {
        self.env
            .resolve_type(t)
            .is_some_and(|t| compatible(self.env, &t, world))
    }
}

/// Whether a program type may stand for a world type: the same type, an integer range where
/// the world says `int`, and the same under `?` and `list<>`.
fn compatible(env: &Env, ty: &Ty, world: &str) -> bool {
    let world = world.trim();
    if let Some(inner) = world.strip_suffix('?') {
        return matches!(ty, Ty::Opt(t) if compatible(env, t, inner));
    }
    if let Some(inner) = world
        .strip_prefix("list<")
        .and_then(|w| w.strip_suffix('>'))
    {
        return matches!(ty, Ty::List(t) if compatible(env, t, inner));
    }
    match ty {
        Ty::Domain(d, name) => name == world || (world == "int" && env.is_range(*d)),
        other => other.to_string() == world,
    }
}

/// `name(T, U): V`
fn show(s: &Sig) -> String {
    let mut out = s.name.clone();
    if !s.params.is_empty() {
        out.push_str(&format!("({})", s.params.join(", ")));
    }
    if let Some(t) = &s.ty {
        out.push_str(&format!(": {t}"));
    }
    out
}

fn list(items: &[String]) -> String {
    let quoted: Vec<String> = items.iter().map(|i| format!("`{i}`")).collect();
    quoted.join(", ")
}
