//! Push and swap (Luna and Bekris 2011): robots go to their goals one at a time, pushing
//! others out of the way along a shortest path; two robots that block each other exchange
//! places at a vertex of degree three or more, and every other robot is put back.
//!
//! The plan is a sequence of single moves into empty vertices, so it has no vertex or edge
//! conflicts; [`timed_paths`] spreads it over time, one move per step.

use super::Graph;
use crate::error::{Endpoint, PlanError};
use std::collections::VecDeque;

/// One robot moving along one edge into an empty vertex.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Move {
    /// The robot.
    pub(crate) robot: usize,
    /// Where it was.
    pub(crate) from: usize,
    /// Where it goes (adjacent and empty).
    pub(crate) to: usize,
}

struct World<'g> {
    g: &'g Graph,
    pos: Vec<usize>,
    occ: Vec<Option<usize>>,
    moves: Vec<Move>,
    budget: usize,
}

impl World<'_> {
    fn step(&mut self, robot: usize, to: usize) -> Result<(), PlanError> {
        if self.moves.len() >= self.budget {
            return Err(PlanError::BudgetExhausted {
                budget: format!("{} moves", self.budget),
            });
        }
        let from = self.pos[robot];
        debug_assert!(self.occ[to].is_none() && self.g.adj[from].contains(&to));
        self.occ[from] = None;
        self.occ[to] = Some(robot);
        self.pos[robot] = to;
        self.moves.push(Move { robot, from, to });
        Ok(())
    }

    /// Undoes moves back to `mark`.
    fn undo(&mut self, mark: usize) {
        while self.moves.len() > mark {
            let Some(m) = self.moves.pop() else { break };
            self.occ[m.to] = None;
            self.occ[m.from] = Some(m.robot);
            self.pos[m.robot] = m.from;
        }
    }

    /// Breadth-first path from `from` to the first vertex satisfying `goal`, never entering
    /// `blocked` vertices.
    fn bfs(
        &self,
        from: usize,
        blocked: &[usize],
        goal: impl Fn(usize) -> bool,
    ) -> Option<Vec<usize>> {
        let mut parent = vec![usize::MAX; self.g.len()];
        parent[from] = from;
        let mut q = VecDeque::from([from]);
        while let Some(u) = q.pop_front() {
            if goal(u) {
                let mut path = vec![u];
                let mut x = u;
                while x != from {
                    x = parent[x];
                    path.push(x);
                }
                path.reverse();
                return Some(path);
            }
            for &v in &self.g.adj[u] {
                if parent[v] == usize::MAX && !blocked.contains(&v) {
                    parent[v] = u;
                    q.push_back(v);
                }
            }
        }
        None
    }

    /// Empties vertex `v` by shifting robots along a path to the nearest empty vertex that
    /// avoids `blocked`. False (and no moves) if there is none.
    fn clear(&mut self, v: usize, blocked: &[usize]) -> Result<bool, PlanError> {
        if self.occ[v].is_none() {
            return Ok(true);
        }
        let Some(path) = self.bfs(v, blocked, |u| self.occ[u].is_none()) else {
            return Ok(false);
        };
        for i in (0..path.len() - 1).rev() {
            if let Some(r) = self.occ[path[i]] {
                self.step(r, path[i + 1])?;
            }
        }
        Ok(true)
    }

    fn protected(&self, done: &[usize], extra: &[usize]) -> Vec<usize> {
        done.iter()
            .map(|&r| self.pos[r])
            .chain(extra.iter().copied())
            .collect()
    }

    /// Pushes `r` along its shortest path to `goal`; returns the vertex it is stuck before,
    /// or `None` once at the goal.
    fn push(&mut self, r: usize, goal: usize, done: &[usize]) -> Result<Option<usize>, PlanError> {
        let Some(path) = self.bfs(self.pos[r], &[], |u| u == goal) else {
            return Err(PlanError::NoPath);
        };
        for &v in &path[1..] {
            let blocked = self.protected(done, &[self.pos[r]]);
            if self.occ[v].is_some_and(|q| done.contains(&q)) || !self.clear(v, &blocked)? {
                return Ok(Some(v));
            }
            self.step(r, v)?;
        }
        Ok(None)
    }

    /// Exchanges `r` and the robot `s` on the adjacent vertex, restoring everyone else.
    fn swap(&mut self, r: usize, s: usize, done: &[usize]) -> Result<bool, PlanError> {
        let from = self.pos[r];
        // Branch vertices by distance from r.
        let dist = self.g.distances(from);
        let mut branches: Vec<usize> = (0..self.g.len())
            .filter(|&v| self.g.adj[v].len() >= 3 && dist[v] != u32::MAX)
            .collect();
        branches.sort_by_key(|&v| (dist[v], v));
        for b in branches {
            let mark = self.moves.len();
            if let Some((lead, follow)) = self.bring_pair(r, s, b, done)? {
                if self.clear_two(b, self.pos[follow], done)? {
                    let before = self.moves.len();
                    self.exchange(lead, follow, b)?;
                    // Replay the approach backwards with the two robots' roles exchanged.
                    let approach: Vec<Move> = self.moves[mark..before].to_vec();
                    for m in approach.iter().rev() {
                        let who = if m.robot == lead {
                            follow
                        } else if m.robot == follow {
                            lead
                        } else {
                            m.robot
                        };
                        self.step(who, m.from)?;
                    }
                    return Ok(true);
                }
            }
            self.undo(mark);
        }
        Ok(false)
    }

    /// Moves the adjacent pair `r`, `s` so that one of them stands on `b` and the other
    /// next to it; returns (the one on `b`, the other).
    fn bring_pair(
        &mut self,
        r: usize,
        s: usize,
        b: usize,
        done: &[usize],
    ) -> Result<Option<(usize, usize)>, PlanError> {
        let (pr, ps) = (self.pos[r], self.pos[s]);
        // The robot whose way to b does not pass the other leads.
        let (lead, follow) = match self.bfs(pr, &[ps], |u| u == b) {
            Some(_) => (r, s),
            None => (s, r),
        };
        let Some(path) = self.bfs(self.pos[lead], &[self.pos[follow]], |u| u == b) else {
            return Ok(None);
        };
        for &w in &path[1..] {
            let blocked = self.protected(done, &[self.pos[lead], self.pos[follow]]);
            if self.occ[w].is_some_and(|q| done.contains(&q)) || !self.clear(w, &blocked)? {
                return Ok(None);
            }
            let behind = self.pos[lead];
            self.step(lead, w)?;
            self.step(follow, behind)?;
        }
        Ok(Some((lead, follow)))
    }

    /// Empties two neighbours of `b` other than `f`.
    fn clear_two(&mut self, b: usize, f: usize, done: &[usize]) -> Result<bool, PlanError> {
        let mut freed: Vec<usize> = Vec::new();
        let nbrs: Vec<usize> = self.g.adj[b].iter().copied().filter(|&n| n != f).collect();
        for n in nbrs {
            if freed.len() == 2 {
                break;
            }
            if self.occ[n].is_some_and(|q| done.contains(&q)) {
                continue;
            }
            let mut blocked = self.protected(done, &[b, f]);
            blocked.extend(&freed);
            let mark = self.moves.len();
            if self.clear(n, &blocked)? {
                freed.push(n);
            } else {
                self.undo(mark);
            }
        }
        Ok(freed.len() == 2)
    }

    /// The swap primitive at `b`: `lead` on `b`, `follow` on a neighbour, two other
    /// neighbours empty.
    fn exchange(&mut self, lead: usize, follow: usize, b: usize) -> Result<(), PlanError> {
        let f = self.pos[follow];
        let empty: Vec<usize> = self.g.adj[b]
            .iter()
            .copied()
            .filter(|&n| n != f && self.occ[n].is_none())
            .take(2)
            .collect();
        let [n1, n2] = empty[..] else {
            return Err(PlanError::NoPath);
        };
        self.step(lead, n1)?;
        self.step(follow, b)?;
        self.step(follow, n2)?;
        self.step(lead, b)?;
        self.step(lead, f)?;
        self.step(follow, b)?;
        Ok(())
    }

    /// Brings `r` to `goal` by pushes and swaps.
    fn route(&mut self, r: usize, goal: usize, done: &[usize]) -> Result<(), PlanError> {
        while self.pos[r] != goal {
            let Some(v) = self.push(r, goal, done)? else {
                break;
            };
            let Some(s) = self.occ[v] else { continue };
            if !self.swap(r, s, &[])? {
                return Err(PlanError::NoPath);
            }
        }
        Ok(())
    }
}

