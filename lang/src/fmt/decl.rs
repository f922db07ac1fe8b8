//! Declarations: `fluent`, `fn` and `domain` without a trailing `;`, `import`, `init` and
//! `reward` with one, actions and procedures with their bodies.

use super::expr::{expr, list};
use super::printer::Printer;
use crate::ast::{
    Decl, DeclKind, DomainDecl, DomainDef, FluentDecl, FluentKind, FnDecl, Param, TypeExpr,
    TypeKind,
};

impl Printer<'_> {
    /// Prints a declaration on its own line(s), with its comments.
    pub(super) fn decl(&mut self, d: &Decl) {
        self.begin(d.span);
        match &d.node {
            DeclKind::Import(path) => self.push(&format!("import \"{}\";", path.node)),
            DeclKind::Domain(dom) => self.push(&domain(dom)),
            DeclKind::Fluent(f) => self.push(&fluent(f)),
            DeclKind::Init(i) => {
                let args = call_args(&i.args);
                let value = expr(&i.value);
                self.push(&format!("init {}{args} = {value};", i.fluent.node));
            }
            DeclKind::Fn(f) => self.push(&function(f)),
            DeclKind::Action(a) => self.action(a, self.trim_end(d.span).saturating_sub(1)),
            DeclKind::Reward(r) => {
                let leaves = if r.leaves { " leaves" } else { "" };
                self.push(&format!("reward{leaves} = {};", expr(&r.expr)));
            }
            DeclKind::Proc(p) => {
                self.push(&format!("proc {}({})", p.name.node, params(&p.params)));
                self.block(&p.body);
            }
        }
        self.end(d.span);
    }
}

fn extern_kw(is_extern: bool) -> &'static str {
    if is_extern { "extern " } else { "" }
}

fn domain(d: &DomainDecl) -> String {
    let def = match &d.def {
        None => String::new(),
        Some(DomainDef::Symbols(syms)) if syms.is_empty() => " = { }".to_string(),
        Some(DomainDef::Symbols(syms)) => {
            let names: Vec<&str> = syms.iter().map(|s| s.node.as_str()).collect();
            format!(" = {{ {} }}", names.join(", "))
        }
        Some(DomainDef::Range(lo, hi)) => format!(" = {}..{}", lo.node, hi.node),
    };
    format!("{}domain {}{def}", extern_kw(d.is_extern), d.name.node)
}

fn fluent(f: &FluentDecl) -> String {
    let kind = match f.kind {
        FluentKind::Plain => "",
        FluentKind::Sensed => "sensed ",
        FluentKind::Shared => "shared ",
        FluentKind::Continuous => "continuous ",
    };
    let ps = if f.has_parens || !f.params.is_empty() {
        format!("({})", params(&f.params))
    } else {
        String::new()
    };
    let init = f
        .init
        .as_ref()
        .map_or(String::new(), |e| format!(" = {}", expr(e)));
    let ext = extern_kw(f.is_extern);
    format!("{ext}{kind}fluent {}{ps}: {}{init}", f.name.node, ty(&f.ty))
}

fn function(f: &FnDecl) -> String {
    let body = f
        .body
        .as_ref()
        .map_or(String::new(), |e| format!(" = {}", expr(e)));
    let ext = extern_kw(f.is_extern);
    let ps = params(&f.params);
    format!("{ext}fn {}({ps}): {}{body}", f.name.node, ty(&f.ret))
}

/// `(a, b)`, or nothing for no arguments.
pub(super) fn call_args(args: &[crate::ast::Expr]) -> String {
    if args.is_empty() {
        String::new()
    } else {
        format!("({})", list(args))
    }
}

/// `x: T, y: U`.
pub(super) fn params(ps: &[Param]) -> String {
    let shown: Vec<String> = ps
        .iter()
        .map(|p| format!("{}: {}", p.name.node, ty(&p.ty)))
        .collect();
    shown.join(", ")
}

/// A type as written: `int`, `list<T>`, `T?`.
fn ty(t: &TypeExpr) -> String {
    match &t.node {
        TypeKind::Named(n) => n.clone(),
        TypeKind::List(inner) => format!("list<{}>", ty(inner)),
        TypeKind::Optional(inner) => format!("{}?", ty(inner)),
    }
}
