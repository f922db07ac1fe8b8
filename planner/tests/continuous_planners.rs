//! Every continuous planner on a table of worlds: paths checked by an independent
//! fine-resolution sweep, seeded reproducibility, typed errors, visibility-graph optima and
//! RRT*'s monotone, converging cost.

mod continuous_common;

use continuous_common::{
    ALGOS, Algo, bench_world_exact, corridor_world, mixed_world, run, sweep_valid,
};
use readylog_planner::continuous::*;
use readylog_planner::math::{Point2, length_polyline2};
use readylog_planner::{Endpoint, PlanError};
use std::f64::consts::PI;

#[test]
fn every_path_passes_the_independent_sweep() {
    for (name, w) in [
        ("bench50", bench_world_exact()),
        ("corridor", corridor_world()),
        ("mixed", mixed_world()),
    ] {
        for &algo in ALGOS {
            for seed in 0..4 {
                let sol = run(algo, &w, seed, 200_000)
                    .unwrap_or_else(|e| panic!("{name} {algo:?} seed {seed}: {e}"));
                assert_eq!(sol.path.first(), Some(&w.start), "{name} {algo:?}");
                assert_eq!(sol.path.last(), Some(&w.goal), "{name} {algo:?}");
                if let Err(at) = sweep_valid(&w.workspace, &sol.path) {
                    panic!("{name} {algo:?} seed {seed}: path collides at {at:?}");
                }
            }
        }
    }
}

#[test]
fn no_planner_beats_the_visibility_graph() {
    for w in [bench_world_exact(), corridor_world(), mixed_world()] {
        let best = plan_visgraph(&w.workspace, w.start, w.goal, &VisGraphParams::default())
            .unwrap()
            .length();
        // The visibility graph is optimal among circumscribed polygons (64 sides), at most a
        // factor 1/cos(pi/64) above the true optimum.
        let floor = best * (PI / 64.0).cos() - 1e-9;
        for &algo in ALGOS {
            let len = run(algo, &w, 3, 200_000).unwrap().length();
            assert!(
                len >= floor,
                "{algo:?} length {len} below the optimum {best}"
            );
        }
    }
}

#[test]
fn seeded_runs_are_reproducible_bit_for_bit() {
    let w = bench_world_exact();
    for &algo in ALGOS {
        let a = run(algo, &w, 42, 200_000).unwrap();
        let b = run(algo, &w, 42, 200_000).unwrap();
        assert_eq!(a, b, "{algo:?}");
    }
    let a = run(Algo::Rrt, &w, 1, 200_000).unwrap();
    let b = run(Algo::Rrt, &w, 2, 200_000).unwrap();
    assert_ne!(a.path, b.path, "different seeds should explore differently");
}

#[test]
fn bad_endpoints_are_typed_errors_for_every_planner() {
    let base = mixed_world();
    let blocked = base.workspace.circles[0].center;
    for &algo in ALGOS {
        let mut w = base.clone();
        w.start = blocked;
        assert_eq!(
            run(algo, &w, 1, 1000),
            Err(PlanError::InCollision(Endpoint::Start)),
            "{algo:?}"
        );
        let mut w = base.clone();
        w.goal = Point2::new(200.0, 5.0);
        assert_eq!(
            run(algo, &w, 1, 1000),
            Err(PlanError::OutsideBounds(Endpoint::Goal)),
            "{algo:?}"
        );
        let mut w = base.clone();
        w.goal = Point2::new(f64::NAN, 5.0);
        assert_eq!(
            run(algo, &w, 1, 1000),
            Err(PlanError::OutsideBounds(Endpoint::Goal)),
            "{algo:?}"
        );
    }
}

#[test]
fn an_enclosed_goal_exhausts_the_budget_or_has_no_path() {
    // The goal sits in a box of four walls.
    let wall = |x0: f64, y0: f64, x1: f64, y1: f64| {
        Polygon::new(&[
            Point2::new(x0, y0),
            Point2::new(x1, y0),
            Point2::new(x1, y1),
            Point2::new(x0, y1),
        ])
        .unwrap()
    };
    let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(20.0, 20.0), 0.2)
        .with_polygon(wall(10.0, 10.0, 16.0, 11.0))
        .with_polygon(wall(10.0, 15.0, 16.0, 16.0))
        .with_polygon(wall(10.0, 10.0, 11.0, 16.0))
        .with_polygon(wall(15.0, 10.0, 16.0, 16.0));
    let w = World2d {
        workspace: ws,
        start: Point2::new(2.0, 2.0),
        goal: Point2::new(13.0, 13.0),
    };
    for &algo in ALGOS {
        let got = run(algo, &w, 1, 1000);
        let want = if algo == Algo::VisGraph {
            PlanError::NoPath
        } else {
            PlanError::BudgetExhausted {
                budget: "1000 iterations".into(),
            }
        };
        assert_eq!(got, Err(want), "{algo:?}");
    }
}

fn square(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
    Polygon::new(&[
        Point2::new(x0, y0),
        Point2::new(x1, y0),
        Point2::new(x1, y1),
        Point2::new(x0, y1),
    ])
    .unwrap()
}

