//! Criterion benchmarks of the grid planners on the last 200 queries of each shipped Moving
//! AI map; every answer is checked against the file's optimum while it is timed.

use criterion::{Criterion, criterion_main};
use readylog_planner::grid::{self, Grid, Query, SearchSpace, baseline};
use std::hint::black_box;
use std::path::PathBuf;

fn load(map: &str) -> (Grid, Vec<Query>) {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/movingai");
    let g = grid::load_map(&dir.join(map)).unwrap();
    let mut q = grid::load_scen(&dir.join(format!("{map}.scen"))).unwrap();
    let keep = q.len().saturating_sub(200);
    q.drain(..keep);
    (g, q)
}

fn check(q: &Query, len: f64) {
    assert!(
        (len - q.optimal).abs() <= 1e-4 * q.optimal.max(1.0),
        "{q:?}: {len}"
    );
}

fn bench_map(c: &mut Criterion, map: &str) {
    let (g, queries) = load(map);
    let mut group = c.benchmark_group(map);
    group.sample_size(10);
    let mut space = SearchSpace::new();
    group.bench_function("astar", |b| {
        b.iter(|| {
            for q in &queries {
                let p = grid::astar(&g, &mut space, q.start, q.goal, None).unwrap();
                check(q, black_box(p.length));
            }
        });
    });
    group.bench_function("jps", |b| {
        b.iter(|| {
            for q in &queries {
                let p = grid::jps(&g, &mut space, q.start, q.goal, None).unwrap();
                check(q, black_box(p.length));
            }
        });
    });
    group.bench_function("pathfinding_astar", |b| {
        b.iter(|| {
            for q in &queries {
                let p = baseline::pathfinding_astar(&g, q.start, q.goal).unwrap();
                check(q, black_box(p.length));
            }
        });
    });
    group.finish();
}

fn planners(c: &mut Criterion) {
    for map in ["arena2.map", "maze512-1-0.map", "random512-10-0.map"] {
        bench_map(c, map);
    }
}

/// A private module, so the function `criterion_group!` generates needs no documentation.
mod group {
    criterion::criterion_group!(benches, super::planners);
}

criterion_main!(group::benches);
