//! Ant colony optimisation for grid paths (Dorigo, Maniezzo and Colorni, "Ant System",
//! IEEE SMC-B 1996, in the max-min form of Stuetzle and Hoos, 2000): a seeded heuristic
//! baseline, approximate by nature.
//!
//! Each ant walks legal 8-connected moves from the start without revisiting a cell,
//! choosing a move with probability proportional to `tau(v)^alpha * eta^beta`, where
//! `tau` is the pheromone on the cell entered and `eta = exp(progress)`, `progress` being
//! the octile distance to the goal the move gains minus the move's length (0 for a move
//! straight at the goal, negative otherwise). An ant at a dead end steps back along its
//! path and chooses again (the dead end stays visited), so its path never has loops; an ant
//! that uses up its step limit, or backs up to the start with nothing left, dies.
//!
//! After each iteration pheromone evaporates; the best path so far deposits what
//! evaporates (so its cells settle at the upper bound) and the iteration's best deposits
//! that times `best length / its length`, within the max-min bounds [0.01, 1]. The best
//! path is finally shortened by string pulling, so its segments are in line of sight.

use super::cost::octile;
use super::map::{Cell, Grid};
use super::path::path_length;
use super::search::{GridPath, SearchSpace, budget_error, check_endpoints};
use super::smooth::string_pull;
use crate::error::PlanError;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The colony's parameters; every field documents its default.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AcoParams {
    /// Ants per iteration. Default 20.
    pub ants: u32,
    /// Iterations. Default 30.
    pub iterations: u32,
    /// Weight of the pheromone. Default 1.0.
    pub alpha: f64,
    /// Weight of the heuristic progress. Default 4.0.
    pub beta: f64,
    /// Fraction of pheromone that evaporates per iteration. Default 0.1.
    pub evaporation: f64,
    /// Step limit per ant (moves and steps back), as a multiple of the octile start-goal
    /// distance plus 8 (width + height). Default 4.0.
    pub step_factor: f64,
    /// The RNG seed (ChaCha8). Default 1.
    pub seed: u64,
}

impl Default for AcoParams {
    fn default() -> Self {
        AcoParams {
            ants: 20,
            iterations: 30,
            alpha: 1.0,
            beta: 4.0,
            evaporation: 0.1,
            step_factor: 4.0,
            seed: 1,
        }
    }
}

struct Colony<'a> {
    grid: &'a Grid,
    goal: Cell,
    tau: Vec<f64>,
    visited: Vec<u32>,
    stamp: u32,
}

impl Colony<'_> {
    fn h(&self, i: u32) -> f64 {
        let (x, y) = self.grid.cell(i);
        octile(x.abs_diff(self.goal.0), y.abs_diff(self.goal.1)) as f64 / super::cost::SCALE as f64
    }

    /// One ant's walk; the cells it visited, or `None` if it died. Adds its steps to `steps`.
    fn walk(
        &mut self,
        p: &AcoParams,
        rng: &mut ChaCha8Rng,
        start: u32,
        goal: u32,
        limit: usize,
        steps: &mut u64,
    ) -> Option<Vec<u32>> {
        self.stamp += 1;
        let stamp = self.stamp;
        let mut path = vec![start];
        self.visited[start as usize] = stamp;
        let mut at = start;
        let mut options: Vec<(u32, f64)> = Vec::with_capacity(8);
        let mut walked = 0usize;
        while at != goal {
            if walked > limit {
                return None;
            }
            walked += 1;
            options.clear();
            let hu = self.h(at);
            let mut total = 0.0;
            let visited = &self.visited;
            let tau = &self.tau;
            let h = |i: u32| {
                let (x, y) = self.grid.cell(i);
                octile(x.abs_diff(self.goal.0), y.abs_diff(self.goal.1)) as f64
                    / super::cost::SCALE as f64
            };
            self.grid.for_each_move(at, |v, diagonal| {
                if visited[v as usize] == stamp {
                    return;
                }
                let len = if diagonal {
                    std::f64::consts::SQRT_2
                } else {
                    1.0
                };
                let progress = hu - h(v) - len;
                let w = tau[v as usize].powf(p.alpha) * (p.beta * progress).exp();
                total += w;
                options.push((v, w));
            });
            if options.is_empty() {
                // A dead end: step back (the cell stays visited) and choose again there.
                path.pop();
                at = *path.last()?;
                *steps += 1;
                continue;
            }
            let mut pick = rng.random::<f64>() * total;
            let mut next = options[options.len() - 1].0;
            for &(v, w) in &options {
                if pick < w {
                    next = v;
                    break;
                }
                pick -= w;
            }
            at = next;
            self.visited[at as usize] = stamp;
            path.push(at);
            *steps += 1;
        }
        Some(path)
    }
}

