//! The side-by-side baseline: the `pathfinding` crate's A* (evenfurther/pathfinding) under
//! exactly our move rules and fixed-point costs, for benchmarks.

use super::cost::{Cost, DIAGONAL, STRAIGHT, octile};
use super::map::{Cell, Grid};
use super::path::path_length;
use super::search::{GridPath, check_endpoints};
use crate::error::PlanError;

/// The legal 8-connected moves out of `(x, y)` with their costs, through the bounds-checked
/// [`Grid::is_free`] only (no padded-index tricks).
fn moves(grid: &Grid, (x, y): Cell) -> Vec<(Cell, Cost)> {
    let (x, y) = (i64::from(x), i64::from(y));
    let free = |dx: i64, dy: i64| grid.is_free_i(x + dx, y + dy);
    let mut out = Vec::with_capacity(8);
    for (dx, dy) in super::map::DIRS {
        let (dx, dy) = (i64::from(dx), i64::from(dy));
        if !free(dx, dy) {
            continue;
        }
        let diagonal = dx != 0 && dy != 0;
        if diagonal && !(free(dx, 0) && free(0, dy)) {
            continue;
        }
        let cell = ((x + dx) as u32, (y + dy) as u32);
        out.push((cell, if diagonal { DIAGONAL } else { STRAIGHT }));
    }
    out
}

/// An optimal path by `pathfinding::directed::astar::astar`; `expansions` counts the
/// successor calls (one per expanded node).
///
/// # Errors
/// Bad endpoints or [`PlanError::NoPath`].
pub fn pathfinding_astar(grid: &Grid, start: Cell, goal: Cell) -> Result<GridPath, PlanError> {
    check_endpoints(grid, start, goal)?;
    let mut expansions = 0u64;
    let found = pathfinding::directed::astar::astar(
        &start,
        |&c| {
            expansions += 1;
            moves(grid, c)
        },
        |&(x, y)| octile(x.abs_diff(goal.0), y.abs_diff(goal.1)),
        |&c| c == goal,
    );
    let (cells, _) = found.ok_or(PlanError::NoPath)?;
    Ok(GridPath {
        length: path_length(&cells),
        cells,
        expansions,
    })
}