/// Plans every robot to its goal; `budget` bounds the number of single moves.
pub fn plan_push_and_swap(
    g: &Graph,
    starts: &[usize],
    goals: &[usize],
    budget: usize,
) -> Result<Vec<Move>, PlanError> {
    let n = starts.len();
    if goals.len() != n {
        return Err(PlanError::NoPath);
    }
    let mut occ = vec![None; g.len()];
    for (i, (&s, &t)) in starts.iter().zip(goals).enumerate() {
        if s >= g.len() {
            return Err(PlanError::OutsideBounds(Endpoint::Start));
        }
        if t >= g.len() {
            return Err(PlanError::OutsideBounds(Endpoint::Goal));
        }
        if occ[s].is_some() {
            return Err(PlanError::InCollision(Endpoint::Start));
        }
        if goals[..i].contains(&t) {
            return Err(PlanError::InCollision(Endpoint::Goal));
        }
        occ[s] = Some(i);
    }
    let mut w = World {
        g,
        pos: starts.to_vec(),
        occ,
        moves: Vec::new(),
        budget,
    };
    let mut done: Vec<usize> = Vec::new();
    for r in 0..n {
        w.route(r, goals[r], &done)?;
        done.push(r);
        // A swap can move a finished robot off its goal: send such robots back.
        let mut rounds = 0;
        while let Some(&q) = done.iter().find(|&&q| w.pos[q] != goals[q]) {
            rounds += 1;
            if rounds > 4 * n + 4 {
                return Err(PlanError::BudgetExhausted {
                    budget: format!("{} resolve rounds", 4 * n + 4),
                });
            }
            let others: Vec<usize> = done.iter().copied().filter(|&x| x != q).collect();
            w.route(q, goals[q], &others)?;
        }
    }
    Ok(w.moves)
}

/// Timed paths (one vertex per time step per robot) in which move `k` happens between times
/// `k` and `k + 1` and everyone else waits.
#[must_use]
pub fn timed_paths(starts: &[usize], moves: &[Move]) -> Vec<Vec<usize>> {
    let mut paths: Vec<Vec<usize>> = starts.iter().map(|&s| vec![s]).collect();
    for m in moves {
        for (r, p) in paths.iter_mut().enumerate() {
            let last = p[p.len() - 1];
            p.push(if r == m.robot { m.to } else { last });
        }
    }
    paths
}
