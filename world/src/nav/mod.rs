//! Navigation for wheeled robots on an occupancy floor: the floor and its walls as parry
//! shapes ([`floor`], [`shapes`]), global planning on the inflated grid ([`global`]),
//! look-ahead tracking ([`track`]), local avoidance by a dynamic window ([`local`]) and the
//! `goto` skill that ties them together with replanning ([`goto`]).

pub mod floor;
pub mod global;
pub mod goto;
pub mod local;
pub mod shapes;
pub mod track;

use crate::problem::Problems;
use serde::Deserialize;

/// Navigation parameters (`[office.nav]`), every default documented.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NavConfig {
    /// Cruising speed (m/s), at most the wheels' top speed. Default 0.8.
    pub max_speed: f64,
    /// Top turning rate (rad/s). Default 2.0.
    pub max_omega: f64,
    /// Look-ahead distance of the tracker (m). Default 0.5.
    pub lookahead: f64,
    /// Extra clearance from walls the global plan keeps beyond the radius (m). Default 0.1.
    pub wall_margin: f64,
    /// The gap to keep from people and other robots (m, surface to surface). Default 0.3.
    pub safety_margin: f64,
    /// How near the goal counts as arrived (m). Default 0.15.
    pub goal_tolerance: f64,
    /// How near the heading counts as aligned (rad). Default 0.05.
    pub heading_tolerance: f64,
    /// How often the controller runs (Hz). Default 20.
    pub control_hz: f64,
    /// Seconds without 0.2 m of progress before a replan, and after two replans `stuck`.
    /// Default 6.
    pub stuck_time: f64,
    /// A goto times out after `timeout_base + timeout_factor * length / max_speed` s.
    /// Default 30.
    pub timeout_base: f64,
    /// See `timeout_base`. Default 3.
    pub timeout_factor: f64,
    /// The mean speed `travel_time` assumes (m/s). Default 0.6.
    pub cruise_speed: f64,
}

impl Default for NavConfig {
    fn default() -> Self {
        NavConfig {
            max_speed: 0.8,
            max_omega: 2.0,
            lookahead: 0.5,
            wall_margin: 0.1,
            safety_margin: 0.3,
            goal_tolerance: 0.15,
            heading_tolerance: 0.05,
            control_hz: 20.0,
            stuck_time: 6.0,
            timeout_base: 30.0,
            timeout_factor: 3.0,
            cruise_speed: 0.6,
        }
    }
}

impl NavConfig {
    /// Checks every value against its documented range; `key` is the table's
    /// (`office.nav`).
    pub fn check(&self, key: &str, p: &mut Problems) {
        let fields = [
            ("max_speed", self.max_speed),
            ("max_omega", self.max_omega),
            ("lookahead", self.lookahead),
            ("wall_margin", self.wall_margin),
            ("safety_margin", self.safety_margin),
            ("goal_tolerance", self.goal_tolerance),
            ("heading_tolerance", self.heading_tolerance),
            ("control_hz", self.control_hz),
            ("stuck_time", self.stuck_time),
            ("timeout_base", self.timeout_base),
            ("timeout_factor", self.timeout_factor),
            ("cruise_speed", self.cruise_speed),
        ];
        for (name, v) in fields {
            p.range(&format!("{key}.{name}"), v);
        }
    }
}
