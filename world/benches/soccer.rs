//! The soccer world's speed: ten robots and a ball (5 v 5, both teams scripted), as a
//! real-time factor (simulated seconds per wall-clock second); the target is 200x.
//!
//! `cargo bench -p readylog-world --bench soccer -- --warm-up-time 1 --measurement-time 3`

use criterion::{Criterion, criterion_main};
use readylog_world::model::{RobotSpec, WorldModel};
use readylog_world::params::SimParams;
use readylog_world::soccer::{SoccerConfig, SoccerWorld};
use std::hint::black_box;
use std::time::Instant;

const STARTS: [[f64; 3]; 5] = [
    [1.6, 7.0, 0.0],
    [5.0, 9.0, 0.0],
    [8.5, 7.0, 0.0],
    [5.0, 5.0, 0.0],
    [7.5, 10.5, 0.0],
];

fn five_a_side(seed: u64) -> SoccerWorld {
    let robots: Vec<RobotSpec> = STARTS
        .iter()
        .enumerate()
        .map(|(k, s)| RobotSpec {
            name: format!("b{}", k + 1),
            model: "omni".into(),
            start: *s,
            team: "blue".into(),
            program: "none.rlg".into(),
            proc: "main".into(),
        })
        .collect();
    let cfg = SoccerConfig {
        opponents: 5,
        scripted_ours: true,
        ..SoccerConfig::default()
    };
    SoccerWorld::new(&cfg, &robots, SimParams::default(), seed).unwrap()
}

/// Plays `seconds` of simulated time at the default step.
fn play(w: &mut SoccerWorld, seconds: f64) -> [u32; 2] {
    let end = w.time() + seconds;
    while w.time() < end {
        w.step(0.01);
    }
    w.score()
}

fn bench(c: &mut Criterion) {
    // The factor itself, measured once over a ten-minute match.
    let mut w = five_a_side(1);
    let t0 = Instant::now();
    let score = play(&mut w, 600.0);
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "soccer 5 v 5: 600 s simulated in {wall:.3} s: real-time factor {:.0}x (score {} : {})",
        600.0 / wall,
        score[0],
        score[1]
    );
    let mut g = c.benchmark_group("soccer");
    g.sample_size(10);
    g.bench_function("5 v 5 scripted, 60 s simulated", |b| {
        b.iter_batched(
            || five_a_side(2),
            |mut w| black_box(play(&mut w, 60.0)),
            criterion::BatchSize::LargeInput,
        );
    });
    g.finish();
}

/// A private module, so the function `criterion_group!` generates needs no documentation.
mod group {
    criterion::criterion_group!(benches, super::bench);
}
criterion_main!(group::benches);
