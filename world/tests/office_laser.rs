//! The laser against known answers: in a box room with no noise every beam's range is the
//! analytic distance to the wall it points at; a disc in the room shortens the beams it meets.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use readylog_planner::grid::Grid;
use readylog_world::nav::floor::{FloorMap, Rect};
use readylog_world::sensor::{LaserSpec, scan};

/// A 4 x 3 m box of 0.2 m cells with one-cell walls: the free inside is [0.2, 3.8] x [0.2, 2.8].
fn box_room() -> FloorMap {
    let g = Grid::from_fn(20, 15, |x, y| x > 0 && y > 0 && x < 19 && y < 14);
    FloorMap::new(g, 0.2)
}

/// The distance from `(x, y)` along angle `a` to the box's inside walls.
fn analytic(x: f64, y: f64, a: f64) -> f64 {
    let (dx, dy) = (a.cos(), a.sin());
    let mut t = f64::INFINITY;
    if dx > 1e-12 {
        t = t.min((3.8 - x) / dx);
    }
    if dx < -1e-12 {
        t = t.min((0.2 - x) / dx);
    }
    if dy > 1e-12 {
        t = t.min((2.8 - y) / dy);
    }
    if dy < -1e-12 {
        t = t.min((0.2 - y) / dy);
    }
    t
}

fn quiet(beams: usize) -> LaserSpec {
    LaserSpec {
        beams,
        fov: std::f64::consts::TAU - 0.01,
        range: 10.0,
        noise: 0.0,
        near: 0.5,
        detect_noise: 0.0,
    }
}

#[test]
fn ranges_in_a_box_equal_the_analytic_distances() {
    let map = box_room();
    let spec = quiet(181);
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let mut out = Vec::new();
    for pose in [[1.0, 1.0, 0.0], [2.345, 0.71, 1.1], [3.5, 2.5, -2.9]] {
        scan(&spec, &map, &[], &[], pose, &mut rng, &mut out);
        assert_eq!(out.len(), 181);
        for (i, r) in out.iter().enumerate() {
            let want = analytic(pose[0], pose[1], pose[2] + spec.bearing(i));
            assert!((r - want).abs() < 1e-9, "{pose:?} beam {i}: {r} vs {want}");
        }
    }
}

#[test]
fn a_short_range_caps_the_beams_and_noise_has_its_deviation() {
    let map = box_room();
    let mut spec = quiet(8);
    spec.range = 1.0;
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    let mut out = Vec::new();
    scan(&spec, &map, &[], &[], [2.0, 1.5, 0.0], &mut rng, &mut out);
    assert!(out.iter().all(|&r| r == 1.0), "{out:?}");
    spec = quiet(1);
    spec.noise = 0.05;
    let n = 4000;
    let mut sum2 = 0.0;
    for _ in 0..n {
        scan(&spec, &map, &[], &[], [2.0, 1.5, 0.0], &mut rng, &mut out);
        sum2 += (out[0] - 1.8).powi(2);
    }
    let sd = (sum2 / f64::from(n)).sqrt();
    assert!((sd - 0.05).abs() < 0.005, "{sd}");
}

#[test]
fn discs_and_closed_doors_stop_beams() {
    let map = box_room();
    let spec = quiet(1);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut out = Vec::new();
    // A person of radius 0.25 at 1 m straight ahead: the beam stops at 0.75 m.
    scan(
        &spec,
        &map,
        &[],
        &[[2.0, 1.0, 0.25]],
        [1.0, 1.0, 0.0],
        &mut rng,
        &mut out,
    );
    assert!((out[0] - 0.75).abs() < 1e-12, "{out:?}");
    let door = Rect {
        x0: 3.0,
        y0: 0.2,
        x1: 3.2,
        y1: 2.8,
    };
    scan(
        &spec,
        &map,
        &[door],
        &[],
        [1.0, 1.0, 0.0],
        &mut rng,
        &mut out,
    );
    assert!((out[0] - 2.0).abs() < 1e-12, "{out:?}");
}
