//! The visibility graph (Lozano-Pérez and Wesley 1979) among inflated convex obstacles, and
//! its reduced form keeping only supporting (bitangent) edges; shortest paths by A*.
//!
//! Obstacles are grown by the robot's radius and replaced by circumscribed polygons: a circle
//! by a regular polygon of `circle_sides` sides, a polygon's corners by arcs of tangent
//! segments at most `2 pi / circle_sides` apart. Each replacement contains the true grown
//! obstacle, so the returned path is valid and its length is the exact optimum among the
//! replacements: at most a factor `1 / cos(pi / circle_sides)` above the true optimum.

use super::sampling::{PlanStats, Solution};
use super::workspace2d::Workspace2d;
use crate::error::PlanError;
use crate::math::{Point2, Vector2};
use petgraph::graph::{NodeIndex, UnGraph};
use std::f64::consts::{PI, TAU};

/// Parameters of the visibility graph.
#[derive(Clone, Debug, PartialEq)]
pub struct VisGraphParams {
    /// Sides of the polygon that replaces a circle (and of each corner's arcs). Default 64.
    pub circle_sides: usize,
    /// Keep only bitangent edges (the reduced visibility graph). Default true.
    pub reduced: bool,
    /// Extra growth of every obstacle so the path keeps a positive clearance. Default 1e-7.
    pub margin: f64,
}

impl Default for VisGraphParams {
    fn default() -> Self {
        VisGraphParams {
            circle_sides: 64,
            reduced: true,
            margin: 1e-7,
        }
    }
}

/// A counter-clockwise convex polygon with its outward unit normals and bounding box.
struct Hull {
    pts: Vec<Point2>,
    normals: Vec<Vector2>,
    lo: Point2,
    hi: Point2,
}

impl Hull {
    fn new(pts: Vec<Point2>) -> Self {
        let n = pts.len();
        let normals = (0..n)
            .map(|i| {
                let d = pts[(i + 1) % n] - pts[i];
                Vector2::new(d.y, -d.x).normalize()
            })
            .collect();
        let lo = Point2::new(
            pts.iter().map(|p| p.x).fold(f64::INFINITY, f64::min),
            pts.iter().map(|p| p.y).fold(f64::INFINITY, f64::min),
        );
        let hi = Point2::new(
            pts.iter().map(|p| p.x).fold(f64::NEG_INFINITY, f64::max),
            pts.iter().map(|p| p.y).fold(f64::NEG_INFINITY, f64::max),
        );
        Hull {
            pts,
            normals,
            lo,
            hi,
        }
    }

    /// True when the open segment from `a` to `b` passes through the polygon's interior.
    fn blocks(&self, a: &Point2, b: &Point2) -> bool {
        const EPS: f64 = 1e-9;
        if a.x.max(b.x) < self.lo.x
            || a.x.min(b.x) > self.hi.x
            || a.y.max(b.y) < self.lo.y
            || a.y.min(b.y) > self.hi.y
        {
            return false;
        }
        let d = b - a;
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for (q, n) in self.pts.iter().zip(&self.normals) {
            let f0 = n.dot(&(a - q)) + EPS;
            let fd = n.dot(&d);
            if fd.abs() < 1e-15 {
                if f0 >= 0.0 {
                    return false;
                }
            } else if fd > 0.0 {
                t1 = t1.min(-f0 / fd);
            } else {
                t0 = t0.max(-f0 / fd);
            }
            if t1 - t0 <= 1e-12 {
                return false;
            }
        }
        true
    }

    fn contains_strictly(&self, p: &Point2) -> bool {
        self.pts
            .iter()
            .zip(&self.normals)
            .all(|(q, n)| n.dot(&(p - q)) < -1e-9)
    }
}

fn dir(theta: f64) -> Vector2 {
    Vector2::new(theta.cos(), theta.sin())
}

