//! Paths on a grid: their length, line of sight, and an independent legality check.
//!
//! The checks here use only [`Grid::is_free`] (bounds-checked), not the planners' move
//! code, so a benchmark that re-walks a path with them checks the planners independently.

use super::map::{Cell, Grid};
use std::fmt;

/// The Euclidean length of a polyline through the cells' centres.
#[must_use]
pub fn path_length(path: &[Cell]) -> f64 {
    path.windows(2)
        .map(|w| {
            let dx = f64::from(w[0].0) - f64::from(w[1].0);
            let dy = f64::from(w[0].1) - f64::from(w[1].1);
            // Exact for cell coordinates (integers below 2^26), and faster than hypot.
            (dx * dx + dy * dy).sqrt()
        })
        .sum()
}

/// Why a path is not legal.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PathFault {
    /// The path has no cells.
    Empty,
    /// The first cell is not the start.
    WrongStart(Cell),
    /// The last cell is not the goal.
    WrongGoal(Cell),
    /// A cell of the path is blocked or outside the map.
    Blocked(Cell),
    /// Two consecutive cells are not 8-neighbours.
    NotAdjacent(Cell, Cell),
    /// A diagonal step passes a blocked orthogonal neighbour.
    CornerCut(Cell, Cell),
    /// A segment crosses or touches a blocked cell.
    NoLineOfSight(Cell, Cell),
}

impl fmt::Display for PathFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PathFault::Empty => f.write_str("the path is empty"),
            PathFault::WrongStart(c) => write!(f, "the path starts at {c:?}, not the start"),
            PathFault::WrongGoal(c) => write!(f, "the path ends at {c:?}, not the goal"),
            PathFault::Blocked(c) => write!(f, "the path enters blocked cell {c:?}"),
            PathFault::NotAdjacent(a, b) => write!(f, "step {a:?} -> {b:?} is not a move"),
            PathFault::CornerCut(a, b) => write!(f, "step {a:?} -> {b:?} cuts a corner"),
            PathFault::NoLineOfSight(a, b) => {
                write!(
                    f,
                    "segment {a:?} -> {b:?} crosses or touches a blocked cell"
                )
            }
        }
    }
}

fn check_ends(grid: &Grid, path: &[Cell], start: Cell, goal: Cell) -> Result<(), PathFault> {
    let (Some(&first), Some(&last)) = (path.first(), path.last()) else {
        return Err(PathFault::Empty);
    };
    if first != start {
        return Err(PathFault::WrongStart(first));
    }
    if last != goal {
        return Err(PathFault::WrongGoal(last));
    }
    match path.iter().find(|&&c| !grid.is_free(c)) {
        Some(&c) => Err(PathFault::Blocked(c)),
        None => Ok(()),
    }
}

/// Checks a path of 8-connected moves from `start` to `goal`: every cell free, every step
/// to an 8-neighbour, no diagonal step past a blocked orthogonal neighbour.
///
/// # Errors
/// The first [`PathFault`] found.
pub fn check_grid_path(
    grid: &Grid,
    path: &[Cell],
    start: Cell,
    goal: Cell,
) -> Result<(), PathFault> {
    check_ends(grid, path, start, goal)?;
    for w in path.windows(2) {
        let (a, b) = (w[0], w[1]);
        let dx = i64::from(b.0) - i64::from(a.0);
        let dy = i64::from(b.1) - i64::from(a.1);
        if dx.abs() > 1 || dy.abs() > 1 || (dx == 0 && dy == 0) {
            return Err(PathFault::NotAdjacent(a, b));
        }
        if dx != 0 && dy != 0 && !(grid.is_free((b.0, a.1)) && grid.is_free((a.0, b.1))) {
            return Err(PathFault::CornerCut(a, b));
        }
    }
    Ok(())
}

/// Checks an any-angle path from `start` to `goal`: no segment between consecutive cells
/// touches a blocked cell. The test is [`segment_is_clear`], written independently of the
/// [`line_of_sight`] the planners use, so a fault in one is caught by the other.
///
/// # Errors
/// The first [`PathFault`] found.
pub fn check_any_angle_path(
    grid: &Grid,
    path: &[Cell],
    start: Cell,
    goal: Cell,
) -> Result<(), PathFault> {
    check_ends(grid, path, start, goal)?;
    match path
        .windows(2)
        .find(|w| !segment_is_clear(grid, w[0], w[1]))
    {
        Some(w) => Err(PathFault::NoLineOfSight(w[0], w[1])),
        None => Ok(()),
    }
}

