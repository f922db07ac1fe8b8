//! Determinism: two runs of one busy scenario with one seed give bit-identical
//! trajectories, and a reference run matches its stored digest.
//!
//! The digest lives in tests/office_digest.txt; regenerate it with
//! `UPDATE_GOLDEN=1 cargo test -p readylog-world --test office_determinism`.

mod office_support;

use office_support::*;
use readylog_world::model::{WVal, WorldEvent, WorldModel};
use readylog_world::office::OfficeWorld;

const BUSY: &str = "door_close_rate = 0.02\ndoor_reopen_rate = 0.05\n\
    [people]\ncount = 5\ndwell = 4.0\nrequest_rate = 0.02\n\
    [requests]\nmax = 30\nscheduled = [{ at = 1.0, from = \"mailroom\", to = \"office3\" }]\n";

/// Every robot's and person's position as bits, every step, and every event and outcome.
#[derive(Default, PartialEq, Debug)]
struct Trace {
    bits: Vec<u64>,
    log: Vec<String>,
}

fn run(seed: u64) -> Trace {
    let cfg = config(BUSY);
    let robots = [robot("r1", [6.4, 10.0, 0.0]), robot("r2", [8.0, 11.0, 3.0])];
    let mut w: OfficeWorld = world(&cfg, &robots, seed);
    let plan = [["office3", "lab"], ["kitchen", "office7"]];
    let mut next = [0usize, 0];
    let mut t = Trace::default();
    let mut ev: Vec<WorldEvent> = Vec::new();
    for (i, legs) in plan.iter().enumerate() {
        w.start(i, "goto", &[room(legs[0])]).unwrap();
    }
    for _ in 0..6000 {
        w.step(0.01);
        for i in 0..2 {
            let p = w.robot_pose(i);
            t.bits.extend(p.iter().map(|v| v.to_bits()));
            if let Some(d) = w.take_done(i) {
                t.log
                    .push(format!("{:.2} r{i} {} {:?}", w.time(), d.outcome, d.reason));
                next[i] += 1;
                if next[i] < 2 {
                    w.start(i, "goto", &[room(plan[i][next[i]])]).unwrap();
                } else {
                    w.start(i, "wait", &[WVal::Real(1.0)]).unwrap();
                }
            }
        }
        for p in w.people_positions() {
            t.bits.extend(p.iter().map(|v| v.to_bits()));
        }
        w.take_events(&mut ev);
        for e in ev.drain(..) {
            t.log
                .push(format!("{:.2} {} {:?}", w.time(), e.name, e.args));
        }
        let mut s = Vec::new();
        w.sense(0, &mut s);
        if let Some((_, _, WVal::Pose(x, y, th))) = s.first() {
            t.bits.extend([x.to_bits(), y.to_bits(), th.to_bits()]);
        }
    }
    t.log.push(format!("{:?}", w.metrics()));
    t
}

/// FNV-1a over the bits and the log.
fn digest(t: &Trace) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |b: u8| {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    };
    for v in &t.bits {
        v.to_le_bytes().into_iter().for_each(&mut eat);
    }
    for l in &t.log {
        l.bytes().for_each(&mut eat);
    }
    format!("{h:016x}")
}

#[test]
fn two_runs_with_one_seed_are_bit_identical() {
    let (a, b) = (run(42), run(42));
    assert_eq!(a.log, b.log);
    assert!(a.bits == b.bits, "trajectories differ");
    assert!(a.log.iter().any(|l| l.contains("request")), "{:?}", a.log);
    let c = run(43);
    assert!(a.bits != c.bits, "another seed, another run");
}

#[test]
fn the_reference_run_matches_its_digest() {
    let t = run(7);
    let got = format!(
        "# office_determinism: the digest of the reference run, then its log.\n\
         # Regenerate: UPDATE_GOLDEN=1 cargo test -p readylog-world --test office_determinism\n\
         {}\n{}\n",
        digest(&t),
        t.log.join("\n")
    );
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/office_digest.txt");
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        std::fs::write(&path, &got).unwrap();
    }
    let want = std::fs::read_to_string(&path)
        .unwrap_or_else(|_| panic!("no {}: run with UPDATE_GOLDEN=1", path.display()));
    assert_eq!(
        got, want,
        "the reference run changed: if on purpose, UPDATE_GOLDEN=1"
    );
}

/// The world's time was a running sum of `dt` and read `2.0000000000000013` after 200
/// steps; it is now the step count times `dt`.
#[test]
fn time_after_two_hundred_steps_is_exactly_two_seconds() {
    let mut w = world(&config(""), &[robot("r1", [6.4, 10.0, 0.0])], 1);
    for k in 1..=1000u32 {
        w.step(0.01);
        if k % 100 == 0 {
            assert_eq!(w.time().to_string(), (k / 100).to_string());
        }
    }
    assert_eq!(w.time(), 10.0);
}
