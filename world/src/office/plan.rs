//! Planning on the office floor with doors as someone believes them: inflated grids and
//! routes between rooms memoised by the set of closed doors, and the doors along a path.

use super::world::OfficeWorld;
use crate::nav::global::{path_length, plan_path, plan_walk};
use crate::sensor::laser::cast_rect;
use readylog_planner::PlanError;
use readylog_planner::grid::{Cell, Grid, SearchSpace, inflate};
use std::collections::BTreeMap;
use std::sync::Arc;

/// A route memo: (closed doors, from room, to room) to the path, `None` when there is none.
type Routes = BTreeMap<(u64, usize, usize), Option<Arc<Vec<[f64; 2]>>>>;

/// Memoised planning state (deterministic: keys are door masks and room indices).
#[derive(Debug, Default)]
pub(crate) struct Planning {
    grids: BTreeMap<(u64, bool), Arc<Grid>>,
    routes: Routes,
    space: SearchSpace,
}

impl OfficeWorld {
    /// The grid inflated for robots (`person` false) or people with the doors of `mask`
    /// closed.
    pub(crate) fn inflated(&self, pl: &mut Planning, mask: u64, person: bool) -> Arc<Grid> {
        if let Some(g) = pl.grids.get(&(mask, person)) {
            return g.clone();
        }
        let closed: Vec<&[Cell]> = (0..self.door_ids.len())
            .filter(|i| mask & (1 << i) != 0)
            .map(|i| self.door(i).cells.as_slice())
            .collect();
        let base = self.map.grid_with(&closed);
        let r = if person {
            self.cfg.people.radius + 0.05
        } else {
            self.cfg.robot.radius + self.cfg.nav.wall_margin
        };
        let g = Arc::new(inflate(&base, r / self.map.res));
        pl.grids.insert((mask, person), g.clone());
        g
    }

    /// A path from `from` to `to` on the grid of `mask` (robots' or people's inflation).
    pub(crate) fn plan_with(
        &self,
        pl: &mut Planning,
        mask: u64,
        person: bool,
        from: [f64; 2],
        to: [f64; 2],
    ) -> Result<Vec<[f64; 2]>, PlanError> {
        let g = self.inflated(pl, mask, person);
        if person {
            return plan_walk(&self.map, &g, &mut pl.space, from, to);
        }
        plan_path(&self.map, &g, &mut pl.space, from, to)
    }

    /// Like [`Self::plan_with`] for a robot, with the cells within `clear` m of each disc
    /// `[x, y, r]` of `around` blocked too (people it could not get past).
    pub(crate) fn plan_around(
        &self,
        pl: &mut Planning,
        mask: u64,
        around: &[[f64; 3]],
        from: [f64; 2],
        to: [f64; 2],
        clear: f64,
    ) -> Result<Vec<[f64; 2]>, PlanError> {
        let mut g = (*self.inflated(pl, mask, false)).clone();
        for d in around {
            let reach = d[2] + clear;
            let lo = |v: f64| ((v - reach) / self.map.res).floor().max(0.0) as u32;
            let hi = |v: f64| ((v + reach) / self.map.res).ceil().max(0.0) as u32;
            for y in lo(d[1])..=hi(d[1]) {
                for x in lo(d[0])..=hi(d[0]) {
                    let [cx, cy] = self.map.centre((x, y));
                    if (cx - d[0]).hypot(cy - d[1]) < reach {
                        g.set_free((x, y), false);
                    }
                }
            }
        }
        plan_path(&self.map, &g, &mut pl.space, from, to)
    }

    /// The robots' route from room `a`'s goal to room `b`'s with the doors of `mask`
    /// closed, `None` when there is none.
    pub(crate) fn room_route(&self, mask: u64, a: usize, b: usize) -> Option<Arc<Vec<[f64; 2]>>> {
        let mut pl = self.planning.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(r) = pl.routes.get(&(mask, a, b)) {
            return r.clone();
        }
        let (ga, gb) = (self.rooms[a].goal, self.rooms[b].goal);
        let route = if a == b {
            Some(Arc::new(vec![ga]))
        } else {
            self.plan_with(&mut pl, mask, false, ga, gb)
                .ok()
                .map(Arc::new)
        };
        pl.routes.insert((mask, a, b), route.clone());
        route
    }

    /// The doors a path passes through, with the distance along the path to each (m), in
    /// path order.
    pub(crate) fn doors_along(&self, path: &[[f64; 2]]) -> Vec<(usize, f64)> {
        let mut out = Vec::new();
        let mut along = 0.0;
        for w in path.windows(2) {
            let (dx, dy) = (w[1][0] - w[0][0], w[1][1] - w[0][1]);
            let len = dx.hypot(dy);
            if len > 1e-12 {
                for i in 0..self.door_ids.len() {
                    let hit = cast_rect(&self.door(i).rect, w[0][0], w[0][1], dx / len, dy / len);
                    if let Some(t) = hit.filter(|&t| t <= len)
                        && !out.iter().any(|&(j, _)| j == i)
                    {
                        out.push((i, along + t));
                    }
                }
            }
            along += len;
        }
        out.sort_by(|a, b| a.1.total_cmp(&b.1));
        out
    }

    /// The probability that every door on the route from `a` to `b` is open when the robot
    /// reaches it, given what robot `belief` says now.
    pub(crate) fn route_open_prob(&self, belief: u64, a: usize, b: usize) -> f64 {
        let route = self
            .room_route(belief, a, b)
            .or_else(|| self.room_route(0, a, b));
        let Some(route) = route else {
            return 0.0;
        };
        let speed = self.cfg.nav.cruise_speed;
        self.doors_along(&route)
            .iter()
            .map(|&(i, d)| self.door(i).open_prob(belief & (1 << i) == 0, d / speed))
            .product()
    }

    /// The length of the robots' route from `a` to `b` under `belief` (infinite when none).
    pub(crate) fn route_cost(&self, belief: u64, a: usize, b: usize) -> f64 {
        self.room_route(belief, a, b)
            .map_or(f64::INFINITY, |r| path_length(&r))
    }
}
