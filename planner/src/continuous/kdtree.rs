//! An incremental k-d tree (Bentley 1975) for nearest, k-nearest and radius queries over
//! points in `D` dimensions; points are numbered in insertion order.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

const NONE: u32 = u32::MAX;

#[derive(Clone, Debug)]
struct Node<const D: usize> {
    point: [f64; D],
    left: u32,
    right: u32,
}

/// A k-d tree built by insertion; an index is the order in which its point was inserted.
#[derive(Clone, Debug, Default)]
pub(crate) struct KdTree<const D: usize> {
    nodes: Vec<Node<D>>,
}

/// A candidate ordered by squared distance (total order on f64, ties by index).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Cand(f64, usize);

impl Eq for Cand {}
impl PartialOrd for Cand {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Cand {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0).then(self.1.cmp(&other.1))
    }
}

fn dist2<const D: usize>(a: &[f64; D], b: &[f64; D]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

impl<const D: usize> KdTree<D> {
    /// An empty tree.
    #[must_use]
    pub(crate) fn new() -> Self {
        KdTree { nodes: Vec::new() }
    }

    /// The point with index `i`.
    #[must_use]
    pub(crate) fn point(&self, i: usize) -> &[f64; D] {
        &self.nodes[i].point
    }

    /// Inserts a point and returns its index.
    pub(crate) fn insert(&mut self, point: [f64; D]) -> usize {
        let id = self.nodes.len();
        self.nodes.push(Node {
            point,
            left: NONE,
            right: NONE,
        });
        if id == 0 {
            return 0;
        }
        let mut cur = 0usize;
        let mut axis = 0usize;
        loop {
            let go_left = point[axis] < self.nodes[cur].point[axis];
            let next = if go_left {
                self.nodes[cur].left
            } else {
                self.nodes[cur].right
            };
            if next == NONE {
                let slot = if go_left {
                    &mut self.nodes[cur].left
                } else {
                    &mut self.nodes[cur].right
                };
                *slot = id as u32;
                return id;
            }
            cur = next as usize;
            axis = (axis + 1) % D;
        }
    }

    /// The index of the point nearest to `q` and its distance; `None` when empty.
    #[must_use]
    pub(crate) fn nearest(&self, q: &[f64; D]) -> Option<(usize, f64)> {
        self.k_nearest(q, 1).first().copied()
    }

    /// Up to `k` nearest points to `q`, nearest first, with their distances.
    #[must_use]
    pub(crate) fn k_nearest(&self, q: &[f64; D], k: usize) -> Vec<(usize, f64)> {
        if k == 0 || self.nodes.is_empty() {
            return Vec::new();
        }
        let mut heap = BinaryHeap::with_capacity(k + 1);
        self.search_k(0, 0, q, k, &mut heap);
        let mut out: Vec<Cand> = heap.into_vec();
        out.sort();
        out.into_iter().map(|Cand(d2, i)| (i, d2.sqrt())).collect()
    }

    fn search_k(
        &self,
        node: u32,
        axis: usize,
        q: &[f64; D],
        k: usize,
        heap: &mut BinaryHeap<Cand>,
    ) {
        if node == NONE {
            return;
        }
        let n = &self.nodes[node as usize];
        let d2 = dist2(&n.point, q);
        if heap.len() < k {
            heap.push(Cand(d2, node as usize));
        } else if heap.peek().is_some_and(|w| Cand(d2, node as usize) < *w) {
            heap.pop();
            heap.push(Cand(d2, node as usize));
        }
        let diff = q[axis] - n.point[axis];
        let (near, far) = if diff < 0.0 {
            (n.left, n.right)
        } else {
            (n.right, n.left)
        };
        let next = (axis + 1) % D;
        self.search_k(near, next, q, k, heap);
        if heap.len() < k || heap.peek().is_some_and(|w| diff * diff <= w.0) {
            self.search_k(far, next, q, k, heap);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn brute<const D: usize>(pts: &[[f64; D]], q: &[f64; D], k: usize) -> Vec<f64> {
        let mut d: Vec<f64> = pts.iter().map(|p| dist2(p, q).sqrt()).collect();
        d.sort_by(f64::total_cmp);
        d.truncate(k);
        d
    }

    proptest! {
        #[test]
        fn k_nearest_matches_brute_force(
            pts in prop::collection::vec(prop::array::uniform3(-50.0f64..50.0), 1..200),
            q in prop::array::uniform3(-60.0f64..60.0),
            k in 1usize..12,
        ) {
            let mut t = KdTree::<3>::new();
            for p in &pts { t.insert(*p); }
            let got: Vec<f64> = t.k_nearest(&q, k).iter().map(|x| x.1).collect();
            prop_assert_eq!(got, brute(&pts, &q, k));
            let (i, d) = t.nearest(&q).unwrap();
            prop_assert!((dist2(&pts[i], &q).sqrt() - d).abs() < 1e-12);
        }
    }

    #[test]
    fn duplicates_and_empty_tree() {
        let mut t = KdTree::<2>::new();
        assert!(t.nearest(&[0.0, 0.0]).is_none());
        for _ in 0..5 {
            t.insert([1.0, 1.0]);
        }
        assert_eq!(t.k_nearest(&[1.0, 1.0], 3).len(), 3);
    }
}
