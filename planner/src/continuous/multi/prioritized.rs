//! Prioritized planning (Erdmann and Lozano-Pérez 1987; Silver 2005's cooperative A*): robots
//! plan one after another by space-time A*, each avoiding the vertex and edge reservations
//! of those before it; a robot that has arrived keeps its goal reserved for ever.

use super::Graph;
use crate::error::{Endpoint, PlanError};
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap, HashSet};

/// Parameters of prioritized planning.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PrioritizedParams {
    /// Latest time step a robot may still be moving at; 0 means four times the number of
    /// vertices. Default 0.
    pub max_time: usize,
    /// Space-time A* expansions allowed per robot. Default 1 000 000.
    pub budget: u64,
}

impl Default for PrioritizedParams {
    fn default() -> Self {
        PrioritizedParams {
            max_time: 0,
            budget: 1_000_000,
        }
    }
}

/// A robot that could not be planned, with the paths of the robots planned before it.
#[derive(Clone, Debug, PartialEq)]
pub struct PrioritizedFailure {
    /// The index of the robot that failed.
    pub robot: usize,
    /// Why.
    pub error: PlanError,
    /// Paths of the robots planned before it (indexed like the robots; empty if unplanned).
    pub planned: Vec<Vec<usize>>,
}

/// The reservations of the robots planned so far.
#[derive(Debug, Default)]
struct Reservations {
    vertex: HashSet<(usize, usize)>,
    /// A move from `.0` to `.1` starting at time `.2`.
    edge: HashSet<(usize, usize, usize)>,
    /// Vertex -> time from which a robot parks there for ever.
    parked: HashMap<usize, usize>,
    /// Vertex -> the last time any robot occupies it while moving.
    last_use: HashMap<usize, usize>,
}

impl Reservations {
    fn add(&mut self, path: &[usize]) {
        for (t, &v) in path.iter().enumerate() {
            self.vertex.insert((v, t));
            let last = self.last_use.entry(v).or_insert(t);
            *last = (*last).max(t);
            if t + 1 < path.len() {
                self.edge.insert((v, path[t + 1], t));
            }
        }
        if let Some(&goal) = path.last() {
            self.parked.insert(goal, path.len() - 1);
        }
    }

    fn free(&self, from: usize, to: usize, t: usize) -> bool {
        !self.vertex.contains(&(to, t + 1))
            && self.parked.get(&to).is_none_or(|&p| t + 1 < p)
            && !self.edge.contains(&(to, from, t))
    }
}

/// Plans robots in the order `order` (default: by index). Robot `i` goes from `starts[i]` to
/// `goals[i]`; paths are vertex sequences, one per time step from time 0 to arrival.
pub fn plan_prioritized(
    g: &Graph,
    starts: &[usize],
    goals: &[usize],
    order: Option<&[usize]>,
    p: &PrioritizedParams,
) -> Result<Vec<Vec<usize>>, PrioritizedFailure> {
    let n = starts.len();
    let fail = |robot, error, planned: &Vec<Vec<usize>>| PrioritizedFailure {
        robot,
        error,
        planned: planned.clone(),
    };
    let mut paths: Vec<Vec<usize>> = vec![Vec::new(); n];
    if goals.len() != n {
        return Err(fail(goals.len().min(n), PlanError::NoPath, &paths));
    }
    for (i, (&s, &t)) in starts.iter().zip(goals).enumerate() {
        if s >= g.len() {
            return Err(fail(i, PlanError::OutsideBounds(Endpoint::Start), &paths));
        }
        if t >= g.len() {
            return Err(fail(i, PlanError::OutsideBounds(Endpoint::Goal), &paths));
        }
        if starts[..i].contains(&s) {
            return Err(fail(i, PlanError::InCollision(Endpoint::Start), &paths));
        }
        if goals[..i].contains(&t) {
            return Err(fail(i, PlanError::InCollision(Endpoint::Goal), &paths));
        }
    }
    let default_order: Vec<usize> = (0..n).collect();
    let order = order.unwrap_or(&default_order);
    let max_time = if p.max_time == 0 {
        4 * g.len()
    } else {
        p.max_time
    };
    let mut res = Reservations::default();
    for &i in order {
        match space_time_astar(g, starts[i], goals[i], &res, max_time, p.budget) {
            Ok(path) => {
                res.add(&path);
                paths[i] = path;
            }
            Err(e) => return Err(fail(i, e, &paths)),
        }
    }
    Ok(paths)
}

fn space_time_astar(
    g: &Graph,
    s: usize,
    goal: usize,
    res: &Reservations,
    max_time: usize,
    budget: u64,
) -> Result<Vec<usize>, PlanError> {
    let h = g.distances(goal);
    if h[s] == u32::MAX {
        return Err(PlanError::NoPath);
    }
    if res.vertex.contains(&(s, 0)) {
        return Err(PlanError::InCollision(Endpoint::Start));
    }
    // The goal may be taken only after everyone else has finished passing through it.
    let earliest = res.last_use.get(&goal).map_or(0, |&t| t + 1);
    let mut open = BinaryHeap::new();
    let mut parent: HashMap<(usize, usize), (usize, usize)> = HashMap::new();
    let mut closed: HashSet<(usize, usize)> = HashSet::new();
    open.push(Reverse((h[s] as usize, 0usize, s)));
    let mut expansions = 0u64;
    while let Some(Reverse((_, t, v))) = open.pop() {
        if !closed.insert((v, t)) {
            continue;
        }
        if v == goal && t >= earliest {
            let mut path = vec![v];
            let mut cur = (v, t);
            while let Some(&prev) = parent.get(&cur) {
                path.push(prev.0);
                cur = prev;
            }
            path.reverse();
            return Ok(path);
        }
        expansions += 1;
        if expansions > budget {
            return Err(PlanError::BudgetExhausted {
                budget: format!("{budget} expansions"),
            });
        }
        if t >= max_time {
            continue;
        }
        for &w in g.adj[v].iter().chain(std::iter::once(&v)) {
            if h[w] == u32::MAX || closed.contains(&(w, t + 1)) || !res.free(v, w, t) {
                continue;
            }
            parent.entry((w, t + 1)).or_insert((v, t));
            open.push(Reverse((t + 1 + h[w] as usize, t + 1, w)));
        }
    }
    Err(PlanError::NoPath)
}
