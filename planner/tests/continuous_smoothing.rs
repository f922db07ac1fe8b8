//! Shortcut smoothing and cubic splines: never longer, same endpoints, collision-free by the
//! independent sweep, curvature within the limit, seeded.

mod continuous_common;

use continuous_common::{
    ALGOS, Algo, bench_world_exact, corridor_world, mixed_world, run, sweep_valid,
};
use readylog_planner::continuous::smoothing::{
    CubicSpline, SplineError, shortcut_greedy, shortcut_random, spline_path,
};
use readylog_planner::continuous::{Polygon, Workspace2d};
use readylog_planner::math::{Point2, length_polyline2};

#[test]
fn shortcuts_never_lengthen_and_stay_free() {
    for w in [bench_world_exact(), corridor_world(), mixed_world()] {
        for &algo in ALGOS {
            if algo == Algo::VisGraph {
                continue;
            }
            for seed in 0..3 {
                let raw = run(algo, &w, seed, 200_000).unwrap().path;
                let before = length_polyline2(&raw);
                let greedy = shortcut_greedy(&w.workspace, &raw).path;
                let random = shortcut_random(&w.workspace, &raw, seed, 200).path;
                let both = shortcut_random(&w.workspace, &greedy, seed, 200).path;
                for p in [&greedy, &random, &both] {
                    assert_eq!((p.first(), p.last()), (raw.first(), raw.last()));
                    assert!(length_polyline2(p) <= before + 1e-9, "{algo:?}");
                    assert!(sweep_valid(&w.workspace, p).is_ok(), "{algo:?} seed {seed}");
                }
                assert!(length_polyline2(&both) <= length_polyline2(&greedy) + 1e-9);
            }
        }
    }
}

#[test]
fn random_shortcut_is_seeded_and_improves_a_detour() {
    let w = bench_world_exact();
    let raw = run(Algo::Rrt, &w, 4, 100_000).unwrap().path;
    let a = shortcut_random(&w.workspace, &raw, 9, 100);
    let b = shortcut_random(&w.workspace, &raw, 9, 100);
    assert_eq!(a, b);
    assert!(
        length_polyline2(&a.path) < length_polyline2(&raw),
        "RRT paths always have slack"
    );
    assert!(a.checks.motions > 0 && a.checks.motions <= 100);
}

#[test]
fn greedy_straightens_a_zigzag_in_free_space() {
    let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(10.0, 10.0), 0.0);
    let zig: Vec<Point2> = (0..=10)
        .map(|i| Point2::new(f64::from(i), if i % 2 == 0 { 1.0 } else { 3.0 }))
        .collect();
    let s = shortcut_greedy(&ws, &zig);
    assert_eq!(s.path, vec![zig[0], zig[10]]);
    // With a box in the way it must keep a bend.
    let boxed = ws.with_polygon(
        Polygon::new(&[
            Point2::new(4.0, 0.5),
            Point2::new(6.0, 0.5),
            Point2::new(6.0, 1.5),
            Point2::new(4.0, 1.5),
        ])
        .unwrap(),
    );
    let zig: Vec<Point2> = (0..=10)
        .map(|i| Point2::new(f64::from(i), if i % 2 == 0 { 1.0 } else { 3.0 }))
        .filter(|p| boxed.point_valid(p))
        .collect();
    let s = shortcut_greedy(&boxed, &zig);
    assert!(s.path.len() >= 3);
    assert!(sweep_valid(&boxed, &s.path).is_ok());
}

#[test]
fn spline_interpolates_its_knots_with_natural_ends() {
    let pts = [
        Point2::new(0.0, 0.0),
        Point2::new(3.0, 4.0),
        Point2::new(6.0, 0.0),
        Point2::new(10.0, 2.0),
    ];
    let sp = CubicSpline::new(&pts).unwrap();
    let mut u = 0.0;
    for (i, p) in pts.iter().enumerate() {
        if i > 0 {
            u += (pts[i] - pts[i - 1]).norm();
        }
        assert!((sp.eval(u).0 - p).norm() < 1e-9, "knot {i}");
    }
    assert!(sp.eval(0.0).2.coords.norm() < 1e-12 && sp.eval(sp.span()).2.coords.norm() < 1e-12);
    // A straight line has zero curvature.
    let line = CubicSpline::new(&[
        Point2::new(0.0, 0.0),
        Point2::new(1.0, 1.0),
        Point2::new(3.0, 3.0),
    ])
    .unwrap();
    assert!(line.curvature(1.7) < 1e-9);
}

