//! PRM, the probabilistic roadmap (Kavraki et al. 1996): valid samples joined to their k
//! nearest neighbours by valid motions, in a petgraph graph searched by A*.

use super::kdtree::KdTree;
use super::sampling::{PlanStats, SamplingParams, Solution, sample_uniform};
use super::workspace2d::{Checker, Workspace2d};
use crate::error::PlanError;
use crate::math::Point2;
use petgraph::graph::{NodeIndex, UnGraph};
use petgraph::unionfind::UnionFind;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// A roadmap: positions in a petgraph graph (edge weights are lengths) and a k-d tree.
#[derive(Clone, Debug, Default)]
pub(crate) struct Roadmap {
    /// The graph; node `i` of the graph is point `i` of the k-d tree.
    pub(crate) graph: UnGraph<Point2, f64>,
    kd: KdTree<2>,
}

impl Roadmap {
    /// Adds a vertex (no edges).
    pub(crate) fn add_vertex(&mut self, p: Point2) -> NodeIndex {
        self.kd.insert([p.x, p.y]);
        self.graph.add_node(p)
    }

    /// Up to `k` vertices nearest to `p`, nearest first, excluding `p`'s own vertex `except`.
    #[must_use]
    pub(crate) fn k_nearest(&self, p: &Point2, k: usize, except: NodeIndex) -> Vec<NodeIndex> {
        self.kd
            .k_nearest(&[p.x, p.y], k + 1)
            .into_iter()
            .map(|(i, _)| NodeIndex::new(i))
            .filter(|&n| n != except)
            .take(k)
            .collect()
    }

    /// A* from `s` to `g`: the sequence of vertices, or `None`.
    #[must_use]
    pub(crate) fn astar(&self, s: NodeIndex, g: NodeIndex) -> Option<Vec<NodeIndex>> {
        let goal = self.graph[g];
        petgraph::algo::astar(
            &self.graph,
            s,
            |n| n == g,
            |e| *e.weight(),
            |n| (self.graph[n] - goal).norm(),
        )
        .map(|(_, p)| p)
    }
}

/// Builds a roadmap until the start and goal are connected, then returns the A* path;
/// budget in iterations (samples drawn).
pub fn plan_prm(
    ws: &Workspace2d,
    start: Point2,
    goal: Point2,
    params: &SamplingParams,
) -> Result<Solution, PlanError> {
    ws.check_endpoints(&start, &goal)?;
    let ck = Checker::new(ws);
    let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
    let mut map = Roadmap::default();
    let mut uf: UnionFind<usize> = UnionFind::new(0);
    let connect = |map: &mut Roadmap, uf: &mut UnionFind<usize>, p: Point2| {
        let v = map.add_vertex(p);
        uf.new_set();
        for n in map.k_nearest(&p, params.k, v) {
            let q = map.graph[n];
            if ck.motion_valid(&p, &q) {
                map.graph.add_edge(v, n, (p - q).norm());
                uf.union(v.index(), n.index());
            }
        }
        v
    };
    let s = connect(&mut map, &mut uf, start);
    let g = connect(&mut map, &mut uf, goal);
    for it in 0..=params.budget {
        if uf.equiv(s.index(), g.index()) {
            let nodes = map.astar(s, g).ok_or(PlanError::NoPath)?;
            let path = nodes.iter().map(|&n| map.graph[n]).collect();
            let stats = PlanStats {
                iterations: it,
                first_solution: it,
                checks: ck.counts(),
                vertices: map.graph.node_count(),
            };
            return Ok(Solution { path, stats });
        }
        if it == params.budget {
            break;
        }
        let p = sample_uniform(ws, &mut rng);
        if ck.point_valid(&p) {
            connect(&mut map, &mut uf, p);
        }
    }
    Err(PlanError::BudgetExhausted {
        budget: format!("{} iterations", params.budget),
    })
}
