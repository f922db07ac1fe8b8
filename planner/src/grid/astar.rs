//! A* search (Hart, Nilsson and Raphael, 1968) on the 8-connected grid with the octile
//! heuristic, and a variant whose steps also pay a per-cell clearance cost.

use super::cost::{Cost, DIAGONAL, STRAIGHT, octile};
use super::map::{Cell, Grid};
use super::occupancy::CostMap;
use super::path::path_length;
use super::search::{GridPath, SearchSpace, budget_error, check_endpoints};
use crate::error::PlanError;

/// How a best-first search ended.
pub(crate) enum Outcome {
    /// The goal was expanded.
    Reached,
    /// The open list ran empty.
    Exhausted,
    /// The budget ran out.
    OutOfBudget(u64),
}

/// The best-first search behind A* and Dijkstra: expands from `start` in order of
/// `g + h(x, y)` on a bucket queue, stopping when `goal` (if any) is expanded.
/// `step(to, diagonal)` gives a move's cost. Closed nodes are never reopened and keys must
/// not decrease, so `h` must be consistent with `step`.
pub(crate) fn best_first(
    grid: &Grid,
    space: &mut SearchSpace,
    start: u32,
    goal: Option<u32>,
    budget: Option<u64>,
    h: impl Fn(u32, u32) -> Cost,
    step: impl Fn(u32, bool) -> Cost,
) -> (Outcome, u64) {
    space.begin(grid.padded_len());
    let (sx, sy) = grid.cell(start);
    let h0 = h(sx, sy);
    space.open.clear(h0);
    let generation = space.generation;
    let closed = generation + 1;
    let SearchSpace { nodes, open, .. } = space;
    nodes[start as usize] = super::search::Node {
        g: 0,
        parent: start,
        mark: generation,
    };
    open.push(h0, start);
    let mut expansions = 0u64;
    let limit = budget.unwrap_or(u64::MAX);
    let free = grid.raw();
    let stride = grid.stride();
    while let Some((_, u)) = open.pop() {
        let n = &mut nodes[u as usize];
        if n.mark == closed {
            continue;
        }
        n.mark = closed;
        let g = n.g;
        expansions += 1;
        if Some(u) == goal {
            return (Outcome::Reached, expansions);
        }
        if expansions >= limit {
            return (Outcome::OutOfBudget(limit), expansions);
        }
        let (ux, uy) = grid.cell(u);
        let mut relax = |v: u32, vx: u32, vy: u32, diagonal: bool| {
            let nv = &mut nodes[v as usize];
            let ng = g + step(v, diagonal);
            if nv.mark < generation {
                *nv = super::search::Node {
                    g: ng,
                    parent: u,
                    mark: generation,
                };
            } else if nv.mark == generation && ng < nv.g {
                nv.g = ng;
                nv.parent = u;
            } else {
                return;
            }
            open.push(ng + h(vx, vy), v);
        };
        let at = |i: u32| free[i as usize] != 0;
        let (e, w, s, no) = (at(u + 1), at(u - 1), at(u + stride), at(u - stride));
        if e {
            relax(u + 1, ux + 1, uy, false);
        }
        if w {
            relax(u - 1, ux.wrapping_sub(1), uy, false);
        }
        if s {
            relax(u + stride, ux, uy + 1, false);
        }
        if no {
            relax(u - stride, ux, uy.wrapping_sub(1), false);
        }
        if e && s && at(u + stride + 1) {
            relax(u + stride + 1, ux + 1, uy + 1, true);
        }
        if e && no && at(u - stride + 1) {
            relax(u - stride + 1, ux + 1, uy.wrapping_sub(1), true);
        }
        if w && s && at(u + stride - 1) {
            relax(u + stride - 1, ux.wrapping_sub(1), uy + 1, true);
        }
        if w && no && at(u - stride - 1) {
            relax(u - stride - 1, ux.wrapping_sub(1), uy.wrapping_sub(1), true);
        }
    }
    (Outcome::Exhausted, expansions)
}

