//! Proptest strategies for random readylog trees: expressions with every operator, every
//! statement, effect, action item and declaration.

pub mod decl;
pub mod expr;
pub mod stmt;

use proptest::prelude::*;
use readylog_lang::ast::{Ident, Param, TypeExpr, TypeKind};
use readylog_lang::{Span, Spanned};

/// Wraps a node with an empty span (equality ignores spans).
pub fn sp<T>(node: T) -> Spanned<T> {
    Spanned::new(node, Span::default())
}

/// A name: ordinary ones, ones that start like keywords, and the aggregate words that stay
/// usable as names.
pub fn ident() -> impl Strategy<Value = Ident> {
    prop::sample::select(vec![
        "a", "b", "x", "rx", "d_1", "_t", "Dir", "notx", "orders", "iffy", "count", "sum", "min",
        "max",
    ])
    .prop_map(|s| sp(s.to_string()))
}

/// A type: named, `list<T>` and `T?`.
pub fn type_expr() -> impl Strategy<Value = TypeExpr> {
    let named = prop::sample::select(vec!["int", "bool", "real", "text", "Dir", "vec2"])
        .prop_map(|s| sp(TypeKind::Named(s.to_string())));
    let plain = named.prop_recursive(2, 4, 1, |inner| {
        inner.prop_map(|t| sp(TypeKind::List(Box::new(t))))
    });
    (plain, any::<bool>()).prop_map(|(t, opt)| {
        if opt {
            sp(TypeKind::Optional(Box::new(t)))
        } else {
            t
        }
    })
}

/// Up to two parameters.
pub fn params() -> impl Strategy<Value = Vec<Param>> {
    prop::collection::vec(
        (ident(), type_expr()).prop_map(|(name, ty)| Param { name, ty }),
        0..3,
    )
}
