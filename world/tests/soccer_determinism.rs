//! Determinism: two runs with one seed give bit-identical trajectories and sensed values,
//! another seed gives others, and a reference run matches its golden digest.
//! Regenerate the digest with `UPDATE_GOLDEN=1 cargo test -p readylog-world --test soccer_determinism`.

mod soccer_support;

use readylog_world::model::{WVal, WorldModel};
use readylog_world::soccer::SoccerWorld;

const GOLDEN: &str = "tests/soccer_golden/digest.txt";

/// FNV-1a over 64-bit words.
struct Digest(u64);

impl Digest {
    fn word(&mut self, w: u64) {
        for b in w.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }

    fn real(&mut self, x: f64) {
        self.word(x.to_bits());
    }
}

/// Every body's and the ball's state, bit for bit, each step; robot 0's sensed values
/// every 10 steps; the metrics at the end.
fn trajectory(seed: u64, secs: f64) -> (Vec<u64>, u64) {
    let mut w: SoccerWorld = soccer_support::scripted_world(3, seed);
    let mut bits = Vec::new();
    let mut d = Digest(0xcbf2_9ce4_8422_2325);
    let mut sensed = Vec::new();
    let steps = (secs / 0.01) as u64;
    for k in 0..steps {
        w.step(0.01);
        for b in w.bodies() {
            for x in [b.pos.x, b.pos.y, b.theta, b.vel.x, b.vel.y, b.omega] {
                bits.push(x.to_bits());
                d.real(x);
            }
        }
        let (p, v) = w.ball_state();
        for x in [p.x, p.y, v.x, v.y] {
            bits.push(x.to_bits());
            d.real(x);
        }
        if k % 10 == 0 {
            sensed.clear();
            w.sense(0, &mut sensed);
            for (_, _, v) in &sensed {
                match v {
                    WVal::Vec2(x, y) => {
                        d.real(*x);
                        d.real(*y);
                    }
                    WVal::Pose(x, y, t) => {
                        d.real(*x);
                        d.real(*y);
                        d.real(*t);
                    }
                    WVal::Bool(b) => d.word(u64::from(*b)),
                    WVal::Int(i) => d.word(*i as u64),
                    _ => {}
                }
            }
        }
    }
    for (_, v) in w.metrics() {
        d.real(v);
    }
    (bits, d.0)
}

#[test]
fn one_seed_gives_one_trajectory_bit_for_bit() {
    let (a, da) = trajectory(11, 30.0);
    let (b, db) = trajectory(11, 30.0);
    assert_eq!(a.len(), b.len());
    if let Some(k) = (0..a.len()).find(|&k| a[k] != b[k]) {
        panic!("runs differ at word {k}");
    }
    assert_eq!(da, db);
    let (_, dc) = trajectory(12, 30.0);
    assert_ne!(da, dc, "another seed should give another match");
}

#[test]
fn the_reference_match_matches_its_golden_digest() {
    let (_, d) = trajectory(1, 60.0);
    let text = format!(
        "# Digest of the soccer reference run: 3 v 3 scripted, seed 1, 60 s.\n# Regenerate with UPDATE_GOLDEN=1 cargo test -p readylog-world --test soccer_determinism\n{d:016x}\n"
    );
    if std::env::var("UPDATE_GOLDEN").is_ok() {
        std::fs::write(GOLDEN, &text).expect("write the golden digest");
        return;
    }
    let want =
        std::fs::read_to_string(GOLDEN).expect("the golden digest (UPDATE_GOLDEN=1 writes it)");
    assert_eq!(
        text, want,
        "the reference run changed; if on purpose, UPDATE_GOLDEN=1"
    );
}
