//! Jump point search (Harabor and Grastien, "Online Graph Pruning for Pathfinding on Grid
//! Maps", AAAI 2011) in its no-corner-cutting variant: optimal, 8-connected.
//!
//! Without corner cutting a diagonal move has no forced neighbours; a straight move along
//! `d` has a forced neighbour on side `s` when the cell at `s` is free but the cell at
//! `s - d` (beside the previous cell) is blocked. Diagonal jumps stop wherever a straight
//! jump along either component finds a jump point.

use super::bits::LineBits;
use super::cost::{Cost, octile};
use super::map::{Cell, Grid};
use super::path::path_length;
use super::radix::RadixHeap;
use super::search::{GridPath, Node, SearchSpace, budget_error, check_endpoints};
use crate::error::PlanError;

/// Cells a straight jump looks at one by one before it scans 64 at a time.
const SHORT_SCAN: usize = 3;

struct Jumper<'a> {
    grid: &'a Grid,
    free: &'a [u8],
    rows: &'a LineBits,
    cols: &'a LineBits,
    goal: u32,
    /// The goal's padded column and row.
    goal_at: (u32, u32),
}

impl Jumper<'_> {
    #[inline(always)]
    fn ok(&self, i: i64) -> bool {
        self.free[i as usize] != 0
    }

    /// Jumps straight along `d` (±1 or ±stride) from `from`: the first cell that is the
    /// goal or has a forced neighbour, `None` at a dead end. The first few cells are looked
    /// at one by one (corridors are often short), the rest 64 at a time.
    #[inline]
    fn straight(&self, from: u32, d: i64) -> Option<u32> {
        let p = if d == 1 || d == -1 {
            i64::from(self.grid.stride())
        } else {
            1
        };
        let mut x = i64::from(from);
        // The side cells of the previous step, carried over rather than loaded again.
        let (mut left, mut right) = (self.ok(x + p), self.ok(x - p));
        for _ in 0..SHORT_SCAN {
            let n = x + d;
            if !self.ok(n) {
                return None;
            }
            let (l, r) = (self.ok(n + p), self.ok(n - p));
            if n as u32 == self.goal || (l && !left) || (r && !right) {
                return Some(n as u32);
            }
            (left, right, x) = (l, r, n);
        }
        self.straight_by_bits(x as u32, d)
    }

    /// [`Self::straight`] 64 cells at a time.
    #[inline]
    fn straight_by_bits(&self, from: u32, d: i64) -> Option<u32> {
        let (x, y) = self.grid.cell(from);
        let (col, row) = (x + 1, y + 1);
        let stride = self.grid.stride();
        let horizontal = d == 1 || d == -1;
        let (bits, line, pos, goal_line, goal_pos) = if horizontal {
            (self.rows, row, col, self.goal_at.1, self.goal_at.0)
        } else {
            (self.cols, col, row, self.goal_at.0, self.goal_at.1)
        };
        let up = d > 0;
        let stop = if up {
            bits.scan_up(line as usize, pos)
        } else {
            bits.scan_down(line as usize, pos)
        };
        let goal_ahead = goal_line == line
            && if up {
                goal_pos > pos && goal_pos <= stop.pos
            } else {
                goal_pos < pos && goal_pos >= stop.pos
            };
        if goal_ahead {
            return Some(self.goal);
        }
        if stop.blocked {
            return None;
        }
        Some(if horizontal {
            row * stride + stop.pos
        } else {
            stop.pos * stride + col
        })
    }

    /// The cell-by-cell form of [`Self::straight`] (`p` the perpendicular offset), the
    /// reference the bit-parallel one is tested against.
    #[cfg(test)]
    fn straight_by_cells(&self, from: u32, d: i64, p: i64) -> Option<u32> {
        let mut x = i64::from(from);
        loop {
            let n = x + d;
            if !self.ok(n) {
                return None;
            }
            if n as u32 == self.goal
                || (self.ok(n + p) && !self.ok(x + p))
                || (self.ok(n - p) && !self.ok(x - p))
            {
                return Some(n as u32);
            }
            x = n;
        }
    }

    /// Jumps diagonally along `dx + dy` (offsets of the two straight components).
    #[inline]
    fn diagonal(&self, from: u32, dx: i64, dy: i64) -> Option<u32> {
        let mut x = i64::from(from);
        loop {
            if !(self.ok(x + dx) && self.ok(x + dy) && self.ok(x + dx + dy)) {
                return None;
            }
            let n = x + dx + dy;
            if n as u32 == self.goal
                || self.straight(n as u32, dx).is_some()
                || self.straight(n as u32, dy).is_some()
            {
                return Some(n as u32);
            }
            x = n;
        }
    }
}

/// The unit step (-1, 0 or 1) from `a` towards `b`.
fn sign(a: u32, b: u32) -> i64 {
    i64::from(b > a) - i64::from(b < a)
}

/// The successors (jump points) of `node` (at cell `nc`) reached from `parent`, pushed
/// into `out`.
fn successors(
    grid: &Grid,
    j: &Jumper<'_>,
    (node, nc): (u32, Cell),
    parent: u32,
    out: &mut Vec<u32>,
) {
    let s = i64::from(grid.stride());
    let mut push = |found: Option<u32>| {
        if let Some(v) = found {
            out.push(v);
        }
    };
    if parent == node {
        for (dx, dy) in [(1, 0), (-1, 0), (0, s), (0, -s)] {
            push(j.straight(node, dx + dy));
        }
        for (dx, dy) in [(1, s), (1, -s), (-1, s), (-1, -s)] {
            push(j.diagonal(node, dx, dy));
        }
        return;
    }
    let pc = grid.cell(parent);
    let (dx, dy) = (sign(pc.0, nc.0), sign(pc.1, nc.1) * s);
    let n = i64::from(node);
    if dx != 0 && dy != 0 {
        push(j.straight(node, dx));
        push(j.straight(node, dy));
        push(j.diagonal(node, dx, dy));
        return;
    }
    let d = dx + dy;
    let p = if dx == 0 { 1 } else { s };
    push(j.straight(node, d));
    for side in [p, -p] {
        if j.ok(n + side) && !j.ok(n - d + side) {
            push(j.straight(node, side));
            push(j.diagonal(node, d, side));
        }
    }
}

