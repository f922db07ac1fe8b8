//! Occupancy grids from geometry: rasterised polygons and circles, inflation by a Euclidean
//! distance transform (Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled
//! Functions", 2012), and a clearance cost map in the manner of Nav2's inflation layer.

use super::map::{Cell, Grid};

/// A disc obstacle in world units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circle {
    /// The centre `(x, y)`.
    pub center: (f64, f64),
    /// The radius (> 0).
    pub radius: f64,
}

/// How world coordinates map to cells: cell `(x, y)` covers
/// `[origin + x * resolution, origin + (x + 1) * resolution)` on each axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Raster {
    /// Number of columns.
    pub(crate) width: u32,
    /// Number of rows.
    pub(crate) height: u32,
    /// The side of a cell in world units (> 0).
    pub(crate) resolution: f64,
    /// The world coordinates of the corner of cell (0, 0).
    pub(crate) origin: (f64, f64),
}

impl Raster {
    /// The world coordinates of a cell's centre.
    #[must_use]
    pub(crate) fn center(&self, (x, y): Cell) -> (f64, f64) {
        (
            self.origin.0 + (f64::from(x) + 0.5) * self.resolution,
            self.origin.1 + (f64::from(y) + 0.5) * self.resolution,
        )
    }

    /// The cell containing a world point, `None` outside the raster.
    #[must_use]
    pub fn cell_at(&self, (x, y): (f64, f64)) -> Option<Cell> {
        let cx = ((x - self.origin.0) / self.resolution).floor();
        let cy = ((y - self.origin.1) / self.resolution).floor();
        let inside =
            cx >= 0.0 && cy >= 0.0 && cx < f64::from(self.width) && cy < f64::from(self.height);
        inside.then_some((cx as u32, cy as u32))
    }
}

fn distance_point_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> f64 {
    let (vx, vy) = (b.0 - a.0, b.1 - a.1);
    let len2 = vx * vx + vy * vy;
    let t = if len2 > 0.0 {
        (((p.0 - a.0) * vx + (p.1 - a.1) * vy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p.0 - a.0 - t * vx).hypot(p.1 - a.1 - t * vy)
}

fn inside_polygon(p: (f64, f64), poly: &[(f64, f64)]) -> bool {
    let mut inside = false;
    let mut j = poly.len() - 1;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[j]);
        if (a.1 > p.1) != (b.1 > p.1) && p.0 < (b.0 - a.0) * (p.1 - a.1) / (b.1 - a.1) + a.0 {
            inside = !inside;
        }
        j = i;
    }
    inside
}

/// Rasterises obstacles: a cell is blocked when any part of it may overlap a polygon or a
/// circle, tested conservatively as "the shape comes within half a cell diagonal of the
/// cell's centre". Polygons are vertex lists (either orientation, at least 3 vertices;
/// shorter lists are ignored).
#[must_use]
pub fn rasterise(raster: &Raster, polygons: &[Vec<(f64, f64)>], circles: &[Circle]) -> Grid {
    let reach = raster.resolution * std::f64::consts::FRAC_1_SQRT_2;
    Grid::from_fn(raster.width, raster.height, |x, y| {
        let p = raster.center((x, y));
        let in_circle = circles
            .iter()
            .any(|c| (p.0 - c.center.0).hypot(p.1 - c.center.1) <= c.radius + reach);
        let in_polygon = polygons.iter().filter(|poly| poly.len() >= 3).any(|poly| {
            inside_polygon(p, poly)
                || (0..poly.len()).any(|i| {
                    distance_point_segment(p, poly[i], poly[(i + 1) % poly.len()]) <= reach
                })
        });
        !(in_circle || in_polygon)
    })
}

/// Stands for "no blocked cell yet" in the squared transform (finite, so no NaN arises).
const FAR: f64 = 1e20;

/// 1-D squared distance transform of `f` into `d` (Felzenszwalb and Huttenlocher): the
/// lower envelope of the parabolas `(q - p)^2 + f[p]`. `v` and `z` are scratch space.
fn edt_1d(f: &[f64], d: &mut [f64], v: &mut [usize], z: &mut [f64]) {
    let n = f.len();
    let mut k = 0usize;
    v[0] = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    for q in 1..n {
        let fq = f[q] + (q * q) as f64;
        let mut s;
        loop {
            let p = v[k];
            s = (fq - (f[p] + (p * p) as f64)) / (2.0 * (q - p) as f64);
            if s <= z[k] {
                k -= 1;
            } else {
                break;
            }
        }
        k += 1;
        v[k] = q;
        z[k] = s;
        z[k + 1] = f64::INFINITY;
    }
    k = 0;
    for (q, out) in d.iter_mut().enumerate().take(n) {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let dq = q as f64 - v[k] as f64;
        *out = dq * dq + f[v[k]];
    }
}

