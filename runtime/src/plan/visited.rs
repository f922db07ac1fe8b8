//! The configurations a search has expanded, as 64-bit fingerprints.
//!
//! A configuration is (remainder, state); its fingerprint is a 64-bit hash of the remainder's
//! id and the state (time, dense and sparse fluents) with a fixed seed, so a search is the
//! same on every run. Keeping 8 bytes per configuration instead of the
//! configuration (a state of 20 fluents is about 700 bytes) is what lets a search visit ten
//! million configurations in a few hundred megabytes.
//!
//! **Collisions.** Two different configurations with the same fingerprint make the search
//! take the second for one it has seen and not expand it. For n configurations the chance
//! that any two collide is at most n²/2⁶⁵: 5·10⁻⁸ for a million, 3·10⁻⁶ at the default budget
//! of ten million. A collision can only cut the search short (no plan found, or for
//! `shortest` possibly a longer plan); it never produces a wrong plan, since every step of a
//! plan is a transition the search computed. A 128-bit fingerprint would make this ~10⁻²⁵ at
//! twice the memory; at these odds the memory matters more.

use crate::node::NodeId;
use crate::state::State;
use crate::value::{Traj, Value};
use std::collections::{HashMap, HashSet};
use std::hash::{BuildHasherDefault, Hasher};

/// The seed of the fingerprints (fixed: the same search on every run).
const SEED: u64 = 0x5eed_0f5e_a2c4;

/// The fingerprint of configuration `(n, s)`: the remainder, the time and every fluent value.
#[must_use]
pub fn fingerprint(n: NodeId, s: &State) -> u64 {
    let mut h = Fp(SEED);
    h.word(u64::from(n));
    h.word(s.time.to_bits());
    for v in s.dense_values() {
        h.scalar(v);
    }
    for (f, args, v) in s.sparse_entries() {
        h.word(u64::from(f));
        h.values(args);
        h.value(v);
    }
    h.finish()
}

/// The fingerprint's accumulator. Values are written as 64-bit words, a tag in the top byte
/// saying how many words follow, so different states are different word sequences. Each
/// word is mixed in by a bijection of the accumulator (xor, multiply by an odd constant,
/// xorshift): two sequences that differ in one word never collide, and for more differences
/// a collision needs the accumulator's difference to cancel a word's difference exactly.
/// `finish` is murmur3's 64-bit finaliser, for hash-table indexing.
struct Fp(u64);

/// Payloads that fit beside the tag.
const LOW: u64 = (1 << 56) - 1;

impl Fp {
    #[inline]
    fn word(&mut self, w: u64) {
        let x = (self.0 ^ w).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        self.0 = x ^ (x >> 29);
    }

    #[inline]
    fn tagged(&mut self, tag: u64, payload: u64) {
        self.word(tag << 56 | (payload & LOW));
    }

    fn reals(&mut self, tag: u64, xs: &[f64]) {
        self.tagged(tag, 0);
        for x in xs {
            self.word(x.to_bits());
        }
    }

    fn values(&mut self, vs: &[Value]) {
        self.tagged(13, vs.len() as u64);
        for v in vs {
            self.value(v);
        }
    }

    /// [`Fp::value`], with the common kinds in line.
    #[inline]
    fn scalar(&mut self, v: &Value) {
        match v {
            Value::Bool(b) => self.tagged(0, u64::from(*b)),
            Value::Int(i) if (-(1 << 55)..(1 << 55)).contains(i) => self.tagged(1, *i as u64),
            Value::Sym(s) => self.tagged(4, u64::from(*s)),
            Value::None => self.tagged(9, 0),
            v => self.value(v),
        }
    }

