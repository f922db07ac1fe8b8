//! Kinodynamic RRT: plans re-integrated here from their controls (by this file's own Euler
//! integrator) stay within the speed and acceleration bounds, avoid obstacles by the
//! independent sweep, and end at the goal.

mod continuous_common;

use continuous_common::{corridor_world, mixed_world, sweep_valid};
use readylog_planner::continuous::kinorrt::{KinoPlan, Model};
use readylog_planner::continuous::*;
use readylog_planner::math::Point2;
use readylog_planner::{Endpoint, PlanError};

const DI: Model = Model::DoubleIntegrator {
    v_max: 2.0,
    a_max: 1.5,
};
const UNI: Model = Model::Unicycle {
    v_max: 2.0,
    a_max: 1.0,
    omega_max: 1.2,
};

/// Re-integrates the controls from the start and checks the bounds at every step; returns
/// the positions.
fn reintegrate(model: &Model, plan: &KinoPlan) -> Vec<Point2> {
    let mut s = plan.start;
    let mut out = vec![Point2::new(s[0], s[1])];
    for seg in &plan.segments {
        let u = seg.control;
        match *model {
            Model::DoubleIntegrator { v_max, a_max } => {
                assert!(
                    (u[0] * u[0] + u[1] * u[1]).sqrt() <= a_max + 1e-12,
                    "acceleration {u:?}"
                );
                for _ in 0..seg.steps {
                    s = [
                        s[0] + s[2] * plan.dt,
                        s[1] + s[3] * plan.dt,
                        s[2] + u[0] * plan.dt,
                        s[3] + u[1] * plan.dt,
                    ];
                    assert!(
                        (s[2] * s[2] + s[3] * s[3]).sqrt() <= v_max + 1e-12,
                        "speed at {s:?}"
                    );
                    out.push(Point2::new(s[0], s[1]));
                }
            }
            Model::Unicycle {
                v_max,
                a_max,
                omega_max,
            } => {
                assert!(
                    u[0].abs() <= a_max + 1e-12 && u[1].abs() <= omega_max + 1e-12,
                    "control {u:?}"
                );
                for _ in 0..seg.steps {
                    let (c, sn) = (s[2].cos(), s[2].sin());
                    s = [
                        s[0] + s[3] * c * plan.dt,
                        s[1] + s[3] * sn * plan.dt,
                        s[2] + u[1] * plan.dt,
                        s[3] + u[0] * plan.dt,
                    ];
                    assert!(s[3] >= -1e-12 && s[3] <= v_max + 1e-12, "speed at {s:?}");
                    out.push(Point2::new(s[0], s[1]));
                }
            }
        }
    }
    out
}

#[test]
fn reintegrated_plans_respect_bounds_and_reach_the_goal() {
    for w in [corridor_world(), mixed_world()] {
        for model in [DI, UNI] {
            for seed in 0..3 {
                let p = KinoParams {
                    seed,
                    budget: 60_000,
                    ..KinoParams::default()
                };
                let plan = plan_kino_rrt(&w.workspace, &model, w.start, w.goal, &p)
                    .unwrap_or_else(|e| panic!("{model:?} seed {seed}: {e}"));
                let pts = reintegrate(&model, &plan);
                assert_eq!(
                    pts,
                    plan.path(),
                    "the plan's states are its controls' integration"
                );
                assert!(
                    (pts[pts.len() - 1] - w.goal).norm() <= p.goal_tolerance,
                    "{model:?} ends away from the goal"
                );
                assert_eq!(pts[0], w.start);
                assert!(
                    sweep_valid(&w.workspace, &pts).is_ok(),
                    "{model:?} seed {seed} collides"
                );
            }
        }
    }
}

#[test]
fn kinodynamic_plans_are_seeded() {
    let w = mixed_world();
    let p = KinoParams {
        seed: 5,
        budget: 60_000,
        ..KinoParams::default()
    };
    let a = plan_kino_rrt(&w.workspace, &DI, w.start, w.goal, &p).unwrap();
    let b = plan_kino_rrt(&w.workspace, &DI, w.start, w.goal, &p).unwrap();
    assert_eq!(a, b);
}

#[test]
fn kinodynamic_errors_are_typed() {
    let w = mixed_world();
    let p = KinoParams {
        budget: 3,
        ..KinoParams::default()
    };
    assert_eq!(
        plan_kino_rrt(&w.workspace, &DI, w.start, w.goal, &p),
        Err(PlanError::BudgetExhausted {
            budget: "3 iterations".into()
        })
    );
    let inside = w.workspace.circles[0].center;
    assert_eq!(
        plan_kino_rrt(&w.workspace, &UNI, w.start, inside, &p),
        Err(PlanError::InCollision(Endpoint::Goal))
    );
}
