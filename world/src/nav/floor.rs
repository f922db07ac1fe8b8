//! A floor for navigation: the static occupancy grid in metres (y up), its walls as parry
//! shapes (`WallShapes`) for the disc contacts of bodies against walls and movable
//! blockers (closed doors), and a precomputed lower bound on the clearance for the local
//! planner.

use super::shapes::{WallShapes, contact_disc_rect, wall_rects};
use crate::math::parry2d::query::Contact;
use readylog_planner::grid::{Cell, DistanceMap, Grid};

/// An axis-aligned rectangle (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// Lower x.
    pub x0: f64,
    /// Lower y.
    pub y0: f64,
    /// Upper x.
    pub x1: f64,
    /// Upper y.
    pub y1: f64,
}

impl Rect {
    /// The distance from a point to the rectangle (0 inside).
    #[must_use]
    pub(crate) fn distance(&self, x: f64, y: f64) -> f64 {
        let dx = (self.x0 - x).max(x - self.x1).max(0.0);
        let dy = (self.y0 - y).max(y - self.y1).max(0.0);
        dx.hypot(dy)
    }

    /// Whether the point lies inside (borders included).
    #[must_use]
    pub(crate) fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.x0 && x <= self.x1 && y >= self.y0 && y <= self.y1
    }

    /// The centre.
    #[must_use]
    pub(crate) fn centre(&self) -> [f64; 2] {
        [(self.x0 + self.x1) / 2.0, (self.y0 + self.y1) / 2.0]
    }
}

/// How many sub-cells a cell side is split into for the clearance field.
const SUB: u32 = 4;

/// The static floor: cell `(x, y)` covers `[x r, (x + 1) r) x [y r, (y + 1) r)`.
#[derive(Clone, Debug)]
pub struct FloorMap {
    /// The occupancy grid, y up, doors open.
    pub grid: Grid,
    /// The side of a cell (m).
    pub res: f64,
    field: DistanceMap,
    walls: WallShapes,
}

impl FloorMap {
    /// A floor from a grid (y up) and its resolution.
    #[must_use]
    pub fn new(grid: Grid, res: f64) -> Self {
        let fine = Grid::from_fn(grid.width() * SUB, grid.height() * SUB, |x, y| {
            grid.is_free((x / SUB, y / SUB))
        });
        let field = DistanceMap::new(&fine);
        let rects = wall_rects(&grid)
            .into_iter()
            .map(|[x0, y0, x1, y1]| {
                let m = |v: u32| f64::from(v) * res;
                Rect {
                    x0: m(x0),
                    y0: m(y0),
                    x1: m(x1),
                    y1: m(y1),
                }
            })
            .collect();
        let (w, h) = (
            f64::from(grid.width()) * res,
            f64::from(grid.height()) * res,
        );
        let walls = WallShapes::new(rects, w, h);
        FloorMap {
            grid,
            res,
            field,
            walls,
        }
    }

    /// Extent in x (m).
    #[must_use]
    pub fn width_m(&self) -> f64 {
        f64::from(self.grid.width()) * self.res
    }

    /// Extent in y (m).
    #[must_use]
    pub fn height_m(&self) -> f64 {
        f64::from(self.grid.height()) * self.res
    }

    /// The centre of a cell (m).
    #[must_use]
    pub(crate) fn centre(&self, (x, y): Cell) -> [f64; 2] {
        [
            (f64::from(x) + 0.5) * self.res,
            (f64::from(y) + 0.5) * self.res,
        ]
    }

    /// The square a cell covers.
    #[must_use]
    pub(crate) fn cell_rect(&self, (x, y): Cell) -> Rect {
        let (x0, y0) = (f64::from(x) * self.res, f64::from(y) * self.res);
        Rect {
            x0,
            y0,
            x1: x0 + self.res,
            y1: y0 + self.res,
        }
    }

    /// A lower bound on the distance from a point to the static walls (within 0.36 cells of
    /// the truth): the sub-cell distance field less the two half-diagonals it may be off by.
    #[must_use]
    pub(crate) fn wall_clearance(&self, x: f64, y: f64) -> f64 {
        let s = self.res / f64::from(SUB);
        let d = self.field.at_point(x / s, y / s);
        ((d - std::f64::consts::SQRT_2) * s).max(0.0)
    }

    /// A lower bound on the distance from a point to the walls and the `blockers`.
    #[must_use]
    pub(crate) fn clearance(&self, x: f64, y: f64, blockers: &[Rect]) -> f64 {
        blockers
            .iter()
            .map(|b| b.distance(x, y))
            .fold(self.wall_clearance(x, y), f64::min)
    }

    /// The deepest contact of a disc of radius `r` at `(x, y)` with the walls, the outside
    /// of the map or a blocker (parry queries; touching is no contact). The clearance field
    /// answers first when it proves the disc clear of every wall.
    #[must_use]
    pub(crate) fn disc_contact(
        &self,
        x: f64,
        y: f64,
        r: f64,
        blockers: &[Rect],
    ) -> Option<Contact> {
        let mut deepest = blockers
            .iter()
            .filter_map(|b| contact_disc_rect([x, y], r, b))
            .min_by(|a, b| a.dist.total_cmp(&b.dist));
        if self.wall_clearance(x, y) <= r
            && let Some(k) = self.walls.contact_disc([x, y], r)
            && deepest.is_none_or(|d| k.dist < d.dist)
        {
            deepest = Some(k);
        }
        deepest
    }

    /// Whether a disc of radius `r` at `(x, y)` overlaps a wall, the outside of the map or a
    /// blocker (`Self::disc_contact`).
    #[must_use]
    pub fn disc_hits(&self, x: f64, y: f64, r: f64, blockers: &[Rect]) -> bool {
        self.disc_contact(x, y, r, blockers).is_some()
    }

    /// The free cells whose centres lie in `rect`.
    #[must_use]
    pub(crate) fn cells_in(&self, rect: &Rect) -> Vec<Cell> {
        let mut out = Vec::new();
        for y in 0..self.grid.height() {
            for x in 0..self.grid.width() {
                let [cx, cy] = self.centre((x, y));
                if rect.contains(cx, cy) {
                    out.push((x, y));
                }
            }
        }
        out
    }

    /// The grid with the cells of `closed` blocked.
    #[must_use]
    pub(crate) fn grid_with(&self, closed: &[&[Cell]]) -> Grid {
        let mut g = self.grid.clone();
        for cells in closed {
            for &c in *cells {
                g.set_free(c, false);
            }
        }
        g
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clearance_is_a_lower_bound_and_discs_hit_walls() {
        // A 2 m box of 0.2 m cells with a one-cell wall around.
        let g = Grid::from_fn(10, 10, |x, y| x > 0 && y > 0 && x < 9 && y < 9);
        let f = FloorMap::new(g, 0.2);
        // The centre is 0.8 m from the inner wall faces.
        let c = f.wall_clearance(1.0, 1.0);
        assert!(c <= 0.8 && c > 0.7, "{c}");
        assert!(!f.disc_hits(1.0, 1.0, 0.79, &[]));
        assert!(f.disc_hits(1.0, 1.0, 0.81, &[]));
        assert!(!f.disc_hits(0.5, 0.5, 0.29, &[]));
        assert!(f.disc_hits(0.5, 0.5, 0.31, &[]));
        let door = Rect {
            x0: 1.2,
            y0: 0.0,
            x1: 1.4,
            y1: 2.0,
        };
        assert!(f.disc_hits(1.0, 1.0, 0.25, &[door]));
        assert!((f.clearance(1.0, 1.0, &[door]) - 0.2).abs() < 1e-12);
    }
}
