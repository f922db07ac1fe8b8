//! Differential drive (unicycle kinematics with wheel-speed and acceleration limits).
//!
//! A command `(v, omega)` becomes target wheel speeds `v -+ omega * b / 2`; when either
//! exceeds the speed limit both are scaled down together (the curvature is kept); each wheel
//! then moves towards its target by at most the acceleration limit times `dt`, and the pose
//! is integrated exactly over `dt` along the arc the two wheel speeds describe. Motion noise
//! is wheel slip: each wheel's travel over the step is perturbed by a normal deviate whose
//! standard deviation is `noise` times the travel, drawn from the world's seeded RNG.

use crate::math::wrap_angle;
use crate::problem::Problems;
use rand::Rng;
use rand_distr::{Distribution, Normal};
use serde::Deserialize;

/// The limits of a differential-drive base. A scenario's `[office.robot]` table may set any
/// field.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DiffDriveLimits {
    /// The distance between the wheels (m). Default 0.4.
    pub wheel_base: f64,
    /// The top speed of each wheel's rim (m/s). Default 1.0.
    pub max_wheel_speed: f64,
    /// The top acceleration of each wheel's rim (m/s^2). Default 2.0.
    pub max_wheel_accel: f64,
    /// Wheel slip: the standard deviation of a wheel's travel per step as a fraction of that
    /// travel. Default 0.02 (0 for a noiseless robot).
    pub noise: f64,
}

impl Default for DiffDriveLimits {
    fn default() -> Self {
        DiffDriveLimits {
            wheel_base: 0.4,
            max_wheel_speed: 1.0,
            max_wheel_accel: 2.0,
            noise: 0.02,
        }
    }
}

impl DiffDriveLimits {
    /// Checks every value against its documented range; `key` is the table's
    /// (`office.robot.wheels`).
    pub fn check(&self, key: &str, p: &mut Problems) {
        let fields = [
            ("wheel_base", self.wheel_base),
            ("max_wheel_speed", self.max_wheel_speed),
            ("max_wheel_accel", self.max_wheel_accel),
            ("noise", self.noise),
        ];
        for (name, v) in fields {
            p.range(&format!("{key}.{name}"), v);
        }
    }

    /// The top forward speed (m/s).
    #[must_use]
    pub fn max_speed(&self) -> f64 {
        self.max_wheel_speed
    }

    /// The top turning rate on the spot (rad/s).
    #[must_use]
    pub fn max_omega(&self) -> f64 {
        2.0 * self.max_wheel_speed / self.wheel_base
    }

    /// The wheel speeds `[left, right]` for a command, saturated to the speed limit with the
    /// curvature kept.
    #[must_use]
    pub fn wheel_targets(&self, v: f64, omega: f64) -> [f64; 2] {
        let half = omega * self.wheel_base / 2.0;
        let (l, r) = (v - half, v + half);
        let top = l.abs().max(r.abs());
        if top > self.max_wheel_speed {
            let k = self.max_wheel_speed / top;
            [l * k, r * k]
        } else {
            [l, r]
        }
    }
}

/// A differential-drive body: its pose and the speeds its wheels turn at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiffDrive {
    /// The pose `[x, y, theta]` (m, m, rad).
    pub pose: [f64; 3],
    /// The wheel rim speeds `[left, right]` (m/s), always within the limits.
    pub wheels: [f64; 2],
    /// Its limits.
    pub limits: DiffDriveLimits,
}

/// One proposed step: the wheel speeds and pose it would lead to.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    /// The wheel speeds at the end of the step.
    pub wheels: [f64; 2],
    /// The pose at the end of the step.
    pub pose: [f64; 3],
}

impl DiffDrive {
    /// A body at rest at `pose`.
    #[must_use]
    pub fn new(pose: [f64; 3], limits: DiffDriveLimits) -> Self {
        DiffDrive {
            pose,
            wheels: [0.0, 0.0],
            limits,
        }
    }

    /// The body's forward speed (m/s) and turning rate (rad/s) from its wheels.
    #[must_use]
    pub fn velocity(&self) -> (f64, f64) {
        let [l, r] = self.wheels;
        ((l + r) / 2.0, (r - l) / self.limits.wheel_base)
    }

