//! Artificial potential fields (Khatib 1986): gradient descent on an attractive potential
//! towards the goal plus repulsive potentials near obstacles, with local-minimum detection.

use super::sampling::{PlanStats, Solution};
use super::workspace2d::{Checker, Workspace2d};
use crate::error::PlanError;
use crate::math::parry2d::query::PointQuery;
use crate::math::{Isometry2, Point2, Vector2};

/// Parameters of the potential-field descent.
#[derive(Clone, Debug, PartialEq)]
pub struct ApfParams {
    /// Attractive gain. The attraction is quadratic within 1 unit of the goal and conic
    /// (constant magnitude) beyond. Default 1.
    pub k_att: f64,
    /// Repulsive gain. Default 1.
    pub eta: f64,
    /// Distance within which an obstacle repels (from the robot's edge). Default 2.
    pub influence: f64,
    /// Length of one descent step. Default 0.05.
    pub step: f64,
    /// Steps allowed. Default 20 000.
    pub budget: u64,
    /// Steps over which too little progress means a local minimum. Default 100.
    pub window: usize,
}

impl Default for ApfParams {
    fn default() -> Self {
        ApfParams {
            k_att: 1.0,
            eta: 1.0,
            influence: 2.0,
            step: 0.05,
            budget: 20_000,
            window: 100,
        }
    }
}

/// How a descent ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// The descent reached the goal.
    Reached,
    /// The descent stopped making progress (or the next step would collide) here.
    LocalMinimum {
        /// Where it stopped.
        at: Point2,
    },
    /// The step budget ran out while still moving.
    BudgetExhausted,
}

/// The positions visited by a descent and how it ended.
#[derive(Clone, Debug, PartialEq)]
pub struct Descent {
    /// Every position, from the start.
    pub path: Vec<Point2>,
    /// How it ended.
    pub outcome: Outcome,
}

/// The negative gradient of the total potential at `q`.
#[must_use]
pub(crate) fn force(ws: &Workspace2d, goal: &Point2, q: &Point2, p: &ApfParams) -> Vector2 {
    let to_goal = goal - q;
    let d = to_goal.norm();
    let mut f = if d > 1.0 {
        to_goal * (p.k_att / d)
    } else {
        to_goal * p.k_att
    };
    let mut repel = |rho: f64, away: Vector2| {
        if rho < p.influence && away.norm() > 0.0 {
            let rho = rho.max(1e-6);
            f += away.normalize() * (p.eta * (1.0 / rho - 1.0 / p.influence) / (rho * rho));
        }
    };
    let r = ws.robot_radius;
    for c in &ws.circles {
        let away = q - c.center;
        repel(away.norm() - c.radius - r, away);
    }
    for poly in &ws.polygons {
        let proj = poly.shape().project_point(&Isometry2::identity(), q, true);
        let away = q - proj.point;
        repel(away.norm() - r, away);
    }
    // The bounds repel like walls.
    for (rho, away) in [
        (q.x - ws.min.x - r, Vector2::x()),
        (ws.max.x - q.x - r, -Vector2::x()),
        (q.y - ws.min.y - r, Vector2::y()),
        (ws.max.y - q.y - r, -Vector2::y()),
    ] {
        repel(rho, away);
    }
    f
}

/// Descends the field from `start`, one fixed-length step along the force at a time.
#[must_use]
pub fn descend(
    ws: &Workspace2d,
    start: Point2,
    goal: Point2,
    p: &ApfParams,
    ck: &Checker,
) -> Descent {
    let mut path = vec![start];
    let mut q = start;
    for _ in 0..p.budget {
        if (goal - q).norm() <= p.step {
            if ck.motion_valid(&q, &goal) {
                path.push(goal);
                return Descent {
                    path,
                    outcome: Outcome::Reached,
                };
            }
            return Descent {
                path,
                outcome: Outcome::LocalMinimum { at: q },
            };
        }
        let f = force(ws, &goal, &q, p);
        if f.norm().is_nan() || f.norm() <= 1e-12 {
            return Descent {
                path,
                outcome: Outcome::LocalMinimum { at: q },
            };
        }
        let next = q + f.normalize() * p.step;
        if !ck.motion_valid(&q, &next) {
            return Descent {
                path,
                outcome: Outcome::LocalMinimum { at: q },
            };
        }
        q = next;
        path.push(q);
        let n = path.len();
        if n > p.window && (path[n - 1 - p.window] - q).norm() < 2.0 * p.step {
            return Descent {
                path,
                outcome: Outcome::LocalMinimum { at: q },
            };
        }
    }
    Descent {
        path,
        outcome: Outcome::BudgetExhausted,
    }
}

/// Plans by potential-field descent. A local minimum is reported as [`PlanError::NoPath`]
/// (the method is incomplete: a path may exist that the field does not lead to); use
/// [`descend`] to see where it stopped.
pub fn plan_apf(
    ws: &Workspace2d,
    start: Point2,
    goal: Point2,
    p: &ApfParams,
) -> Result<Solution, PlanError> {
    ws.check_endpoints(&start, &goal)?;
    let ck = Checker::new(ws);
    let d = descend(ws, start, goal, p, &ck);
    let steps = d.path.len() as u64 - 1;
    match d.outcome {
        Outcome::Reached => {
            let stats = PlanStats {
                iterations: steps,
                first_solution: steps,
                checks: ck.counts(),
                vertices: d.path.len(),
            };
            Ok(Solution {
                path: d.path,
                stats,
            })
        }
        Outcome::LocalMinimum { .. } => Err(PlanError::NoPath),
        Outcome::BudgetExhausted => Err(PlanError::BudgetExhausted {
            budget: format!("{} steps", p.budget),
        }),
    }
}
