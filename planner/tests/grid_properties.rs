//! Property tests of the grid planners on random grids: A* equals Dijkstra, JPS equals A*,
//! D* Lite after random cell changes equals A* from scratch, Theta* is never longer than
//! A*, FMM stays within its documented bound, ACO is deterministic; every path is legal.

use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use readylog_planner::PlanError;
use readylog_planner::grid::{
    self, AcoParams, Cell, DStarLite, Grid, SearchSpace, check_any_angle_path, check_grid_path,
};

/// A random grid and two free cells of it (or the same cell twice when only one is free).
#[derive(Clone, Debug)]
struct Case {
    grid: Grid,
    start: Cell,
    goal: Cell,
    seed: u64,
}

fn make_case(w: u32, h: u32, density: f64, seed: u64) -> Option<Case> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let grid = Grid::from_fn(w, h, |_, _| rng.random::<f64>() >= density);
    let free: Vec<Cell> = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .filter(|&c| grid.is_free(c))
        .collect();
    if free.is_empty() {
        return None;
    }
    let start = free[rng.random_range(0..free.len())];
    let goal = free[rng.random_range(0..free.len())];
    Some(Case {
        grid,
        start,
        goal,
        seed,
    })
}

fn cases() -> impl Strategy<Value = Option<Case>> {
    (2u32..28, 2u32..28, 0.0f64..0.45, any::<u64>())
        .prop_map(|(w, h, d, seed)| make_case(w, h, d, seed))
}

fn same(a: &Result<grid::GridPath, PlanError>, b: &Result<grid::GridPath, PlanError>) -> bool {
    match (a, b) {
        (Ok(a), Ok(b)) => (a.length - b.length).abs() <= 1e-9 * a.length.max(1.0),
        (Err(a), Err(b)) => a == b,
        _ => false,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn astar_equals_dijkstra_and_jps_equals_astar(case in cases()) {
        let Some(c) = case else { return Ok(()) };
        let mut space = SearchSpace::new();
        let a = grid::astar(&c.grid, &mut space, c.start, c.goal, None);
        let d = grid::dijkstra(&c.grid, &mut space, c.start, c.goal, None);
        let j = grid::jps(&c.grid, &mut space, c.start, c.goal, None);
        prop_assert!(same(&a, &d), "astar {a:?} dijkstra {d:?}");
        prop_assert!(same(&j, &a), "jps {j:?} astar {a:?}");
        for p in [&a, &d, &j].into_iter().flatten() {
            prop_assert_eq!(check_grid_path(&c.grid, &p.cells, c.start, c.goal), Ok(()));
        }
        if let Ok(p) = &a {
            let field = grid::distance_field(&c.grid, c.start).unwrap();
            let df = field.get(c.goal).unwrap();
            prop_assert!((df - p.length).abs() <= 1e-5 * p.length.max(1.0), "{df} {}", p.length);
        }
    }

    #[test]
    fn dstar_lite_after_changes_equals_astar_from_scratch(case in cases(), changes in 1usize..12) {
        let Some(c) = case else { return Ok(()) };
        let mut d = DStarLite::new(&c.grid, c.start, c.goal).unwrap();
        let mut space = SearchSpace::new();
        let first = d.plan(None);
        prop_assert!(same(&first, &grid::astar(&c.grid, &mut space, c.start, c.goal, None)));
        let mut rng = ChaCha8Rng::seed_from_u64(c.seed ^ 0x5eed);
        for _ in 0..changes {
            let cell = (rng.random_range(0..c.grid.width()), rng.random_range(0..c.grid.height()));
            if cell != c.start && cell != c.goal {
                let free = !d.grid().is_free(cell);
                d.set_free(cell, free);
            }
        }
        let replanned = d.plan(None);
        let scratch = grid::astar(d.grid(), &mut space, c.start, c.goal, None);
        prop_assert!(same(&replanned, &scratch), "dstar {replanned:?} astar {scratch:?}");
        if let Ok(p) = &replanned {
            prop_assert_eq!(check_grid_path(d.grid(), &p.cells, c.start, c.goal), Ok(()));
        }
    }

    #[test]
    fn theta_is_never_longer_than_astar(case in cases()) {
        let Some(c) = case else { return Ok(()) };
        let mut space = SearchSpace::new();
        let a = grid::astar(&c.grid, &mut space, c.start, c.goal, None);
        let t = grid::theta_star(&c.grid, &mut space, c.start, c.goal, None);
        match (&a, &t) {
            (Ok(a), Ok(t)) => {
                prop_assert!(t.length <= a.length + 1e-9, "theta {} astar {}", t.length, a.length);
                prop_assert_eq!(check_any_angle_path(&c.grid, &t.cells, c.start, c.goal), Ok(()));
            }
            (Err(a), Err(t)) => prop_assert_eq!(a, t),
            _ => prop_assert!(false, "astar {a:?} theta {t:?}"),
        }
    }

    #[test]
    fn fmm_is_within_its_documented_bound(case in cases()) {
        let Some(c) = case else { return Ok(()) };
        let mut space = SearchSpace::new();
        let a = grid::astar(&c.grid, &mut space, c.start, c.goal, None);
        let f = grid::fmm(&c.grid, &mut space, c.start, c.goal, None);
        match (&a, &f) {
            (Ok(a), Ok(f)) => {
                let (dx, dy) = (f64::from(c.start.0) - f64::from(c.goal.0), f64::from(c.start.1) - f64::from(c.goal.1));
                prop_assert!(f.length >= dx.hypot(dy) - 1e-9);
                prop_assert!(f.length <= 1.1 * a.length + 1e-9, "fmm {} astar {}", f.length, a.length);
                prop_assert_eq!(check_any_angle_path(&c.grid, &f.cells, c.start, c.goal), Ok(()));
            }
            (Err(a), Err(f)) => prop_assert_eq!(a, f),
            _ => prop_assert!(false, "astar {a:?} fmm {f:?}"),
        }
    }

    #[test]
    fn aco_paths_are_legal_and_seeded(case in cases()) {
        let Some(c) = case else { return Ok(()) };
        let params = AcoParams { ants: 6, iterations: 4, seed: c.seed, ..AcoParams::default() };
        let mut space = SearchSpace::new();
        let first = grid::aco(&c.grid, &mut space, c.start, c.goal, &params, None);
        let again = grid::aco(&c.grid, &mut space, c.start, c.goal, &params, None);
        prop_assert_eq!(&first, &again);
        let a = grid::astar(&c.grid, &mut space, c.start, c.goal, None);
        if let Ok(p) = &first {
            prop_assert_eq!(check_any_angle_path(&c.grid, &p.cells, c.start, c.goal), Ok(()));
            prop_assert!(a.is_ok());
        } else if a.is_err() {
            prop_assert_eq!(first, Err(PlanError::NoPath));
        }
    }
}
