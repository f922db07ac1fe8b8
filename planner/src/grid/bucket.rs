//! A bucket queue for [`Cost`] keys (Dial, "Algorithm 360: Shortest-path forest with
//! topological ordering", CACM 1969), one bucket per cell of cost, kept exact inside a
//! bucket: a monotone priority queue for searches whose keys are octile f-values.
//!
//! Keys popped never decrease (A* and jump point search with a consistent heuristic): a
//! key pushed must be at least the queue's floor, the last key popped or the floor it was
//! cleared to.
//! Buckets form a ring over the keys `[floor, floor + ring)` cells, which grows when a key
//! lands past its end. The bucket being popped is kept sorted, so it pops its smallest key
//! first and, among equal keys, the entry pushed last (the deeper node); on a map without diagonal moves every key in a bucket is equal and push and pop
//! are a `Vec` push and pop.

use super::cost::{Cost, SCALE};

/// Buckets of a new queue.
const FIRST_RING: usize = 256;

/// A monotone min-queue of `(key, item)` pairs.
#[derive(Debug)]
pub(crate) struct BucketQueue<T> {
    buckets: Vec<Vec<(Cost, T)>>,
    /// The bucket (key / [`SCALE`]) being popped; it is sorted, largest key first.
    current: u64,
    /// The floor: no key below it may be pushed.
    last: Cost,
    len: usize,
}

impl<T> Default for BucketQueue<T> {
    fn default() -> Self {
        BucketQueue {
            buckets: (0..FIRST_RING).map(|_| Vec::new()).collect(),
            current: 0,
            last: 0,
            len: 0,
        }
    }
}

impl<T: Copy> BucketQueue<T> {
    /// Empties the queue and resets its floor to `floor` (a search's first key).
    pub(crate) fn clear(&mut self, floor: Cost) {
        for b in &mut self.buckets {
            b.clear();
        }
        self.current = floor / SCALE;
        self.last = floor;
        self.len = 0;
    }

    /// Number of entries (the tests compare it with a reference queue).
    #[cfg(test)]
    #[must_use]
    pub(crate) fn len(&self) -> usize {
        self.len
    }

    /// True when empty.
    #[cfg(test)]
    #[must_use]
    pub(crate) fn is_empty(&self) -> bool {
        self.len == 0
    }

    #[inline(always)]
    fn slot(&self, bucket: u64) -> usize {
        bucket as usize & (self.buckets.len() - 1)
    }

    /// Adds an entry; `key` must be at least the floor (debug-checked; in release a smaller
    /// key is treated as equal to it).
    #[inline(always)]
    pub(crate) fn push(&mut self, key: Cost, item: T) {
        debug_assert!(key >= self.last, "bucket queue keys must not decrease");
        let key = key.max(self.last);
        let bucket = key / SCALE;
        if bucket - self.current >= self.buckets.len() as u64 {
            self.grow(bucket);
        }
        self.len += 1;
        let slot = self.slot(bucket);
        let b = &mut self.buckets[slot];
        if bucket != self.current || b.last().is_none_or(|e| e.0 >= key) {
            b.push((key, item));
        } else {
            insert_sorted(b, (key, item));
        }
    }

    /// Widens the ring so that `bucket` fits.
    #[cold]
    fn grow(&mut self, bucket: u64) {
        let need = ((bucket - self.current + 1) * 2).next_power_of_two() as usize;
        let old = std::mem::take(&mut self.buckets);
        let n = old.len();
        self.buckets = (0..need).map(|_| Vec::new()).collect();
        // The current bucket first, in its order, then the others.
        let first = self.current as usize & (n - 1);
        for k in 0..n {
            for &(key, item) in &old[(first + k) & (n - 1)] {
                let slot = self.slot(key / SCALE);
                self.buckets[slot].push((key, item));
            }
        }
    }

    /// Removes an entry with the smallest key.
    #[inline]
    pub(crate) fn pop(&mut self) -> Option<(Cost, T)> {
        if self.len == 0 {
            return None;
        }
        loop {
            let slot = self.slot(self.current);
            if let Some(top) = self.buckets[slot].pop() {
                self.len -= 1;
                self.last = top.0;
                return Some(top);
            }
            self.current += 1;
            let next = self.slot(self.current);
            sort_bucket(&mut self.buckets[next]);
        }
    }
}

/// Inserts into a bucket sorted largest key first, after every key at least as large.
#[inline(never)]
fn insert_sorted<T>(b: &mut Vec<(Cost, T)>, entry: (Cost, T)) {
    let i = b.partition_point(|e| e.0 >= entry.0);
    b.insert(i, entry);
}

/// Sorts a bucket largest key first, keeping the push order of equal keys (so the last
/// pushed pops first).
fn sort_bucket<T>(b: &mut [(Cost, T)]) {
    let Some(&(k0, _)) = b.first() else { return };
    if b.iter().all(|e| e.0 == k0) {
        return;
    }
    b.sort_by_key(|e| std::cmp::Reverse(e.0));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pops_in_key_order_with_last_pushed_first_on_ties() {
        let mut q = BucketQueue::default();
        q.clear(3 * SCALE);
        let k = |cells: u64, frac: u64| cells * SCALE + frac;
        for (key, n) in [(k(3, 2), 6), (k(5, 0), 1), (k(3, 7), 2), (k(9, 0), 3)] {
            q.push(key, n);
        }
        q.push(k(3, 7), 4);
        q.push(k(1000, 1), 5);
        assert_eq!(q.pop(), Some((k(3, 2), 6)));
        assert_eq!(q.pop(), Some((k(3, 7), 4)));
        q.push(k(3, 9), 7);
        q.push(k(3, 7), 8);
        let rest: Vec<_> = std::iter::from_fn(|| q.pop().map(|e| e.1)).collect();
        assert_eq!(rest, vec![8, 2, 7, 1, 3, 5]);
        assert!(q.is_empty());
    }

    #[test]
    fn an_emptied_queue_keeps_its_floor_at_the_last_pop() {
        // A search whose open list runs empty between a pop and its successors' pushes:
        // the first successor pushed must not raise the floor above the second.
        let mut q = BucketQueue::default();
        q.clear(10 * SCALE);
        q.push(10 * SCALE, 1);
        assert_eq!(q.pop(), Some((10 * SCALE, 1)));
        q.push(14 * SCALE, 2);
        q.push(11 * SCALE, 3);
        assert_eq!(q.pop(), Some((11 * SCALE, 3)));
        assert_eq!(q.pop(), Some((14 * SCALE, 2)));
        assert_eq!(q.pop(), None);
    }

    #[test]
    fn matches_a_sorted_list_on_random_monotone_pushes() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let mut q = BucketQueue::default();
        let mut reference: Vec<(Cost, u32)> = Vec::new();
        let mut floor = 700 * SCALE + 5;
        q.clear(floor);
        for n in 0..20_000u32 {
            if rng.random_bool(0.55) || reference.is_empty() {
                let span = if rng.random_bool(0.1) { 3000 } else { 3 };
                let key = floor + rng.random_range(0..span * SCALE / 4) * 4;
                q.push(key, n);
                reference.push((key, n));
            } else {
                // The smallest key, the last pushed among equals.
                let min = reference.iter().map(|e| e.0).min().unwrap();
                let i = reference.iter().rposition(|e| e.0 == min).unwrap();
                let want = reference.remove(i);
                assert_eq!(q.pop(), Some(want));
                floor = want.0;
            }
        }
        assert_eq!(q.len(), reference.len());
    }
}
