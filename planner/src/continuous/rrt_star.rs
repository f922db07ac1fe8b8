//! RRT* (Karaman and Frazzoli 2011): an anytime, asymptotically optimal RRT that chooses the
//! cheapest parent among the k-nearest (k = 1.1 e (1 + 1/d) ln n, as OMPL) and rewires them.

use super::sampling::{PlanStats, SamplingParams, Solution, Tree, sample_uniform, steer};
use super::workspace2d::{Checker, Workspace2d};
use crate::error::PlanError;
use crate::math::Point2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// What RRT* tells its observer after each iteration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Progress {
    /// The iteration just finished (1-based).
    pub(crate) iteration: u64,
    /// The cost of the best path so far, if any.
    pub best: Option<f64>,
}

/// Runs RRT* for the whole budget (iterations) and returns the best path found.
///
/// The best cost never increases from one iteration to the next, so a larger budget with the
/// same seed never gives a longer path.
pub fn plan_rrt_star(
    ws: &Workspace2d,
    start: Point2,
    goal: Point2,
    params: &SamplingParams,
) -> Result<Solution, PlanError> {
    plan_rrt_star_observed(ws, start, goal, params, &mut |_| true)
}

/// As [`plan_rrt_star`], calling `observe` after every iteration; it stops early when
/// `observe` returns false (how a caller imposes a deadline of its own).
pub fn plan_rrt_star_observed(
    ws: &Workspace2d,
    start: Point2,
    goal: Point2,
    params: &SamplingParams,
    observe: &mut dyn FnMut(Progress) -> bool,
) -> Result<Solution, PlanError> {
    ws.check_endpoints(&start, &goal)?;
    let ck = Checker::new(ws);
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let range = params.range_for(ws);
    // OMPL's default: a rewire factor of 1.1 over the bound e (1 + 1/d).
    let k_rrt = 1.1 * std::f64::consts::E * (1.0 + 1.0 / 2.0);
    let mut tree = Tree::new(start);
    let mut cost = vec![0.0f64];
    let mut children: Vec<Vec<usize>> = vec![Vec::new()];
    let mut goal_id: Option<usize> = None;
    let mut first = 0u64;
    let mut used = 0u64;
    for it in 1..=params.budget {
        used = it;
        let q = if rng.random::<f64>() < params.goal_bias {
            goal
        } else {
            sample_uniform(ws, &mut rng)
        };
        let near = tree.nearest(&q);
        let new = steer(&tree.point(near), &q, range);
        let is_goal = new == goal;
        if new == tree.point(near) || (is_goal && goal_id.is_some()) {
            if !observe(Progress {
                iteration: it,
                best: goal_id.map(|g| cost[g]),
            }) {
                break;
            }
            continue;
        }
        let k = (k_rrt * ((tree.len() + 1) as f64).ln()).ceil() as usize;
        let mut nbrs = tree.k_nearest(&new, k.max(1));
        if !nbrs.contains(&near) {
            nbrs.push(near);
        }
        // Choose the parent: cheapest neighbour first, the first valid motion wins.
        let mut cands: Vec<(f64, usize)> = nbrs
            .iter()
            .map(|&n| (cost[n] + (tree.point(n) - new).norm(), n))
            .collect();
        cands.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut chosen = None;
        for &(c, n) in &cands {
            if ck.motion_valid(&tree.point(n), &new) {
                chosen = Some((c, n));
                break;
            }
        }
        if let Some((c_new, parent)) = chosen {
            let id = tree.add(new, parent);
            cost.push(c_new);
            children.push(Vec::new());
            children[parent].push(id);
            for &n in &nbrs {
                if n == parent {
                    continue;
                }
                let via = c_new + (tree.point(n) - new).norm();
                if via < cost[n] && ck.motion_valid(&new, &tree.point(n)) {
                    let old = tree.parent(n);
                    children[old].retain(|&c| c != n);
                    tree.set_parent(n, id);
                    children[id].push(n);
                    let delta = cost[n] - via;
                    let mut stack = vec![n];
                    while let Some(x) = stack.pop() {
                        cost[x] -= delta;
                        stack.extend(children[x].iter().copied());
                    }
                }
            }
            if is_goal {
                goal_id = Some(id);
                first = it;
            }
        }
        if !observe(Progress {
            iteration: it,
            best: goal_id.map(|g| cost[g]),
        }) {
            break;
        }
    }
    match goal_id {
        Some(g) => {
            let stats = PlanStats {
                iterations: used,
                first_solution: first,
                checks: ck.counts(),
                vertices: tree.len(),
            };
            Ok(Solution {
                path: tree.path_to(g),
                stats,
            })
        }
        None => Err(PlanError::BudgetExhausted {
            budget: format!("{used} iterations"),
        }),
    }
}
