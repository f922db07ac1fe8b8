//! The grid planners against the Moving AI optimal lengths on a fixed subset of each
//! shipped map's queries, every path re-walked for legality. A*, Dijkstra and JPS: every
//! 20th query and the last 50 of arena2, every 40th and the last 25 of random512, every
//! 100th and the last 10 of the maze. Theta* (slower, a line-of-sight test per neighbour):
//! half as many. The subsets keep `cargo test` quick in debug builds; `readylog bench
//! grid` runs every query.

use readylog_planner::grid::{
    self, Cell, Grid, GridPath, Query, SearchSpace, check_any_angle_path, check_grid_path,
};
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("data/movingai")
        .join(name)
}

fn load(map: &str, every: usize, last: usize) -> (Grid, Vec<Query>) {
    let grid = grid::load_map(&data(map)).unwrap();
    let all = grid::load_scen(&data(&format!("{map}.scen"))).unwrap();
    let n = all.len();
    let picked = all
        .into_iter()
        .enumerate()
        .filter(|(i, _)| i % every == 0 || *i + last >= n)
        .map(|(_, q)| q)
        .collect();
    (grid, picked)
}

type Planner = fn(
    &Grid,
    &mut SearchSpace,
    Cell,
    Cell,
    Option<u64>,
) -> Result<GridPath, readylog_planner::PlanError>;

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-4 * b.max(1.0)
}

fn optimal_on(map: &str, every: usize, last: usize, planners: &[(&str, Planner)]) {
    let (g, queries) = load(map, every, last);
    assert!(queries.len() >= last);
    let mut space = SearchSpace::new();
    for q in &queries {
        for (name, plan) in planners {
            let p = plan(&g, &mut space, q.start, q.goal, None)
                .unwrap_or_else(|e| panic!("{name} {map} {:?}->{:?}: {e}", q.start, q.goal));
            check_grid_path(&g, &p.cells, q.start, q.goal)
                .unwrap_or_else(|e| panic!("{name} {map} {:?}->{:?}: {e}", q.start, q.goal));
            assert!(
                close(p.length, q.optimal),
                "{name} {map} {q:?}: {}",
                p.length
            );
        }
    }
}

fn theta_on(map: &str, every: usize, last: usize) {
    let (g, queries) = load(map, every, last);
    let mut space = SearchSpace::new();
    for q in &queries {
        let p = grid::theta_star(&g, &mut space, q.start, q.goal, None).unwrap();
        check_any_angle_path(&g, &p.cells, q.start, q.goal)
            .unwrap_or_else(|e| panic!("theta {map} {q:?}: {e}"));
        assert!(
            p.length <= q.optimal * (1.0 + 1e-4) + 1e-9,
            "theta {map} {q:?}: {}",
            p.length
        );
    }
}

const OPTIMAL: [(&str, Planner); 3] = [
    ("astar", grid::astar),
    ("dijkstra", grid::dijkstra),
    ("jps", grid::jps),
];

fn dstar(
    g: &Grid,
    _: &mut SearchSpace,
    s: Cell,
    t: Cell,
    budget: Option<u64>,
) -> Result<GridPath, readylog_planner::PlanError> {
    grid::DStarLite::new(g, s, t)?.plan(budget)
}

#[test]
fn optimal_planners_match_arena2() {
    optimal_on("arena2.map", 20, 50, &OPTIMAL);
    optimal_on("arena2.map", 60, 5, &[("dstar", dstar)]);
}

#[test]
fn optimal_planners_match_random512() {
    optimal_on("random512-10-0.map", 40, 25, &OPTIMAL);
}

#[test]
fn optimal_planners_match_maze512() {
    optimal_on("maze512-1-0.map", 100, 10, &OPTIMAL);
}

#[test]
fn theta_is_never_longer_on_arena2() {
    theta_on("arena2.map", 40, 25);
}

#[test]
fn theta_is_never_longer_on_random512() {
    theta_on("random512-10-0.map", 80, 12);
}

#[test]
fn theta_is_never_longer_on_maze512() {
    theta_on("maze512-1-0.map", 200, 5);
}

#[test]
fn aco_on_arena2_is_legal_and_reports_success_and_ratio() {
    let (g, queries) = load("arena2.map", 150, 0);
    let params = grid::AcoParams {
        ants: 8,
        iterations: 6,
        ..grid::AcoParams::default()
    };
    let mut space = SearchSpace::new();
    let (mut solved, mut ratio) = (0u32, 0.0);
    for q in &queries {
        if let Ok(p) = grid::aco(&g, &mut space, q.start, q.goal, &params, None) {
            check_any_angle_path(&g, &p.cells, q.start, q.goal)
                .unwrap_or_else(|e| panic!("aco {q:?}: {e}"));
            solved += 1;
            ratio += if q.optimal > 0.0 {
                p.length / q.optimal
            } else {
                1.0
            };
        }
    }
    let n = queries.len() as u32;
    println!(
        "ACO on arena2 ({n} queries, 8 ants x 6 iterations): success {solved}/{n}, mean ratio {:.3}",
        ratio / f64::from(solved.max(1))
    );
    assert!(solved * 2 >= n, "ACO solved only {solved} of {n}");
}
