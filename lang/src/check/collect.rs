//! The first pass: every declared name into the table, duplicates and unknown types reported.

use super::Checker;
use super::env::{BUILTIN_TYPES, DomainInfo, FluentInfo, Members, NameKind, Signature};
use super::suggest::did_you_mean;
use super::types::Ty;
use crate::ast::{Decl, DeclKind, DomainDef, Param, TypeExpr, TypeKind};
use crate::code::Code;
use crate::source::FileId;
use crate::span::{Ident, Span};

impl Checker {
    /// Collects every declaration's name and signature.
    pub(crate) fn collect(&mut self, decls: &[(FileId, &Decl)]) {
        for (file, d) in decls {
            self.file = *file;
            if let DeclKind::Domain(dom) = &d.node {
                self.domain(dom);
            }
        }
        if self.env.lookup("Robot").is_none() {
            let id = self.env.domains.len();
            self.env.domains.push(DomainInfo {
                name: "Robot".into(),
                members: Members::Symbols(vec!["agent".into()]),
                is_extern: true,
            });
            self.env.names.insert(
                "Robot".into(),
                (NameKind::Domain(id), usize::MAX, Span::default()),
            );
            self.env.symbols.entry("agent".into()).or_default().push(id);
        }
        if let Some(NameKind::Domain(d)) = self.env.lookup("Robot") {
            self.env.robot = Some(d);
        }
        for (file, d) in decls {
            self.file = *file;
            self.signature(d);
        }
    }

    fn declare(&mut self, name: &Ident, kind: NameKind) -> bool {
        if let Some((prev, file, span)) = self.env.names.get(&name.node).copied() {
            let what = prev.describe();
            let d = self.error(
                Code::Duplicate,
                name.span,
                format!("`{}` is declared twice", name.node),
            );
            d.label("declared again here");
            if file != usize::MAX {
                d.related(file, span, format!("first declared here as {what}"));
            }
            d.hint("each name may be declared once; rename one of them");
            return false;
        }
        if self.env.symbols.contains_key(&name.node) && !matches!(kind, NameKind::Domain(_)) {
            self.error(Code::Duplicate, name.span, format!("`{}` is already a domain symbol", name.node))
                .hint("symbols of domains share one namespace with fluents, functions, actions and procedures");
            return false;
        }
        self.env
            .names
            .insert(name.node.clone(), (kind, self.file, name.span));
        true
    }

    fn domain(&mut self, dom: &crate::ast::DomainDecl) {
        let id = self.env.domains.len();
        let members = match &dom.def {
            None => Members::Unknown,
            Some(DomainDef::Range(lo, hi)) => {
                if lo.node > hi.node {
                    self.error(
                        Code::BadDomain,
                        lo.span.to(hi.span),
                        format!("the range {}..{} is empty", lo.node, hi.node),
                    )
                    .hint("write the smaller bound first");
                }
                Members::Range(lo.node, hi.node)
            }
            Some(DomainDef::Symbols(syms)) => self.domain_symbols(&dom.name, syms),
        };
        if dom.def.is_none() && !dom.is_extern {
            self.error(Code::MissingDefinition, dom.name.span, format!("domain `{}` has no members", dom.name.node))
                .hint("write `domain D = { a, b }` or `domain D = 1..10`, or `extern domain D` for one the environment provides");
        }
        if !self.declare(&dom.name, NameKind::Domain(id)) {
            return;
        }
        if let Members::Symbols(syms) = &members {
            for s in syms {
                self.env.symbols.entry(s.clone()).or_default().push(id);
            }
        }
        self.env.domains.push(DomainInfo {
            name: dom.name.node.clone(),
            members,
            is_extern: dom.is_extern,
        });
    }

