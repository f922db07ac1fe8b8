//! A uniform-grid broad phase for circular obstacles: each cell lists the circles whose grown
//! bounding box overlaps it, so a point test looks at a few circles instead of all.

use super::workspace2d::Workspace2d;
use crate::math::Point2;

/// Circles bucketed by grid cell (compressed rows: `start[c]..start[c + 1]` index `items`).
#[derive(Clone, Debug)]
pub(crate) struct CircleGrid {
    min: Point2,
    inv_cell: f64,
    nx: usize,
    ny: usize,
    start: Vec<u32>,
    items: Vec<u32>,
}

impl CircleGrid {
    /// Buckets the workspace's circles, grown by the robot radius, into an `n` by `n` grid.
    #[must_use]
    pub(crate) fn new(ws: &Workspace2d, n: usize) -> Self {
        let n = n.max(1);
        let extent = (ws.max.x - ws.min.x).max(ws.max.y - ws.min.y).max(1e-9);
        let inv_cell = n as f64 / extent;
        let (nx, ny) = (n, n);
        let cell_of = |x: f64, lo: f64, len: usize| {
            (((x - lo) * inv_cell).floor().max(0.0) as usize).min(len - 1)
        };
        let mut buckets: Vec<Vec<u32>> = vec![Vec::new(); nx * ny];
        for (i, c) in ws.circles.iter().enumerate() {
            let reach = c.radius + ws.robot_radius;
            let (x0, x1) = (
                cell_of(c.center.x - reach, ws.min.x, nx),
                cell_of(c.center.x + reach, ws.min.x, nx),
            );
            let (y0, y1) = (
                cell_of(c.center.y - reach, ws.min.y, ny),
                cell_of(c.center.y + reach, ws.min.y, ny),
            );
            for y in y0..=y1 {
                for x in x0..=x1 {
                    buckets[y * nx + x].push(i as u32);
                }
            }
        }
        let mut start = Vec::with_capacity(nx * ny + 1);
        let mut items = Vec::new();
        for b in &buckets {
            start.push(items.len() as u32);
            items.extend_from_slice(b);
        }
        start.push(items.len() as u32);
        CircleGrid {
            min: ws.min,
            inv_cell,
            nx,
            ny,
            start,
            items,
        }
    }

    /// The indices of the circles that may contain `p` (grown), for `p` inside the bounds.
    #[must_use]
    pub(crate) fn candidates(&self, p: &Point2) -> &[u32] {
        let x = (((p.x - self.min.x) * self.inv_cell).floor().max(0.0) as usize).min(self.nx - 1);
        let y = (((p.y - self.min.y) * self.inv_cell).floor().max(0.0) as usize).min(self.ny - 1);
        let c = y * self.nx + x;
        &self.items[self.start[c] as usize..self.start[c + 1] as usize]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn candidates_include_every_circle_that_holds_the_point() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let mut ws = Workspace2d::new(Point2::new(-5.0, 0.0), Point2::new(45.0, 20.0), 0.7);
        for _ in 0..40 {
            let c = Point2::new(rng.random_range(-5.0..45.0), rng.random_range(0.0..20.0));
            ws = ws.with_circle(c, rng.random_range(0.1..4.0));
        }
        let grid = CircleGrid::new(&ws, 16);
        for _ in 0..5000 {
            let p = Point2::new(rng.random_range(-5.0..45.0), rng.random_range(0.0..20.0));
            let cand = grid.candidates(&p);
            for (i, c) in ws.circles.iter().enumerate() {
                if (p - c.center).norm() <= c.radius + ws.robot_radius {
                    assert!(cand.contains(&(i as u32)), "circle {i} missed at {p:?}");
                }
            }
        }
    }
}
