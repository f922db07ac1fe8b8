//! Lazy PRM (Bohlin and Kavraki 2000): a roadmap sampled without regard to obstacles whose
//! vertices and edges are checked only when the current shortest path uses them.

use super::kdtree::KdTree;
use super::sampling::{PlanStats, SamplingParams, Solution, sample_uniform};
use super::workspace2d::{Checker, Workspace2d};
use crate::error::PlanError;
use crate::math::Point2;
use petgraph::graph::{NodeIndex, UnGraph};
use petgraph::unionfind::UnionFind;
use petgraph::visit::EdgeRef;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A roadmap edge: its length and whether its motion has been checked valid.
#[derive(Clone, Copy, Debug)]
struct LazyEdge {
    length: f64,
    checked: bool,
}

/// A vertex: its position, whether it was checked valid, whether it was found invalid.
#[derive(Clone, Copy, Debug)]
struct LazyVertex {
    p: Point2,
    checked: bool,
    dead: bool,
}

/// A total order on f64 keys for the A* open list.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key(f64);
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Key {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&o.0)
    }
}

/// The roadmap. Vertices are never removed from the graph (an invalid one loses its edges
/// and is marked dead) so graph indices stay equal to k-d tree indices.
struct Lazy<'c, 'w> {
    g: UnGraph<LazyVertex, LazyEdge>,
    kd: KdTree<2>,
    uf: UnionFind<usize>,
    k: usize,
    ck: &'c Checker<'w>,
    // A* buffers, reused between searches (a stamp marks which entries are current).
    cost: Vec<f64>,
    parent: Vec<u32>,
    stamp: Vec<u32>,
    closed: Vec<u32>,
    round: u32,
}

impl Lazy<'_, '_> {
    fn add(&mut self, p: Point2, checked: bool) -> NodeIndex {
        let found = self.kd.k_nearest(&[p.x, p.y], self.k);
        self.kd.insert([p.x, p.y]);
        let v = self.g.add_node(LazyVertex {
            p,
            checked,
            dead: false,
        });
        self.uf.new_set();
        for (i, d) in found {
            let n = NodeIndex::new(i);
            if !self.g[n].dead {
                self.g.add_edge(
                    v,
                    n,
                    LazyEdge {
                        length: d,
                        checked: false,
                    },
                );
                self.uf.union(v.index(), i);
            }
        }
        v
    }

    fn kill(&mut self, n: NodeIndex) {
        self.g[n].dead = true;
        let edges: Vec<_> = self.g.edges(n).map(|e| e.id()).collect();
        for e in edges {
            self.g.remove_edge(e);
        }
    }

    /// Recomputes the components after removals.
    fn rebuild_components(&mut self) {
        self.uf = UnionFind::new(self.g.node_count());
        for e in self.g.edge_references() {
            self.uf.union(e.source().index(), e.target().index());
        }
    }

    /// Checks the path's vertices, then (if all are valid) its edges, removing every invalid
    /// one found; true when the whole path is valid.
    fn validate(&mut self, nodes: &[NodeIndex]) -> bool {
        let mut valid = true;
        for &n in nodes {
            if !self.g[n].checked {
                if self.ck.point_valid(&self.g[n].p) {
                    self.g[n].checked = true;
                } else {
                    self.kill(n);
                    valid = false;
                }
            }
        }
        if !valid {
            return false;
        }
        for w in nodes.windows(2) {
            let Some(e) = self.g.find_edge(w[0], w[1]) else {
                return false;
            };
            if !self.g[e].checked {
                if self.ck.motion_valid(&self.g[w[0]].p, &self.g[w[1]].p) {
                    self.g[e].checked = true;
                } else {
                    self.g.remove_edge(e);
                    valid = false;
                }
            }
        }
        valid
    }

    /// A* over the current roadmap with straight-line distance as the heuristic.
    fn astar(&mut self, s: NodeIndex, t: NodeIndex) -> Option<Vec<NodeIndex>> {
        let n = self.g.node_count();
        self.cost.resize(n, f64::INFINITY);
        self.parent.resize(n, u32::MAX);
        self.stamp.resize(n, 0);
        self.closed.resize(n, 0);
        self.round += 1;
        let round = self.round;
        let goal = self.g[t].p;
        let mut open = BinaryHeap::new();
        self.cost[s.index()] = 0.0;
        self.stamp[s.index()] = round;
        self.parent[s.index()] = s.index() as u32;
        open.push((Reverse(Key((self.g[s].p - goal).norm())), s.index()));
        while let Some((_, u)) = open.pop() {
            if self.closed[u] == round {
                continue;
            }
            self.closed[u] = round;
            if u == t.index() {
                let mut path = vec![t];
                let mut x = u;
                while self.parent[x] as usize != x {
                    x = self.parent[x] as usize;
                    path.push(NodeIndex::new(x));
                }
                path.reverse();
                return Some(path);
            }
            let cu = self.cost[u];
            for e in self.g.edges(NodeIndex::new(u)) {
                let v = e.target().index();
                let c = cu + e.weight().length;
                if self.stamp[v] != round || c < self.cost[v] {
                    self.stamp[v] = round;
                    self.cost[v] = c;
                    self.parent[v] = u as u32;
                    let h = (self.g[NodeIndex::new(v)].p - goal).norm();
                    open.push((Reverse(Key(c + h)), v));
                }
            }
        }
        None
    }
}

/// Lazy PRM: adds unchecked samples until the start and goal share a component of the
/// unchecked roadmap, then searches and checks lazily, removing what is invalid, until a
/// path survives its checks; budget in iterations (samples drawn).
pub fn plan_lazy_prm(
    ws: &Workspace2d,
    start: Point2,
    goal: Point2,
    params: &SamplingParams,
) -> Result<Solution, PlanError> {
    ws.check_endpoints(&start, &goal)?;
    let ck = Checker::new(ws);
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let mut lz = Lazy {
        g: UnGraph::default(),
        kd: KdTree::new(),
        uf: UnionFind::new(0),
        k: params.k,
        ck: &ck,
        cost: Vec::new(),
        parent: Vec::new(),
        stamp: Vec::new(),
        closed: Vec::new(),
        round: 0,
    };
    let s = lz.add(start, true);
    let t = lz.add(goal, true);
    let mut used = 0u64;
    loop {
        if lz.uf.equiv(s.index(), t.index()) {
            while let Some(nodes) = lz.astar(s, t) {
                if lz.validate(&nodes) {
                    let path = nodes.iter().map(|&n| lz.g[n].p).collect();
                    let vertices = lz.g.node_count();
                    let stats = PlanStats {
                        iterations: used,
                        first_solution: used,
                        checks: ck.counts(),
                        vertices,
                    };
                    return Ok(Solution { path, stats });
                }
            }
            lz.rebuild_components();
        }
        if used >= params.budget {
            return Err(PlanError::BudgetExhausted {
                budget: format!("{} iterations", params.budget),
            });
        }
        let p = sample_uniform(ws, &mut rng);
        lz.add(p, false);
        used += 1;
    }
}
