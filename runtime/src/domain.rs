//! Domains: the symbols or integers that `pick`, quantifiers, `for` effects and parameters
//! range over. An integer range keeps only its bounds; its members are made one at a time
//! when it is enumerated, so declaring `1..9223372036854775807` costs nothing.

use crate::value::Value;
use std::collections::HashMap;

/// A domain and its members, in domain order.
#[derive(Clone, Debug)]
pub struct Domain {
    /// Its name.
    pub name: String,
    members: Members,
}

#[derive(Clone, Debug)]
enum Members {
    /// Symbols in declaration order, with each symbol id's position.
    Symbols {
        values: Vec<Value>,
        index: HashMap<u32, u32>,
    },
    /// The integers `lo..=hi` (empty when `lo > hi`).
    Range { lo: i64, hi: i64 },
}

impl Domain {
    /// The domain of the symbols with these ids, in this order.
    #[must_use]
    pub fn symbols(name: &str, ids: &[u32]) -> Self {
        let index = ids
            .iter()
            .enumerate()
            .map(|(i, s)| (*s, i as u32))
            .collect();
        let values = ids.iter().map(|s| Value::Sym(*s)).collect();
        Domain {
            name: name.to_string(),
            members: Members::Symbols { values, index },
        }
    }

    /// The domain of the integers `lo` to `hi` inclusive.
    #[must_use]
    pub fn range(name: &str, lo: i64, hi: i64) -> Self {
        Domain {
            name: name.to_string(),
            members: Members::Range { lo, hi },
        }
    }

    /// How many members it has (`u64::MAX` for the one range with 2^64 members).
    #[must_use]
    pub fn len(&self) -> u64 {
        match &self.members {
            Members::Symbols { values, .. } => values.len() as u64,
            Members::Range { lo, hi } if lo > hi => 0,
            Members::Range { lo, hi } => (hi.abs_diff(*lo)).saturating_add(1),
        }
    }

    /// True when it has no members.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The bounds of an integer range.
    #[must_use]
    pub fn bounds(&self) -> Option<(i64, i64)> {
        match self.members {
            Members::Range { lo, hi } => Some((lo, hi)),
            Members::Symbols { .. } => None,
        }
    }

    /// The member at position `i`.
    #[must_use]
    pub fn get(&self, i: usize) -> Option<Value> {
        match &self.members {
            Members::Symbols { values, .. } => values.get(i).cloned(),
            Members::Range { lo, hi } => {
                let v = lo.checked_add_unsigned(i as u64)?;
                (v <= *hi).then_some(Value::Int(v))
            }
        }
    }

    /// The members in domain order, made one at a time.
    #[must_use]
    pub fn iter(&self) -> Iter<'_> {
        match &self.members {
            Members::Symbols { values, .. } => Iter::Symbols(values.iter()),
            Members::Range { lo, hi } => Iter::Range(*lo..=*hi),
        }
    }

    /// The position of `v` in the domain, if it is a member.
    #[must_use]
    pub fn position(&self, v: &Value) -> Option<usize> {
        match (&self.members, v) {
            (Members::Symbols { index, .. }, Value::Sym(s)) => index.get(s).map(|i| *i as usize),
            (Members::Range { lo, hi }, Value::Int(i)) if i >= lo && i <= hi => {
                usize::try_from(i.abs_diff(*lo)).ok()
            }
            _ => None,
        }
    }

    /// Whether `v` is a member.
    #[must_use]
    pub fn contains(&self, v: &Value) -> bool {
        match (&self.members, v) {
            (Members::Range { lo, hi }, Value::Int(i)) => i >= lo && i <= hi,
            _ => self.position(v).is_some(),
        }
    }

    /// The domain as the user wrote it: `Floor` (1..10).
    #[must_use]
    pub fn describe(&self) -> String {
        match self.members {
            Members::Range { lo, hi } => format!("`{}` ({lo}..{hi})", self.name),
            Members::Symbols { .. } => format!("`{}`", self.name),
        }
    }
}

/// The members of a domain, one at a time (see [`Domain::iter`]).
#[derive(Clone, Debug)]
pub enum Iter<'a> {
    /// A domain of symbols.
    Symbols(std::slice::Iter<'a, Value>),
    /// An integer range.
    Range(std::ops::RangeInclusive<i64>),
}

impl Iterator for Iter<'_> {
    type Item = Value;

    fn next(&mut self) -> Option<Value> {
        match self {
            Iter::Symbols(values) => values.next().cloned(),
            Iter::Range(range) => range.next().map(Value::Int),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_range_is_its_bounds_and_makes_members_when_asked() {
        let whole = Domain::range("W", i64::MIN, i64::MAX);
        assert_eq!(whole.len(), u64::MAX);
        let big = Domain::range("D", 1, i64::MAX);
        assert_eq!(big.len(), i64::MAX as u64);
        assert_eq!(big.get(0), Some(Value::Int(1)));
        assert_eq!(
            big.position(&Value::Int(i64::MAX)),
            Some(i64::MAX as usize - 1)
        );
        assert_eq!(big.position(&Value::Int(0)), None);
        assert!(big.contains(&Value::Int(7)) && !big.contains(&Value::Int(-7)));
        let small = Domain::range("S", -2, 2);
        let members: Vec<Value> = small.iter().collect();
        assert_eq!(members, (-2..=2).map(Value::Int).collect::<Vec<_>>());
        assert_eq!((small.get(4), small.get(5)), (Some(Value::Int(2)), None));
        assert_eq!(small.describe(), "`S` (-2..2)");
        let syms = Domain::symbols("Dir", &[7, 3]);
        assert_eq!(
            syms.iter().collect::<Vec<_>>(),
            [Value::Sym(7), Value::Sym(3)]
        );
        assert_eq!((syms.position(&Value::Sym(3)), syms.len()), (Some(1), 2));
        assert!(Domain::range("E", 1, 0).is_empty());
    }
}
