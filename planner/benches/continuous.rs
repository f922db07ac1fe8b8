//! Criterion benchmarks of the continuous planners and shortcut smoothing on the saved
//! benchmark world (50 circles, motions checked every 0.71 units); every path is re-checked
//! (endpoints, validity, and never shorter than the visibility graph's optimum allows).

use criterion::{Criterion, criterion_main};
use readylog_planner::continuous::smoothing::shortcut;
use readylog_planner::continuous::{
    Algorithm, Checker, MotionCheck, Solution, VisGraphParams, World2d, load_world, plan_visgraph,
};
use std::hint::black_box;
use std::path::PathBuf;

fn world() -> World2d {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/worlds/bench50.toml");
    load_world(&p).unwrap()
}

fn check(w: &World2d, sol: &Solution, floor: f64) {
    assert_eq!(
        (sol.path.first(), sol.path.last()),
        (Some(&w.start), Some(&w.goal))
    );
    assert!(
        Checker::new(&w.workspace).path_valid(&sol.path),
        "invalid path"
    );
    assert!(
        sol.length() >= floor,
        "{} below the optimum's floor {floor}",
        sol.length()
    );
}

fn planners(c: &mut Criterion) {
    let w = world();
    let mut exact = w.workspace.clone();
    exact.motion = MotionCheck::Exact;
    let optimum = plan_visgraph(&exact, w.start, w.goal, &VisGraphParams::default())
        .unwrap()
        .length();
    let floor = optimum * (std::f64::consts::PI / 64.0).cos() - 1e-9;
    let mut group = c.benchmark_group("bench50");
    for algo in [
        Algorithm::RrtConnect,
        Algorithm::Rrt,
        Algorithm::LazyPrm,
        Algorithm::Prm,
    ] {
        let mut seed = 0u64;
        group.bench_function(algo.name(), |b| {
            b.iter(|| {
                seed += 1;
                let sol = algo.plan(&w, black_box(seed), None).unwrap();
                check(&w, &sol, floor);
                sol.stats.checks.points
            })
        });
    }
    let mut seed = 0u64;
    group.bench_function("rrtstar_2000", |b| {
        b.iter(|| {
            seed += 1;
            let sol = Algorithm::RrtStar
                .plan(&w, black_box(seed), Some(2000))
                .unwrap();
            check(&w, &sol, floor);
        })
    });
    let raw = Algorithm::RrtConnect.plan(&w, 7, None).unwrap();
    let mut seed = 0u64;
    group.bench_function("shortcut", |b| {
        b.iter(|| {
            seed += 1;
            let s = shortcut(&w.workspace, black_box(&raw.path), seed);
            assert!(Checker::new(&w.workspace).path_valid(&s.path));
            assert!(readylog_planner::math::length_polyline2(&s.path) <= raw.length());
        })
    });
    group.sample_size(10);
    group.bench_function("visgraph", |b| {
        b.iter(|| {
            plan_visgraph(&exact, w.start, w.goal, &VisGraphParams::default())
                .unwrap()
                .length()
        })
    });
    group.finish();
}

/// A private module, so the function `criterion_group!` generates needs no documentation.
mod group {
    criterion::criterion_group!(benches, super::planners);
}

criterion_main!(group::benches);