fn inflate(ws: &Workspace2d, p: &VisGraphParams) -> Vec<Hull> {
    let sides = p.circle_sides.max(3);
    let r = ws.robot_radius + p.margin;
    let mut out = Vec::new();
    for c in &ws.circles {
        let big = (c.radius + r) / (PI / sides as f64).cos();
        out.push(Hull::new(
            (0..sides)
                .map(|i| c.center + dir(TAU * i as f64 / sides as f64) * big)
                .collect(),
        ));
    }
    let step = TAU / sides as f64;
    for poly in &ws.polygons {
        let v = poly.vertices();
        let n = v.len();
        let normal = |i: usize| {
            let d = v[(i + 1) % n] - v[i];
            Vector2::new(d.y, -d.x).normalize()
        };
        let mut pts = Vec::new();
        for (i, corner) in v.iter().enumerate() {
            let (n1, n2) = (normal((i + n - 1) % n), normal(i));
            let th1 = n1.y.atan2(n1.x);
            // The turn in (0, 2 pi]: computed, not looped to, so no number can keep it going.
            let turn = (n2.y.atan2(n2.x) - th1).rem_euclid(TAU);
            let turn = if turn > 0.0 { turn } else { TAU };
            let m = (turn / step).ceil().max(1.0) as usize;
            let delta = turn / m as f64;
            let reach = r / (delta / 2.0).cos();
            for j in 0..m {
                pts.push(corner + dir(th1 + (j as f64 + 0.5) * delta) * reach);
            }
        }
        out.push(Hull::new(pts));
    }
    out
}

/// The graph over the start, the goal and the obstacles' corners.
struct Vis {
    pts: Vec<Point2>,
    /// For a corner, its hull and index in that hull; `None` for the start and goal.
    owner: Vec<Option<(usize, usize)>>,
}

fn supports(h: &Hull, i: usize, other: &Point2) -> bool {
    let n = h.pts.len();
    let u = h.pts[i];
    let d = other - u;
    let a = d.perp(&(h.pts[(i + n - 1) % n] - u));
    let b = d.perp(&(h.pts[(i + 1) % n] - u));
    let tol = 1e-9 * d.norm();
    (a >= -tol && b >= -tol) || (a <= tol && b <= tol)
}

/// Plans the shortest path in the (reduced) visibility graph; no budget (the construction is
/// bounded by the number of corners squared times the number of obstacles).
pub fn plan_visgraph(
    ws: &Workspace2d,
    start: Point2,
    goal: Point2,
    params: &VisGraphParams,
) -> Result<Solution, PlanError> {
    ws.check_endpoints(&start, &goal)?;
    let hulls = inflate(ws, params);
    let r = ws.robot_radius;
    let inside_bounds = |p: &Point2| {
        p.x >= ws.min.x + r && p.x <= ws.max.x - r && p.y >= ws.min.y + r && p.y <= ws.max.y - r
    };
    let mut vis = Vis {
        pts: vec![start, goal],
        owner: vec![None, None],
    };
    for (hi, h) in hulls.iter().enumerate() {
        for (i, p) in h.pts.iter().enumerate() {
            let free = inside_bounds(p)
                && hulls
                    .iter()
                    .enumerate()
                    .all(|(o, g)| o == hi || !g.contains_strictly(p));
            if free {
                vis.pts.push(*p);
                vis.owner.push(Some((hi, i)));
            }
        }
    }
    let mut graph: UnGraph<Point2, f64> = UnGraph::with_capacity(vis.pts.len(), 0);
    for p in &vis.pts {
        graph.add_node(*p);
    }
    let mut checks = 0u64;
    let n = vis.pts.len();
    for a in 0..n {
        for b in (a + 1)..n {
            let (pa, pb) = (vis.pts[a], vis.pts[b]);
            if params.reduced {
                let ok_a = vis.owner[a].is_none_or(|(h, i)| supports(&hulls[h], i, &pb));
                if !ok_a || !vis.owner[b].is_none_or(|(h, i)| supports(&hulls[h], i, &pa)) {
                    continue;
                }
            }
            checks += 1;
            if hulls.iter().all(|h| !h.blocks(&pa, &pb)) {
                graph.add_edge(NodeIndex::new(a), NodeIndex::new(b), (pb - pa).norm());
            }
        }
    }
    let (s, g) = (NodeIndex::new(0), NodeIndex::new(1));
    let (_, nodes) = petgraph::algo::astar(
        &graph,
        s,
        |x| x == g,
        |e| *e.weight(),
        |x| (graph[x] - goal).norm(),
    )
    .ok_or(PlanError::NoPath)?;
    let path = nodes.iter().map(|&x| graph[x]).collect();
    let stats = PlanStats {
        checks: super::CheckCounts {
            points: 0,
            motions: checks,
        },
        vertices: graph.node_count(),
        ..PlanStats::default()
    };
    Ok(Solution { path, stats })
}
