//! Workspaces no planner can compute with (bounds whose squared extents overflow, numbers
//! that are not finite, a motion check too fine) are bad input for every continuous
//! planner, found before any planning: prm, lazyprm and rrtconnect once ran forever on
//! bounds of 1e160 (squared distances were infinite, so the k-d tree pruned nothing and
//! steering never advanced). World files keep coordinates within a million units.

use readylog_planner::PlanError;
use readylog_planner::continuous::multirotor::{MultirotorParams, Roadmap3d};
use readylog_planner::continuous::workspace3d::Workspace3d;
use readylog_planner::continuous::{
    Algorithm, MotionCheck, Polygon, Workspace2d, World2d, parse_world,
};
use readylog_planner::math::{Point2, Point3};
use std::sync::mpsc;
use std::time::Duration;

/// A wall from the bottom of bounds `[0, side]^2` to y = 7, start and goal on either side.
fn walled(side: f64) -> World2d {
    let wall = [(4.0, -1.0), (6.0, -1.0), (6.0, 7.0), (4.0, 7.0)].map(|(x, y)| Point2::new(x, y));
    let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(side, side), 0.0)
        .with_polygon(Polygon::new(&wall).unwrap());
    World2d {
        workspace: ws,
        start: Point2::new(1.0, 1.0),
        goal: Point2::new(9.0, 9.0),
    }
}

/// Plans with a hang guard (not a timing): a planner that does not return fails the test.
fn plan(algo: Algorithm, w: World2d) -> Result<(), PlanError> {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(algo.plan(&w, 1, Some(2000)).map(|_| ()));
    });
    rx.recv_timeout(Duration::from_secs(60))
        .unwrap_or_else(|_| panic!("{} did not return", algo.name()))
}

#[test]
fn bounds_whose_squares_overflow_are_bad_input_for_every_planner() {
    for side in [1e155, 1e160, f64::INFINITY] {
        for algo in Algorithm::ALL {
            let e = plan(algo, walled(side)).unwrap_err();
            assert!(
                matches!(e, PlanError::BadWorkspace(_)),
                "{}: {e}",
                algo.name()
            );
            assert!(e.is_bad_input());
        }
    }
    assert!(plan(Algorithm::RrtConnect, walled(10.0)).is_ok());
}

#[test]
fn obstacles_that_are_not_finite_and_too_fine_a_check_are_bad_input() {
    let mut w = walled(10.0);
    w.workspace
        .circles
        .push(readylog_planner::continuous::Circle {
            center: Point2::new(f64::NAN, 2.0),
            radius: 1.0,
        });
    let e = plan(Algorithm::Prm, w).unwrap_err();
    assert!(e.to_string().contains("a circle has the number NaN"), "{e}");
    let mut w = walled(10.0);
    w.workspace.motion = MotionCheck::Discrete { resolution: 1e-12 };
    let e = plan(Algorithm::LazyPrm, w).unwrap_err();
    assert!(e.to_string().contains("resolution"), "{e}");
}

#[test]
fn a_three_dimensional_query_in_huge_bounds_is_bad_input() {
    let ws = Workspace3d::new(
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(1e160, 1e160, 10.0),
        0.5,
    );
    let params = MultirotorParams {
        samples: 50,
        ..MultirotorParams::default()
    };
    let mut map = Roadmap3d::build(&ws, &params);
    let e = map
        .query(&ws, Point3::new(1.0, 1.0, 1.0), Point3::new(9.0, 9.0, 1.0))
        .unwrap_err();
    assert!(matches!(e, PlanError::BadWorkspace(_)), "{e}");
}

#[test]
fn world_files_keep_numbers_within_a_million_units() {
    let good = "[world]\nmin = [0, 0]\nmax = [10, 10]\nstart = [1, 1]\ngoal = [9, 9]\n";
    assert!(parse_world(good, "w.toml").is_ok());
    let cases = [
        (
            good.replace("max = [10, 10]", "max = [1e160, 1e160]"),
            (3, 7),
            "max must be finite numbers in [-1e6, 1e6]",
        ),
        (
            good.replace("max = [10, 10]", "max = [2e6, 10]"),
            (3, 7),
            "max must be",
        ),
        (
            format!("{good}\n[[circle]]\ncenter = [5, 5]\nradius = 1e7\n"),
            (9, 10),
            "radius must be at most 1e6",
        ),
        (
            good.replace("goal", "resolution = 1e-9\ngoal"),
            (5, 14),
            "resolution must be at least the diagonal",
        ),
    ];
    for (text, at, want) in cases {
        let e = parse_world(&text, "w.toml").unwrap_err();
        assert_eq!((e.line, e.column), at, "{e}");
        assert!(e.message.starts_with(want), "{e}");
        assert!(e.hint.is_some(), "{e}");
    }
}
