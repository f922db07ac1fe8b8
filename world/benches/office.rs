//! The office world's speed: one courier driving gotos round the floor among three people,
//! as a real-time factor (simulated seconds per wall-clock second).
//!
//! `cargo bench -p readylog-world --bench office -- --warm-up-time 1 --measurement-time 3`

use criterion::{Criterion, criterion_main};
use readylog_world::model::{RobotSpec, WVal, WorldModel};
use readylog_world::office::{OfficeConfig, OfficeWorld};
use readylog_world::params::SimParams;
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

const TOUR: [&str; 6] = [
    "office3", "kitchen", "meeting", "office5", "lab", "mailroom",
];

fn courier(people: usize) -> OfficeWorld {
    let text = format!(
        "map = \"office.map\"\nlayout = \"office_rooms.toml\"\n[people]\ncount = {people}\n"
    );
    let cfg: OfficeConfig = toml::from_str(&text).unwrap();
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../programs/delivery");
    let robot = RobotSpec {
        name: "r1".into(),
        model: "diff_drive".into(),
        start: [6.4, 10.0, 0.0],
        team: "blue".into(),
        program: "courier.rlg".into(),
        proc: "main".into(),
    };
    OfficeWorld::new(&cfg, &[robot], &dir, SimParams::default(), 1).unwrap()
}

/// Drives the tour for `seconds` of simulated time; returns the gotos that ended.
fn drive(w: &mut OfficeWorld, seconds: f64) -> usize {
    let (mut k, mut ended) = (0, 0);
    w.start(0, "goto", &[WVal::Sym(TOUR[0].into())]).unwrap();
    let end = w.time() + seconds;
    while w.time() < end {
        w.step(0.01);
        if w.take_done(0).is_some() {
            ended += 1;
            k = (k + 1) % TOUR.len();
            w.start(0, "goto", &[WVal::Sym(TOUR[k].into())]).unwrap();
        }
    }
    ended
}

fn bench(c: &mut Criterion) {
    // The factor itself, measured once over ten simulated minutes.
    let mut w = courier(3);
    let t0 = Instant::now();
    let ended = drive(&mut w, 600.0);
    let wall = t0.elapsed().as_secs_f64();
    println!(
        "office: 600 s simulated in {wall:.3} s: real-time factor {:.0}x ({ended} gotos, {:.0} m)",
        600.0 / wall,
        w.counters().distance
    );
    let mut g = c.benchmark_group("office");
    g.sample_size(10);
    g.bench_function("one courier, 3 people, 60 s simulated", |b| {
        b.iter_batched(
            || courier(3),
            |mut w| black_box(drive(&mut w, 60.0)),
            criterion::BatchSize::LargeInput,
        );
    });
    g.bench_function("world construction", |b| b.iter(|| black_box(courier(3))));
    g.finish();
}

/// A private module, so the function `criterion_group!` generates needs no documentation.
mod group {
    criterion::criterion_group!(benches, super::bench);
}
criterion_main!(group::benches);