/// The octile heuristic towards `goal`, computed from padded indices.
pub(crate) fn octile_to(goal: Cell) -> impl Fn(u32, u32) -> Cost {
    move |x, y| octile(x.abs_diff(goal.0), y.abs_diff(goal.1))
}

/// Turns a finished search into a path or the matching error.
pub(crate) fn finish(
    grid: &Grid,
    space: &SearchSpace,
    goal: u32,
    (outcome, expansions): (Outcome, u64),
) -> Result<GridPath, PlanError> {
    match outcome {
        Outcome::Reached => {
            let cells = space.trace(grid, goal);
            Ok(GridPath {
                length: path_length(&cells),
                cells,
                expansions,
            })
        }
        Outcome::Exhausted => Err(PlanError::NoPath),
        Outcome::OutOfBudget(b) => Err(budget_error(b)),
    }
}

fn uniform(_: u32, diagonal: bool) -> Cost {
    if diagonal { DIAGONAL } else { STRAIGHT }
}

/// An optimal 8-connected path from `start` to `goal` (costs 1 and sqrt 2, no corner
/// cutting), expanding at most `budget` nodes.
///
/// # Errors
/// Bad endpoints, [`PlanError::NoPath`] or [`PlanError::BudgetExhausted`].
pub fn astar(
    grid: &Grid,
    space: &mut SearchSpace,
    start: Cell,
    goal: Cell,
    budget: Option<u64>,
) -> Result<GridPath, PlanError> {
    check_endpoints(grid, start, goal)?;
    let (s, t) = (grid.index(start), grid.index(goal));
    let run = super::octile::uniform_astar(grid, space, s, (goal, t), budget);
    finish(grid, space, t, run)
}

/// A* where entering a cell also pays its clearance cost: a move costs its length times
/// `1 + cost(cell) / 256` (see [`CostMap`]), so paths keep away from obstacles where that
/// is cheap. Cells the cost map marks lethal are not entered. The octile heuristic stays
/// admissible because no move costs less than its length.
///
/// # Errors
/// Bad endpoints (a lethal start or goal is [`PlanError::InCollision`]),
/// [`PlanError::NoPath`] or [`PlanError::BudgetExhausted`].
pub fn astar_with_costs(
    costs: &CostMap,
    space: &mut SearchSpace,
    start: Cell,
    goal: Cell,
    budget: Option<u64>,
) -> Result<GridPath, PlanError> {
    let free = costs.passable();
    check_endpoints(free, start, goal)?;
    let (s, t) = (free.index(start), free.index(goal));
    let step = |v: u32, diagonal: bool| {
        let base = uniform(v, diagonal);
        base + base * Cost::from(costs.cost_at_index(v)) / 256
    };
    let run = best_first(free, space, s, Some(t), budget, octile_to(goal), step);
    finish(free, space, t, run)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::occupancy::DistanceMap;

    #[test]
    fn cost_map_paths_keep_away_from_the_wall() {
        let g = Grid::from_fn(40, 15, |x, y| !(y == 7 && (8..32).contains(&x)));
        let (s, t) = ((0, 6), (39, 6));
        let mut space = SearchSpace::new();
        let plain = astar(&g, &mut space, s, t, None).unwrap();
        let costs = CostMap::new(&g, 0.0, 0.5);
        let kept = astar_with_costs(&costs, &mut space, s, t, None).unwrap();
        let dm = DistanceMap::new(&g);
        // Along the wall (the ends sit next to the map's edge, which counts as blocked).
        let clearance = |p: &GridPath| {
            let beside = p.cells.iter().filter(|c| (10..30).contains(&c.0));
            beside.map(|&c| dm.at(c)).fold(f64::MAX, f64::min)
        };
        assert!(clearance(&plain) <= 1.0);
        assert!(clearance(&kept) >= 3.0, "{:?}", kept.cells);
        assert!(kept.length > plain.length);
        let blocked = CostMap::new(&g, 1.0, 0.5);
        assert_eq!(
            astar_with_costs(&blocked, &mut space, (10, 6), t, None),
            Err(PlanError::InCollision(crate::Endpoint::Start))
        );
    }
}
