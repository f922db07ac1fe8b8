//! D* Lite (Koenig and Likhachev, "D* Lite", AAAI 2002): incremental replanning on the
//! 8-connected grid when cells change or the start moves.
//!
//! The search runs backwards from the goal, so `g` is a cell's distance to the goal; after
//! cells change only the vertices whose distances the change affects are expanded again.

use super::cost::{Cost, DIAGONAL, INFINITE, STRAIGHT, octile};
use super::map::{Cell, Grid};
use super::path::path_length;
use super::search::{GridPath, budget_error, check_endpoints};
use crate::error::{Endpoint, PlanError};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

type Key = (Cost, Cost);

/// An incremental planner holding its own copy of the grid.
#[derive(Clone, Debug)]
pub struct DStarLite {
    grid: Grid,
    start: u32,
    goal: u32,
    last: u32,
    km: Cost,
    g: Vec<Cost>,
    rhs: Vec<Cost>,
    key: Vec<Key>,
    queued: Vec<bool>,
    open: BinaryHeap<Reverse<(Key, u32)>>,
    offsets: [i64; 8],
}

impl DStarLite {
    /// A planner from `start` to `goal` on a copy of `grid`; nothing is searched yet.
    ///
    /// # Errors
    /// [`PlanError::OutsideBounds`] or [`PlanError::InCollision`] for a bad endpoint.
    pub fn new(grid: &Grid, start: Cell, goal: Cell) -> Result<Self, PlanError> {
        check_endpoints(grid, start, goal)?;
        let n = grid.padded_len();
        let (s, t) = (grid.index(start), grid.index(goal));
        let mut d = DStarLite {
            offsets: grid.offsets(),
            grid: grid.clone(),
            start: s,
            goal: t,
            last: s,
            km: 0,
            g: vec![INFINITE; n],
            rhs: vec![INFINITE; n],
            key: vec![(0, 0); n],
            queued: vec![false; n],
            open: BinaryHeap::new(),
        };
        d.rhs[t as usize] = 0;
        d.enqueue(t);
        Ok(d)
    }

    /// The cells whose distance to the goal the planner has computed (for pictures).
    #[must_use]
    pub(crate) fn expanded_cells(&self) -> Vec<Cell> {
        (0..self.g.len() as u32)
            .filter(|&i| self.g[i as usize] < INFINITE && self.grid.free_at(i))
            .map(|i| self.grid.cell(i))
            .collect()
    }

    /// The planner's current grid.
    #[must_use]
    pub fn grid(&self) -> &Grid {
        &self.grid
    }

    fn h(&self, a: u32, b: u32) -> Cost {
        let (ca, cb) = (self.grid.cell(a), self.grid.cell(b));
        octile(ca.0.abs_diff(cb.0), ca.1.abs_diff(cb.1))
    }

    fn calc_key(&self, s: u32) -> Key {
        let m = self.g[s as usize].min(self.rhs[s as usize]);
        if m >= INFINITE {
            return (INFINITE, INFINITE);
        }
        (m + self.h(self.start, s) + self.km, m)
    }

    fn enqueue(&mut self, s: u32) {
        let k = self.calc_key(s);
        self.key[s as usize] = k;
        self.queued[s as usize] = true;
        self.open.push(Reverse((k, s)));
    }

    /// The cost of moving between neighbours `a` and `b` (direction `dir`), or INFINITE.
    fn cost(&self, a: u32, dir: usize) -> (u32, Cost) {
        let b = (i64::from(a) + self.offsets[dir]) as u32;
        let f = |i: i64| self.grid.free_at(i as u32);
        if !f(i64::from(a)) || !f(i64::from(b)) {
            return (b, INFINITE);
        }
        if dir < 4 {
            return (b, STRAIGHT);
        }
        let (dx, dy) = super::map::DIRS[dir];
        let s = i64::from(self.grid.stride());
        let ok = f(i64::from(a) + i64::from(dx)) && f(i64::from(a) + i64::from(dy) * s);
        (b, if ok { DIAGONAL } else { INFINITE })
    }

    fn is_map_cell(&self, i: u32) -> bool {
        let s = self.grid.stride();
        let (x, y) = (i % s, i / s);
        x >= 1 && y >= 1 && x <= self.grid.width() && y <= self.grid.height()
    }

    fn update_vertex(&mut self, u: u32) {
        if u != self.goal {
            let mut best = INFINITE;
            for dir in 0..8 {
                let (v, c) = self.cost(u, dir);
                if c < INFINITE {
                    best = best.min(c + self.g[v as usize]);
                }
            }
            self.rhs[u as usize] = best.min(INFINITE);
        }
        if self.g[u as usize] != self.rhs[u as usize] {
            self.enqueue(u);
        } else {
            self.queued[u as usize] = false;
        }
    }

