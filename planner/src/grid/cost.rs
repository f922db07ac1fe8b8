//! The cost-ordering policy of every grid planner: fixed-point path costs in `u64`.
//!
//! Policy: a path cost is a [`Cost`], an unsigned integer counting 2^-20 cells
//! ([`SCALE`] units per cell). A straight move costs [`STRAIGHT`], a diagonal move
//! [`DIAGONAL`] (sqrt 2 rounded to the nearest unit), and any-angle segments the rounded
//! Euclidean length ([`cost_of_len`]). Open lists order by these integers, so ordering is
//! total, exact and platform independent; ties on `f` go to the larger `g` (the node
//! nearer the goal). Lengths reported to users are recomputed in `f64` from the path's
//! geometry ([`crate::grid::path_length`]), never taken from the fixed-point sum; the
//! rounding error of a diagonal is below 3.4e-7 of its length, far inside the 1e-4
//! tolerance of the Moving AI optimum.

use std::cmp::Ordering;

/// A fixed-point path cost: [`SCALE`] units per cell.
pub type Cost = u64;

/// Units per cell (2^20).
pub const SCALE: Cost = 1 << 20;

/// The cost of a straight (orthogonal) move: one cell.
pub(crate) const STRAIGHT: Cost = SCALE;

/// The cost of a diagonal move: sqrt(2) cells, rounded to the nearest unit.
pub(crate) const DIAGONAL: Cost = 1_482_910;

/// The cost of an unreached node; larger than any real path cost.
pub(crate) const INFINITE: Cost = Cost::MAX / 4;

/// Converts a length in cells to a [`Cost`], rounding to the nearest unit.
#[must_use]
pub fn cost_of_len(len: f64) -> Cost {
    (len * SCALE as f64).round() as Cost
}

/// Converts a [`Cost`] back to cells.
#[must_use]
pub fn len_of_cost(cost: Cost) -> f64 {
    cost as f64 / SCALE as f64
}

/// The octile distance (8-connected, no obstacles) between cells `dx` and `dy` apart.
#[inline]
#[must_use]
pub(crate) fn octile(dx: u32, dy: u32) -> Cost {
    let (lo, hi) = if dx < dy { (dx, dy) } else { (dy, dx) };
    Cost::from(lo) * DIAGONAL + Cost::from(hi - lo) * STRAIGHT
}

/// An open-list entry: smallest `f` first, then largest `g`, then smallest node index.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Open {
    /// `g + h`.
    pub(crate) f: Cost,
    /// The cost from the search's source.
    pub(crate) g: Cost,
    /// The node (a padded cell index).
    pub(crate) node: u32,
}

impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        // BinaryHeap is a max-heap: the "greatest" entry is the one to expand first.
        other
            .f
            .cmp(&self.f)
            .then(self.g.cmp(&other.g))
            .then(other.node.cmp(&self.node))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BinaryHeap;

    #[test]
    fn diagonal_is_sqrt2_to_within_half_a_unit() {
        let exact = std::f64::consts::SQRT_2 * SCALE as f64;
        assert!((DIAGONAL as f64 - exact).abs() <= 0.5);
    }

    #[test]
    fn octile_of_3_1_is_2_plus_sqrt2() {
        assert_eq!(octile(3, 1), 2 * STRAIGHT + DIAGONAL);
        assert_eq!(octile(1, 3), octile(3, 1));
    }

    #[test]
    fn heap_pops_smallest_f_then_largest_g() {
        let mut h = BinaryHeap::new();
        h.push(Open {
            f: 10,
            g: 1,
            node: 1,
        });
        h.push(Open {
            f: 5,
            g: 2,
            node: 2,
        });
        h.push(Open {
            f: 5,
            g: 4,
            node: 3,
        });
        h.push(Open {
            f: 7,
            g: 0,
            node: 4,
        });
        let order: Vec<u32> = std::iter::from_fn(|| h.pop().map(|o| o.node)).collect();
        assert_eq!(order, vec![3, 2, 4, 1]);
    }
}
