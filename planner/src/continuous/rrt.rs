//! RRT, the rapidly-exploring random tree (LaValle 1998), with goal biasing.

use super::sampling::{PlanStats, SamplingParams, Solution, Tree, sample_uniform, steer};
use super::workspace2d::{Checker, Workspace2d};
use crate::error::PlanError;
use crate::math::Point2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Grows one tree from `start` until a vertex lands on `goal`; budget in iterations.
pub fn plan_rrt(
    ws: &Workspace2d,
    start: Point2,
    goal: Point2,
    params: &SamplingParams,
) -> Result<Solution, PlanError> {
    ws.check_endpoints(&start, &goal)?;
    let ck = Checker::new(ws);
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let range = params.range_for(ws);
    let mut tree = Tree::new(start);
    for it in 1..=params.budget {
        let q = if rng.random::<f64>() < params.goal_bias {
            goal
        } else {
            sample_uniform(ws, &mut rng)
        };
        let near = tree.nearest(&q);
        let from = tree.point(near);
        let new = steer(&from, &q, range);
        if new == from || !ck.motion_valid(&from, &new) {
            continue;
        }
        let id = tree.add(new, near);
        if new == goal {
            let stats = PlanStats {
                iterations: it,
                first_solution: it,
                checks: ck.counts(),
                vertices: tree.len(),
            };
            return Ok(Solution {
                path: tree.path_to(id),
                stats,
            });
        }
    }
    Err(PlanError::BudgetExhausted {
        budget: format!("{} iterations", params.budget),
    })
}
