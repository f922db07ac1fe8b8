//! States by progression: fluent values indexed by fluent id, shared copy-on-write.

use crate::ir::{FluentId, Program};
use crate::value::Value;
use std::hash::{Hash, Hasher};
use std::sync::Arc;

/// A fluent instance stored outside the dense vector: fluent, arguments, value.
type SparseEntry = (FluentId, Arc<[Value]>, Value);

/// The values of all fluents at one point, and the time.
///
/// Fluents whose parameters are finite domains live in a dense vector; the rest (parameters
/// of type `int`, `real`...) in a small sparse list. Both are shared between states and
/// copied only when an action writes them.
#[derive(Clone, Debug)]
pub struct State {
    dense: Arc<[Value]>,
    /// `None` while empty, so that copying a state without sparse fluents costs no
    /// reference count.
    sparse: Option<Arc<Vec<SparseEntry>>>,
    /// The simulated time in seconds.
    pub time: f64,
}

impl PartialEq for State {
    fn eq(&self, other: &Self) -> bool {
        self.time.to_bits() == other.time.to_bits()
            && (Arc::ptr_eq(&self.dense, &other.dense) || self.dense == other.dense)
            && self.sparse_list() == other.sparse_list()
    }
}

impl Eq for State {}

impl Hash for State {
    fn hash<H: Hasher>(&self, h: &mut H) {
        self.time.to_bits().hash(h);
        self.dense.hash(h);
        self.sparse_list().hash(h);
    }
}

impl State {
    /// A state with every dense slot set to `none`, at time 0.
    #[must_use]
    pub fn empty(prog: &Program) -> Self {
        State {
            dense: Arc::from(vec![Value::None; prog.slots]),
            sparse: None,
            time: 0.0,
        }
    }

    /// The dense slot of a fluent instance, if the fluent is dense and the arguments are
    /// members of its domains.
    #[must_use]
    pub fn slot(prog: &Program, f: FluentId, args: &[Value]) -> Option<usize> {
        let fl = &prog.fluents[f as usize];
        let doms = fl.dense.as_ref()?;
        let mut idx = 0usize;
        for (d, a) in doms.iter().zip(args) {
            let dom = &prog.domains[*d as usize];
            idx = idx * dom.len() as usize + dom.position(a)?;
        }
        Some(fl.base + idx)
    }

    /// The dense values, slot by slot.
    #[must_use]
    pub fn dense_values(&self) -> &[Value] {
        &self.dense
    }

    /// The value in dense slot `i`.
    #[inline]
    pub(crate) fn dense_slot(&self, i: usize) -> &Value {
        &self.dense[i]
    }

    /// The stored value of a fluent instance, if one was stored (`None` means: use the
    /// fluent's default).
    #[must_use]
    pub fn get(&self, prog: &Program, f: FluentId, args: &[Value]) -> Option<&Value> {
        if prog.fluents[f as usize].dense.is_some() {
            return State::slot(prog, f, args).map(|s| &self.dense[s]);
        }
        self.sparse_list()
            .iter()
            .find(|(g, a, _)| *g == f && a.as_ref() == args)
            .map(|(_, _, v)| v)
    }

    /// Stores the value of a fluent instance. Returns false when the arguments are outside
    /// the fluent's domains.
    pub fn set(&mut self, prog: &Program, f: FluentId, args: &[Value], v: Value) -> bool {
        if prog.fluents[f as usize].dense.is_some() {
            let Some(s) = State::slot(prog, f, args) else {
                return false;
            };
            Arc::make_mut(&mut self.dense)[s] = v;
            return true;
        }
        let sparse = Arc::make_mut(self.sparse.get_or_insert_with(Default::default));
        match sparse
            .iter_mut()
            .find(|(g, a, _)| *g == f && a.as_ref() == args)
        {
            Some(entry) => entry.2 = v,
            None => sparse.push((f, Arc::from(args), v)),
        }
        true
    }

    /// A copy of the state with its own dense values, for an action to write into: no
    /// reference count of `self`'s values is touched (a clone followed by a write would
    /// count up, copy, and count down again).
    #[must_use]
    pub(crate) fn copy_for_write(&self) -> State {
        State {
            dense: Arc::from(&self.dense[..]),
            sparse: self.sparse.clone(),
            time: self.time,
        }
    }

    /// [`State::copy_for_write`] into the allocation of `spare` (a dense vector given up
    /// by [`State::into_spare`]) when it has the right length.
    #[must_use]
    pub(crate) fn copy_for_write_into(&self, spare: Option<Arc<[Value]>>) -> State {
        if let Some(mut d) = spare.filter(|d| d.len() == self.dense.len()) {
            if let Some(v) = Arc::get_mut(&mut d) {
                crate::value::copy_values(v, &self.dense);
                return self.with_dense(d);
            }
        }
        self.copy_for_write()
    }

    /// [`State::copy_for_write_into`], then `write` on the copy's dense values (which no
    /// other state holds), with what it gives.
    pub(crate) fn copy_writing<R>(
        &self,
        spare: Option<Arc<[Value]>>,
        write: impl FnOnce(&mut [Value]) -> R,
    ) -> (State, R) {
        if let Some(mut d) = spare.filter(|d| d.len() == self.dense.len()) {
            if let Some(v) = Arc::get_mut(&mut d) {
                crate::value::copy_values(v, &self.dense);
                let r = write(v);
                return (self.with_dense(d), r);
            }
        }
        let mut next = self.copy_for_write();
        let r = write(Arc::make_mut(&mut next.dense));
        (next, r)
    }