    fn compute(&mut self, budget: u64) -> Result<u64, PlanError> {
        let mut expansions = 0u64;
        while let Some(&Reverse((k_old, u))) = self.open.peek() {
            let start = self.start as usize;
            if k_old >= self.calc_key(self.start) && self.rhs[start] == self.g[start] {
                break;
            }
            self.open.pop();
            if !self.queued[u as usize] || self.key[u as usize] != k_old {
                continue;
            }
            let k_new = self.calc_key(u);
            if k_old < k_new {
                self.enqueue(u);
                continue;
            }
            self.queued[u as usize] = false;
            expansions += 1;
            if expansions > budget {
                return Err(budget_error(budget));
            }
            let ui = u as usize;
            if self.g[ui] > self.rhs[ui] {
                self.g[ui] = self.rhs[ui];
            } else {
                self.g[ui] = INFINITE;
                self.update_vertex(u);
            }
            for dir in 0..8 {
                let v = (i64::from(u) + self.offsets[dir]) as u32;
                if self.is_map_cell(v) {
                    self.update_vertex(v);
                }
            }
        }
        Ok(expansions)
    }

    /// Plans (or replans after changes) and returns the path from the current start;
    /// `expansions` counts only the vertices this call expanded. `budget` limits them.
    ///
    /// # Errors
    /// [`PlanError::NoPath`] or [`PlanError::BudgetExhausted`].
    pub fn plan(&mut self, budget: Option<u64>) -> Result<GridPath, PlanError> {
        let expansions = self.compute(budget.unwrap_or(u64::MAX))?;
        if self.g[self.start as usize] >= INFINITE {
            return Err(PlanError::NoPath);
        }
        let mut cells = vec![self.grid.cell(self.start)];
        let mut at = self.start;
        while at != self.goal {
            let mut best = (INFINITE, at);
            for dir in 0..8 {
                let (v, c) = self.cost(at, dir);
                if c < INFINITE && c + self.g[v as usize] < best.0 {
                    best = (c + self.g[v as usize], v);
                }
            }
            if best.1 == at || cells.len() > self.grid.padded_len() {
                return Err(PlanError::NoPath);
            }
            at = best.1;
            cells.push(self.grid.cell(at));
        }
        Ok(GridPath {
            length: path_length(&cells),
            cells,
            expansions,
        })
    }

    /// Moves the start (the robot advanced) to `cell`.
    ///
    /// # Errors
    /// [`PlanError::OutsideBounds`] or [`PlanError::InCollision`] for a bad cell.
    pub fn move_start(&mut self, cell: Cell) -> Result<(), PlanError> {
        if cell.0 >= self.grid.width() || cell.1 >= self.grid.height() {
            return Err(PlanError::OutsideBounds(Endpoint::Start));
        }
        if !self.grid.is_free(cell) {
            return Err(PlanError::InCollision(Endpoint::Start));
        }
        self.start = self.grid.index(cell);
        self.km += self.h(self.last, self.start);
        self.last = self.start;
        Ok(())
    }

    /// Marks `cell` free or blocked and updates the affected vertices: the cell and its
    /// eight neighbours (which covers every diagonal move that corner rule involves).
    /// Cells outside the map are ignored; returns whether anything changed.
    pub fn set_free(&mut self, cell: Cell, free: bool) -> bool {
        if cell.0 >= self.grid.width()
            || cell.1 >= self.grid.height()
            || self.grid.is_free(cell) == free
        {
            return false;
        }
        self.grid.set_free(cell, free);
        let c = self.grid.index(cell);
        self.update_vertex(c);
        for dir in 0..8 {
            let v = (i64::from(c) + self.offsets[dir]) as u32;
            if self.is_map_cell(v) {
                self.update_vertex(v);
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::{SearchSpace, astar};

    #[test]
    fn moving_along_and_blocking_ahead_replans_like_astar() {
        let g = Grid::from_fn(30, 20, |x, y| !(x == 15 && y < 15));
        let (s, t) = ((2, 2), (28, 2));
        let mut d = DStarLite::new(&g, s, t).unwrap();
        let first = d.plan(None).unwrap();
        let mut space = SearchSpace::new();
        let scratch = astar(&g, &mut space, s, t, None).unwrap();
        assert!((first.length - scratch.length).abs() < 1e-9);
        // The robot advances five cells, then sees the gap below the wall close.
        let here = first.cells[5];
        d.move_start(here).unwrap();
        for y in 15..20 {
            d.set_free((15, y), y != 17);
        }
        let again = d.plan(None).unwrap();
        assert_eq!(again.cells[0], here);
        let scratch = astar(d.grid(), &mut space, here, t, None).unwrap();
        assert!((again.length - scratch.length).abs() < 1e-9);
        // Closing the last gap leaves no path; reopening one brings it back.
        for y in 15..20 {
            d.set_free((15, y), false);
        }
        assert_eq!(d.plan(None), Err(PlanError::NoPath));
        d.set_free((15, 19), true);
        let reopened = d.plan(None).unwrap();
        let scratch = astar(d.grid(), &mut space, here, t, None).unwrap();
        assert!((reopened.length - scratch.length).abs() < 1e-9);
        assert_eq!(
            d.move_start((15, 0)),
            Err(PlanError::InCollision(Endpoint::Start))
        );
    }
}
