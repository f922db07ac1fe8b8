//! Jump point search (Harabor and Grastien, "Online Graph Pruning for Pathfinding on Grid
//! Maps", AAAI 2011) in its no-corner-cutting variant: optimal, 8-connected. The jumps
//! are in the private module `jump`.

use super::bucket::BucketQueue;
use super::cost::{Cost, octile};
use super::jump::{At, EAST, Jumper, NORTH, SOUTH, WEST, horizontal};
use super::map::{Cell, Grid};
use super::path::path_length;
use super::search::{GridPath, SearchSpace, budget_error, check_endpoints};
use crate::error::PlanError;

/// How a jump point was reached: by a straight jump along [`EAST`], [`WEST`], [`SOUTH`]
/// or [`NORTH`], by a diagonal one (`DIAGONAL + 2 * (h == WEST) + (v == NORTH)`), or
/// [`START`].
type Arrival = u8;

/// The first diagonal arrival (east and south).
const DIAGONAL: Arrival = 4;

/// The arrival of the start: every direction is open.
const START: Arrival = 8;

/// The arrival code of a diagonal along `H + V`.
const fn diagonal_code(h: u8, v: u8) -> Arrival {
    DIAGONAL + 2 * (h == WEST) as u8 + (v == NORTH) as u8
}

/// An open-list entry: a jump point, the position in the expansion log of the jump point
/// it was reached from, and how.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Entry {
    node: u32,
    parent: u32,
    arrival: Arrival,
}

/// The state of one search: the jumps, the open list and the closed bitset.
struct Search<'a> {
    jumper: Jumper<'a>,
    open: &'a mut BucketQueue<Entry>,
    shut: &'a mut [u64],
    goal: At,
    /// The log position of the jump point being expanded.
    here: u32,
}