fn len_of(grid: &Grid, path: &[u32]) -> f64 {
    path_length(&path.iter().map(|&i| grid.cell(i)).collect::<Vec<_>>())
}

/// A path by ant colony optimisation; deterministic for a given `params.seed`.
/// `expansions` counts ant steps; `budget`, if given, limits them. `space` records the
/// cells the ants visited.
///
/// # Errors
/// Bad endpoints, [`PlanError::NoPath`] (no ant reached the goal) or
/// [`PlanError::BudgetExhausted`].
pub fn aco(
    grid: &Grid,
    space: &mut SearchSpace,
    start: Cell,
    goal: Cell,
    params: &AcoParams,
    budget: Option<u64>,
) -> Result<GridPath, PlanError> {
    check_endpoints(grid, start, goal)?;
    let (s, t) = (grid.index(start), grid.index(goal));
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let direct = octile(start.0.abs_diff(goal.0), start.1.abs_diff(goal.1)) as f64
        / super::cost::SCALE as f64;
    let limit =
        (params.step_factor * direct) as usize + 8 * (grid.width() + grid.height()) as usize;
    let (tau_max, tau_min) = (1.0, 0.01);
    let mut colony = Colony {
        grid,
        goal,
        tau: vec![tau_max; grid.padded_len()],
        visited: vec![0; grid.padded_len()],
        stamp: 0,
    };
    let mut best: Option<(f64, Vec<u32>)> = None;
    let mut steps = 0u64;
    let cap = budget.unwrap_or(u64::MAX);
    for _ in 0..params.iterations {
        let mut iteration_best: Option<(f64, Vec<u32>)> = None;
        for _ in 0..params.ants {
            if steps >= cap {
                return best.map_or(Err(budget_error(cap)), |(_, p)| Ok(finish(grid, &p, steps)));
            }
            if let Some(path) = colony.walk(params, &mut rng, s, t, limit, &mut steps) {
                let l = len_of(grid, &path);
                if iteration_best.as_ref().is_none_or(|(b, _)| l < *b) {
                    iteration_best = Some((l, path));
                }
            }
        }
        for x in &mut colony.tau {
            *x = (*x * (1.0 - params.evaporation)).max(tau_min);
        }
        if let Some((l, path)) = iteration_best {
            if best.as_ref().is_none_or(|(b, _)| l < *b) {
                best = Some((l, path.clone()));
            }
            // Deposits in units of tau_max: the best-so-far path gains what evaporates, so
            // its cells settle at tau_max; the iteration's best gains that scaled by
            // best length / its length.
            let best_len = best.as_ref().map_or(l, |(b, _)| *b);
            let gain = params.evaporation * best_len / l.max(f64::MIN_POSITIVE);
            for &i in &path {
                colony.tau[i as usize] = (colony.tau[i as usize] + gain).min(tau_max);
            }
        }
        if let Some((_, path)) = &best {
            for &i in path {
                colony.tau[i as usize] = (colony.tau[i as usize] + params.evaporation).min(tau_max);
            }
        }
    }
    space.begin(grid.padded_len());
    let closed = space.generation + 1;
    for (node, &v) in space.nodes.iter_mut().zip(&colony.visited) {
        if v > 0 {
            node.mark = closed;
        }
    }
    match best {
        Some((_, p)) => Ok(finish(grid, &p, steps)),
        None => Err(PlanError::NoPath),
    }
}

fn finish(grid: &Grid, path: &[u32], steps: u64) -> GridPath {
    let cells: Vec<Cell> = path.iter().map(|&i| grid.cell(i)).collect();
    let cells = string_pull(grid, &cells);
    GridPath {
        length: path_length(&cells),
        cells,
        expansions: steps,
    }
}
