//! Global planning: Theta* (any-angle) on the occupancy inflated by the robot's radius and
//! margin, from the free cell nearest the robot to the goal, in metres.

use super::floor::FloorMap;
use readylog_planner::PlanError;
use readylog_planner::grid::{Cell, Grid, SearchSpace, jps, string_pull, theta_star};

/// The free cell of `grid` nearest (by cell centres) to `(x, y)` within `reach` cells,
/// searched ring by ring; the nearest of a ring by Euclidean distance, ties to the first.
#[must_use]
pub(crate) fn nearest_free(
    map: &FloorMap,
    grid: &Grid,
    x: f64,
    y: f64,
    reach: u32,
) -> Option<Cell> {
    let (cx, cy) = ((x / map.res).floor() as i64, (y / map.res).floor() as i64);
    if grid.is_free_i(cx, cy) {
        return Some((cx as u32, cy as u32));
    }
    let r = i64::from(reach);
    for ring in 1..=r {
        let mut best: Option<(f64, Cell)> = None;
        for dy in -ring..=ring {
            for dx in -ring..=ring {
                if dx.abs() != ring && dy.abs() != ring {
                    continue;
                }
                let (qx, qy) = (cx + dx, cy + dy);
                if !grid.is_free_i(qx, qy) {
                    continue;
                }
                let c = (qx as u32, qy as u32);
                let [px, py] = map.centre(c);
                let d = (px - x).hypot(py - y);
                if best.is_none_or(|(b, _)| d < b) {
                    best = Some((d, c));
                }
            }
        }
        if let Some((_, c)) = best {
            return Some(c);
        }
    }
    None
}

/// A path in metres from `from` to `to` on the inflated grid `grid`: the robot's own
/// position first, then Theta*'s waypoints, then the goal itself. The start snaps to the
/// nearest free cell within 1 m, the goal to one within 0.4 m.
///
/// # Errors
/// [`PlanError::InCollision`] when no free cell is near an end, [`PlanError::NoPath`] when
/// the ends are not connected.
pub(crate) fn plan_path(
    map: &FloorMap,
    grid: &Grid,
    space: &mut SearchSpace,
    from: [f64; 2],
    to: [f64; 2],
) -> Result<Vec<[f64; 2]>, PlanError> {
    let (s, g) = snap_ends(map, grid, from, to)?;
    let found = theta_star(grid, space, s, g, None)?;
    let mut pts = vec![from];
    pts.extend(found.cells.iter().map(|&c| map.centre(c)));
    pts.push(to);
    pts.dedup_by(|a, b| (a[0] - b[0]).hypot(a[1] - b[1]) < 1e-9);
    Ok(pts)
}

/// The free cells a plan from `from` to `to` starts and ends at: the start within 1 m, the
/// goal within 0.4 m.
fn snap_ends(
    map: &FloorMap,
    grid: &Grid,
    from: [f64; 2],
    to: [f64; 2],
) -> Result<(Cell, Cell), PlanError> {
    use readylog_planner::Endpoint;
    let cells = |m: f64| (m / map.res).ceil() as u32;
    let s = nearest_free(map, grid, from[0], from[1], cells(1.0))
        .ok_or(PlanError::InCollision(Endpoint::Start))?;
    let g = nearest_free(map, grid, to[0], to[1], cells(0.4))
        .ok_or(PlanError::InCollision(Endpoint::Goal))?;
    Ok((s, g))
}

/// Like [`plan_path`] but cheaper, for people: jump point search (optimal 8-connected)
/// then string pulling, instead of Theta*.
///
/// # Errors
/// As [`plan_path`].
pub(crate) fn plan_walk(
    map: &FloorMap,
    grid: &Grid,
    space: &mut SearchSpace,
    from: [f64; 2],
    to: [f64; 2],
) -> Result<Vec<[f64; 2]>, PlanError> {
    let (s, g) = snap_ends(map, grid, from, to)?;
    let found = jps(grid, space, s, g, None)?;
    let mut pts = vec![from];
    pts.extend(
        string_pull(grid, &found.cells)
            .iter()
            .map(|&c| map.centre(c)),
    );
    pts.push(to);
    pts.dedup_by(|a, b| (a[0] - b[0]).hypot(a[1] - b[1]) < 1e-9);
    Ok(pts)
}

/// The length of a path in metres.
#[must_use]
pub(crate) fn path_length(path: &[[f64; 2]]) -> f64 {
    path.windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wall_with_a_gap_is_passed_through_the_gap() {
        // 4 x 4 m, a wall at x = 2 with a gap at the top.
        let g = Grid::from_fn(20, 20, |x, y| !(x == 10 && y < 15));
        let map = FloorMap::new(g.clone(), 0.2);
        let inflated = readylog_planner::grid::inflate(&g, 1.0);
        let mut space = SearchSpace::new();
        let p = plan_path(&map, &inflated, &mut space, [1.0, 1.0], [3.0, 1.0]).unwrap();
        assert_eq!(p[0], [1.0, 1.0]);
        assert_eq!(*p.last().unwrap(), [3.0, 1.0]);
        assert!(p.iter().any(|q| q[1] > 3.0));
        assert!(path_length(&p) > 4.5);
    }
}
