//! Fixed-seed measurements that the issue asks to report (run with `--nocapture` to see
//! them): D* Lite's replanning work against A* from scratch after random cell changes, and
//! FMM's length ratio to the 8-connected optimum.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use readylog_planner::grid::{self, Cell, DStarLite, Grid, SearchSpace};

fn random_grid(rng: &mut ChaCha8Rng, w: u32, h: u32, density: f64) -> Grid {
    Grid::from_fn(w, h, |_, _| rng.random::<f64>() >= density)
}

fn free_cell(rng: &mut ChaCha8Rng, g: &Grid) -> Cell {
    loop {
        let c = (
            rng.random_range(0..g.width()),
            rng.random_range(0..g.height()),
        );
        if g.is_free(c) {
            return c;
        }
    }
}

#[test]
fn dstar_lite_replans_with_fewer_expansions_than_astar_from_scratch() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut space = SearchSpace::new();
    let (mut dstar, mut astar, mut runs) = (0u64, 0u64, 0);
    while runs < 40 {
        let g = random_grid(&mut rng, 96, 96, 0.25);
        let (s, t) = (free_cell(&mut rng, &g), free_cell(&mut rng, &g));
        let mut d = DStarLite::new(&g, s, t).unwrap();
        if d.plan(None).is_err() {
            continue;
        }
        for _ in 0..10 {
            let c = (rng.random_range(0..96), rng.random_range(0..96));
            if c != s && c != t {
                let free = !d.grid().is_free(c);
                d.set_free(c, free);
            }
        }
        let (re, scratch) = (d.plan(None), grid::astar(d.grid(), &mut space, s, t, None));
        match (re, scratch) {
            (Ok(re), Ok(sc)) => {
                assert!((re.length - sc.length).abs() < 1e-9);
                dstar += re.expansions;
                astar += sc.expansions;
                runs += 1;
            }
            (Err(a), Err(b)) => assert_eq!(a, b),
            (a, b) => panic!("dstar {a:?} astar {b:?}"),
        }
    }
    let ratio = dstar as f64 / astar as f64;
    println!("D* Lite replanning / A* from scratch expansions: {dstar} / {astar} = {ratio:.3}");
    assert!(ratio < 1.0, "D* Lite expanded {dstar}, A* {astar}");
}

#[test]
fn fmm_length_ratio_on_random_grids() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let mut space = SearchSpace::new();
    let (mut worst, mut sum, mut n) = (0.0f64, 0.0, 0);
    while n < 60 {
        let g = random_grid(&mut rng, 64, 64, 0.2);
        let (s, t) = (free_cell(&mut rng, &g), free_cell(&mut rng, &g));
        let (Ok(a), Ok(f)) = (
            grid::astar(&g, &mut space, s, t, None),
            grid::fmm(&g, &mut space, s, t, None),
        ) else {
            continue;
        };
        if a.length > 0.0 {
            let r = f.length / a.length;
            worst = worst.max(r);
            sum += r;
            n += 1;
        }
    }
    println!(
        "FMM / A* length: mean {:.4}, worst {worst:.4}",
        sum / f64::from(n)
    );
    assert!(worst <= 1.1);
}