/// The same rule as [`line_of_sight`] by brute force: every cell of the segment's bounding
/// box whose closed square the segment meets (separating-axis test, exact integers) must
/// be free. Slow (the box's area) but simple; the benchmark's checker.
#[must_use]
pub fn segment_is_clear(grid: &Grid, a: Cell, b: Cell) -> bool {
    // Doubled coordinates: centres at odd numbers, cell (c, r) spans [2c, 2c + 2] x [2r, 2r + 2].
    let p = (2 * i64::from(a.0) + 1, 2 * i64::from(a.1) + 1);
    let q = (2 * i64::from(b.0) + 1, 2 * i64::from(b.1) + 1);
    let d = (q.0 - p.0, q.1 - p.1);
    let side = |x: i64, y: i64| d.0 * (y - p.1) - d.1 * (x - p.0);
    let (x0, x1) = (a.0.min(b.0), a.0.max(b.0));
    let (y0, y1) = (a.1.min(b.1), a.1.max(b.1));
    for r in y0..=y1 {
        for c in x0..=x1 {
            let (cx, cy) = (2 * i64::from(c), 2 * i64::from(r));
            let corners = [
                side(cx, cy),
                side(cx + 2, cy),
                side(cx, cy + 2),
                side(cx + 2, cy + 2),
            ];
            let apart = corners.iter().all(|&s| s > 0) || corners.iter().all(|&s| s < 0);
            if !apart && !grid.is_free((c, r)) {
                return false;
            }
        }
    }
    true
}

