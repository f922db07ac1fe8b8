//! The A* loop for uniform move costs (1 and sqrt 2) with the octile heuristic: the same
//! search as [`best_first`](super::astar::best_first) with those arguments (same keys,
//! same push order, so the same expansions and parents), with each of the eight moves
//! relaxed in line and the heuristic computed only for nodes that are pushed.

use super::astar::Outcome;
use super::bucket::BucketQueue;
use super::cost::{Cost, DIAGONAL, STRAIGHT, octile};
use super::map::{Cell, Grid};
use super::search::{Node, SearchSpace};

/// One expansion's view of the search: the node expanded and where its successors go.
struct Expand<'a> {
    nodes: &'a mut [Node],
    open: &'a mut BucketQueue<u32>,
    generation: u32,
    /// The node being expanded and its g-value.
    u: u32,
    g: Cost,
}

impl Expand<'_> {
    /// Relaxes the move to `v` costing `step`, `v` lying `(dx, dy)` from the goal.
    #[inline(always)]
    fn relax(&mut self, v: u32, step: Cost, dx: i32, dy: i32) {
        let ng = self.g + step;
        let nv = &mut self.nodes[v as usize];
        if nv.mark < self.generation {
            *nv = Node {
                g: ng,
                parent: self.u,
                mark: self.generation,
            };
        } else if nv.mark == self.generation && ng < nv.g {
            nv.g = ng;
            nv.parent = self.u;
        } else {
            return;
        }
        self.open
            .push(ng + octile(dx.unsigned_abs(), dy.unsigned_abs()), v);
    }
}

/// A* from `start` to the cell `goal` (padded index `target`) with costs 1 and sqrt 2,
/// no corner cutting, expanding at most `budget` nodes; leaves g-values and parents in
/// `space` as [`best_first`](super::astar::best_first) does.
pub(crate) fn uniform_astar(
    grid: &Grid,
    space: &mut SearchSpace,
    start: u32,
    (goal, target): (Cell, u32),
    budget: Option<u64>,
) -> (Outcome, u64) {
    space.begin(grid.padded_len());
    let (gx, gy) = (goal.0 as i32, goal.1 as i32);
    let (sx, sy) = grid.cell(start);
    let h0 = octile(sx.abs_diff(goal.0), sy.abs_diff(goal.1));
    space.open.clear(h0);
    let generation = space.generation;
    let closed = generation + 1;
    let SearchSpace { nodes, open, .. } = space;
    nodes[start as usize] = Node {
        g: 0,
        parent: start,
        mark: generation,
    };
    open.push(h0, start);
    let mut x = Expand {
        nodes,
        open,
        generation,
        u: start,
        g: 0,
    };
    let mut expansions = 0u64;
    let limit = budget.unwrap_or(u64::MAX);
    let free = grid.raw();
    let stride = grid.stride();
    while let Some((_, u)) = x.open.pop() {
        let n = &mut x.nodes[u as usize];
        if n.mark == closed {
            continue;
        }
        n.mark = closed;
        x.g = n.g;
        x.u = u;
        expansions += 1;
        if u == target {
            return (Outcome::Reached, expansions);
        }
        if expansions >= limit {
            return (Outcome::OutOfBudget(limit), expansions);
        }
        let (ux, uy) = grid.cell(u);
        let (dx, dy) = (ux as i32 - gx, uy as i32 - gy);
        let at = |i: u32| free[i as usize] != 0;
        let (e, w, s, no) = (at(u + 1), at(u - 1), at(u + stride), at(u - stride));
        if e {
            x.relax(u + 1, STRAIGHT, dx + 1, dy);
        }
        if w {
            x.relax(u - 1, STRAIGHT, dx - 1, dy);
        }
        if s {
            x.relax(u + stride, STRAIGHT, dx, dy + 1);
        }
        if no {
            x.relax(u - stride, STRAIGHT, dx, dy - 1);
        }
        if e && s && at(u + stride + 1) {
            x.relax(u + stride + 1, DIAGONAL, dx + 1, dy + 1);
        }
        if e && no && at(u - stride + 1) {
            x.relax(u - stride + 1, DIAGONAL, dx + 1, dy - 1);
        }
        if w && s && at(u + stride - 1) {
            x.relax(u + stride - 1, DIAGONAL, dx - 1, dy + 1);
        }
        if w && no && at(u - stride - 1) {
            x.relax(u - stride - 1, DIAGONAL, dx - 1, dy - 1);
        }
    }
    (Outcome::Exhausted, expansions)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::astar::{best_first, octile_to};
    use rand::{Rng, SeedableRng};

    fn uniform(_: u32, diagonal: bool) -> Cost {
        if diagonal { DIAGONAL } else { STRAIGHT }
    }

    #[test]
    fn expands_and_links_exactly_as_best_first_does() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let (mut a, mut b) = (SearchSpace::new(), SearchSpace::new());
        for round in 0..40 {
            let density = [0.1, 0.25, 0.4][round % 3];
            let g = Grid::from_fn(37, 29, |_, _| !rng.random_bool(density));
            let free: Vec<Cell> = (0..37 * 29)
                .map(|i| (i % 37, i / 37))
                .filter(|&c| g.is_free(c))
                .collect();
            let s = free[rng.random_range(0..free.len())];
            let t = free[rng.random_range(0..free.len())];
            let (si, ti) = (g.index(s), g.index(t));
            let budget = (round % 4 == 0).then_some(50);
            let (oa, ea) = uniform_astar(&g, &mut a, si, (t, ti), budget);
            let (ob, eb) = best_first(&g, &mut b, si, Some(ti), budget, octile_to(t), uniform);
            assert_eq!(ea, eb, "round {round}");
            assert_eq!(
                std::mem::discriminant(&oa),
                std::mem::discriminant(&ob),
                "round {round}"
            );
            for i in 0..g.padded_len() as u32 {
                assert_eq!(a.is_expanded(i), b.is_expanded(i), "round {round} node {i}");
                assert_eq!(a.g(i), b.g(i), "round {round} node {i}");
            }
            if matches!(oa, Outcome::Reached) {
                assert_eq!(a.trace(&g, ti), b.trace(&g, ti), "round {round}");
            }
        }
    }
}
