//! Path post-processing: string pulling with line of sight, and corner-cutting spline
//! smoothing (Chaikin, 1974; it converges to the quadratic B-spline of the waypoints) that
//! never brings the path closer to an obstacle than a required clearance.

use super::map::{Cell, Grid};
use super::path::line_of_sight;

/// Removes every waypoint the path can skip: from each kept waypoint, the next one kept is
/// the last before line of sight ([`line_of_sight`]) first fails. The result has the same
/// ends and is never longer.
#[must_use]
pub fn string_pull(grid: &Grid, path: &[Cell]) -> Vec<Cell> {
    let Some(&first) = path.first() else {
        return Vec::new();
    };
    let mut out = vec![first];
    let mut anchor = 0;
    let mut i = 1;
    while i < path.len() {
        if i + 1 < path.len() && line_of_sight(grid, path[anchor], path[i + 1]) {
            i += 1;
            continue;
        }
        out.push(path[i]);
        anchor = i;
        i += 1;
    }
    out
}

/// The centres of cells as points in cell units (cell `(x, y)` spans `[x, x + 1)`).
#[must_use]
pub fn centres(path: &[Cell]) -> Vec<(f64, f64)> {
    path.iter()
        .map(|&(x, y)| (f64::from(x) + 0.5, f64::from(y) + 0.5))
        .collect()
}

/// The distance from the point `p` (cell units) to the nearest blocked cell (or the
/// outside of the map), looking `reach` cells around it; `reach` when none is nearer.
#[must_use]
pub(crate) fn clearance_at(grid: &Grid, p: (f64, f64), reach: f64) -> f64 {
    let r = reach.ceil() as i64 + 1;
    let (cx, cy) = (p.0.floor() as i64, p.1.floor() as i64);
    let mut best = reach;
    for y in cy - r..=cy + r {
        for x in cx - r..=cx + r {
            if !grid.is_free_i(x, y) {
                let dx = (x as f64 - p.0).max(p.0 - (x + 1) as f64).max(0.0);
                let dy = (y as f64 - p.1).max(p.1 - (y + 1) as f64).max(0.0);
                best = best.min(dx.hypot(dy));
            }
        }
    }
    best
}

/// The smallest clearance along the segment `a`-`b`, sampled every 1/16 cell.
fn segment_clearance(grid: &Grid, a: (f64, f64), b: (f64, f64), reach: f64) -> f64 {
    let len = (b.0 - a.0).hypot(b.1 - a.1);
    let n = (len * 16.0).ceil().max(1.0) as usize;
    (0..=n)
        .map(|i| {
            let t = i as f64 / n as f64;
            clearance_at(grid, (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)), reach)
        })
        .fold(f64::INFINITY, f64::min)
}

fn lerp(a: (f64, f64), b: (f64, f64), t: f64) -> (f64, f64) {
    (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))
}

/// Smooths a polyline (cell units) by `rounds` of Chaikin corner cutting: each corner
/// `p` between `a` and `b` becomes the two points a quarter of the way along its segments.
/// A cut is kept only if the new segment's clearance (sampled every 1/16 cell) is at least
/// `min(clearance, the clearance of the corner it replaces)`, so the smoothed path never
/// comes nearer to an obstacle than the input did or than `clearance` cells. The ends stay.
#[must_use]
pub fn smooth(
    grid: &Grid,
    points: &[(f64, f64)],
    clearance: f64,
    rounds: usize,
) -> Vec<(f64, f64)> {
    let mut pts = points.to_vec();
    for _ in 0..rounds {
        if pts.len() < 3 {
            break;
        }
        let mut out = vec![pts[0]];
        for i in 1..pts.len() - 1 {
            let (a, p, b) = (pts[i - 1], pts[i], pts[i + 1]);
            let (qa, qb) = (lerp(p, a, 0.25), lerp(p, b, 0.25));
            let before = segment_clearance(grid, qa, p, clearance)
                .min(segment_clearance(grid, p, qb, clearance));
            if segment_clearance(grid, qa, qb, clearance) >= clearance.min(before) {
                out.push(qa);
                out.push(qb);
            } else {
                out.push(p);
            }
        }
        out.push(pts[pts.len() - 1]);
        pts = out;
    }
    pts
}

/// The length of a polyline in cell units.
#[must_use]
pub fn polyline_length(points: &[(f64, f64)]) -> f64 {
    points
        .windows(2)
        .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::path::check_any_angle_path;

    #[test]
    fn string_pulling_an_l_keeps_the_corner_only_when_needed() {
        let open = Grid::new(5, 5);
        let l = [(0, 0), (0, 1), (0, 2), (1, 2), (2, 2)];
        assert_eq!(string_pull(&open, &l), vec![(0, 0), (2, 2)]);
        let blocked = Grid::from_fn(5, 5, |x, y| !(x == 1 && y == 1));
        let pulled = string_pull(&blocked, &l);
        assert!(check_any_angle_path(&blocked, &pulled, (0, 0), (2, 2)).is_ok());
        assert!(pulled.len() >= 3);
    }

    #[test]
    fn smoothing_keeps_ends_and_clearance_and_shortens() {
        let g = Grid::from_fn(20, 20, |x, y| {
            !((8..=11).contains(&x) && (8..=11).contains(&y))
        });
        let pts = centres(&[(2, 2), (2, 14), (14, 14)]);
        let s = smooth(&g, &pts, 1.0, 4);
        assert_eq!(s.first(), pts.first());
        assert_eq!(s.last(), pts.last());
        assert!(s.len() > pts.len());
        assert!(polyline_length(&s) < polyline_length(&pts));
        let before = segment_clearance(&g, pts[0], pts[1], 1.0)
            .min(segment_clearance(&g, pts[1], pts[2], 1.0));
        for w in s.windows(2) {
            assert!(segment_clearance(&g, w[0], w[1], 1.0) >= before.min(1.0) - 1e-9);
        }
    }

    #[test]
    fn clearance_counts_the_outside_as_blocked() {
        let g = Grid::new(4, 4);
        assert!((clearance_at(&g, (0.5, 2.0), 3.0) - 0.5).abs() < 1e-12);
        assert!((clearance_at(&g, (2.0, 2.0), 1.0) - 1.0).abs() < 1e-12);
    }
}