/// An optimal 8-connected path (costs 1 and sqrt 2, no corner cutting) by jump point
/// search. `expansions` counts expanded jump points; `budget` limits them.
///
/// # Errors
/// Bad endpoints, [`PlanError::NoPath`] or [`PlanError::BudgetExhausted`].
pub fn jps(
    grid: &Grid,
    space: &mut SearchSpace,
    start: Cell,
    goal: Cell,
    budget: Option<u64>,
) -> Result<GridPath, PlanError> {
    check_endpoints(grid, start, goal)?;
    let (s, t) = (grid.index(start), grid.index(goal));
    let (rows, cols) = grid.line_bits();
    let jumper = Jumper {
        grid,
        free: grid.raw(),
        rows,
        cols,
        goal: t,
        goal_at: (goal.0 + 1, goal.1 + 1),
    };
    space.begin(grid.padded_len());
    let h = |(x, y): Cell| octile(x.abs_diff(goal.0), y.abs_diff(goal.1));
    // Closed flags as a bitset that stays in cache. The open list carries each entry's
    // parent, and g is its key minus h, so a jump point far away is touched in the node
    // array only once, when it is expanded; an entry whose node is already closed is stale.
    let mut shut = std::mem::take(&mut space.shut);
    shut.clear();
    shut.resize(grid.padded_len() / 64 + 1, 0);
    let mut open = std::mem::take(&mut space.jump_open);
    open.clear();
    open.push(h(start), (s, s));
    let result = search(grid, space, &jumper, t, budget, &h, &mut open, &mut shut);
    space.shut = shut;
    space.jump_open = open;
    result
}

/// The main loop of [`jps`].
#[expect(
    clippy::too_many_arguments,
    reason = "the loop's state, split out only so the caller can keep the buffers"
)]
fn search(
    grid: &Grid,
    space: &mut SearchSpace,
    jumper: &Jumper<'_>,
    t: u32,
    budget: Option<u64>,
    h: &impl Fn(Cell) -> Cost,
    open: &mut RadixHeap<(u32, u32)>,
    shut: &mut [u64],
) -> Result<GridPath, PlanError> {
    let closed = space.generation + 1;
    let bit = |i: u32| (i as usize / 64, 1u64 << (i % 64));
    let mut expansions = 0u64;
    let limit = budget.unwrap_or(u64::MAX);
    let mut found = Vec::with_capacity(8);
    while let Some((key, (u, parent))) = open.pop() {
        let (w, b) = bit(u);
        if shut[w] & b != 0 {
            continue;
        }
        shut[w] |= b;
        let uc = grid.cell(u);
        let g = key - h(uc);
        space.nodes[u as usize] = Node {
            g,
            parent,
            mark: closed,
        };
        expansions += 1;
        if u == t {
            let cells = expand_segments(&space.trace(grid, t));
            return Ok(GridPath {
                length: path_length(&cells),
                cells,
                expansions,
            });
        }
        if expansions >= limit {
            return Err(budget_error(limit));
        }
        found.clear();
        successors(grid, jumper, (u, uc), parent, &mut found);
        for &v in &found {
            let (w, b) = bit(v);
            if shut[w] & b != 0 {
                continue;
            }
            let vc = grid.cell(v);
            let ng = g + octile(uc.0.abs_diff(vc.0), uc.1.abs_diff(vc.1));
            open.push(ng + h(vc), (v, u));
        }
    }
    Err(PlanError::NoPath)
}

/// Fills in the cells between jump points (each pair lies on a straight or diagonal line).
fn expand_segments(points: &[Cell]) -> Vec<Cell> {
    let mut cells = vec![points[0]];
    for w in points.windows(2) {
        let (mut x, mut y) = (i64::from(w[0].0), i64::from(w[0].1));
        let (bx, by) = (i64::from(w[1].0), i64::from(w[1].1));
        let (sx, sy) = ((bx - x).signum(), (by - y).signum());
        while (x, y) != (bx, by) {
            x += sx;
            y += sy;
            cells.push((x as u32, y as u32));
        }
    }
    cells
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bit_parallel_jumps_match_cell_by_cell_jumps() {
        // A 150-wide grid so scans cross several 64-bit words.
        let g = Grid::from_fn(150, 40, |x, y| (x * 31 + y * 17) % 13 != 0 || y == 20);
        let (rows, cols) = g.line_bits();
        let s = i64::from(g.stride());
        for goal in [(149, 20), (70, 20), (3, 5)] {
            let j = Jumper {
                grid: &g,
                free: g.raw(),
                rows,
                cols,
                goal: g.index(goal),
                goal_at: (goal.0 + 1, goal.1 + 1),
            };
            for y in 0..40 {
                for x in 0..150 {
                    if !g.is_free((x, y)) {
                        continue;
                    }
                    let i = g.index((x, y));
                    for (d, p) in [(1, s), (-1, s), (s, 1), (-s, 1)] {
                        assert_eq!(
                            j.straight(i, d),
                            j.straight_by_cells(i, d, p),
                            "{x},{y} {d}"
                        );
                    }
                }
            }
        }
    }
}
