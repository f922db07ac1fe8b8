//! Shared by the continuous-planning tests: worlds, a planner table and an independent
//! fine-resolution collision sweep that does not use the planner crate's checks.

// Each test binary uses only some of these helpers; the rest would warn as dead code.
#![allow(dead_code)]

use readylog_planner::PlanError;
use readylog_planner::continuous::*;
use readylog_planner::math::Point2;
use std::path::Path;

/// The planners under test.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Algo {
    Rrt,
    RrtConnect,
    RrtStar,
    Prm,
    LazyPrm,
    VisGraph,
}

pub const ALGOS: &[Algo] = &[
    Algo::Rrt,
    Algo::RrtConnect,
    Algo::RrtStar,
    Algo::Prm,
    Algo::LazyPrm,
    Algo::VisGraph,
];

/// Runs one planner; RRT* runs at most 3000 iterations (it always uses its whole budget).
pub fn run(algo: Algo, w: &World2d, seed: u64, budget: u64) -> Result<Solution, PlanError> {
    let p = SamplingParams::new(seed, budget);
    let (ws, s, g) = (&w.workspace, w.start, w.goal);
    match algo {
        Algo::Rrt => plan_rrt(ws, s, g, &p),
        Algo::RrtConnect => plan_rrt_connect(ws, s, g, &p),
        Algo::RrtStar => plan_rrt_star(ws, s, g, &SamplingParams::new(seed, budget.min(3000))),
        Algo::Prm => plan_prm(ws, s, g, &p),
        Algo::LazyPrm => plan_lazy_prm(ws, s, g, &p),
        Algo::VisGraph => plan_visgraph(ws, s, g, &VisGraphParams::default()),
    }
}

/// The saved benchmark world with exact motion checks.
pub fn bench_world_exact() -> World2d {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/worlds/bench50.toml");
    let mut w = load_world(&path).unwrap();
    w.workspace.motion = MotionCheck::Exact;
    w
}

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
    Polygon::new(&[
        Point2::new(x0, y0),
        Point2::new(x1, y0),
        Point2::new(x1, y1),
        Point2::new(x0, y1),
    ])
    .unwrap()
}

/// Walls with staggered gaps for a disc robot of radius 0.5.
pub fn corridor_world() -> World2d {
    let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(30.0, 20.0), 0.5)
        .with_polygon(rect(6.0, 0.0, 7.0, 15.0))
        .with_polygon(rect(13.0, 5.0, 14.0, 20.0))
        .with_polygon(rect(20.0, 0.0, 21.0, 15.0))
        .with_circle(Point2::new(25.0, 10.0), 2.0);
    World2d {
        workspace: ws,
        start: Point2::new(2.0, 2.0),
        goal: Point2::new(28.0, 2.0),
    }
}

/// Circles, triangles and a pentagon, robot radius 0.3.
pub fn mixed_world() -> World2d {
    let tri = |a: (f64, f64), b: (f64, f64), c: (f64, f64)| {
        Polygon::new(&[
            Point2::new(a.0, a.1),
            Point2::new(b.0, b.1),
            Point2::new(c.0, c.1),
        ])
        .unwrap()
    };
    let pent: Vec<Point2> = (0..5)
        .map(|i| {
            let t = std::f64::consts::TAU * f64::from(i) / 5.0;
            Point2::new(14.0 + 3.0 * t.cos(), 6.0 + 3.0 * t.sin())
        })
        .collect();
    let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(20.0, 20.0), 0.3)
        .with_circle(Point2::new(5.0, 5.0), 2.0)
        .with_circle(Point2::new(10.0, 12.0), 3.0)
        .with_circle(Point2::new(15.0, 16.0), 1.5)
        .with_polygon(tri((2.0, 10.0), (7.0, 11.0), (3.0, 16.0)))
        .with_polygon(tri((8.0, 2.0), (12.0, 1.0), (11.0, 7.0)))
        .with_polygon(Polygon::new(&pent).unwrap());
    World2d {
        workspace: ws,
        start: Point2::new(1.0, 1.0),
        goal: Point2::new(19.0, 19.0),
    }
}

/// The distance from `p` to a convex polygon given by its vertices, computed here from
/// first principles (0 inside).
fn distance_point_convex(p: &Point2, v: &[Point2]) -> f64 {
    let n = v.len();
    let area: f64 = (0..n)
        .map(|i| v[i].x * v[(i + 1) % n].y - v[(i + 1) % n].x * v[i].y)
        .sum();
    let sign = area.signum();
    let inside = (0..n).all(|i| {
        let (a, b) = (v[i], v[(i + 1) % n]);
        sign * ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) >= 0.0
    });
    if inside {
        return 0.0;
    }
    (0..n)
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % n]);
            let (dx, dy) = (b.x - a.x, b.y - a.y);
            let t = (((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
            ((p.x - a.x - t * dx).powi(2) + (p.y - a.y - t * dy).powi(2)).sqrt()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Samples the path every 0.005 units and checks the disc at each sample against the bounds
/// and every obstacle; returns the first colliding sample.
pub fn sweep_valid(ws: &Workspace2d, path: &[Point2]) -> Result<(), Point2> {
    let r = ws.robot_radius;
    let ok = |p: Point2| {
        let inb = p.x >= ws.min.x + r - 1e-12
            && p.x <= ws.max.x - r + 1e-12
            && p.y >= ws.min.y + r - 1e-12
            && p.y <= ws.max.y - r + 1e-12;
        inb && ws.circles.iter().all(|c| {
            ((p.x - c.center.x).powi(2) + (p.y - c.center.y).powi(2)).sqrt() > c.radius + r
        }) && ws
            .polygons
            .iter()
            .all(|poly| distance_point_convex(&p, poly.vertices()) > r)
    };
    for seg in path.windows(2) {
        let (a, b) = (seg[0], seg[1]);
        let n = (((b - a).norm()) / 0.005).ceil().max(1.0) as usize;
        for i in 0..=n {
            let p = a + (b - a) * (i as f64 / n as f64);
            if !ok(p) {
                return Err(p);
            }
        }
    }
    Ok(())
}
