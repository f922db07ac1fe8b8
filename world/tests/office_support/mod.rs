//! Shared helpers of the office tests: the delivery floor, robots, running skills.
#![allow(dead_code)]

use readylog_world::model::{RobotSpec, SkillDone, WVal, WorldModel};
use readylog_world::office::{OfficeConfig, OfficeWorld};
use readylog_world::params::SimParams;
use std::path::PathBuf;

/// programs/delivery, where office.map lives.
pub fn delivery_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../programs/delivery")
}

/// The `[office]` table on the delivery floor with `extra` lines appended (TOML).
pub fn config(extra: &str) -> OfficeConfig {
    let text = format!("map = \"office.map\"\nlayout = \"office_rooms.toml\"\n{extra}");
    toml::from_str(&text).unwrap_or_else(|e| panic!("{e}"))
}

/// A robot spec at `start`.
pub fn robot(name: &str, start: [f64; 3]) -> RobotSpec {
    RobotSpec {
        name: name.into(),
        model: "diff_drive".into(),
        start,
        team: "blue".into(),
        program: "courier.rlg".into(),
        proc: "main".into(),
    }
}

/// A world on the delivery floor.
pub fn world(cfg: &OfficeConfig, robots: &[RobotSpec], seed: u64) -> OfficeWorld {
    OfficeWorld::new(cfg, robots, &delivery_dir(), SimParams::default(), seed)
        .unwrap_or_else(|e| panic!("{e}"))
}

/// Runs skill `action` of robot `i` until it ends (or `limit` seconds pass), calling
/// `each` after every step.
pub fn run_skill(
    w: &mut OfficeWorld,
    i: usize,
    action: &str,
    args: &[WVal],
    limit: f64,
    mut each: impl FnMut(&OfficeWorld),
) -> Option<SkillDone> {
    w.start(i, action, args).unwrap();
    let end = w.time() + limit;
    while w.time() < end {
        w.step(0.01);
        each(w);
        if let Some(d) = w.take_done(i) {
            return Some(d);
        }
    }
    None
}

/// A room name as a value.
pub fn room(name: &str) -> WVal {
    WVal::Sym(name.into())
}