    fn domain_symbols(&mut self, name: &Ident, syms: &[Ident]) -> Members {
        if syms.is_empty() {
            self.error(
                Code::BadDomain,
                name.span,
                format!("domain `{}` is empty", name.node),
            )
            .hint("a domain needs at least one member");
        }
        let mut seen: Vec<&str> = Vec::new();
        for s in syms {
            if seen.contains(&s.node.as_str()) {
                self.error(
                    Code::BadDomain,
                    s.span,
                    format!("`{}` is listed twice in domain `{}`", s.node, name.node),
                );
            }
            seen.push(&s.node);
        }
        Members::Symbols(seen.iter().map(|s| (*s).to_string()).collect())
    }

    fn signature(&mut self, d: &Decl) {
        match &d.node {
            DeclKind::Fluent(f) => {
                let params = self.param_types(&f.params);
                let ty = self.type_of(&f.ty);
                let idx = self.env.fluents.len();
                if self.declare(&f.name, NameKind::Fluent(idx)) {
                    self.env.fluents.push(FluentInfo {
                        kind: f.kind,
                        params,
                        ty,
                    });
                }
            }
            DeclKind::Fn(f) => {
                let params = self.param_types(&f.params);
                let ret = self.type_of(&f.ret);
                let idx = self.env.fns.len();
                if self.declare(&f.name, NameKind::Fn(idx)) {
                    self.env.fns.push(Signature {
                        params,
                        ret,
                        is_extern: f.is_extern,
                        is_exogenous: false,
                    });
                }
            }
            DeclKind::Action(a) => {
                let params = self.param_types(&a.params);
                let idx = self.env.actions.len();
                if self.declare(&a.name, NameKind::Action(idx)) {
                    let sig = Signature {
                        params,
                        ret: Ty::Bool,
                        is_extern: a.is_extern,
                        is_exogenous: a.is_exogenous,
                    };
                    self.env.actions.push(sig);
                }
            }
            DeclKind::Proc(p) => {
                let params = self.param_types(&p.params);
                let idx = self.env.procs.len();
                if self.declare(&p.name, NameKind::Proc(idx)) {
                    self.env.procs.push(Signature {
                        params,
                        ret: Ty::Bool,
                        is_extern: false,
                        is_exogenous: false,
                    });
                }
            }
            _ => {}
        }
    }

    fn param_types(&mut self, params: &[Param]) -> Vec<(String, Ty)> {
        let mut seen: Vec<&str> = Vec::new();
        let mut out = Vec::new();
        for p in params {
            if seen.contains(&p.name.node.as_str()) {
                self.error(
                    Code::Duplicate,
                    p.name.span,
                    format!("parameter `{}` is declared twice", p.name.node),
                );
            }
            seen.push(&p.name.node);
            out.push((p.name.node.clone(), self.type_of(&p.ty)));
        }
        out
    }

    /// Resolves a type expression, reporting unknown names.
    pub(crate) fn type_of(&mut self, t: &TypeExpr) -> Ty {
        if let Some(ty) = self.env.resolve_type(t) {
            return ty;
        }
        match &t.node {
            TypeKind::List(inner) | TypeKind::Optional(inner) => {
                self.type_of(inner);
            }
            TypeKind::Named(n) => self.unknown_type(n, t.span),
        }
        Ty::Error
    }

    fn unknown_type(&mut self, n: &str, span: Span) {
        if let Some(kind) = self.env.lookup(n) {
            self.error(
                Code::WrongKind,
                span,
                format!("`{n}` is {}, not a type", kind.describe()),
            );
            return;
        }
        let domains: Vec<String> = self.env.domains.iter().map(|d| d.name.clone()).collect();
        let candidates = BUILTIN_TYPES
            .iter()
            .copied()
            .chain(domains.iter().map(String::as_str));
        let hint = did_you_mean(n, candidates).map(|s| format!("did you mean `{s}`?"));
        let d = self.error(Code::UnknownName, span, format!("unknown type `{n}`"));
        d.hint(hint.unwrap_or_else(|| {
            "the types are bool, int, real, text, vec2, vec3, pose, list<T>, T? and declared domains".into()
        }));
    }
}
