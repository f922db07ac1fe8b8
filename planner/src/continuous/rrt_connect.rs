//! RRT-Connect (Kuffner and LaValle 2000): two trees, one from each end, each extending
//! and then greedily connecting towards the other.

use super::sampling::{PlanStats, SamplingParams, Solution, Tree, sample_uniform, steer};
use super::workspace2d::{Checker, Workspace2d};
use crate::error::PlanError;
use crate::math::Point2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

enum Grow {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

fn extend(tree: &mut Tree, q: &Point2, range: f64, ck: &Checker) -> Grow {
    let near = tree.nearest(q);
    let from = tree.point(near);
    let new = steer(&from, q, range);
    if new == from || !ck.motion_valid(&from, &new) {
        return Grow::Trapped;
    }
    let id = tree.add(new, near);
    if new == *q {
        Grow::Reached(id)
    } else {
        Grow::Advanced(id)
    }
}

/// Grows trees from `start` and `goal` until they meet; budget in iterations (samples).
pub fn plan_rrt_connect(
    ws: &Workspace2d,
    start: Point2,
    goal: Point2,
    params: &SamplingParams,
) -> Result<Solution, PlanError> {
    ws.check_endpoints(&start, &goal)?;
    let ck = Checker::new(ws);
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let range = params.range_for(ws);
    let mut trees = [Tree::new(start), Tree::new(goal)];
    if ck.motion_valid(&start, &goal) && (goal - start).norm() <= range {
        let stats = PlanStats {
            checks: ck.counts(),
            vertices: 2,
            ..PlanStats::default()
        };
        return Ok(Solution {
            path: vec![start, goal],
            stats,
        });
    }
    let mut a = 0usize;
    for it in 1..=params.budget {
        let q = sample_uniform(ws, &mut rng);
        let grown = match extend(&mut trees[a], &q, range, &ck) {
            Grow::Trapped => None,
            Grow::Advanced(i) | Grow::Reached(i) => Some(i),
        };
        if let Some(ia) = grown {
            let target = trees[a].point(ia);
            let b = 1 - a;
            loop {
                match extend(&mut trees[b], &target, range, &ck) {
                    Grow::Advanced(_) => continue,
                    Grow::Trapped => break,
                    Grow::Reached(ib) => {
                        let (is, ig) = if a == 0 { (ia, ib) } else { (ib, ia) };
                        let mut path = trees[0].path_to(is);
                        let mut back = trees[1].path_to(ig);
                        back.reverse();
                        path.extend(back.into_iter().skip(1));
                        let vertices = trees[0].len() + trees[1].len();
                        let stats = PlanStats {
                            iterations: it,
                            first_solution: it,
                            checks: ck.counts(),
                            vertices,
                        };
                        return Ok(Solution { path, stats });
                    }
                }
            }
        }
        a = 1 - a;
    }
    Err(PlanError::BudgetExhausted {
        budget: format!("{} iterations", params.budget),
    })
}
