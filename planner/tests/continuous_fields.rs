//! Potential fields: the attractive/repulsive field stops in a U-shaped trap where the
//! harmonic potential reaches the goal; paths pass the independent sweep.

mod continuous_common;

use continuous_common::{corridor_world, sweep_valid};
use readylog_planner::PlanError;
use readylog_planner::continuous::apf::{Outcome, descend};
use readylog_planner::continuous::harmonic::relax;
use readylog_planner::continuous::*;
use readylog_planner::math::Point2;

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
    Polygon::new(&[
        Point2::new(x0, y0),
        Point2::new(x1, y0),
        Point2::new(x1, y1),
        Point2::new(x0, y1),
    ])
    .unwrap()
}

/// A U open towards the start (left), the goal behind its base (right).
fn u_trap() -> World2d {
    let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(20.0, 20.0), 0.3)
        .with_polygon(rect(12.0, 6.0, 13.0, 14.0))
        .with_polygon(rect(7.0, 13.0, 13.0, 14.0))
        .with_polygon(rect(7.0, 6.0, 13.0, 7.0));
    World2d {
        workspace: ws,
        start: Point2::new(8.5, 10.0),
        goal: Point2::new(17.0, 10.0),
    }
}

#[test]
fn apf_stops_in_the_u_trap_and_harmonic_escapes_it() {
    let w = u_trap();
    let ck = Checker::new(&w.workspace);
    let d = descend(&w.workspace, w.start, w.goal, &ApfParams::default(), &ck);
    match d.outcome {
        Outcome::LocalMinimum { at } => {
            assert!(
                at.x > 8.5 && at.x < 12.0 && at.y > 7.0 && at.y < 13.0,
                "stopped at {at:?}"
            );
        }
        other => panic!("expected a local minimum, got {other:?}"),
    }
    assert!(
        sweep_valid(&w.workspace, &d.path).is_ok(),
        "the descent itself stays free"
    );
    assert_eq!(
        plan_apf(&w.workspace, w.start, w.goal, &ApfParams::default()),
        Err(PlanError::NoPath)
    );

    let sol = plan_harmonic(&w.workspace, w.start, w.goal, &HarmonicParams::default()).unwrap();
    assert_eq!((sol.path[0], *sol.path.last().unwrap()), (w.start, w.goal));
    assert!(sweep_valid(&w.workspace, &sol.path).is_ok());
    // It must leave the U through its mouth, left of the arms.
    assert!(
        sol.path.iter().any(|p| p.x < 7.0),
        "harmonic path never left the U"
    );
}

#[test]
fn apf_reaches_the_goal_past_a_side_obstacle() {
    let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(20.0, 20.0), 0.3)
        .with_circle(Point2::new(10.0, 8.0), 2.0)
        .with_polygon(rect(4.0, 12.0, 6.0, 15.0));
    let (s, g) = (Point2::new(2.0, 10.0), Point2::new(18.0, 10.0));
    let sol = plan_apf(&ws, s, g, &ApfParams::default()).unwrap();
    assert_eq!(*sol.path.last().unwrap(), g);
    assert!(sweep_valid(&ws, &sol.path).is_ok());
    let ck = Checker::new(&ws);
    // The field bent the path away from the circle.
    assert!(sol.path.iter().all(|p| ws.clearance(p) > 0.3));
    assert!(descend(&ws, s, g, &ApfParams::default(), &ck).outcome == Outcome::Reached);
}

#[test]
fn harmonic_descends_through_the_corridor_world() {
    let w = corridor_world();
    let sol = plan_harmonic(&w.workspace, w.start, w.goal, &HarmonicParams::default()).unwrap();
    assert!(sweep_valid(&w.workspace, &sol.path).is_ok());
    assert_eq!(*sol.path.last().unwrap(), w.goal);
}

#[test]
fn the_relaxed_potential_has_no_local_minimum_in_the_goals_region() {
    let w = u_trap();
    let h = relax(&w.workspace, &w.goal, &w.start, &HarmonicParams::default()).unwrap();
    let goal_cell = (((w.goal.x) / 0.25) as usize, ((w.goal.y) / 0.25) as usize);
    let mut interior = 0;
    for y in 1..h.ny - 1 {
        for x in 1..h.nx - 1 {
            let i = y * h.nx + x;
            if !h.free[i] || (x, y) == goal_cell {
                continue;
            }
            assert!(
                h.u[i] > 0.0,
                "free cell ({x}, {y}) connected to the goal was not reached"
            );
            interior += 1;
            let higher = [i - 1, i + 1, i - h.nx, i + h.nx]
                .iter()
                .any(|&j| h.u[j] > h.u[i]);
            assert!(higher, "cell ({x}, {y}) is a local extremum");
        }
    }
    assert!(interior > 3000, "{interior}");
}

#[test]
fn an_enclosed_goal_has_no_harmonic_path() {
    let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(20.0, 20.0), 0.2)
        .with_polygon(rect(10.0, 10.0, 16.0, 11.0))
        .with_polygon(rect(10.0, 15.0, 16.0, 16.0))
        .with_polygon(rect(10.0, 10.0, 11.0, 16.0))
        .with_polygon(rect(15.0, 10.0, 16.0, 16.0));
    let (s, g) = (Point2::new(2.0, 2.0), Point2::new(13.0, 13.0));
    assert_eq!(
        plan_harmonic(&ws, s, g, &HarmonicParams::default()),
        Err(PlanError::NoPath)
    );
    assert!(plan_apf(&ws, s, g, &ApfParams::default()).is_err());
}