impl Search<'_> {
    #[inline(always)]
    fn is_shut(&self, i: u32) -> bool {
        self.shut[i as usize / 64] & (1 << (i % 64)) != 0
    }

    /// The octile distance to the goal.
    #[inline(always)]
    fn h(&self, a: At) -> Cost {
        octile(a.col.abs_diff(self.goal.col), a.row.abs_diff(self.goal.row))
    }

    /// Opens `found` (a jump point reached from `from` at cost `g`) unless it is closed.
    #[inline(always)]
    fn open(&mut self, from: At, g: Cost, found: Option<At>, arrival: Arrival) {
        let Some(v) = found else { return };
        if self.is_shut(v.index) {
            return;
        }
        let ng = g + octile(from.col.abs_diff(v.col), from.row.abs_diff(v.row));
        debug_assert!(
            ng + self.h(v) >= g + self.h(from),
            "{from:?} {v:?} {arrival} {g} {ng}"
        );
        let entry = Entry {
            node: v.index,
            parent: self.here,
            arrival,
        };
        self.open.push(ng + self.h(v), entry);
    }

    /// Opens the successors (jump points) of `u`, reached at cost `g` as `arrival` says.
    fn successors(&mut self, u: At, g: Cost, arrival: Arrival) {
        match arrival {
            EAST => self.after_straight::<EAST, SOUTH, NORTH>(u, g),
            WEST => self.after_straight::<WEST, SOUTH, NORTH>(u, g),
            SOUTH => self.after_straight::<SOUTH, EAST, WEST>(u, g),
            NORTH => self.after_straight::<NORTH, EAST, WEST>(u, g),
            4 => self.after_diagonal::<EAST, SOUTH>(u, g),
            5 => self.after_diagonal::<EAST, NORTH>(u, g),
            6 => self.after_diagonal::<WEST, SOUTH>(u, g),
            7 => self.after_diagonal::<WEST, NORTH>(u, g),
            _ => {
                self.jump_straight::<EAST>(u, g);
                self.jump_straight::<WEST>(u, g);
                self.jump_straight::<SOUTH>(u, g);
                self.jump_straight::<NORTH>(u, g);
                self.jump_diagonal::<EAST, SOUTH>(u, g);
                self.jump_diagonal::<EAST, NORTH>(u, g);
                self.jump_diagonal::<WEST, SOUTH>(u, g);
                self.jump_diagonal::<WEST, NORTH>(u, g);
            }
        }
    }

    /// After a diagonal jump along `H + V`: on along both components and the diagonal.
    #[inline(always)]
    fn after_diagonal<const H: u8, const V: u8>(&mut self, u: At, g: Cost) {
        self.jump_straight::<H>(u, g);
        self.jump_straight::<V>(u, g);
        self.jump_diagonal::<H, V>(u, g);
    }

    /// After a straight jump along `A` (with sides `P` and `Q`): on along `A`, and for a
    /// forced neighbour on a side (free beside `u`, blocked beside the cell before) along
    /// that side and the diagonal between.
    #[inline(always)]
    fn after_straight<const A: u8, const P: u8, const Q: u8>(&mut self, u: At, g: Cost) {
        // P is the higher side (east or south), Q the lower.
        let (ahead, forced_p, forced_q, found) = self.jumper.probe::<A>(u);
        self.open(u, g, found, A);
        if forced_p {
            let found = self.jumper.scan::<P>(u);
            self.open(u, g, found, P);
            if ahead {
                self.jump_diagonal_between::<A, P>(u, g);
            }
        }
        if forced_q {
            let found = self.jumper.scan::<Q>(u);
            self.open(u, g, found, Q);
            if ahead {
                self.jump_diagonal_between::<A, Q>(u, g);
            }
        }
    }

    #[inline(always)]
    fn jump_straight<const A: u8>(&mut self, u: At, g: Cost) {
        let found = self.jumper.straight::<A>(u);
        self.open(u, g, found, A);
    }

    /// The diagonal jump along `A + P`, one horizontal and one vertical, in either order.
    #[inline(always)]
    fn jump_diagonal_between<const A: u8, const P: u8>(&mut self, u: At, g: Cost) {
        let (h, v) = if horizontal(A) { (A, P) } else { (P, A) };
        match (h, v) {
            (EAST, SOUTH) => self.jump_diagonal::<EAST, SOUTH>(u, g),
            (EAST, NORTH) => self.jump_diagonal::<EAST, NORTH>(u, g),
            (WEST, SOUTH) => self.jump_diagonal::<WEST, SOUTH>(u, g),
            _ => self.jump_diagonal::<WEST, NORTH>(u, g),
        }
    }

    #[inline(always)]
    fn jump_diagonal<const H: u8, const V: u8>(&mut self, u: At, g: Cost) {
        if self.jumper.diagonal_step_free::<H, V>(u.index) {
            let found = self.jumper.diagonal::<H, V>(u);
            self.open(u, g, found, diagonal_code(H, V));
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
    // Closed flags as a bitset that stays in cache, and g is an entry's key minus h. The
    // open list carries each entry's parent as a position in the log of expanded jump
    // points, so the search touches no per-cell array but the bitset; an entry whose node
    // is already closed is stale.
    space.jumped = true;
    space.jump_log.clear();
    let mut shut = std::mem::take(&mut space.shut);
    shut.clear();
    shut.resize(grid.padded_len() / 64 + 1, 0);
    let h0 = octile(start.0.abs_diff(goal.0), start.1.abs_diff(goal.1));
    let mut open = std::mem::take(&mut space.jump_open);
    open.clear(h0);
    let mut search = Search {
        jumper: Jumper::new(grid, t),
        open: &mut open,
        shut: &mut shut,
        goal: at(grid, t),
        here: 0,
    };
    let first = Entry {
        node: s,
        parent: 0,
        arrival: START,
    };
    search.open.push(h0, first);
    let result = run(grid, space, &mut search, budget);
    space.shut = shut;
    space.jump_open = open;
    result
}

/// A padded index with its padded column and row.
fn at(grid: &Grid, index: u32) -> At {
    let (x, y) = grid.cell(index);
    At {
        index,
        col: x + 1,
        row: y + 1,
    }
}

/// The main loop of [`jps`].
fn run(
    grid: &Grid,
    space: &mut SearchSpace,
    search: &mut Search<'_>,
    budget: Option<u64>,
) -> Result<GridPath, PlanError> {
    let log = &mut space.jump_log;
    let mut expansions = 0u64;
    let limit = budget.unwrap_or(u64::MAX);
    let t = search.goal.index;
    while let Some((key, e)) = search.open.pop() {
        let u = e.node;
        let (w, b) = (u as usize / 64, 1u64 << (u % 64));
        if search.shut[w] & b != 0 {
            continue;
        }
        search.shut[w] |= b;
        let ua = at(grid, u);
        let g = key - search.h(ua);
        search.here = log.len() as u32;
        log.push((u, e.parent));
        expansions += 1;
        if u == t {
            let cells = expand_segments(&trace(grid, log));
            return Ok(GridPath {
                length: path_length(&cells),
                cells,
                expansions,
            });
        }
        if expansions >= limit {
            return Err(budget_error(limit));
        }
        search.successors(ua, g, e.arrival);
    }
    Err(PlanError::NoPath)
}

/// The jump points from the start to the last one logged, following parents' positions
/// (the start's parent is itself).
fn trace(grid: &Grid, log: &[(u32, u32)]) -> Vec<Cell> {
    let mut at = log.len() - 1;
    let mut cells = vec![grid.cell(log[at].0)];
    while log[at].1 as usize != at {
        at = log[at].1 as usize;
        cells.push(grid.cell(log[at].0));
    }
    cells.reverse();
    cells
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
    fn expanded_cells_are_the_jump_points_of_the_last_search() {
        // A wall with a gap: the jump points include the start, the goal and the gap's
        // corner, far fewer than A* expands.
        let g = Grid::from_fn(20, 9, |x, y| x != 10 || y == 7);
        let mut space = SearchSpace::new();
        let (s, t) = ((2, 1), (17, 1));
        let j = jps(&g, &mut space, s, t, None).unwrap();
        let cells = space.expanded_cells(&g);
        assert_eq!(cells.len() as u64, j.expansions);
        assert!(cells.contains(&s) && cells.contains(&t), "{cells:?}");
        let a = super::super::astar(&g, &mut space, s, t, None).unwrap();
        assert_eq!(a.length, j.length);
        assert_eq!(space.expanded_cells(&g).len() as u64, a.expansions);
        assert!(a.expansions > j.expansions);
    }
}
