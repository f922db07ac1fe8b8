//! What the sampling planners share: parameters, the solution type, a seeded uniform
//! sampler, steering, and a tree of states with a k-d tree for nearest neighbours.

use super::kdtree::KdTree;
use super::workspace2d::{CheckCounts, Workspace2d};
use crate::math::Point2;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// Parameters of the sampling planners (RRT, RRT-Connect, RRT*, PRM, lazy PRM).
#[derive(Clone, Debug, PartialEq)]
pub struct SamplingParams {
    /// Seed of the planner's ChaCha8 random generator. Default 1.
    pub seed: u64,
    /// The budget in iterations (one random sample each). Default 100 000.
    pub budget: u64,
    /// Longest tree edge; 0 means a fifth of the bounds' diagonal (OMPL's default). Default 0.
    pub range: f64,
    /// Probability of sampling the goal itself (RRT, RRT*). Default 0.05.
    pub goal_bias: f64,
    /// Neighbours each new roadmap vertex is joined to (PRM: 10, lazy PRM: 10). Default 10.
    pub k: usize,
}

impl Default for SamplingParams {
    fn default() -> Self {
        SamplingParams {
            seed: 1,
            budget: 100_000,
            range: 0.0,
            goal_bias: 0.05,
            k: 10,
        }
    }
}

impl SamplingParams {
    /// The default parameters with the given seed and budget.
    #[must_use]
    pub fn new(seed: u64, budget: u64) -> Self {
        SamplingParams {
            seed,
            budget,
            ..SamplingParams::default()
        }
    }

    /// The range in use for a workspace (resolving 0 to a fifth of the diagonal).
    #[must_use]
    pub(crate) fn range_for(&self, ws: &Workspace2d) -> f64 {
        if self.range > 0.0 {
            self.range
        } else {
            0.2 * (ws.max - ws.min).norm()
        }
    }
}

/// Counters a planner reports with its path.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PlanStats {
    /// Iterations used (samples drawn).
    pub iterations: u64,
    /// The iteration at which the first solution was found.
    pub(crate) first_solution: u64,
    /// Validity checks made.
    pub checks: CheckCounts,
    /// Vertices in the tree(s) or roadmap at the end.
    pub vertices: usize,
}

/// A collision-free path from the start to the goal with the planner's counters.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The waypoints, from the start to the goal.
    pub path: Vec<Point2>,
    /// The planner's counters.
    pub stats: PlanStats,
}

impl Solution {
    /// The path's Euclidean length.
    #[must_use]
    pub fn length(&self) -> f64 {
        crate::math::length_polyline2(&self.path)
    }
}

/// A uniform sample of robot positions inside the bounds.
#[must_use]
pub(crate) fn sample_uniform(ws: &Workspace2d, rng: &mut ChaCha8Rng) -> Point2 {
    let r = ws.robot_radius;
    let (lo, hi) = (ws.min.x + r, ws.max.x - r);
    let (lo_y, hi_y) = (ws.min.y + r, ws.max.y - r);
    Point2::new(
        lo + (hi - lo) * rng.random::<f64>(),
        lo_y + (hi_y - lo_y) * rng.random::<f64>(),
    )
}

/// The point at most `range` from `from` towards `to` (`to` itself when it is closer).
#[must_use]
pub(crate) fn steer(from: &Point2, to: &Point2, range: f64) -> Point2 {
    let d = to - from;
    let n = d.norm();
    if n <= range {
        *to
    } else {
        from + d * (range / n)
    }
}

/// A tree of positions: each vertex knows its parent (the root is its own parent).
#[derive(Clone, Debug, Default)]
pub(crate) struct Tree {
    kd: KdTree<2>,
    parent: Vec<usize>,
}

impl Tree {
    /// A tree with one vertex, the root.
    #[must_use]
    pub(crate) fn new(root: Point2) -> Self {
        let mut t = Tree::default();
        t.kd.insert([root.x, root.y]);
        t.parent.push(0);
        t
    }

    /// Adds a vertex under `parent` and returns its index.
    pub(crate) fn add(&mut self, p: Point2, parent: usize) -> usize {
        self.parent.push(parent);
        self.kd.insert([p.x, p.y])
    }

    /// The number of vertices.
    #[must_use]
    pub(crate) fn len(&self) -> usize {
        self.parent.len()
    }

    /// The position of vertex `i`.
    #[must_use]
    pub(crate) fn point(&self, i: usize) -> Point2 {
        let p = self.kd.point(i);
        Point2::new(p[0], p[1])
    }

    /// The parent of vertex `i`.
    #[must_use]
    pub(crate) fn parent(&self, i: usize) -> usize {
        self.parent[i]
    }

    /// Re-parents vertex `i`.
    pub(crate) fn set_parent(&mut self, i: usize, parent: usize) {
        self.parent[i] = parent;
    }

    /// The vertex nearest to `q`.
    #[must_use]
    pub(crate) fn nearest(&self, q: &Point2) -> usize {
        self.kd.nearest(&[q.x, q.y]).map_or(0, |(i, _)| i)
    }

    /// Up to `k` vertices nearest to `q`, nearest first.
    #[must_use]
    pub(crate) fn k_nearest(&self, q: &Point2, k: usize) -> Vec<usize> {
        self.kd
            .k_nearest(&[q.x, q.y], k)
            .into_iter()
            .map(|(i, _)| i)
            .collect()
    }

    /// The path from the root to vertex `i`.
    #[must_use]
    pub(crate) fn path_to(&self, mut i: usize) -> Vec<Point2> {
        let mut out = vec![self.point(i)];
        while self.parent[i] != i {
            i = self.parent[i];
            out.push(self.point(i));
        }
        out.reverse();
        out
    }
}
