//! The table of declared names: what each name is, its type, and where it was declared.

use super::types::{DomainId, Ty};
use crate::ast::{self, FluentKind};
use crate::source::FileId;
use crate::span::Span;
use std::collections::HashMap;

/// The members of a domain.
#[derive(Clone, Debug, PartialEq)]
pub enum Members {
    /// Named symbols, in declaration order.
    Symbols(Vec<String>),
    /// An integer range, both ends included.
    Range(i64, i64),
    /// Provided by the environment at run time (an `extern domain` without a definition).
    Unknown,
}

/// A declared domain.
#[derive(Clone, Debug)]
pub struct DomainInfo {
    /// Its name.
    pub name: String,
    /// Its members.
    pub members: Members,
    /// Declared `extern`.
    pub is_extern: bool,
}

/// A declared fluent.
#[derive(Clone, Debug)]
pub struct FluentInfo {
    /// Its kind.
    pub kind: FluentKind,
    /// Parameter names and types.
    pub params: Vec<(String, Ty)>,
    /// Its value's type.
    pub ty: Ty,
}

/// A declared function, action or procedure signature.
#[derive(Clone, Debug)]
pub struct Signature {
    /// Parameter names and types.
    pub params: Vec<(String, Ty)>,
    /// The result type (functions only; `bool` for the rest).
    pub ret: Ty,
    /// Declared `extern`.
    pub is_extern: bool,
    /// An `exogenous action`.
    pub is_exogenous: bool,
}

/// What a declared name is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NameKind {
    /// A domain.
    Domain(DomainId),
    /// A fluent (index into `fluents`).
    Fluent(usize),
    /// A function (index into `fns`).
    Fn(usize),
    /// An action (index into `actions`).
    Action(usize),
    /// A procedure (index into `procs`).
    Proc(usize),
}

impl NameKind {
    /// The kind in the user's words.
    #[must_use]
    pub fn describe(self) -> &'static str {
        match self {
            NameKind::Domain(_) => "a domain",
            NameKind::Fluent(_) => "a fluent",
            NameKind::Fn(_) => "a function",
            NameKind::Action(_) => "an action",
            NameKind::Proc(_) => "a procedure",
        }
    }
}

/// Every declared name of a program.
#[derive(Clone, Debug, Default)]
pub struct Env {
    /// Domains by id.
    pub domains: Vec<DomainInfo>,
    /// Fluents by index.
    pub fluents: Vec<FluentInfo>,
    /// Functions by index.
    pub fns: Vec<Signature>,
    /// Actions by index.
    pub actions: Vec<Signature>,
    /// Procedures by index.
    pub procs: Vec<Signature>,
    /// Each name's kind and declaration site.
    pub names: HashMap<String, (NameKind, FileId, Span)>,
    /// The domains each symbol belongs to.
    pub symbols: HashMap<String, Vec<DomainId>>,
    /// The domain of `self`.
    pub robot: Option<DomainId>,
}

impl Env {
    /// True when domain `d` is an integer range.
    #[must_use]
    pub fn is_range(&self, d: DomainId) -> bool {
        matches!(
            self.domains.get(d).map(|d| &d.members),
            Some(Members::Range(..))
        )
    }

    /// The kind of a declared name.
    #[must_use]
    pub fn lookup(&self, name: &str) -> Option<NameKind> {
        self.names.get(name).map(|n| n.0)
    }

    /// The type a type expression names, if every name in it is known.
    #[must_use]
    pub fn resolve_type(&self, t: &ast::TypeExpr) -> Option<Ty> {
        Some(match &t.node {
            ast::TypeKind::List(inner) => Ty::List(Box::new(self.resolve_type(inner)?)),
            ast::TypeKind::Optional(inner) => Ty::Opt(Box::new(self.resolve_type(inner)?)),
            ast::TypeKind::Named(n) => match n.as_str() {
                "bool" => Ty::Bool,
                "int" => Ty::Int,
                "real" => Ty::Real,
                "text" => Ty::Text,
                "vec2" => Ty::Vec2,
                "vec3" => Ty::Vec3,
                "pose" => Ty::Pose,
                other => match self.lookup(other)? {
                    NameKind::Domain(d) => Ty::Domain(d, other.to_string()),
                    _ => return None,
                },
            },
        })
    }

    /// All names a "did you mean" may suggest.
    pub fn all_names(&self) -> impl Iterator<Item = &str> {
        self.names
            .keys()
            .map(String::as_str)
            .chain(self.symbols.keys().map(String::as_str))
    }
}

/// The names of the built-in types, for suggestions.
pub(crate) const BUILTIN_TYPES: [&str; 8] = [
    "bool", "int", "real", "text", "vec2", "vec3", "pose", "list",
];
