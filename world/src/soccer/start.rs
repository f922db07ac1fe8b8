//! What the soccer world asks of our robots: one to five, `omni`, one team that is not the
//! opponents', each starting on the scene (the field and its run-off) without overlapping
//! another robot, ours or an opponent in its formation.

use super::config::SoccerConfig;
use super::field;
use super::player::{Side, formation};
use crate::math::Vector2;
use crate::model::RobotSpec;
use crate::problem::{Problems, check_robots};

/// Checks our robots; problems are keyed `robots[i]...`.
pub(crate) fn check_ours(cfg: &SoccerConfig, robots: &[RobotSpec], p: &mut Problems) {
    check_robots(robots, p);
    if robots.is_empty() || robots.len() > 5 {
        let message = format!("soccer needs 1 to 5 robots, not {}", robots.len());
        p.push(
            "robots",
            message,
            Some("the field holds five a side".into()),
        );
    }
    for (i, r) in robots.iter().enumerate() {
        check_one(cfg, robots, i, p);
        if let Some(why) = overlap(cfg, robots, i) {
            let key = format!("robots[{i}].start");
            let message = format!("`{key}` = {:?}: robot `{}` would {why}", r.start, r.name);
            let hint = format!("start robots at least {} m apart", 2.0 * cfg.robot_radius);
            p.push(&key, message, Some(hint));
        }
    }
}

fn check_one(cfg: &SoccerConfig, robots: &[RobotSpec], i: usize, p: &mut Problems) {
    let r = &robots[i];
    if (1..=cfg.opponents).any(|k| r.name == format!("opp{k}")) {
        let message = format!("`robots[{i}].name`: `{}` is taken by the opponents", r.name);
        p.push(&format!("robots[{i}].name"), message, None);
    }
    if r.model != "omni" {
        let message = format!(
            "`robots[{i}].model` = \"{}\" cannot play soccer: use \"omni\"",
            r.model
        );
        p.push(&format!("robots[{i}].model"), message, None);
    }
    let key = format!("robots[{i}].team");
    if r.team != robots[0].team {
        let message = format!(
            "`{key}` = \"{}\" differs from \"{}\": our robots are one team",
            r.team, robots[0].team
        );
        p.push(&key, message, None);
    } else if r.team == cfg.opp_team {
        let message = format!(
            "`{key}` = \"{}\" is the opponents' (`soccer.opp_team`)",
            r.team
        );
        p.push(&key, message, None);
    }
    let pos = Vector2::new(r.start[0], r.start[1]);
    if !(pos.x.is_finite() && pos.y.is_finite() && field::in_scene(pos, cfg.robot_radius)) {
        let key = format!("robots[{i}].start");
        let message = format!(
            "`{key}` = {:?}: robot `{}` would stand off the field",
            r.start, r.name
        );
        let (w, h) = (field::X1 + field::MARGIN, field::Y1 + field::MARGIN);
        let rr = cfg.robot_radius;
        let hint = format!(
            "x in [{rr}, {}] and y in [{rr}, {}] m keep its disc on the scene",
            w - rr,
            h - rr
        );
        p.push(&key, message, Some(hint));
    }
}

/// What robot `i` overlaps at the kick-off, if anything: a robot before it, or an opponent.
fn overlap(cfg: &SoccerConfig, robots: &[RobotSpec], i: usize) -> Option<String> {
    let [x, y, _] = robots[i].start;
    let near = |ox: f64, oy: f64| (ox - x).hypot(oy - y) < 2.0 * cfg.robot_radius;
    if let Some(o) = robots[..i].iter().find(|o| near(o.start[0], o.start[1])) {
        return Some(format!("overlap robot `{}` at the kick-off", o.name));
    }
    let opponents = formation(cfg.opponents.min(5), Side::Theirs);
    let k = opponents.iter().position(|(q, _)| near(q.x, q.y))?;
    Some(format!("overlap opponent `opp{}` at the kick-off", k + 1))
}