/// Discrete curvature through three consecutive samples (circumscribed circle).
fn discrete_curvature(a: Point2, b: Point2, c: Point2) -> f64 {
    let (ab, bc, ca) = ((b - a).norm(), (c - b).norm(), (a - c).norm());
    let cross = ((b - a).x * (c - a).y - (b - a).y * (c - a).x).abs();
    if ab * bc * ca == 0.0 {
        0.0
    } else {
        2.0 * cross / (ab * bc * ca)
    }
}

#[test]
fn splines_are_free_and_within_the_curvature_limit_or_refused() {
    let mut ok = 0;
    for w in [corridor_world(), mixed_world(), bench_world_exact()] {
        for seed in 0..4 {
            let raw = run(Algo::Rrt, &w, seed, 100_000).unwrap().path;
            match spline_path(&w.workspace, &raw, 0.05, 2.0, 6) {
                Ok(s) => {
                    ok += 1;
                    assert!((s.path[0] - raw[0]).norm() < 1e-9);
                    assert!((s.path[s.path.len() - 1] - raw[raw.len() - 1]).norm() < 1e-9);
                    assert!(sweep_valid(&w.workspace, &s.path).is_ok(), "seed {seed}");
                    let kmax = s
                        .path
                        .windows(3)
                        .map(|t| discrete_curvature(t[0], t[1], t[2]))
                        .fold(0.0, f64::max);
                    assert!(kmax <= 2.0 * 1.05, "discrete curvature {kmax}");
                }
                Err(SplineError::Collision) | Err(SplineError::Curvature { .. }) => {}
            }
        }
    }
    assert!(ok >= 6, "only {ok} of 12 splines succeeded");
}

#[test]
fn a_tight_curvature_limit_is_refused() {
    let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(10.0, 10.0), 0.0);
    let path = [
        Point2::new(1.0, 1.0),
        Point2::new(5.0, 6.0),
        Point2::new(9.0, 1.0),
    ];
    let s = spline_path(&ws, &path, 0.05, 10.0, 0).unwrap();
    assert!(s.path.len() > 100);
    match spline_path(&ws, &path, 0.05, 0.01, 0) {
        Err(SplineError::Curvature { found }) => assert!(found > 0.01),
        other => panic!("expected a curvature error, got {other:?}"),
    }
}

#[test]
fn a_spline_that_dips_into_an_obstacle_is_refined_or_refused() {
    // The natural spline swings below y = 5 before the steep rise at x = 4; a thin slab
    // just under the polyline catches the swing.
    let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(10.0, 10.0), 0.0).with_polygon(
        Polygon::new(&[
            Point2::new(1.0, 4.0),
            Point2::new(3.0, 4.0),
            Point2::new(3.0, 4.99),
            Point2::new(1.0, 4.99),
        ])
        .unwrap(),
    );
    let path = [
        Point2::new(0.0, 5.0),
        Point2::new(4.0, 5.0),
        Point2::new(5.0, 9.0),
        Point2::new(6.0, 5.0),
        Point2::new(10.0, 5.0),
    ];
    assert!(sweep_valid(&ws, &path).is_ok());
    assert_eq!(
        spline_path(&ws, &path, 0.02, 1e9, 0).map(|_| ()),
        Err(SplineError::Collision)
    );
    match spline_path(&ws, &path, 0.02, 1e9, 8) {
        Ok(s) => assert!(sweep_valid(&ws, &s.path).is_ok()),
        Err(e) => assert_eq!(e, SplineError::Collision),
    }
}

#[test]
fn shortcuts_stay_valid_under_the_worlds_discrete_checks() {
    // bench50 checks motions every 0.71 units: a cut piece of a valid segment is checked at
    // other states, so the shortcut must re-check the pieces it keeps.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/worlds/bench50.toml");
    let w = readylog_planner::continuous::load_world(&path).unwrap();
    for seed in 0..20 {
        let raw = readylog_planner::continuous::Algorithm::RrtConnect
            .plan(&w, seed, None)
            .unwrap()
            .path;
        let s = readylog_planner::continuous::smoothing::shortcut(&w.workspace, &raw, seed);
        assert!(
            readylog_planner::continuous::Checker::new(&w.workspace).path_valid(&s.path),
            "seed {seed}"
        );
    }
}