    /// This state with the dense values `dense`.
    fn with_dense(&self, dense: Arc<[Value]>) -> State {
        State {
            dense,
            sparse: self.sparse.clone(),
            time: self.time,
        }
    }

    /// Whether `other` is this state itself: the same vectors (not only equal values) and
    /// the same time.
    pub(crate) fn same_as(&self, other: &State) -> bool {
        let sparse = match (&self.sparse, &other.sparse) {
            (None, None) => true,
            (Some(a), Some(b)) => Arc::ptr_eq(a, b),
            _ => false,
        };
        sparse
            && Arc::ptr_eq(&self.dense, &other.dense)
            && self.time.to_bits() == other.time.to_bits()
    }

    /// The dense vector, when nothing else holds it, for [`State::copy_for_write_into`]
    /// to reuse its allocation.
    pub(crate) fn into_spare(self) -> Option<Arc<[Value]>> {
        let mut dense = self.dense;
        Arc::get_mut(&mut dense).is_some().then_some(dense)
    }

    /// The sparse entries (empty when there are none).
    fn sparse_list(&self) -> &[SparseEntry] {
        self.sparse.as_deref().map_or(&[], Vec::as_slice)
    }

    /// Stores a value in dense slot `i`.
    pub(crate) fn set_slot(&mut self, i: usize, v: Value) {
        Arc::make_mut(&mut self.dense)[i] = v;
    }

    /// The fluent instances stored outside the dense vector (fluents with a parameter of a
    /// type that is not a finite domain): fluent, arguments, value.
    pub fn sparse_entries(&self) -> impl Iterator<Item = (FluentId, &[Value], &Value)> {
        self.sparse_list()
            .iter()
            .map(|(f, a, v)| (*f, a.as_ref(), v))
    }

    /// Whether `self` and `other` hold the same value for every fluent (the time aside).
    #[must_use]
    pub fn same_fluents(&self, other: &State) -> bool {
        (Arc::ptr_eq(&self.dense, &other.dense) || self.dense == other.dense)
            && self.sparse_list() == other.sparse_list()
    }

    /// A cheap 64-bit digest of the state, for memo tables and golden digests.
    #[must_use]
    pub fn digest(&self) -> u64 {
        let mut h = std::collections::hash_map::DefaultHasher::new();
        self.hash(&mut h);
        h.finish()
    }
}

/// Comparing and merging states as online execution in a world needs them.
impl State {
    /// Writes into `self` every fluent instance that differs between `before` and `after`
    /// (the effects of an action computed in `before`, laid over a state that has moved on
    /// since: sensed values, exogenous events).
    pub fn overlay(&mut self, before: &State, after: &State) {
        if !Arc::ptr_eq(&before.dense, &after.dense) {
            let changed: Vec<usize> = (0..after.dense.len().min(before.dense.len()))
                .filter(|&i| before.dense[i] != after.dense[i])
                .collect();
            if !changed.is_empty() {
                let dense = Arc::make_mut(&mut self.dense);
                for i in changed {
                    dense[i] = after.dense[i].clone();
                }
            }
        }
        for e in after.sparse_list() {
            if !before.sparse_list().contains(e) {
                let sparse = Arc::make_mut(self.sparse.get_or_insert_with(Default::default));
                match sparse.iter_mut().find(|x| x.0 == e.0 && x.1 == e.1) {
                    Some(x) => x.2 = e.2.clone(),
                    None => sparse.push(e.clone()),
                }
            }
        }
    }

    /// Whether `self` and `other` agree on every fluent that is not sensed (time aside): what
    /// a world cannot have changed behind the program's back without an event.
    #[must_use]
    pub fn same_unsensed(&self, prog: &Program, other: &State) -> bool {
        use readylog_lang::ast::FluentKind;
        for fl in &prog.fluents {
            if fl.kind == FluentKind::Sensed {
                continue;
            }
            let Some(doms) = &fl.dense else { continue };
            let n: usize = doms
                .iter()
                .map(|d| prog.domains[*d as usize].len() as usize)
                .product();
            let range = fl.base..(fl.base + n).min(self.dense.len());
            if self.dense.get(range.clone()) != other.dense.get(range) {
                return false;
            }
        }
        let unsensed = |s: &State| -> Vec<SparseEntry> {
            let mut v: Vec<SparseEntry> = s
                .sparse_list()
                .iter()
                .filter(|e| prog.fluents[e.0 as usize].kind != FluentKind::Sensed)
                .cloned()
                .collect();
            v.sort_by(|a, b| {
                a.0.cmp(&b.0)
                    .then_with(|| format!("{:?}", a.1).cmp(&format!("{:?}", b.1)))
            });
            v
        };
        unsensed(self) == unsensed(other)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_state_is_itself_but_not_an_equal_copy() {
        let prog = crate::test_program("fluent n: int = 0");
        let s = crate::act::initial_state(&prog).unwrap();
        let copy = s.copy_for_write();
        assert_eq!(s, copy);
        assert!(s.same_as(&s.clone()));
        assert!(!s.same_as(&copy));
        let mut later = s.clone();
        later.time += 1.0;
        assert!(!s.same_as(&later));
        let (written, ()) = s.copy_writing(copy.into_spare(), |d| d[0] = Value::Int(4));
        assert_eq!(written.dense_values(), &[Value::Int(4)]);
        assert_eq!(s.dense_values(), &[Value::Int(0)]);
    }
}