/// True when the straight segment between the centres of `a` and `b` touches no blocked
/// cell, counting a touch at a corner: the segment may not cross a blocked cell nor squeeze
/// between two diagonally adjacent ones. For neighbouring cells this is exactly the legal
/// move rule without corner cutting. Exact integer arithmetic.
#[must_use]
pub fn line_of_sight(grid: &Grid, a: Cell, b: Cell) -> bool {
    if !grid.is_free(a) || !grid.is_free(b) {
        return false;
    }
    // Both ends are map cells, so every cell the segment touches is one too (it stays in
    // their bounding box) and the padded array can be read without further checks.
    let (raw, stride) = (grid.raw(), i64::from(grid.stride()));
    let free = |c: i64, r: i64| raw[((r + 1) * stride + c + 1) as usize] != 0;
    let (a, b) = if a.0 <= b.0 { (a, b) } else { (b, a) };
    let (x0, y0, x1, y1) = (
        i64::from(a.0),
        i64::from(a.1),
        i64::from(b.0),
        i64::from(b.1),
    );
    if x0 == x1 {
        return (y0.min(y1)..=y0.max(y1)).all(|y| free(x0, y));
    }
    // Doubled coordinates: cell centres at odd numbers, cell c spans [2c, 2c + 2].
    let (px0, py0, px1, py1) = (2 * x0 + 1, 2 * y0 + 1, 2 * x1 + 1, 2 * y1 + 1);
    let (ddx, ddy) = (px1 - px0, py1 - py0);
    let d = 2 * ddx;
    for c in x0..=x1 {
        let xa = (2 * c).max(px0);
        let xb = (2 * c + 2).min(px1);
        // y * ddx at xa and xb (exact numerators over ddx, both positive).
        let ya = py0 * ddx + (xa - px0) * ddy;
        let yb = py0 * ddx + (xb - px0) * ddy;
        let (lo, hi) = (ya.min(yb), ya.max(yb));
        // Rows r with 2r <= hi / ddx and 2r + 2 >= lo / ddx.
        let (r_lo, r_hi) = ((lo + d - 1) / d - 1, hi / d);
        if !(r_lo..=r_hi).all(|r| free(c, r)) {
            return false;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(rows: &[&str]) -> Grid {
        Grid::from_fn(rows[0].len() as u32, rows.len() as u32, |x, y| {
            rows[y as usize].as_bytes()[x as usize] == b'.'
        })
    }

    #[test]
    fn diagonal_sight_needs_both_orthogonal_cells() {
        let g = grid(&[".@", ".."]);
        assert!(!line_of_sight(&g, (0, 1), (1, 0)));
        assert!(!line_of_sight(&g, (0, 0), (1, 1)));
        assert!(line_of_sight(&g, (0, 0), (0, 1)));
    }

    #[test]
    fn long_segment_touching_a_corner_is_blocked() {
        // The segment (0,0)->(2,2) passes through the shared corner of (1,0)/(0,1) etc.
        let g = grid(&["...", "..@", "..."]);
        assert!(!line_of_sight(&g, (0, 0), (2, 2)));
        assert!(line_of_sight(&g, (0, 0), (1, 2)));
        // (0,0) -> (4,1): passes rows 0 and 1 only between; a block at (2,0) is crossed
        let g = grid(&["..@..", "....."]);
        assert!(!line_of_sight(&g, (0, 0), (4, 1)));
        let g = grid(&[".....", "..@.."]);
        assert!(!line_of_sight(&g, (0, 0), (4, 1)));
        let g = grid(&[".....", ".....", "..@.."]);
        assert!(line_of_sight(&g, (0, 0), (4, 1)));
    }

    #[test]
    fn sight_is_symmetric_and_matches_moves() {
        let g = grid(&["..@.", "....", ".@..", "...."]);
        for a in 0..16u32 {
            for b in 0..16u32 {
                let (ca, cb) = ((a % 4, a / 4), (b % 4, b / 4));
                assert_eq!(line_of_sight(&g, ca, cb), line_of_sight(&g, cb, ca));
                let adjacent = ca.0.abs_diff(cb.0) <= 1 && ca.1.abs_diff(cb.1) <= 1 && a != b;
                if adjacent && g.is_free(ca) && g.is_free(cb) {
                    let ok = check_grid_path(&g, &[ca, cb], ca, cb).is_ok();
                    assert_eq!(ok, line_of_sight(&g, ca, cb), "{ca:?} {cb:?}");
                }
            }
        }
    }

    #[test]
    fn brute_force_and_fast_sight_agree_everywhere_on_a_busy_grid() {
        let g = Grid::from_fn(13, 11, |x, y| (x * 5 + y * 3) % 7 != 0);
        for a in 0..143u32 {
            for b in 0..143u32 {
                let (ca, cb) = ((a % 13, a / 13), (b % 13, b / 13));
                if g.is_free(ca) && g.is_free(cb) {
                    let (fast, slow) = (line_of_sight(&g, ca, cb), segment_is_clear(&g, ca, cb));
                    assert_eq!(fast, slow, "{ca:?} -> {cb:?}");
                }
            }
        }
    }

    #[test]
    fn check_grid_path_finds_each_fault() {
        let g = grid(&[".@.", "...", "..."]);
        assert_eq!(
            check_grid_path(&g, &[], (0, 0), (0, 0)),
            Err(PathFault::Empty)
        );
        assert_eq!(
            check_grid_path(&g, &[(0, 0), (1, 0)], (0, 0), (1, 0)),
            Err(PathFault::Blocked((1, 0)))
        );
        assert_eq!(
            check_grid_path(&g, &[(0, 0), (0, 2)], (0, 0), (0, 2)),
            Err(PathFault::NotAdjacent((0, 0), (0, 2)))
        );
        assert_eq!(
            check_grid_path(&g, &[(0, 1), (1, 0)], (0, 1), (1, 0)),
            Err(PathFault::Blocked((1, 0)))
        );
        assert_eq!(
            check_grid_path(&g, &[(0, 0), (1, 1)], (0, 0), (1, 1)),
            Err(PathFault::CornerCut((0, 0), (1, 1)))
        );
        assert!(check_grid_path(&g, &[(0, 0), (0, 1), (1, 2)], (0, 0), (1, 2)).is_ok());
        assert!((path_length(&[(0, 0), (0, 1), (1, 2)]) - (1.0 + 2f64.sqrt())).abs() < 1e-12);
    }
}
