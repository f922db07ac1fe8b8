//! The real-time multirotor method (after lazy-PRM planners for drones): a probabilistic
//! graph sampled once without regard to obstacles, each query searched by A* with an
//! artificial-field cost that prefers clearance, edges checked lazily, then shortened.

use super::kdtree::KdTree;
use super::workspace3d::Workspace3d;
use crate::error::PlanError;
use crate::math::{Point3, length_polyline3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashSet};

/// Parameters of the roadmap and its queries.
#[derive(Clone, Debug, PartialEq)]
pub struct MultirotorParams {
    /// Seed of the ChaCha8 generator. Default 1.
    pub seed: u64,
    /// Vertices sampled once, uniformly in the bounds, ignoring obstacles. Default 3 000.
    pub samples: usize,
    /// Neighbours each vertex is joined to. Default 12.
    pub k: usize,
    /// Weight of the clearance field in an edge's cost. Default 2.
    pub field_weight: f64,
    /// Clearance (beyond the robot radius) below which the field rises. Default 3.
    pub influence: f64,
    /// A* searches allowed per query (each one followed by lazy checks). Default 1 000.
    pub budget: u64,
}

impl Default for MultirotorParams {
    fn default() -> Self {
        MultirotorParams {
            seed: 1,
            samples: 3_000,
            k: 12,
            field_weight: 2.0,
            influence: 3.0,
            budget: 1_000,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Status {
    Unknown,
    Valid,
    Invalid,
}

#[derive(Clone, Debug)]
struct Edge {
    a: usize,
    b: usize,
    length: f64,
    status: Status,
}

/// A roadmap sampled once; queries check and prune it lazily, and keep their endpoints.
#[derive(Clone, Debug)]
pub struct Roadmap3d {
    pts: Vec<Point3>,
    /// A vertex's field value once its clearance is known; `None` while unchecked.
    field: Vec<Option<f64>>,
    vertex: Vec<Status>,
    edges: Vec<Edge>,
    adj: Vec<Vec<usize>>,
    kd: KdTree<3>,
    params: MultirotorParams,
}

/// A planned 3D path.
#[derive(Clone, Debug, PartialEq)]
pub struct Path3 {
    /// The A* path through the roadmap, start to goal.
    pub raw: Vec<Point3>,
    /// The path after greedy shortening.
    pub shortened: Vec<Point3>,
    /// A* searches this query needed.
    pub searches: u64,
}

impl Path3 {
    /// The shortened path's length.
    #[must_use]
    pub fn length(&self) -> f64 {
        length_polyline3(&self.shortened)
    }
}

impl Roadmap3d {
    /// Samples the roadmap in the workspace's bounds (obstacles are not looked at).
    #[must_use]
    pub fn build(ws: &Workspace3d, params: &MultirotorParams) -> Self {
        let mut rng = ChaCha8Rng::seed_from_u64(params.seed);
        let mut map = Roadmap3d {
            pts: Vec::new(),
            field: Vec::new(),
            vertex: Vec::new(),
            edges: Vec::new(),
            adj: Vec::new(),
            kd: KdTree::new(),
            params: params.clone(),
        };
        let r = ws.robot_radius;
        for _ in 0..params.samples {
            let p = Point3::new(
                rng.random_range(ws.min.x + r..=ws.max.x - r),
                rng.random_range(ws.min.y + r..=ws.max.y - r),
                rng.random_range(ws.min.z + r..=ws.max.z - r),
            );
            map.add_vertex(p);
        }
        map
    }

    /// The number of vertices.
    #[must_use]
    pub fn len(&self) -> usize {
        self.pts.len()
    }

    /// True when the roadmap has no vertex.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.pts.is_empty()
    }

    fn add_vertex(&mut self, p: Point3) -> usize {
        let near = self.kd.k_nearest(&[p.x, p.y, p.z], self.params.k);
        let v = self.kd.insert([p.x, p.y, p.z]);
        self.pts.push(p);
        self.field.push(None);
        self.vertex.push(Status::Unknown);
        self.adj.push(Vec::new());
        let mut seen = HashSet::new();
        for (n, d) in near {
            if self.vertex[n] != Status::Invalid && seen.insert(n) {
                let e = self.edges.len();
                self.edges.push(Edge {
                    a: v,
                    b: n,
                    length: d,
                    status: Status::Unknown,
                });
                self.adj[v].push(e);
                self.adj[n].push(e);
            }
        }
        v
    }

    /// Checks a vertex (once) and returns its field value, `None` if it is in collision.
    fn field_at(&mut self, ws: &Workspace3d, v: usize) -> Option<f64> {
        if self.vertex[v] == Status::Unknown {
            let p = self.pts[v];
            if ws.point_valid(&p) {
                let c = ws.clearance(&p) - ws.robot_radius;
                let f = (1.0 - c / self.params.influence).max(0.0);
                self.field[v] = Some(f * f);
                self.vertex[v] = Status::Valid;
            } else {
                self.vertex[v] = Status::Invalid;
            }
        }
        self.field[v]
    }

    fn astar(&mut self, ws: &Workspace3d, s: usize, t: usize) -> Option<Vec<usize>> {
        let n = self.pts.len();
        let mut g = vec![f64::INFINITY; n];
        let mut parent = vec![usize::MAX; n];
        let mut closed = vec![false; n];
        let mut open = BinaryHeap::new();
        let h = |p: &Point3| (p - self.pts[t]).norm();
        g[s] = 0.0;
        open.push((Reverse(Key(h(&self.pts[s]))), s));
        while let Some((_, u)) = open.pop() {
            if closed[u] {
                continue;
            }
            closed[u] = true;
            if u == t {
                let mut path = vec![t];
                let mut x = t;
                while x != s {
                    x = parent[x];
                    path.push(x);
                }
                path.reverse();
                return Some(path);
            }
            let Some(fu) = self.field_at(ws, u) else {
                continue;
            };
            for i in 0..self.adj[u].len() {
                let e = self.adj[u][i];
                if self.edges[e].status == Status::Invalid {
                    continue;
                }
                let v = if self.edges[e].a == u {
                    self.edges[e].b
                } else {
                    self.edges[e].a
                };
                if closed[v] {
                    continue;
                }
                let Some(fv) = self.field_at(ws, v) else {
                    continue;
                };
                let w = self.params.field_weight;
                let c = g[u] + self.edges[e].length * (1.0 + w * 0.5 * (fu + fv));
                if c < g[v] {
                    g[v] = c;
                    parent[v] = u;
                    open.push((Reverse(Key(c + (self.pts[v] - self.pts[t]).norm())), v));
                }
            }
        }
        None
    }

    /// Plans from `start` to `goal`: A* over the roadmap, lazy edge checks (an invalid edge
    /// is removed and A* runs again), then greedy shortening.
    pub fn query(
        &mut self,
        ws: &Workspace3d,
        start: Point3,
        goal: Point3,
    ) -> Result<Path3, PlanError> {
        ws.check_endpoints(&start, &goal)?;
        let s = self.add_vertex(start);
        let t = self.add_vertex(goal);
        for search in 1..=self.params.budget {
            let Some(nodes) = self.astar(ws, s, t) else {
                return Err(PlanError::NoPath);
            };
            let mut valid = true;
            for w in nodes.windows(2) {
                let e = self.adj[w[0]].iter().copied().find(|&e| {
                    let ed = &self.edges[e];
                    ed.status != Status::Invalid
                        && ((ed.a == w[0] && ed.b == w[1]) || (ed.a == w[1] && ed.b == w[0]))
                });
                let Some(e) = e else {
                    return Err(PlanError::NoPath);
                };
                if self.edges[e].status == Status::Unknown {
                    let ok = ws.segment_valid(&self.pts[w[0]], &self.pts[w[1]]);
                    self.edges[e].status = if ok { Status::Valid } else { Status::Invalid };
                    if !ok {
                        valid = false;
                        break;
                    }
                }
            }
            if valid {
                let raw: Vec<Point3> = nodes.iter().map(|&v| self.pts[v]).collect();
                let shortened = shorten(ws, &raw);
                return Ok(Path3 {
                    raw,
                    shortened,
                    searches: search,
                });
            }
        }
        Err(PlanError::BudgetExhausted {
            budget: format!("{} searches", self.params.budget),
        })
    }
}

/// Joins the farthest visible waypoint from each waypoint in turn.
#[must_use]
pub(crate) fn shorten(ws: &Workspace3d, path: &[Point3]) -> Vec<Point3> {
    if path.len() < 3 {
        return path.to_vec();
    }
    let mut out = vec![path[0]];
    let mut i = 0;
    while i + 1 < path.len() {
        let mut j = path.len() - 1;
        while j > i + 1 && !ws.segment_valid(&path[i], &path[j]) {
            j -= 1;
        }
        out.push(path[j]);
        i = j;
    }
    out
}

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
