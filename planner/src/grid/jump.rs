//! The jumps of jump point search (Harabor and Grastien, AAAI 2011) without corner
//! cutting: straight jumps 63 cells at a time over the grid's row and column bitsets, and
//! diagonal jumps that test each step's two straight jumps the same way.
//!
//! A straight move along `d` has a forced neighbour on side `s` when the cell at `s` is
//! free but the cell at `s - d` (beside the previous cell) is blocked. A diagonal move has
//! no forced neighbours; a diagonal jump stops wherever a straight jump along either
//! component finds a jump point. Directions are const parameters ([`EAST`], [`WEST`],
//! [`SOUTH`], [`NORTH`]), so every jump is compiled for its direction.

use super::bits::{LineBits, Stop};
use super::map::Grid;

/// Towards higher x.
pub(crate) const EAST: u8 = 0;
/// Towards lower x.
pub(crate) const WEST: u8 = 1;
/// Towards higher y.
pub(crate) const SOUTH: u8 = 2;
/// Towards lower y.
pub(crate) const NORTH: u8 = 3;

/// True for [`EAST`] and [`WEST`].
#[inline(always)]
pub(crate) const fn horizontal(axis: u8) -> bool {
    axis == EAST || axis == WEST
}

/// True for the directions towards higher coordinates ([`EAST`], [`SOUTH`]).
#[inline(always)]
const fn ascending(axis: u8) -> bool {
    axis == EAST || axis == SOUTH
}

/// A cell by padded index and padded column and row (`(x + 1, y + 1)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct At {
    pub(crate) index: u32,
    pub(crate) col: u32,
    pub(crate) row: u32,
}

impl At {
    /// The cell `n` steps along `axis`.
    #[inline(always)]
    fn step<const A: u8>(self, stride: u32, n: u32) -> At {
        match A {
            EAST => At {
                index: self.index + n,
                col: self.col + n,
                row: self.row,
            },
            WEST => At {
                index: self.index - n,
                col: self.col - n,
                row: self.row,
            },
            SOUTH => At {
                index: self.index + n * stride,
                col: self.col,
                row: self.row + n,
            },
            _ => At {
                index: self.index - n * stride,
                col: self.col,
                row: self.row - n,
            },
        }
    }
}

/// The jumps towards one goal on one grid.
pub(crate) struct Jumper<'a> {
    free: &'a [u8],
    rows: &'a LineBits,
    cols: &'a LineBits,
    stride: u32,
    goal: At,
}

impl<'a> Jumper<'a> {
    /// Jumps on `grid` towards `goal` (padded index).
    pub(crate) fn new(grid: &'a Grid, goal: u32) -> Self {
        let (rows, cols) = grid.line_bits();
        let (x, y) = grid.cell(goal);
        Jumper {
            free: grid.raw(),
            rows,
            cols,
            stride: grid.stride(),
            goal: At {
                index: goal,
                col: x + 1,
                row: y + 1,
            },
        }
    }

    /// True when the padded index is free.
    #[inline(always)]
    pub(crate) fn ok(&self, i: u32) -> bool {
        self.free[i as usize] != 0
    }

    /// The padded-index offset of a step along `axis`.
    #[inline(always)]
    pub(crate) fn offset<const A: u8>(&self) -> i64 {
        match A {
            EAST => 1,
            WEST => -1,
            SOUTH => i64::from(self.stride),
            _ => -i64::from(self.stride),
        }
    }

    /// The cell one step along `A` from `i`.
    #[inline(always)]
    pub(crate) fn next<const A: u8>(&self, i: u32) -> u32 {
        (i64::from(i) + self.offset::<A>()) as u32
    }

    /// Jumps straight along `A` from `from`: the first cell that is the goal or has a
    /// forced neighbour, `None` at a dead end.
    #[inline(always)]
    pub(crate) fn straight<const A: u8>(&self, from: At) -> Option<At> {
        if self.ok(self.next::<A>(from.index)) {
            self.scan::<A>(from)
        } else {
            None
        }
    }

    /// [`Self::straight`] once the first step is known to be free.
    #[inline(always)]
    pub(crate) fn scan<const A: u8>(&self, from: At) -> Option<At> {
        let (bits, line, pos) = if horizontal(A) {
            (self.rows, from.row, from.col)
        } else {
            (self.cols, from.col, from.row)
        };
        let stop = if ascending(A) {
            bits.scan_up(line as usize, pos)
        } else {
            bits.scan_down(line as usize, pos)
        };
        self.stopped_at::<A>(from, stop)
    }

    /// What a straight arrival along `A` at `from` sees: whether the next cell is free,
    /// forced neighbours at `from` on the higher and the lower side (east or south, west
    /// or north), and the jump on along `A`.
    #[inline(always)]
    pub(crate) fn probe<const A: u8>(&self, from: At) -> (bool, bool, bool, Option<At>) {
        let (bits, line, pos) = if horizontal(A) {
            (self.rows, from.row, from.col)
        } else {
            (self.cols, from.col, from.row)
        };
        let probe = if ascending(A) {
            bits.probe_up(line as usize, pos)
        } else {
            bits.probe_down(line as usize, pos)
        };
        let on = if probe.ahead {
            self.stopped_at::<A>(from, probe.stop)
        } else {
            None
        };
        (probe.ahead, probe.forced_hi, probe.forced_lo, on)
    }

