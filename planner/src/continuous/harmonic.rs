//! Harmonic potential fields (Connolly, Burns and Weiss 1990): the solution of Laplace's
//! equation on a grid, 1 on obstacles and borders and 0 at the goal, which has no local
//! minima; paths follow its steepest descent from cell to cell.
//!
//! The grid stores `u = 1 - phi` (1 at the goal, 0 on obstacles), whose far-off values are
//! tiny but keep their relative precision, where `phi` itself would round to exactly 1.
//! Relaxation is Gauss-Seidel from `u = 0`: a sweep only raises values and leaves each cell
//! at most the mean of its neighbours, so at any sweep count every reached cell has a
//! strictly higher neighbour (no spurious extremum), and unreached cells stay exactly 0.

use super::sampling::{PlanStats, Solution};
use super::workspace2d::{Checker, Workspace2d};
use crate::error::PlanError;
use crate::math::Point2;

/// Parameters of the harmonic planner.
#[derive(Clone, Debug, PartialEq)]
pub struct HarmonicParams {
    /// Cell side in world units. A cell is free only if its whole square is free for the
    /// robot, so paths between free cell centres are valid. Default 0.25.
    pub cell: f64,
    /// Gauss-Seidel sweeps allowed. Default 50 000.
    pub budget: u64,
    /// Stop relaxing once the start is reached and no value changes by more than this
    /// fraction of itself in a sweep. Default 1e-4.
    pub tolerance: f64,
}

impl Default for HarmonicParams {
    fn default() -> Self {
        HarmonicParams {
            cell: 0.25,
            budget: 50_000,
            tolerance: 1e-4,
        }
    }
}

/// The relaxed potential on the grid.
#[derive(Clone, Debug)]
pub struct Harmonic {
    /// Columns.
    pub nx: usize,
    /// Rows.
    pub ny: usize,
    /// `u = 1 - phi` per cell, row-major: 1 at the goal, 0 on blocked cells.
    pub u: Vec<f64>,
    /// Whether each cell is free.
    pub free: Vec<bool>,
    /// Sweeps used.
    pub(crate) sweeps: u64,
    min: Point2,
    cell: f64,
}

impl Harmonic {
    /// The centre of cell `(x, y)`.
    #[must_use]
    pub(crate) fn centre(&self, x: usize, y: usize) -> Point2 {
        Point2::new(
            self.min.x + (x as f64 + 0.5) * self.cell,
            self.min.y + (y as f64 + 0.5) * self.cell,
        )
    }

    /// The cell holding `p` (clamped to the grid).
    #[must_use]
    pub(crate) fn cell_of(&self, p: &Point2) -> (usize, usize) {
        let x = ((p.x - self.min.x) / self.cell).floor().max(0.0) as usize;
        let y = ((p.y - self.min.y) / self.cell).floor().max(0.0) as usize;
        (x.min(self.nx - 1), y.min(self.ny - 1))
    }
}

