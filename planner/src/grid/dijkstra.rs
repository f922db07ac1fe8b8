//! Dijkstra's algorithm (Dijkstra, 1959) on the 8-connected grid: one path, or the full
//! distance field from a source.

use super::astar::{Outcome, best_first, finish};
use super::cost::{Cost, DIAGONAL, INFINITE, STRAIGHT, len_of_cost};
use super::map::{Cell, Grid};
use super::search::{GridPath, SearchSpace, check_endpoints};
use crate::error::{Endpoint, PlanError};

fn uniform(_: u32, diagonal: bool) -> Cost {
    if diagonal { DIAGONAL } else { STRAIGHT }
}

/// An optimal 8-connected path from `start` to `goal`, searched without a heuristic.
///
/// # Errors
/// Bad endpoints, [`PlanError::NoPath`] or [`PlanError::BudgetExhausted`].
pub fn dijkstra(
    grid: &Grid,
    space: &mut SearchSpace,
    start: Cell,
    goal: Cell,
    budget: Option<u64>,
) -> Result<GridPath, PlanError> {
    check_endpoints(grid, start, goal)?;
    let (s, t) = (grid.index(start), grid.index(goal));
    let run = best_first(grid, space, s, Some(t), budget, |_, _| 0, uniform);
    finish(grid, space, t, run)
}

/// The 8-connected distance from one source to every cell of a grid.
#[derive(Clone, Debug, PartialEq)]
pub struct DistanceField {
    width: u32,
    costs: Vec<Cost>,
}

impl DistanceField {
    /// The distance in cells from the source to `cell`, `None` when unreachable or outside.
    #[must_use]
    pub fn get(&self, (x, y): Cell) -> Option<f64> {
        if x >= self.width {
            return None;
        }
        match self.costs.get((y * self.width + x) as usize) {
            Some(&c) if c < INFINITE => Some(len_of_cost(c)),
            _ => None,
        }
    }

    /// Number of cells the source reaches (itself included).
    #[must_use]
    pub fn reached(&self) -> usize {
        self.costs.iter().filter(|&&c| c < INFINITE).count()
    }
}

/// The distance from `source` to every cell (Dijkstra run to exhaustion).
///
/// # Errors
/// [`PlanError::OutsideBounds`] or [`PlanError::InCollision`] for a bad source.
pub fn distance_field(grid: &Grid, source: Cell) -> Result<DistanceField, PlanError> {
    if source.0 >= grid.width() || source.1 >= grid.height() {
        return Err(PlanError::OutsideBounds(Endpoint::Start));
    }
    if !grid.is_free(source) {
        return Err(PlanError::InCollision(Endpoint::Start));
    }
    let mut space = SearchSpace::new();
    let (outcome, _) = best_first(
        grid,
        &mut space,
        grid.index(source),
        None,
        None,
        |_, _| 0,
        uniform,
    );
    debug_assert!(matches!(outcome, Outcome::Exhausted));
    let mut costs = Vec::with_capacity((grid.width() * grid.height()) as usize);
    for y in 0..grid.height() {
        for x in 0..grid.width() {
            costs.push(space.g(grid.index((x, y))));
        }
    }
    Ok(DistanceField {
        width: grid.width(),
        costs,
    })
}
