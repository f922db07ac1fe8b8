//! The checker: every pass runs, and every error is reported, sorted by position.
//!
//! Passes: collecting declarations (duplicates, types of signatures), then each
//! declaration's body (names, arity, types, domains, conditions, probabilities, effects,
//! plan options), then the cycles among functions and among procedures that call each
//! other before any step. Imports are resolved by [`load`] before checking.

mod action;
mod binary;
mod call;
mod collect;
mod consts;
mod decl;
pub mod env;
mod expr;
mod finish;
mod fit;
mod load;
mod recursion;
pub mod repl;
mod scc;
mod stmt;
mod suggest;
pub use suggest::did_you_mean;
pub(crate) mod types;

pub use call::{builtin_instead, builtin_takes};
pub use env::Env;
pub use load::{Program, Reader, load, read_from_disk};
pub use types::Ty;

use crate::ast::{Decl, DeclKind};
use crate::code::Code;
use crate::diag::{self, Diagnostic};
use crate::source::FileId;
use crate::span::Span;

/// Checks a loaded program; returns its name table and every diagnostic, sorted.
#[must_use]
pub fn check(program: &Program) -> (Env, Vec<Diagnostic>) {
    let mut c = Checker {
        env: Env::default(),
        diags: Vec::new(),
        file: 0,
        scope: Vec::new(),
        inits: Vec::new(),
    };
    let decls: Vec<(FileId, &Decl)> = program
        .files
        .iter()
        .flat_map(|(id, f)| f.decls.iter().map(move |d| (*id, d)))
        .collect();
    c.collect(&decls);
    for (file, decl) in &decls {
        c.file = *file;
        c.decl(decl);
    }
    c.fn_cycles(&decls);
    c.step_free_recursion(&decls);
    let mut diags = c.diags;
    diag::sort(&mut diags);
    (c.env, diags)
}

/// Loads `text` as the file `path` with its imports from disk, and checks it.
#[must_use]
pub fn check_source(path: &str, text: String) -> (Program, Vec<Diagnostic>) {
    let (program, mut diags) = load(path, text, &mut read_from_disk);
    if diags.is_empty() {
        let (_, more) = check(&program);
        diags = more;
    }
    (program, diags)
}

/// The state of one check.
pub(crate) struct Checker {
    pub(crate) env: Env,
    pub(crate) diags: Vec<Diagnostic>,
    /// The file of the declaration being checked.
    pub(crate) file: FileId,
    /// Local names in scope (parameters, `let`, bound variables), innermost last.
    pub(crate) scope: Vec<(String, Ty)>,
    /// The `init` declarations seen so far: fluent, arguments, place.
    pub(crate) inits: Vec<(String, Vec<crate::ast::Expr>, FileId, Span)>,
}

impl Checker {
    pub(crate) fn error(
        &mut self,
        code: Code,
        span: Span,
        message: impl Into<String>,
    ) -> &mut Diagnostic {
        self.diags
            .push(Diagnostic::error(code, self.file, span, message));
        let last = self.diags.len() - 1;
        &mut self.diags[last]
    }

    pub(crate) fn local(&self, name: &str) -> Option<&Ty> {
        self.scope
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, t)| t)
    }

    fn decl(&mut self, decl: &Decl) {
        self.scope.clear();
        match &decl.node {
            DeclKind::Import(_) | DeclKind::Domain(_) => {}
            DeclKind::Fluent(f) => self.fluent_body(f),
            DeclKind::Init(i) => self.init_decl(i),
            DeclKind::Fn(f) => self.fn_body(f),
            DeclKind::Action(a) => self.action(a),
            DeclKind::Reward(r) => {
                self.expect_numeric(&r.expr, "the reward");
            }
            DeclKind::Proc(p) => {
                self.bind_params(&p.params);
                self.block(&p.body);
            }
        }
    }

    pub(crate) fn bind_params(&mut self, params: &[crate::ast::Param]) {
        for p in params {
            let ty = self.env.resolve_type(&p.ty).unwrap_or(Ty::Error);
            self.scope.push((p.name.node.clone(), ty));
        }
    }
}

impl Diagnostic {
    /// Sets the hint in place (for the checker's `&mut` builder style).
    pub(crate) fn hint(&mut self, hint: impl Into<String>) -> &mut Self {
        self.hint = Some(hint.into());
        self
    }

    /// Sets the label in place.
    pub(crate) fn label(&mut self, label: impl Into<String>) -> &mut Self {
        self.label = Some(label.into());
        self
    }

    /// Adds a related place in place.
    pub(crate) fn related(
        &mut self,
        file: FileId,
        span: Span,
        note: impl Into<String>,
    ) -> &mut Self {
        self.related.push((file, span, note.into()));
        self
    }
}