/// Builds the grid and relaxes Laplace's equation with the goal's cell fixed (u = 1) until
/// the cell of `until` (the start) is reached and the values settle.
pub fn relax(
    ws: &Workspace2d,
    goal: &Point2,
    until: &Point2,
    p: &HarmonicParams,
) -> Result<Harmonic, PlanError> {
    let nx = (((ws.max.x - ws.min.x) / p.cell).ceil() as usize).max(1);
    let ny = (((ws.max.y - ws.min.y) / p.cell).ceil() as usize).max(1);
    let mut h = Harmonic {
        nx,
        ny,
        u: vec![0.0; nx * ny],
        free: vec![false; nx * ny],
        sweeps: 0,
        min: ws.min,
        cell: p.cell,
    };
    let r = ws.robot_radius + p.cell * std::f64::consts::FRAC_1_SQRT_2;
    for y in 0..ny {
        for x in 0..nx {
            let c = h.centre(x, y);
            let inside = c.x >= ws.min.x + r
                && c.x <= ws.max.x - r
                && c.y >= ws.min.y + r
                && c.y <= ws.max.y - r;
            h.free[y * nx + x] = inside && ws.clearance(&c) > r;
        }
    }
    let (gx, gy) = h.cell_of(goal);
    let g = gy * nx + gx;
    let (sx, sy) = h.cell_of(until);
    let s = sy * nx + sx;
    if !h.free[g] || !h.free[s] {
        return Err(PlanError::NoPath);
    }
    h.u[g] = 1.0;
    for sweep in 1..=p.budget {
        let mut change = 0.0f64;
        for y in 1..ny.saturating_sub(1) {
            for x in 1..nx - 1 {
                let i = y * nx + x;
                if !h.free[i] || i == g {
                    continue;
                }
                let new = 0.25 * (h.u[i - 1] + h.u[i + 1] + h.u[i - nx] + h.u[i + nx]);
                if new > 0.0 {
                    change = change.max((new - h.u[i]) / new);
                }
                h.u[i] = new;
            }
        }
        h.sweeps = sweep;
        if change <= p.tolerance {
            // Settled: an unreached start is disconnected from the goal.
            return if h.u[s] > 0.0 {
                Ok(h)
            } else {
                Err(PlanError::NoPath)
            };
        }
    }
    Err(PlanError::BudgetExhausted {
        budget: format!("{} sweeps", p.budget),
    })
}

/// Plans by steepest ascent of `u` (descent of the potential), cell centre to cell centre
/// (a diagonal step only when both cells beside it are free); budget in sweeps.
pub fn plan_harmonic(
    ws: &Workspace2d,
    start: Point2,
    goal: Point2,
    p: &HarmonicParams,
) -> Result<Solution, PlanError> {
    ws.check_endpoints(&start, &goal)?;
    let h = relax(ws, &goal, &start, p)?;
    let ck = Checker::new(ws);
    let (nx, ny) = (h.nx, h.ny);
    let (sx, sy) = h.cell_of(&start);
    let goal_cell = h.cell_of(&goal);
    if !ck.motion_valid(&start, &h.centre(sx, sy)) {
        return Err(PlanError::NoPath);
    }
    let mut cur = (sx, sy);
    let mut path = vec![start, h.centre(sx, sy)];
    while cur != goal_cell {
        let (x, y) = cur;
        let here = h.u[y * nx + x];
        let mut best: Option<((usize, usize), f64)> = None;
        for (dx, dy) in [
            (-1i64, 0i64),
            (1, 0),
            (0, -1),
            (0, 1),
            (-1, -1),
            (1, -1),
            (-1, 1),
            (1, 1),
        ] {
            let (ax, ay) = (x as i64 + dx, y as i64 + dy);
            if ax < 0 || ay < 0 || ax >= nx as i64 || ay >= ny as i64 {
                continue;
            }
            let (ax, ay) = (ax as usize, ay as usize);
            let diagonal_ok = dx == 0 || dy == 0 || (h.free[y * nx + ax] && h.free[ay * nx + x]);
            let v = h.u[ay * nx + ax];
            if h.free[ay * nx + ax] && diagonal_ok && v > here && best.is_none_or(|(_, b)| v > b) {
                best = Some(((ax, ay), v));
            }
        }
        // Reached cells always have a higher neighbour; this guards the invariant.
        let Some((next, _)) = best else {
            return Err(PlanError::NoPath);
        };
        cur = next;
        path.push(h.centre(next.0, next.1));
    }
    if !ck.motion_valid(&path[path.len() - 1], &goal) {
        return Err(PlanError::NoPath);
    }
    path.push(goal);
    let vertices = h.free.iter().filter(|f| **f).count();
    let stats = PlanStats {
        iterations: h.sweeps,
        first_solution: h.sweeps,
        checks: ck.counts(),
        vertices,
    };
    Ok(Solution { path, stats })
}