    /// The jump point of a scan along `A` from `from` that stopped at `stop`: the goal if
    /// the scan passed it, `None` at a dead end.
    #[inline(always)]
    fn stopped_at<const A: u8>(&self, from: At, stop: Stop) -> Option<At> {
        let (line, pos, goal_line, goal_pos) = if horizontal(A) {
            (from.row, from.col, self.goal.row, self.goal.col)
        } else {
            (from.col, from.row, self.goal.col, self.goal.row)
        };
        let goal_ahead = goal_line == line
            && if ascending(A) {
                goal_pos > pos && goal_pos <= stop.pos
            } else {
                goal_pos < pos && goal_pos >= stop.pos
            };
        if goal_ahead {
            Some(self.goal)
        } else if stop.blocked {
            None
        } else {
            Some(from.step::<A>(self.stride, stop.pos.abs_diff(pos)))
        }
    }

    /// True when the diagonal step along `H + V` from `i` is a move (no corner cut).
    #[inline(always)]
    pub(crate) fn diagonal_step_free<const H: u8, const V: u8>(&self, i: u32) -> bool {
        let h = self.next::<H>(i);
        self.ok(h) && self.ok(self.next::<V>(i)) && self.ok(self.next::<V>(h))
    }

    /// Jumps diagonally along `H + V` (a horizontal and a vertical direction) from `from`.
    #[inline(never)]
    pub(crate) fn diagonal<const H: u8, const V: u8>(&self, from: At) -> Option<At> {
        let mut x = from;
        loop {
            if !self.diagonal_step_free::<H, V>(x.index) {
                return None;
            }
            let n = self.next::<V>(self.next::<H>(x.index));
            x = x.step::<H>(self.stride, 1).step::<V>(self.stride, 1);
            if n == self.goal.index
                || self.straight::<H>(x).is_some()
                || self.straight::<V>(x).is_some()
            {
                return Some(x);
            }
        }
    }

    /// The cell-by-cell form of [`Self::straight`], the reference the bit-parallel one is
    /// tested against.
    #[cfg(test)]
    fn straight_by_cells<const A: u8>(&self, from: u32) -> Option<u32> {
        let d = self.offset::<A>();
        let p = if horizontal(A) {
            i64::from(self.stride)
        } else {
            1
        };
        let ok = |i: i64| self.ok(i as u32);
        let mut x = i64::from(from);
        loop {
            let n = x + d;
            if !ok(n) {
                return None;
            }
            if n as u32 == self.goal.index || (ok(n + p) && !ok(x + p)) || (ok(n - p) && !ok(x - p))
            {
                return Some(n as u32);
            }
            x = n;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check<const A: u8>(g: &Grid, j: &Jumper<'_>, at: At) {
        let bits = j.straight::<A>(at);
        assert_eq!(
            bits.map(|a| a.index),
            j.straight_by_cells::<A>(at.index),
            "{at:?} {A}"
        );
        if let Some(a) = bits {
            let (cx, cy) = g.cell(a.index);
            assert_eq!((a.col, a.row), (cx + 1, cy + 1));
        }
        // The probe against cell-by-cell tests; the higher side is east or south.
        let (ahead, hi, lo, on) = j.probe::<A>(at);
        let d = j.offset::<A>();
        let s = if horizontal(A) {
            i64::from(g.stride())
        } else {
            1
        };
        let ok = |i: i64| j.ok(i as u32);
        let i = i64::from(at.index);
        assert_eq!(ahead, ok(i + d), "{at:?} {A}");
        assert_eq!(hi, ok(i + s) && !ok(i - d + s), "{at:?} {A}");
        assert_eq!(lo, ok(i - s) && !ok(i - d - s), "{at:?} {A}");
        if ahead {
            assert_eq!(on, bits, "{at:?} {A}");
        }
    }

    #[test]
    fn bit_parallel_jumps_match_cell_by_cell_jumps() {
        // 150 x 140 so scans cross several 63-cell steps both ways.
        let g = Grid::from_fn(150, 140, |x, y| {
            (x * 31 + y * 17) % 13 != 0 || y == 20 || x == 70
        });
        for goal in [(149, 20), (70, 20), (3, 5), (70, 139)] {
            let j = Jumper::new(&g, g.index(goal));
            for y in 0..140 {
                for x in 0..150 {
                    if !g.is_free((x, y)) {
                        continue;
                    }
                    let at = At {
                        index: g.index((x, y)),
                        col: x + 1,
                        row: y + 1,
                    };
                    check::<EAST>(&g, &j, at);
                    check::<WEST>(&g, &j, at);
                    check::<SOUTH>(&g, &j, at);
                    check::<NORTH>(&g, &j, at);
                }
            }
        }
    }
}