    #[inline(never)]
    fn value(&mut self, v: &Value) {
        match v {
            Value::Bool(b) => self.tagged(0, u64::from(*b)),
            Value::Int(i) if (-(1 << 55)..(1 << 55)).contains(i) => self.tagged(1, *i as u64),
            Value::Int(i) => {
                self.tagged(12, 0);
                self.word(*i as u64);
            }
            Value::Real(r) => self.reals(2, &[*r]),
            Value::Text(t) => {
                self.tagged(3, t.len() as u64);
                for chunk in t.as_bytes().chunks(8) {
                    let mut w = [0u8; 8];
                    w[..chunk.len()].copy_from_slice(chunk);
                    self.word(u64::from_le_bytes(w));
                }
            }
            Value::Sym(s) => self.tagged(4, u64::from(*s)),
            Value::Vec2(x, y) => self.reals(5, &[*x, *y]),
            Value::Vec3(x, y, z) => self.reals(6, &[*x, *y, *z]),
            Value::Pose(x, y, t) => self.reals(7, &[*x, *y, *t]),
            Value::List(items) => self.values(items),
            Value::None => self.tagged(9, 0),
            Value::Traj(Traj::Linear { v0, rate, t0 }) => self.reals(10, &[*v0, *rate, *t0]),
            Value::Traj(Traj::Toward {
                from,
                to,
                speed,
                t0,
            }) => self.reals(11, &[*from, *to, *speed, *t0]),
        }
    }

    fn finish(&self) -> u64 {
        let mut h = self.0;
        h ^= h >> 33;
        h = h.wrapping_mul(0xff51_afd7_ed55_8ccd);
        h ^= h >> 33;
        h = h.wrapping_mul(0xc4ce_b9fe_1a85_ec53);
        h ^ (h >> 33)
    }
}

/// A hasher for keys that are fingerprints already: it passes them through.
#[derive(Default)]
pub struct PassThrough(u64);

impl Hasher for PassThrough {
    fn write(&mut self, bytes: &[u8]) {
        for b in bytes {
            self.0 = self.0.rotate_left(8) ^ u64::from(*b);
        }
    }

    fn write_u64(&mut self, i: u64) {
        self.0 = i;
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

type Fast = BuildHasherDefault<PassThrough>;

/// The configurations expanded so far, and for iterative deepening the fewest actions each
/// was reached with.
#[derive(Debug)]
pub enum Visited {
    /// Depth-first search: seen or not.
    Set(HashSet<u64, Fast>),
    /// Iterative deepening: the fewest actions a configuration was expanded with.
    Depth(HashMap<u64, u32, Fast>),
}

impl Visited {
    /// An empty table; `depth` keeps the number of actions too.
    #[must_use]
    pub fn new(depth: bool) -> Self {
        if depth {
            Visited::Depth(HashMap::default())
        } else {
            Visited::Set(HashSet::default())
        }
    }

    /// Whether a configuration with fingerprint `fp`, reached after `actions` actions, is to
    /// be expanded (and records it): first seen, or seen only with more actions.
    pub fn first_visit(&mut self, fp: u64, actions: u32) -> bool {
        match self {
            Visited::Set(s) => s.insert(fp),
            Visited::Depth(m) => match m.get_mut(&fp) {
                Some(g) if *g <= actions => false,
                Some(g) => {
                    *g = actions;
                    true
                }
                None => {
                    m.insert(fp, actions);
                    true
                }
            },
        }
    }

    /// The configurations recorded.
    #[must_use]
    pub fn len(&self) -> usize {
        match self {
            Visited::Set(s) => s.len(),
            Visited::Depth(m) => m.len(),
        }
    }

    /// True when nothing is recorded.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The bytes the table occupies: a slot and a control byte per bucket (hashbrown's
    /// layout).
    #[must_use]
    pub fn bytes(&self) -> usize {
        match self {
            Visited::Set(s) => s.capacity() * 8 / 7 * 9,
            Visited::Depth(m) => m.capacity() * 8 / 7 * 17,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_configuration_is_expanded_once_and_again_only_with_fewer_actions() {
        let mut set = Visited::new(false);
        assert!(set.first_visit(7, 3));
        assert!(!set.first_visit(7, 0));
        let mut depth = Visited::new(true);
        assert!(depth.first_visit(7, 3));
        assert!(!depth.first_visit(7, 3));
        assert!(!depth.first_visit(7, 4));
        assert!(depth.first_visit(7, 2));
        assert_eq!(depth.len(), 1);
    }

    #[test]
    fn fingerprints_tell_remainders_and_states_apart() {
        let prog = crate::test_program("fluent n: int = 0\nproc main() { }");
        let s = crate::act::initial_state(&prog).unwrap();
        let mut t = s.clone();
        t.time = 1.0;
        assert_eq!(fingerprint(3, &s), fingerprint(3, &s.clone()));
        assert_ne!(fingerprint(3, &s), fingerprint(4, &s));
        assert_ne!(fingerprint(3, &s), fingerprint(3, &t));
    }
}
