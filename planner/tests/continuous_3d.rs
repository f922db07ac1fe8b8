//! The lazy 3D multirotor planner on the fixed city block: at least 99% of seeded queries
//! succeed, every path passes an independent fine sweep, shortening never lengthens.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use readylog_planner::continuous::multirotor::{MultirotorParams, Roadmap3d};
use readylog_planner::continuous::workspace3d::{Workspace3d, city_block};
use readylog_planner::math::{Point3, length_polyline3};
use readylog_planner::{Endpoint, PlanError};

/// Distance from `p` to every obstacle, from first principles.
fn clear(ws: &Workspace3d, p: &Point3) -> bool {
    let r = ws.robot_radius;
    let inside = (0..3).all(|i| p[i] >= ws.min[i] + r - 1e-12 && p[i] <= ws.max[i] - r + 1e-12);
    let boxes = ws.boxes.iter().all(|b| {
        let dx = (b.min.x - p.x).max(p.x - b.max.x).max(0.0);
        let dy = (b.min.y - p.y).max(p.y - b.max.y).max(0.0);
        let dz = (b.min.z - p.z).max(p.z - b.max.z).max(0.0);
        (dx * dx + dy * dy + dz * dz).sqrt() > r
    });
    let spheres = ws
        .spheres
        .iter()
        .all(|s| (p - s.center).norm() > s.radius + r);
    let poles = ws.cylinders.iter().all(|c| {
        let radial =
            (((p.x - c.base.x).powi(2) + (p.y - c.base.y).powi(2)).sqrt() - c.radius).max(0.0);
        let axial = (c.base.z - p.z).max(p.z - c.base.z - c.height).max(0.0);
        (radial * radial + axial * axial).sqrt() > r
    });
    inside && boxes && spheres && poles
}

fn sweep_ok(ws: &Workspace3d, path: &[Point3]) -> bool {
    path.windows(2).all(|w| {
        let n = ((w[1] - w[0]).norm() / 0.02).ceil().max(1.0) as usize;
        (0..=n).all(|i| clear(ws, &(w[0] + (w[1] - w[0]) * (i as f64 / n as f64))))
    })
}

fn random_free(ws: &Workspace3d, rng: &mut ChaCha8Rng) -> Point3 {
    loop {
        let p = Point3::new(
            rng.random_range(1.0..99.0),
            rng.random_range(1.0..99.0),
            rng.random_range(1.0..39.0),
        );
        if clear(ws, &p) {
            return p;
        }
    }
}

#[test]
fn lazy_roadmap_succeeds_on_99_percent_of_city_queries() {
    let ws = city_block();
    let mut map = Roadmap3d::build(&ws, &MultirotorParams::default());
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let queries = 200;
    let mut ok = 0;
    for q in 0..queries {
        let (s, g) = (random_free(&ws, &mut rng), random_free(&ws, &mut rng));
        match map.query(&ws, s, g) {
            Ok(p) => {
                ok += 1;
                assert_eq!((p.raw[0], *p.raw.last().unwrap()), (s, g));
                assert_eq!((p.shortened[0], *p.shortened.last().unwrap()), (s, g));
                assert!(sweep_ok(&ws, &p.raw), "query {q}: raw path collides");
                assert!(
                    sweep_ok(&ws, &p.shortened),
                    "query {q}: shortened path collides"
                );
                assert!(length_polyline3(&p.shortened) <= length_polyline3(&p.raw) + 1e-9);
                assert!(p.length() >= (g - s).norm() - 1e-9);
            }
            Err(e) => assert!(
                matches!(e, PlanError::NoPath | PlanError::BudgetExhausted { .. }),
                "{e}"
            ),
        }
    }
    assert!(
        ok * 100 >= queries * 99,
        "only {ok} of {queries} queries succeeded"
    );
}

#[test]
fn the_clearance_field_keeps_paths_away_from_walls() {
    let ws = city_block();
    let (s, g) = (Point3::new(27.0, 2.0, 3.0), Point3::new(33.0, 98.0, 3.0));
    let mut weighted = Roadmap3d::build(&ws, &MultirotorParams::default());
    let mut plain = Roadmap3d::build(
        &ws,
        &MultirotorParams {
            field_weight: 0.0,
            ..MultirotorParams::default()
        },
    );
    let a = weighted.query(&ws, s, g).unwrap();
    let b = plain.query(&ws, s, g).unwrap();
    let mean_clearance =
        |p: &[Point3]| p.iter().map(|x| ws.clearance(x)).sum::<f64>() / p.len() as f64;
    assert!(
        mean_clearance(&a.raw[1..a.raw.len() - 1]) >= mean_clearance(&b.raw[1..b.raw.len() - 1])
    );
}

#[test]
fn bad_3d_endpoints_are_typed_errors() {
    let ws = city_block();
    let mut map = Roadmap3d::build(
        &ws,
        &MultirotorParams {
            samples: 200,
            ..MultirotorParams::default()
        },
    );
    let inside = Point3::new(15.0, 15.0, 5.0);
    let free = Point3::new(5.0, 50.0, 20.0);
    assert_eq!(
        map.query(&ws, inside, free),
        Err(PlanError::InCollision(Endpoint::Start))
    );
    assert_eq!(
        map.query(&ws, free, Point3::new(50.0, 50.0, 45.0)),
        Err(PlanError::OutsideBounds(Endpoint::Goal))
    );
}

#[test]
fn seeded_roadmaps_give_the_same_paths() {
    let ws = city_block();
    let (s, g) = (Point3::new(7.0, 3.0, 2.0), Point3::new(95.0, 95.0, 20.0));
    let run = |seed| {
        let mut map = Roadmap3d::build(
            &ws,
            &MultirotorParams {
                seed,
                ..MultirotorParams::default()
            },
        );
        map.query(&ws, s, g).unwrap()
    };
    assert_eq!(run(4), run(4));
    assert_ne!(run(4).raw, run(5).raw);
}
