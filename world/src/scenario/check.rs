//! The checks of a scenario that need no map: every numeric key in its range, the robots'
//! count, names and headings, the world's table, scheduled requests within the duration.

use super::{Raw, WorldConfig};
use crate::office::OfficeConfig;
use crate::problem::{Problems, check_robots};

/// The most physics steps a run may take (10^6 s at the default 10 ms step).
pub const MAX_RUN_STEPS: f64 = 1e8;

/// Checks a run's length: `duration` (the scenario's, or `--until`) in its range and at most
/// [`MAX_RUN_STEPS`] steps of `dt`.
pub(super) fn duration(key: &str, duration: f64, dt: f64, p: &mut Problems) {
    let before = p.0.len();
    p.range("duration", duration);
    if let Some(q) = p.0.get_mut(before) {
        q.key = key.to_string();
        q.message = q.message.replacen("`duration`", &format!("`{key}`"), 1);
        return;
    }
    let mut step = Problems::default();
    step.range("params.dt", dt);
    // A step out of its own range is reported as such, not as too many steps.
    let steps = duration / dt;
    if step.is_empty() && steps > MAX_RUN_STEPS {
        let message = format!(
            "`{key}` = {duration} s is {steps:e} steps of {dt} s, more than {MAX_RUN_STEPS:e}"
        );
        let hint = "a run takes at most 10^8 physics steps (days of computing); shorten it or \
                    use a coarser `params.dt`";
        p.push(key, message, Some(hint.into()));
    }
}

/// Checks `raw`; its world and configuration when its world and table make sense.
pub(super) fn raw(raw: &Raw, p: &mut Problems) -> Option<WorldConfig> {
    duration("duration", raw.duration, raw.params.dt, p);
    p.range("max_steps", raw.max_steps as f64);
    raw.params.check(p);
    check_robots(&raw.robots, p);
    let world = world(raw, p)?;
    match &world {
        WorldConfig::Office(o) => {
            o.check(p);
            scheduled_within(o, raw.duration, p);
        }
        WorldConfig::Soccer(s) => s.check(p),
    }
    Some(world)
}

/// The world named by `world`, with its table.
fn world(raw: &Raw, p: &mut Problems) -> Option<WorldConfig> {
    let (message, hint) = match (raw.world.as_str(), &raw.office, &raw.soccer) {
        ("office", Some(o), None) => return Some(WorldConfig::Office(Box::new(o.clone()))),
        ("soccer", None, Some(c)) => return Some(WorldConfig::Soccer(Box::new(c.clone()))),
        ("office", None, _) => (
            "an office scenario needs an `[office]` table".to_string(),
            "see docs/scenarios.md",
        ),
        ("soccer", _, None) => (
            "a soccer scenario needs a `[soccer]` table (it may be empty)".to_string(),
            "add `[soccer]`; its keys are in docs/worlds.md",
        ),
        (k @ ("office" | "soccer"), ..) => (
            format!("a `{k}` scenario has a table of another world"),
            "keep only the table of the scenario's world",
        ),
        (other, ..) => (
            format!("unknown world `{other}`"),
            "the worlds are `office` and `soccer`",
        ),
    };
    p.push("world", message, Some(hint.to_string()));
    None
}

/// Every scheduled request after `duration` is a problem: it would never come.
fn scheduled_within(o: &OfficeConfig, duration: f64, p: &mut Problems) {
    for (i, s) in o.requests.scheduled.iter().enumerate() {
        if s.at > duration {
            let key = format!("office.requests.scheduled[{i}].at");
            let message = format!(
                "`{key}` = {} is after the scenario's `duration` ({duration} s)",
                s.at
            );
            let hint = "a request after the end never comes: schedule it within the run, or \
                        lengthen `duration`";
            p.push(&key, message, Some(hint.into()));
        }
    }
}