    /// Where a command `(v, omega)` held for `dt` takes the body, with the wheels limited
    /// and slip drawn from `rng` (no slip when the limits' noise is 0). Nothing changes until
    /// [`DiffDrive::commit`].
    pub fn propose(&self, v: f64, omega: f64, dt: f64, rng: &mut impl Rng) -> Motion {
        let target = self.limits.wheel_targets(v, omega);
        let dv = self.limits.max_wheel_accel * dt;
        let wheels = [0, 1].map(|i| {
            let w = self.wheels[i] + (target[i] - self.wheels[i]).clamp(-dv, dv);
            w.clamp(-self.limits.max_wheel_speed, self.limits.max_wheel_speed)
        });
        let mut travel = wheels.map(|w| w * dt);
        if self.limits.noise > 0.0 {
            for t in &mut travel {
                let sd = self.limits.noise * t.abs();
                if sd > 0.0 {
                    *t += Normal::new(0.0, sd).map_or(0.0, |n| n.sample(rng));
                }
            }
        }
        Motion {
            wheels,
            pose: integrate_arc(self.pose, travel, self.limits.wheel_base),
        }
    }

    /// Takes a proposed step.
    pub fn commit(&mut self, m: Motion) {
        self.pose = m.pose;
        self.wheels = m.wheels;
    }

    /// Stops the wheels at once (a contact) without moving.
    pub fn stop(&mut self) {
        self.wheels = [0.0, 0.0];
    }
}

/// The pose after the wheels travel `[left, right]` metres: an exact arc (or a straight line).
#[must_use]
pub fn integrate_arc(pose: [f64; 3], travel: [f64; 2], wheel_base: f64) -> [f64; 3] {
    let [x, y, th] = pose;
    let ds = (travel[0] + travel[1]) / 2.0;
    let dth = (travel[1] - travel[0]) / wheel_base;
    if dth.abs() < 1e-12 {
        let m = th + dth / 2.0;
        return [x + ds * m.cos(), y + ds * m.sin(), wrap_angle(th + dth)];
    }
    let r = ds / dth;
    let th2 = th + dth;
    [
        x + r * (th2.sin() - th.sin()),
        y - r * (th2.cos() - th.cos()),
        wrap_angle(th2),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn quiet() -> DiffDriveLimits {
        DiffDriveLimits {
            noise: 0.0,
            ..DiffDriveLimits::default()
        }
    }

    #[test]
    fn saturation_keeps_the_curvature() {
        let l = quiet();
        let [a, b] = l.wheel_targets(2.0, 2.0);
        assert!(a.abs().max(b.abs()) <= l.max_wheel_speed + 1e-12);
        // Curvature omega / v = (b - a) / b_w / ((a + b) / 2) stays 1.
        let k = (b - a) / l.wheel_base / ((a + b) / 2.0);
        assert!((k - 1.0).abs() < 1e-12);
    }

    #[test]
    fn wheels_accelerate_within_the_limit() {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut d = DiffDrive::new([0.0, 0.0, 0.0], quiet());
        let m = d.propose(1.0, 0.0, 0.01, &mut rng);
        assert!((m.wheels[0] - 0.02).abs() < 1e-12);
        d.commit(m);
        for _ in 0..100 {
            let m = d.propose(1.0, 0.0, 0.01, &mut rng);
            assert!((m.wheels[0] - d.wheels[0]).abs() <= 0.02 + 1e-12);
            d.commit(m);
        }
        assert!((d.wheels[0] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_full_circle_returns_to_the_start() {
        // Wheels at 0.1 and 0.3 m/s: v = 0.2, omega = 0.5 rad/s, a circle of radius 0.4 m.
        let b = 0.4;
        let mut p = [1.0, 2.0, 0.3];
        let steps = (std::f64::consts::TAU / 0.5 / 0.01).round() as usize;
        let dt = std::f64::consts::TAU / 0.5 / steps as f64;
        for _ in 0..steps {
            p = integrate_arc(p, [0.1 * dt, 0.3 * dt], b);
        }
        assert!((p[0] - 1.0).abs() < 1e-9 && (p[1] - 2.0).abs() < 1e-9);
        assert!(wrap_angle(p[2] - 0.3).abs() < 1e-9);
    }
}
