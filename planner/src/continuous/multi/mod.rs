//! Multi-robot planning on graphs (robots move along edges or wait, one step per time unit):
//! a graph type, conflict checking, prioritized planning, push and swap, goal assignment.

pub mod assignment;
pub mod prioritized;
pub mod push_and_swap;

use std::collections::VecDeque;

/// An undirected graph of vertices `0..n` given by adjacency lists.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Graph {
    /// The neighbours of each vertex.
    pub adj: Vec<Vec<usize>>,
}

impl Graph {
    /// The 4-connected graph of the free cells of a character grid (`.` free, anything else
    /// blocked); vertex `y * width + x` is cell `(x, y)`, blocked cells have no edges.
    #[must_use]
    pub fn from_grid(rows: &[&str]) -> Self {
        let h = rows.len();
        let w = rows.iter().map(|r| r.len()).max().unwrap_or(0);
        let free = |x: usize, y: usize| rows[y].as_bytes().get(x) == Some(&b'.');
        let mut adj = vec![Vec::new(); w * h];
        for y in 0..h {
            for x in 0..w {
                if !free(x, y) {
                    continue;
                }
                let v = y * w + x;
                if x + 1 < w && free(x + 1, y) {
                    adj[v].push(v + 1);
                    adj[v + 1].push(v);
                }
                if y + 1 < h && free(x, y + 1) {
                    adj[v].push(v + w);
                    adj[v + w].push(v);
                }
            }
        }
        Graph { adj }
    }

    /// Number of vertices.
    #[must_use]
    pub fn len(&self) -> usize {
        self.adj.len()
    }

    /// True when the graph has no vertex.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.adj.is_empty()
    }

    /// Breadth-first distances (in moves) from `from`; `u32::MAX` where unreachable.
    #[must_use]
    pub fn distances(&self, from: usize) -> Vec<u32> {
        let mut d = vec![u32::MAX; self.adj.len()];
        if from >= d.len() {
            return d;
        }
        d[from] = 0;
        let mut q = VecDeque::from([from]);
        while let Some(u) = q.pop_front() {
            for &v in &self.adj[u] {
                if d[v] == u32::MAX {
                    d[v] = d[u] + 1;
                    q.push_back(v);
                }
            }
        }
        d
    }
}

/// A conflict between two robots' timed paths.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Conflict {
    /// Robots `a` and `b` occupy vertex `v` at time `t`.
    Vertex {
        /// One robot.
        a: usize,
        /// The other.
        b: usize,
        /// The vertex.
        v: usize,
        /// The time.
        t: usize,
    },
    /// Robots `a` and `b` swap along one edge between times `t` and `t + 1`.
    Edge {
        /// One robot.
        a: usize,
        /// The other.
        b: usize,
        /// The time the swap starts.
        t: usize,
    },
}

/// The first conflict among timed paths (a robot stays at its last vertex after arriving).
#[must_use]
pub fn first_conflict(paths: &[Vec<usize>]) -> Option<Conflict> {
    let horizon = paths.iter().map(Vec::len).max().unwrap_or(0);
    let at = |p: &Vec<usize>, t: usize| p[t.min(p.len() - 1)];
    for t in 0..horizon {
        for a in 0..paths.len() {
            for b in a + 1..paths.len() {
                if paths[a].is_empty() || paths[b].is_empty() {
                    continue;
                }
                let (pa, pb) = (at(&paths[a], t), at(&paths[b], t));
                if pa == pb {
                    return Some(Conflict::Vertex { a, b, v: pa, t });
                }
                if at(&paths[a], t + 1) == pb && at(&paths[b], t + 1) == pa {
                    return Some(Conflict::Edge { a, b, t });
                }
            }
        }
    }
    None
}
