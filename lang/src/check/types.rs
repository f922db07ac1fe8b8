//! The checker's types and the rules for which value fits where.

use std::fmt;

/// Index of a domain in the checker's table.
pub(crate) type DomainId = usize;

/// A checked type.
#[derive(Clone, Debug, PartialEq)]
pub enum Ty {
    /// `bool`
    Bool,
    /// `int`
    Int,
    /// `real`
    Real,
    /// `text`
    Text,
    /// `vec2`
    Vec2,
    /// `vec3`
    Vec3,
    /// `pose`
    Pose,
    /// A declared domain (symbols or an integer range).
    Domain(DomainId, String),
    /// `list<T>`
    List(Box<Ty>),
    /// `T?`
    Opt(Box<Ty>),
    /// The type of the literal `none`.
    None,
    /// A continuous fluent's trajectory (`linear`, `toward`).
    Trajectory,
    /// Unknown because of an earlier error; fits everywhere so errors do not cascade.
    Error,
}

impl fmt::Display for Ty {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Ty::Bool => f.write_str("bool"),
            Ty::Int => f.write_str("int"),
            Ty::Real => f.write_str("real"),
            Ty::Text => f.write_str("text"),
            Ty::Vec2 => f.write_str("vec2"),
            Ty::Vec3 => f.write_str("vec3"),
            Ty::Pose => f.write_str("pose"),
            Ty::Domain(_, name) => f.write_str(name),
            Ty::List(t) => write!(f, "list<{t}>"),
            Ty::Opt(t) => write!(f, "{t}?"),
            Ty::None => f.write_str("none"),
            Ty::Trajectory => f.write_str("trajectory"),
            Ty::Error => f.write_str("{unknown}"),
        }
    }
}

/// How a value fits an expected type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Fit {
    /// It fits.
    Yes,
    /// It is an optional where a value is needed: unwrap it first.
    Optional,
    /// It does not fit.
    No,
}

impl Ty {
    /// True for `int`, `real` and integer-range domains.
    #[must_use]
    pub(crate) fn is_numeric(&self, ranges: &dyn Fn(DomainId) -> bool) -> bool {
        match self {
            Ty::Int | Ty::Real | Ty::Error => true,
            Ty::Domain(d, _) => ranges(*d),
            _ => false,
        }
    }

    /// True when the type is unknown because of an earlier error.
    #[must_use]
    pub(crate) fn is_error(&self) -> bool {
        matches!(self, Ty::Error)
    }

    /// Whether a value of type `self` may be used where `expected` is required.
    /// `ranges` tells which domains are integer ranges (subtypes of `int`).
    #[must_use]
    pub(crate) fn fits(&self, expected: &Ty, ranges: &dyn Fn(DomainId) -> bool) -> Fit {
        use Ty::*;
        let yes = |b: bool| if b { Fit::Yes } else { Fit::No };
        match (self, expected) {
            (Error, _) | (_, Error) => Fit::Yes,
            (a, b) if a == b => Fit::Yes,
            (Int, Real) => Fit::Yes,
            (Domain(d, _), Int | Real) => yes(ranges(*d)),
            (Int, Domain(d, _)) => yes(ranges(*d)),
            (Domain(a, _), Domain(b, _)) => yes(a == b),
            (None, Opt(_)) => Fit::Yes,
            (Opt(a), Opt(b)) => a.fits(b, ranges),
            (a, Opt(b)) => a.fits(b, ranges),
            (Opt(a), b) => {
                if a.fits(b, ranges) == Fit::Yes {
                    Fit::Optional
                } else {
                    Fit::No
                }
            }
            (List(a), List(b)) => a.fits(b, ranges),
            _ => Fit::No,
        }
    }
}
