//! Goal assignment by the Hungarian method (Kuhn 1955; Munkres 1957, via the `pathfinding`
//! crate's Kuhn-Munkres): each robot gets one goal, minimising the sum of graph distances.

use super::Graph;
use crate::error::{Endpoint, PlanError};
use pathfinding::kuhn_munkres::kuhn_munkres_min;
use pathfinding::matrix::Matrix;

/// The assignment: `goal_of[i]` is the index (into the goals) of robot `i`'s goal.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Assignment {
    /// Robot `i` goes to `goals[goal_of[i]]`.
    pub goal_of: Vec<usize>,
    /// The sum of the robots' distances to their goals.
    pub total: u64,
}

/// Assigns `starts.len()` robots to as many goals minimising the total distance; fails with
/// `OutsideBounds` for a vertex not in the graph and `NoPath` when no complete assignment
/// reaches every goal.
pub fn assign_goals(g: &Graph, starts: &[usize], goals: &[usize]) -> Result<Assignment, PlanError> {
    if starts.len() != goals.len() {
        return Err(PlanError::NoPath);
    }
    if let Some(e) = starts
        .iter()
        .find(|&&s| s >= g.len())
        .map(|_| Endpoint::Start)
    {
        return Err(PlanError::OutsideBounds(e));
    }
    if goals.iter().any(|&t| t >= g.len()) {
        return Err(PlanError::OutsideBounds(Endpoint::Goal));
    }
    if starts.is_empty() {
        return Ok(Assignment {
            goal_of: Vec::new(),
            total: 0,
        });
    }
    let n = starts.len();
    // Unreachable pairs cost more than any complete assignment of reachable ones can.
    let big = (g.len() as i64 + 1) * n as i64;
    let mut weights = Vec::with_capacity(n * n);
    for &s in starts {
        let d = g.distances(s);
        weights.extend(goals.iter().map(|&t| {
            if d[t] == u32::MAX {
                big
            } else {
                i64::from(d[t])
            }
        }));
    }
    let m = Matrix::from_vec(n, n, weights).map_err(|_| PlanError::NoPath)?;
    let (total, goal_of) = kuhn_munkres_min(&m);
    if goal_of.iter().enumerate().any(|(i, &j)| m[(i, j)] >= big) {
        return Err(PlanError::NoPath);
    }
    Ok(Assignment {
        goal_of,
        total: total as u64,
    })
}
