//! The fast marching method (Sethian, "A Fast Marching Level Set Method for Monotonically
//! Advancing Fronts", PNAS 1996): the Eikonal distance from the goal, first-order upwind on
//! the 4-neighbour stencil, and a path by steepest descent of that distance.
//!
//! The front spreads through 4-neighbours only, so it never passes between two diagonally
//! touching blocked cells. The path descends along the legal 8-connected move with the
//! largest drop of distance per unit length, then is shortened by string pulling
//! ([`super::smooth::string_pull`]), so every segment is in line of sight.
//!
//! Documented bound (checked by the property tests): on any grid, the path's length `L`
//! satisfies `E <= L <= 1.1 * A`, where `E` is the straight-line distance between the
//! endpoints and `A` the optimal 8-connected length; since the Euclidean (any-angle)
//! optimum lies in `[A / 1.0824, A]`, `L` is at most 1.1 times the optimum's upper bound.

use super::cost::{Cost, cost_of_len};
use super::map::{Cell, Grid};
use super::path::path_length;
use super::search::{GridPath, SearchSpace, budget_error, check_endpoints};
use super::smooth::string_pull;
use crate::error::PlanError;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// The solution of the 4-neighbour Eikonal update from neighbour values `a` and `b`.
fn eikonal(a: f64, b: f64) -> f64 {
    let (lo, hi) = if a < b { (a, b) } else { (b, a) };
    if hi - lo >= 1.0 {
        lo + 1.0
    } else {
        (lo + hi + (2.0 - (hi - lo) * (hi - lo)).sqrt()) / 2.0
    }
}

/// The arrival times of a front started at `source`, marched until `stop` is accepted (or
/// everywhere): `t[i]` for padded index `i`, `f64::INFINITY` where not accepted.
fn march(
    grid: &Grid,
    space: &mut SearchSpace,
    source: u32,
    stop: u32,
    budget: u64,
) -> Result<(Vec<f64>, u64), PlanError> {
    space.begin(grid.padded_len());
    let closed = space.generation + 1;
    let n = grid.padded_len();
    let s = grid.stride();
    let mut t = vec![f64::INFINITY; n];
    let mut accepted = vec![false; n];
    let mut heap: BinaryHeap<Reverse<(Cost, u32)>> = BinaryHeap::new();
    t[source as usize] = 0.0;
    heap.push(Reverse((0, source)));
    let mut expansions = 0u64;
    let known = |t: &[f64], acc: &[bool], i: u32| {
        if acc[i as usize] {
            t[i as usize]
        } else {
            f64::INFINITY
        }
    };
    while let Some(Reverse((_, u))) = heap.pop() {
        if accepted[u as usize] {
            continue;
        }
        accepted[u as usize] = true;
        space.nodes[u as usize].mark = closed;
        expansions += 1;
        if u == stop {
            break;
        }
        if expansions >= budget {
            return Err(budget_error(budget));
        }
        for v in [u + 1, u - 1, u + s, u - s] {
            if !grid.free_at(v) || accepted[v as usize] {
                continue;
            }
            let a = known(&t, &accepted, v - 1).min(known(&t, &accepted, v + 1));
            let b = known(&t, &accepted, v - s).min(known(&t, &accepted, v + s));
            let tv = eikonal(a, b);
            if tv < t[v as usize] {
                t[v as usize] = tv;
                heap.push(Reverse((cost_of_len(tv), v)));
            }
        }
    }
    for (ti, &acc) in t.iter_mut().zip(&accepted) {
        if !acc {
            *ti = f64::INFINITY;
        }
    }
    Ok((t, expansions))
}

/// A path from `start` to `goal` by fast marching from the goal and steepest descent from
/// the start. `expansions` counts accepted cells (which `space` records); `budget` limits
/// them.
///
/// # Errors
/// Bad endpoints, [`PlanError::NoPath`] or [`PlanError::BudgetExhausted`].
pub fn fmm(
    grid: &Grid,
    space: &mut SearchSpace,
    start: Cell,
    goal: Cell,
    budget: Option<u64>,
) -> Result<GridPath, PlanError> {
    check_endpoints(grid, start, goal)?;
    let (s, g) = (grid.index(start), grid.index(goal));
    let (t, expansions) = march(grid, space, g, s, budget.unwrap_or(u64::MAX))?;
    if !t[s as usize].is_finite() {
        return Err(PlanError::NoPath);
    }
    let mut cells = vec![start];
    let mut at = s;
    while at != g {
        let mut best: Option<(f64, u32)> = None;
        grid.for_each_move(at, |v, diagonal| {
            let drop = (t[at as usize] - t[v as usize])
                / if diagonal {
                    std::f64::consts::SQRT_2
                } else {
                    1.0
                };
            if drop > 0.0 && best.is_none_or(|(d, _)| drop > d) {
                best = Some((drop, v));
            }
        });
        let Some((_, next)) = best else {
            return Err(PlanError::NoPath);
        };
        at = next;
        cells.push(grid.cell(at));
    }
    let cells = string_pull(grid, &cells);
    Ok(GridPath {
        length: path_length(&cells),
        cells,
        expansions,
    })
}

/// The Eikonal distance (first-order fast marching) from `source` to every cell, row-major
/// (`y * width + x`), `None` where unreachable.
///
/// # Errors
/// [`PlanError::OutsideBounds`] or [`PlanError::InCollision`] for a bad source.
pub fn eikonal_field(grid: &Grid, source: Cell) -> Result<Vec<Option<f64>>, PlanError> {
    check_endpoints(grid, source, source)?;
    let (t, _) = march(
        grid,
        &mut SearchSpace::new(),
        grid.index(source),
        u32::MAX,
        u64::MAX,
    )?;
    let mut out = Vec::with_capacity((grid.width() * grid.height()) as usize);
    for y in 0..grid.height() {
        for x in 0..grid.width() {
            let v = t[grid.index((x, y)) as usize];
            out.push(v.is_finite().then_some(v));
        }
    }
    Ok(out)
}