fn vis_len(ws: &Workspace2d, s: Point2, g: Point2, reduced: bool) -> f64 {
    let p = VisGraphParams {
        reduced,
        ..VisGraphParams::default()
    };
    plan_visgraph(ws, s, g, &p).unwrap().length()
}

#[test]
fn visibility_graph_known_optima() {
    let open = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(10.0, 10.0), 0.0);
    let (s, g) = (Point2::new(1.0, 2.0), Point2::new(9.0, 8.0));
    assert!((vis_len(&open, s, g, true) - 10.0).abs() < 1e-9);

    // Around a square, point robot: over the two top corners.
    let sq = open.clone().with_polygon(square(4.0, 4.0, 6.0, 6.0));
    let (s, g) = (Point2::new(0.0, 5.5), Point2::new(10.0, 5.5));
    let want = 2.0 * (16.0f64 + 0.25).sqrt() + 2.0;
    for reduced in [true, false] {
        assert!(
            (vis_len(&sq, s, g, reduced) - want).abs() < 1e-5,
            "reduced {reduced}"
        );
    }

    // A wall with two gaps: the path bends through the nearer one's corners.
    let wall = open
        .clone()
        .with_polygon(square(4.0, 0.0, 5.0, 3.0))
        .with_polygon(square(4.0, 4.0, 5.0, 8.0))
        .with_polygon(square(4.0, 9.0, 5.0, 10.0));
    let (s, g) = (Point2::new(1.0, 6.0), Point2::new(9.0, 6.0));
    // Through the gap at y in (8, 9): corners (4, 8) and (5, 8).
    let want = (9.0f64 + 4.0).sqrt() + 1.0 + (16.0f64 + 4.0).sqrt();
    assert!((vis_len(&wall, s, g, true) - want).abs() < 1e-5);

    // Around a circle of radius 3, point robot: two tangents and an arc.
    let circ = Workspace2d::new(Point2::new(-12.0, -12.0), Point2::new(12.0, 12.0), 0.0)
        .with_circle(Point2::new(0.0, 0.0), 3.0);
    let around = |r: f64| 2.0 * (100.0 - r * r).sqrt() + r * (PI - 2.0 * (r / 10.0).acos());
    let got = vis_len(&circ, Point2::new(-10.0, 0.0), Point2::new(10.0, 0.0), true);
    assert!(
        got >= around(3.0) - 1e-9 && got <= around(3.0 / (PI / 64.0).cos()) + 1e-6,
        "{got}"
    );

    // A disc robot of radius 1 around a 2x2 square: tangents, two quarter-ish arcs, an edge.
    let mut disc = sq.clone();
    disc.robot_radius = 1.0;
    let (s, g) = (Point2::new(1.0, 5.0), Point2::new(9.0, 5.0));
    // From (1,5) to the corner circle at (4,6): distance sqrt(10), tangent 3, arc angle
    // atan(1/3) + asin(1/sqrt(10)).
    let arc = (1.0f64 / 3.0).atan() + (1.0 / 10.0f64.sqrt()).asin();
    let want = 2.0 * (3.0 + arc) + 2.0;
    let got = vis_len(&disc, s, g, true);
    assert!(got >= want - 1e-9 && got <= want + 0.01, "{got} vs {want}");
}

#[test]
fn reduced_and_full_visibility_graphs_agree() {
    for w in [corridor_world(), mixed_world()] {
        let a = vis_len(&w.workspace, w.start, w.goal, true);
        let b = vis_len(&w.workspace, w.start, w.goal, false);
        assert!((a - b).abs() < 1e-7, "reduced {a} full {b}");
    }
}

#[test]
fn rrt_star_cost_never_increases_and_approaches_the_optimum() {
    let w = bench_world_exact();
    let opt = vis_len(&w.workspace, w.start, w.goal, true);
    let mut last = f64::INFINITY;
    for budget in [1000u64, 2000, 4000, 8000, 16000] {
        let sol = plan_rrt_star(
            &w.workspace,
            w.start,
            w.goal,
            &SamplingParams::new(5, budget),
        )
        .unwrap();
        let len = length_polyline2(&sol.path);
        assert!(len <= last + 1e-9, "budget {budget}: {len} after {last}");
        last = len;
    }
    assert!(
        last / opt < 1.03,
        "RRT* at 16000 iterations: {last} vs optimum {opt}"
    );
    let mut trace = Vec::new();
    let _ = plan_rrt_star_observed(
        &w.workspace,
        w.start,
        w.goal,
        &SamplingParams::new(9, 4000),
        &mut |p| {
            trace.push(p.best);
            true
        },
    );
    let costs: Vec<f64> = trace.iter().flatten().copied().collect();
    assert!(!costs.is_empty());
    assert!(
        costs.windows(2).all(|c| c[1] <= c[0]),
        "the observed best cost rose"
    );
    let mut seen = 0;
    let stopped = plan_rrt_star_observed(
        &w.workspace,
        w.start,
        w.goal,
        &SamplingParams::new(9, 4000),
        &mut |_| {
            seen += 1;
            seen < 10
        },
    );
    assert_eq!(seen, 10, "the observer stops the search");
    assert!(stopped.is_err() || stopped.unwrap().stats.iterations == 10);
}
