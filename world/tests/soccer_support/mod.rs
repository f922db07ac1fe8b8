//! Shared helpers of the soccer tests: a team of robots, a world, a match run.

#![allow(dead_code)]

use readylog_world::model::{RobotSpec, WorldModel};
use readylog_world::params::SimParams;
use readylog_world::soccer::{SoccerConfig, SoccerWorld};

/// Our kick-off poses for up to five robots: goalie, defender, attacker, then two more.
pub const STARTS: [[f64; 3]; 5] = [
    [1.6, 7.0, 0.0],
    [5.0, 9.0, 0.0],
    [8.5, 7.0, 0.0],
    [5.0, 5.0, 0.0],
    [7.5, 10.5, 0.0],
];

/// `n` omni robots named goalie, defender, attacker, wing1, wing2.
pub fn robots(n: usize) -> Vec<RobotSpec> {
    let names = ["goalie", "defender", "attacker", "wing1", "wing2"];
    (0..n)
        .map(|k| RobotSpec {
            name: names[k].into(),
            model: "omni".into(),
            start: STARTS[k],
            team: "blue".into(),
            program: "none.rlg".into(),
            proc: "main".into(),
        })
        .collect()
}

/// A world of `n` robots of ours against `cfg.opponents`.
pub fn world(cfg: &SoccerConfig, n: usize, seed: u64) -> SoccerWorld {
    SoccerWorld::new(cfg, &robots(n), SimParams::default(), seed).expect("valid world")
}

/// A match of `n` against `n`, both scripted, at kick-off.
pub fn scripted_world(n: usize, seed: u64) -> SoccerWorld {
    let cfg = SoccerConfig {
        opponents: n,
        scripted_ours: true,
        ..SoccerConfig::default()
    };
    world(&cfg, n, seed)
}

/// A match of `n` against `n`, both scripted, after `secs` simulated seconds.
pub fn scripted_match(n: usize, secs: f64, seed: u64) -> SoccerWorld {
    let mut w = scripted_world(n, seed);
    run(&mut w, secs);
    w
}

/// Steps `w` for `secs` simulated seconds at its step.
pub fn run(w: &mut SoccerWorld, secs: f64) {
    let steps = (secs / 0.01).round() as u64;
    for _ in 0..steps {
        w.step(0.01);
    }
}
