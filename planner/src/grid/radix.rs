//! A radix heap (Ahuja, Mehlhorn, Orlin and Tarjan, "Faster Algorithms for the Shortest
//! Path Problem", JACM 1990): a monotone priority queue for [`Cost`] keys.
//!
//! Keys popped never decrease, which holds for A* with a consistent heuristic and for
//! Dijkstra. Among equal keys the entry pushed last pops first, which on grids favours
//! the deeper node: the tie-breaking the binary-heap planners get from "larger g first".

use super::cost::Cost;

/// A monotone min-queue of `(key, item)` pairs (the item is a node, or a node and more).
#[derive(Debug)]
pub struct RadixHeap<T = u32> {
    buckets: Vec<Vec<(Cost, T)>>,
    /// Bit `i` set when bucket `i` may be non-empty.
    used: u128,
    last: Cost,
    len: usize,
}

impl<T> Default for RadixHeap<T> {
    fn default() -> Self {
        RadixHeap {
            buckets: (0..65).map(|_| Vec::new()).collect(),
            used: 0,
            last: 0,
            len: 0,
        }
    }
}

#[inline]
fn bucket(key: Cost, last: Cost) -> usize {
    (64 - (key ^ last).leading_zeros()) as usize
}

impl<T: Copy> RadixHeap<T> {
    /// Empties the queue and resets its floor to 0.
    pub fn clear(&mut self) {
        for b in &mut self.buckets {
            b.clear();
        }
        self.used = 0;
        self.last = 0;
        self.len = 0;
    }

    /// Number of entries.
    #[must_use]
    pub fn len(&self) -> usize {
        self.len
    }

    /// True when empty.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Adds an entry; `key` must be at least the last key popped (debug-checked; in release
    /// a smaller key is treated as equal to it).
    #[inline]
    pub fn push(&mut self, key: Cost, item: T) {
        debug_assert!(key >= self.last, "radix heap keys must not decrease");
        let key = key.max(self.last);
        let b = bucket(key, self.last);
        self.buckets[b].push((key, item));
        self.used |= 1 << b;
        self.len += 1;
    }

    /// Removes an entry with the smallest key.
    #[inline]
    pub fn pop(&mut self) -> Option<(Cost, T)> {
        if self.len == 0 {
            return None;
        }
        if self.buckets[0].is_empty() {
            let i = (self.used & !1).trailing_zeros() as usize;
            let min = self.buckets[i].iter().map(|e| e.0).min()?;
            self.last = min;
            let moved = std::mem::take(&mut self.buckets[i]);
            self.used &= !(1 << i);
            for &(k, n) in &moved {
                let b = bucket(k, min);
                self.buckets[b].push((k, n));
                self.used |= 1 << b;
            }
            // Keep the emptied bucket's allocation.
            let mut moved = moved;
            moved.clear();
            self.buckets[i] = moved;
        }
        self.len -= 1;
        let top = self.buckets[0].pop();
        if self.buckets[0].is_empty() {
            self.used &= !1;
        }
        top
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pops_in_key_order_with_last_pushed_first_on_ties() {
        let mut h = RadixHeap::default();
        for (k, n) in [(5, 1), (3, 2), (9, 3), (3, 4), (1000, 5)] {
            h.push(k, n);
        }
        assert_eq!(h.pop(), Some((3, 4)));
        h.push(4, 6);
        let rest: Vec<_> = std::iter::from_fn(|| h.pop()).collect();
        assert_eq!(rest, vec![(3, 2), (4, 6), (5, 1), (9, 3), (1000, 5)]);
        assert!(h.is_empty());
    }
}
