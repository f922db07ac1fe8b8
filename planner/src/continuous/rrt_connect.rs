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

/// The most extensions of one connect attempt: two states in the bounds are at most a
/// diagonal apart and each extension covers `range` of it, but at most [`CONNECT_LIMIT`],
/// so that a tiny `range` (or distances that are not finite) cannot grow a tree without
/// end within one iteration.
fn connect_limit(ws: &Workspace2d, range: f64) -> u64 {
    let across = (ws.max - ws.min).norm() / range;
    if across.is_finite() {
        (across.ceil() + 1.0).min(CONNECT_LIMIT as f64) as u64
    } else {
        CONNECT_LIMIT
    }
}

/// The most extensions of one connect attempt (the default range needs at most six).
const CONNECT_LIMIT: u64 = 10_000;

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
    let limit = connect_limit(ws, range);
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
            for _ in 0..limit {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_connect_attempt_is_bounded_whatever_the_range() {
        let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(30.0, 40.0), 0.0);
        assert_eq!(connect_limit(&ws, 10.0), 6);
        assert_eq!(connect_limit(&ws, 1e-300), CONNECT_LIMIT);
        assert_eq!(connect_limit(&ws, 0.0), CONNECT_LIMIT);
        let huge = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(1e300, 1e300), 0.0);
        assert_eq!(connect_limit(&huge, 1.0), CONNECT_LIMIT);
    }
}
