//! Where office robots may start: a known model, the footprint disc inside the map, clear
//! of walls and closed doors, and not overlapping a robot listed before it.

use super::world::OfficeWorld;
use crate::model::RobotSpec;
use crate::problem::{Problems, check_robots};

/// Checks every robot's model and start pose; problems are keyed `robots[i]...`.
pub(crate) fn check_starts(w: &OfficeWorld, robots: &[RobotSpec], p: &mut Problems) {
    check_robots(robots, p);
    for (i, spec) in robots.iter().enumerate() {
        if !matches!(spec.model.as_str(), "diff_drive" | "multirotor") {
            let key = format!("robots[{i}].model");
            let message = format!(
                "`{key}` = `{}`: office robots are `diff_drive` or `multirotor`",
                spec.model
            );
            p.push(&key, message, None);
        }
        if let Some((why, hint)) = blocked(w, robots, i) {
            let key = format!("robots[{i}].start");
            let message = format!(
                "`{key}` = {:?}: robot `{}` would {why}",
                spec.start, spec.name
            );
            p.push(&key, message, Some(hint));
        }
    }
}

/// Why robot `i` cannot start where it is, and a hint; `None` when it can.
fn blocked(w: &OfficeWorld, robots: &[RobotSpec], i: usize) -> Option<(String, String)> {
    let [x, y, _] = robots[i].start;
    let r = w.cfg.robot.radius;
    let (width, height) = (w.map.width_m(), w.map.height_m());
    let inside = x.is_finite()
        && y.is_finite()
        && x - r >= 0.0
        && y - r >= 0.0
        && x + r <= width
        && y + r <= height;
    if !inside {
        let why = format!("stand outside the {width} x {height} m map");
        let hint = format!(
            "x in [{r}, {}] and y in [{r}, {}] m keep its {r} m disc on the map",
            width - r,
            height - r
        );
        return Some((why, hint));
    }
    if w.map.disc_hits(x, y, r, &w.closed_rects()) {
        let why = "stand in a wall or a closed door".to_string();
        return Some((why, format!("its {r} m disc must be clear of walls")));
    }
    let other = robots[..i].iter().find(|o| {
        let [ox, oy, _] = o.start;
        (ox - x).hypot(oy - y) < 2.0 * r
    })?;
    let why = format!("overlap robot `{}` at the start", other.name);
    Some((why, format!("start robots at least {} m apart", 2.0 * r)))
}
