//! Lazy PRM (Bohlin and Kavraki 2000): a roadmap sampled without regard to obstacles whose
//! vertices and edges are checked only when the current shortest path uses them.

use super::kdtree::KdTree;
use super::sampling::{PlanStats, SamplingParams, Solution, sample_uniform};
use super::workspace2d::{Checker, Workspace2d};
use crate::error::PlanError;
use crate::math::Point2;
use petgraph::stable_graph::{EdgeIndex, NodeIndex, StableUnGraph};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// A roadmap edge: its length and whether its motion has been checked valid.
#[derive(Clone, Copy, Debug)]
struct LazyEdge {
    length: f64,
    checked: bool,
}

/// A vertex: its position and whether it has been checked valid.
#[derive(Clone, Copy, Debug)]
struct LazyVertex {
    p: Point2,
    checked: bool,
}

struct Lazy<'c, 'w> {
    g: StableUnGraph<LazyVertex, LazyEdge>,
    kd: KdTree<2>,
    k: usize,
    ck: &'c Checker<'w>,
}

impl Lazy<'_, '_> {
    fn add(&mut self, p: Point2, checked: bool) -> NodeIndex {
        let found = self.kd.k_nearest(&[p.x, p.y], self.k);
        self.kd.insert([p.x, p.y]);
        let v = self.g.add_node(LazyVertex { p, checked });
        for (i, d) in found {
            let n = NodeIndex::new(i);
            if self.g.contains_node(n) {
                self.g.add_edge(
                    v,
                    n,
                    LazyEdge {
                        length: d,
                        checked: false,
                    },
                );
            }
        }
        v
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
                    self.g.remove_node(n);
                    valid = false;
                }
            }
        }
        if !valid {
            return false;
        }
        for w in nodes.windows(2) {
            let Some(e): Option<EdgeIndex> = self.g.find_edge(w[0], w[1]) else {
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

    fn astar(&self, s: NodeIndex, t: NodeIndex) -> Option<Vec<NodeIndex>> {
        let goal = self.g[t].p;
        petgraph::algo::astar(
            &self.g,
            s,
            |n| n == t,
            |e| e.weight().length,
            |n| (self.g[n].p - goal).norm(),
        )
        .map(|(_, p)| p)
    }
}

/// Lazy PRM: grows an unchecked roadmap in batches, searching and checking lazily between
/// batches; budget in iterations (samples drawn).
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
        g: StableUnGraph::default(),
        kd: KdTree::new(),
        k: params.k,
        ck: &ck,
    };
    let s = lz.add(start, true);
    let t = lz.add(goal, true);
    let mut used = 0u64;
    let mut batch = 50u64;
    loop {
        while let Some(nodes) = lz.astar(s, t) {
            if lz.validate(&nodes) {
                let path = nodes.iter().map(|&n| lz.g[n].p).collect();
                let stats = PlanStats {
                    iterations: used,
                    first_solution: used,
                    checks: ck.counts(),
                    vertices: lz.g.node_count(),
                };
                return Ok(Solution { path, stats });
            }
        }
        if used >= params.budget {
            return Err(PlanError::BudgetExhausted {
                budget: format!("{} iterations", params.budget),
            });
        }
        let n = batch.min(params.budget - used);
        for _ in 0..n {
            let p = sample_uniform(ws, &mut rng);
            lz.add(p, false);
        }
        used += n;
        batch = (batch * 2).min(1000);
    }
}