/// The distance (in cells) from every cell centre to the nearest blocked cell centre; the
/// outside of the map counts as blocked. Blocked cells have distance 0.
#[derive(Clone, Debug, PartialEq)]
pub struct DistanceMap {
    width: u32,
    height: u32,
    dist: Vec<f64>,
}

impl DistanceMap {
    /// The exact Euclidean distance transform of `grid` (linear time).
    #[must_use]
    pub fn new(grid: &Grid) -> Self {
        // Work on the padded grid so the border acts as the blocked outside.
        let (w, h) = (
            grid.stride() as usize,
            grid.padded_len() / grid.stride() as usize,
        );
        let raw = grid.raw();
        let mut sq: Vec<f64> = raw
            .iter()
            .map(|&f| if f != 0 { FAR } else { 0.0 })
            .collect();
        let n = w.max(h);
        let (mut f, mut d, mut v, mut z) = (
            vec![0.0; n],
            vec![0.0; n],
            vec![0usize; n],
            vec![0.0; n + 1],
        );
        for x in 0..w {
            for y in 0..h {
                f[y] = sq[y * w + x];
            }
            edt_1d(&f[..h], &mut d[..h], &mut v, &mut z);
            for y in 0..h {
                sq[y * w + x] = d[y];
            }
        }
        for y in 0..h {
            f[..w].copy_from_slice(&sq[y * w..(y + 1) * w]);
            edt_1d(&f[..w], &mut d[..w], &mut v, &mut z);
            sq[y * w..(y + 1) * w].copy_from_slice(&d[..w]);
        }
        let mut dist = Vec::with_capacity((grid.width() * grid.height()) as usize);
        for y in 0..grid.height() {
            for x in 0..grid.width() {
                dist.push(sq[grid.index((x, y)) as usize].sqrt());
            }
        }
        DistanceMap {
            width: grid.width(),
            height: grid.height(),
            dist,
        }
    }

    /// The distance at a cell (0 outside the map).
    #[must_use]
    pub(crate) fn at(&self, (x, y): Cell) -> f64 {
        if x < self.width && y < self.height {
            self.dist[(y * self.width + x) as usize]
        } else {
            0.0
        }
    }

    /// The distance at the cell containing the point `(x, y)` in cell units, where cell
    /// `(i, j)` spans `[i, i + 1) x [j, j + 1)`.
    #[must_use]
    pub fn at_point(&self, x: f64, y: f64) -> f64 {
        if x < 0.0 || y < 0.0 {
            return 0.0;
        }
        self.at((x.floor() as u32, y.floor() as u32))
    }
}

/// The inflation radius in cells for a robot of radius `robot` plus a safety `margin`
/// (world units) on a raster of `resolution` world units per cell.
#[must_use]
pub fn inflation_radius(robot: f64, margin: f64, resolution: f64) -> f64 {
    (robot + margin) / resolution
}

/// Inflates the obstacles of `grid` by `radius` cells (the robot's radius plus a safety
/// margin, divided by the resolution): a free cell stays free only when the nearest blocked
/// cell centre is farther than `radius + 1/sqrt 2` from its centre, which keeps a disc of
/// that radius at the centre off every blocked cell.
#[must_use]
pub fn inflate(grid: &Grid, radius: f64) -> Grid {
    let dm = DistanceMap::new(grid);
    let limit = radius + std::f64::consts::FRAC_1_SQRT_2;
    Grid::from_fn(grid.width(), grid.height(), |x, y| {
        grid.is_free((x, y)) && (radius <= 0.0 || dm.at((x, y)) > limit)
    })
}

/// A clearance cost map: 255 (lethal) where the robot would touch an obstacle, else a
/// cost decaying with the distance to the nearest obstacle, an artificial field that makes
/// [`crate::grid::astar_with_costs`] keep paths away from obstacles.
#[derive(Clone, Debug, PartialEq)]
pub struct CostMap {
    passable: Grid,
    cost: Vec<u8>,
}

