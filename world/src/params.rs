//! The simulation's parameters, in one place, every default documented.

use crate::problem::Problems;
use serde::Deserialize;

/// How the simulation steps. A scenario's `[params]` table overrides any field.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimParams {
    /// The physics step in seconds. Default 0.01 (10 ms).
    pub dt: f64,
    /// How often each robot's program sees the world (its sensed fluents are refreshed and
    /// a waiting program re-evaluates its conditions), in Hz. Default 10.
    pub cycle_hz: f64,
    /// How often the laser scanner fires, in Hz. Default 10.
    pub laser_hz: f64,
    /// How often the pose estimate is refreshed, in Hz. Default 50.
    pub pose_hz: f64,
    /// How often the ball is looked for by the camera, in Hz. Default 30.
    pub camera_hz: f64,
    /// How often a world frame is written to the trace, in Hz. Default 10.
    pub frame_hz: f64,
}

impl Default for SimParams {
    fn default() -> Self {
        SimParams {
            dt: 0.01,
            cycle_hz: 10.0,
            laser_hz: 10.0,
            pose_hz: 50.0,
            camera_hz: 30.0,
            frame_hz: 10.0,
        }
    }
}

/// The time after `steps` steps of `dt`: the nearest double to the exact product. When `dt`
/// divides a second into a whole number of steps (0.01 s: 100), the count is divided by that
/// number, so 24,420 steps of 10 ms read `244.2`, not the `244.20000000000002` of
/// `24420.0 * 0.01`; otherwise it is the product.
#[must_use]
pub fn step_time(steps: u64, dt: f64) -> f64 {
    let per_second = (1.0 / dt).round();
    if per_second >= 1.0 && (per_second * dt - 1.0).abs() < 1e-12 {
        steps as f64 / per_second
    } else {
        steps as f64 * dt
    }
}

impl SimParams {
    /// Every physics steps, how many physics steps make one period of a rate in Hz (at least 1).
    #[must_use]
    pub fn steps_per(&self, hz: f64) -> u64 {
        ((1.0 / (hz * self.dt)).round() as u64).max(1)
    }

    /// Checks every value against its documented range (keys `params.dt`, ...).
    pub fn check(&self, p: &mut Problems) {
        let fields = [
            ("dt", self.dt),
            ("cycle_hz", self.cycle_hz),
            ("laser_hz", self.laser_hz),
            ("pose_hz", self.pose_hz),
            ("camera_hz", self.camera_hz),
            ("frame_hz", self.frame_hz),
        ];
        for (name, v) in fields {
            p.range(&format!("params.{name}"), v);
        }
    }

    /// Checks every value; see [`SimParams::check`].
    ///
    /// # Errors
    /// Every value out of its range.
    pub fn validate(&self) -> Result<(), Problems> {
        let mut p = Problems::default();
        self.check(&mut p);
        p.into_result()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_times_are_the_nearest_doubles() {
        assert_eq!(step_time(24_420, 0.01), 244.2);
        assert_eq!(step_time(200, 0.01), 2.0);
        assert_eq!(step_time(3, 0.1), 0.3);
        assert_eq!(step_time(7, 0.004), 0.028);
        // A step that does not divide a second: the product.
        assert_eq!(step_time(3, 0.03), 3.0 * 0.03);
    }

    #[test]
    fn defaults_give_ten_steps_per_cycle() {
        let p = SimParams::default();
        assert_eq!(p.steps_per(p.cycle_hz), 10);
        assert_eq!(p.steps_per(p.laser_hz), 10);
        assert!(p.validate().is_ok());
        let bad = SimParams { dt: -1.0, ..p };
        assert!(bad.validate().is_err());
        let fast = SimParams {
            dt: 1e-9,
            cycle_hz: 1e9,
            ..p
        };
        let e = fast.validate().unwrap_err();
        assert_eq!(e.0.len(), 2, "{e}");
        assert_eq!(
            (e.0[0].key.as_str(), e.0[1].key.as_str()),
            ("params.dt", "params.cycle_hz")
        );
    }
}