/// The cost of a lethal cell.
pub const LETHAL: u8 = 255;

impl CostMap {
    /// Builds the cost map. `radius`: the inflation radius in cells (as [`inflate`]);
    /// `decay`: how fast the cost falls off beyond it (per cell; 1.0 is a good start);
    /// a free cell at distance `d` costs `round(252 * exp(-decay * (d - radius - 1/sqrt 2)))`.
    #[must_use]
    pub fn new(grid: &Grid, radius: f64, decay: f64) -> Self {
        let dm = DistanceMap::new(grid);
        let passable = inflate(grid, radius);
        let edge = radius.max(0.0) + std::f64::consts::FRAC_1_SQRT_2;
        let mut cost = vec![LETHAL; passable.padded_len()];
        for y in 0..grid.height() {
            for x in 0..grid.width() {
                if passable.is_free((x, y)) {
                    let c = 252.0 * (-decay * (dm.at((x, y)) - edge).max(0.0)).exp();
                    cost[passable.index((x, y)) as usize] = c.round() as u8;
                }
            }
        }
        CostMap { passable, cost }
    }

    /// The inflated grid: lethal cells blocked.
    #[must_use]
    pub fn passable(&self) -> &Grid {
        &self.passable
    }

    /// The cost of a cell, [`LETHAL`] outside the map.
    #[must_use]
    pub fn cost(&self, cell: Cell) -> u8 {
        if cell.0 < self.passable.width() && cell.1 < self.passable.height() {
            self.cost[self.passable.index(cell) as usize]
        } else {
            LETHAL
        }
    }

    /// The cost at a padded index of [`Self::passable`].
    #[inline]
    #[must_use]
    pub(crate) fn cost_at_index(&self, index: u32) -> u8 {
        self.cost[index as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brute_force(grid: &Grid, c: Cell) -> f64 {
        let (w, h) = (i64::from(grid.width()), i64::from(grid.height()));
        let mut best = f64::INFINITY;
        for y in -1..=h {
            for x in -1..=w {
                if !grid.is_free_i(x, y) {
                    let d = ((x - i64::from(c.0)) as f64).hypot((y - i64::from(c.1)) as f64);
                    best = best.min(d);
                }
            }
        }
        best
    }

    #[test]
    fn edt_matches_brute_force() {
        let g = Grid::from_fn(13, 9, |x, y| {
            (x * 7 + y * 3) % 11 != 0 && !(x == 6 && y > 2)
        });
        let dm = DistanceMap::new(&g);
        for y in 0..9 {
            for x in 0..13 {
                assert!(
                    (dm.at((x, y)) - brute_force(&g, (x, y))).abs() < 1e-9,
                    "{x},{y}"
                );
            }
        }
    }

    #[test]
    fn circle_and_polygon_block_their_cells() {
        let r = Raster {
            width: 10,
            height: 10,
            resolution: 0.5,
            origin: (0.0, 0.0),
        };
        let square = vec![(3.0, 3.0), (4.0, 3.0), (4.0, 4.0), (3.0, 4.0)];
        let g = rasterise(
            &r,
            &[square],
            &[Circle {
                center: (1.0, 1.0),
                radius: 0.4,
            }],
        );
        assert!(!g.is_free(r.cell_at((1.0, 1.0)).unwrap()));
        assert!(!g.is_free(r.cell_at((3.5, 3.5)).unwrap()));
        assert!(g.is_free(r.cell_at((4.8, 0.2)).unwrap()));
        assert!(g.is_free(r.cell_at((2.2, 2.2)).unwrap()));
    }

    #[test]
    fn inflation_and_costs_grow_towards_obstacles() {
        let g = Grid::from_fn(21, 21, |x, y| !(x == 10 && y == 10));
        let inflated = inflate(&g, 2.0);
        assert!(!inflated.is_free((12, 10)));
        assert!(!inflated.is_free((12, 11)));
        assert!(inflated.is_free((13, 10)));
        let cm = CostMap::new(&g, 2.0, 0.5);
        assert_eq!(cm.cost((11, 10)), LETHAL);
        assert!(cm.cost((13, 10)) > cm.cost((15, 10)));
        assert!(cm.cost((15, 10)) > 0);
    }
}
