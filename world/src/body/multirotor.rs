//! A multirotor as a point mass in 3D: the controller commands an acceleration, the rotors
//! supply it plus gravity compensation within a thrust limit, the speed is capped, and the
//! vehicle never sinks below an altitude floor (the ground). Motion noise (gusts, rotor
//! imprecision) perturbs the commanded acceleration from the world's seeded RNG.

use crate::math::Vector3;
use crate::problem::Problems;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::Deserialize;

/// Gravity (m/s²).
pub const GRAVITY: f64 = 9.81;

/// The limits of a multirotor. Every default is a small quadrotor. A scenario's
/// `[office.drone.limits]` table may set any field.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MultirotorLimits {
    /// Top speed (m/s, 3D norm). Default 5.0.
    pub max_speed: f64,
    /// Top commanded acceleration (m/s², 3D norm, gravity excluded). Default 4.0.
    pub max_accel: f64,
    /// Top thrust per unit mass (m/s²): the norm of acceleration plus gravity compensation
    /// never exceeds it. Must exceed gravity. Default 2 g = 19.62.
    pub max_thrust: f64,
    /// The lowest altitude (m). Default 0.
    pub floor: f64,
    /// The position gain of the setpoint controller (1/s). Default 1.5.
    pub gain: f64,
    /// Motion noise: the standard deviation of the error on each axis of the commanded
    /// acceleration (m/s²), drawn every step before the limits apply. Default 0.2.
    pub noise: f64,
}

impl Default for MultirotorLimits {
    fn default() -> Self {
        MultirotorLimits {
            max_speed: 5.0,
            max_accel: 4.0,
            max_thrust: 2.0 * GRAVITY,
            floor: 0.0,
            gain: 1.5,
            noise: 0.2,
        }
    }
}

/// The state of a multirotor.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Multirotor {
    /// Position (m), z up.
    pub pos: Vector3,
    /// Velocity (m/s).
    pub vel: Vector3,
}

impl MultirotorLimits {
    /// Checks every value against its documented range; `key` is the table's
    /// (`office.drone.limits`).
    pub fn check(&self, key: &str, p: &mut Problems) {
        let fields = [
            ("max_speed", self.max_speed),
            ("max_accel", self.max_accel),
            ("max_thrust", self.max_thrust),
            ("floor", self.floor),
            ("gain", self.gain),
            ("noise", self.noise),
        ];
        for (name, v) in fields {
            p.range(&format!("{key}.{name}"), v);
        }
    }
}

impl Multirotor {
    /// A vehicle at rest at `pos`.
    #[must_use]
    pub fn at(pos: Vector3) -> Self {
        Multirotor {
            pos,
            vel: Vector3::zeros(),
        }
    }

    /// Advances by `dt` under the commanded acceleration `acc` (gravity excluded), perturbed
    /// by the motion noise, then saturated so that its norm is at most `max_accel`, the thrust
    /// `acc + g` at most `max_thrust` and never downwards (rotors only push), and the speed
    /// at most `max_speed`. Returns the thrust per unit mass used. With noise, three normal
    /// draws are taken from `rng` every step, whatever the command.
    pub fn step<R: Rng>(
        &mut self,
        acc: Vector3,
        lim: &MultirotorLimits,
        dt: f64,
        rng: &mut R,
    ) -> Vector3 {
        let mut acc = acc;
        if lim.noise > 0.0 {
            let mut n = || -> f64 { StandardNormal.sample(&mut *rng) };
            acc += Vector3::new(n(), n(), n()) * lim.noise;
        }
        let mut a = clamp3(acc, lim.max_accel);
        a.z = a.z.max(-GRAVITY);
        let g = Vector3::new(0.0, 0.0, GRAVITY);
        let mut thrust = a + g;
        if thrust.norm() > lim.max_thrust {
            // Keep gravity compensation, shorten the rest until the thrust fits.
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..40 {
                let mid = 0.5 * (lo + hi);
                if (a * mid + g).norm() <= lim.max_thrust {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            a *= lo;
            thrust = a + g;
        }
        let v = clamp3(self.vel + a * dt, lim.max_speed);
        self.vel = v;
        self.pos += v * dt;
        if self.pos.z < lim.floor {
            self.pos.z = lim.floor;
            self.vel.z = self.vel.z.max(0.0);
        }
        thrust
    }

    /// The acceleration a PD controller commands towards `target`: desired velocity
    /// `gain * error` capped at `max_speed`, reached at `max_accel`, braking in time.
    #[must_use]
    pub fn acc_to(&self, target: Vector3, lim: &MultirotorLimits, dt: f64) -> Vector3 {
        let e = target - self.pos;
        let d = e.norm();
        let brake = (2.0 * lim.max_accel * 0.7 * d).sqrt();
        let speed = (lim.gain * d).min(lim.max_speed).min(brake);
        let want = if d > 1e-12 {
            e * (speed / d)
        } else {
            Vector3::zeros()
        };
        (want - self.vel) / dt.max(1e-6)
    }
}

fn clamp3(v: Vector3, max: f64) -> Vector3 {
    let n = v.norm();
    if n > max && n > 0.0 { v * (max / n) } else { v }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn rng() -> ChaCha8Rng {
        ChaCha8Rng::seed_from_u64(7)
    }

    #[test]
    fn reaches_a_setpoint_within_the_limits() {
        let lim = MultirotorLimits::default();
        let mut m = Multirotor::at(Vector3::new(0.0, 0.0, 0.0));
        let goal = Vector3::new(8.0, -3.0, 4.0);
        let dt = 0.01;
        let mut r = rng();
        for _ in 0..3000 {
            let v0 = m.vel;
            let thrust = m.step(m.acc_to(goal, &lim, dt), &lim, dt, &mut r);
            assert!(thrust.norm() <= lim.max_thrust + 1e-9);
            assert!(thrust.z >= -1e-12);
            assert!(m.vel.norm() <= lim.max_speed + 1e-9);
            assert!((m.vel - v0).norm() <= lim.max_accel * dt + 1e-9);
            assert!(m.pos.z >= lim.floor);
        }
        assert!((m.pos - goal).norm() < 0.05, "{:?}", m.pos);
        assert!(m.vel.norm() < 0.05);
    }

    #[test]
    fn the_floor_stops_a_dive() {
        let lim = MultirotorLimits {
            floor: 0.5,
            ..MultirotorLimits::default()
        };
        let mut m = Multirotor::at(Vector3::new(0.0, 0.0, 2.0));
        for _ in 0..1000 {
            m.step(Vector3::new(0.0, 0.0, -100.0), &lim, 0.01, &mut rng());
            assert!(m.pos.z >= 0.5);
        }
        assert_eq!(m.pos.z, 0.5);
    }

    #[test]
    fn a_weak_thrust_limit_shortens_the_acceleration() {
        let lim = MultirotorLimits {
            max_thrust: 11.0,
            noise: 0.0,
            ..MultirotorLimits::default()
        };
        let mut m = Multirotor::at(Vector3::new(0.0, 0.0, 1.0));
        let t = m.step(Vector3::new(4.0, 0.0, 0.0), &lim, 0.01, &mut rng());
        assert!(t.norm() <= 11.0 + 1e-9);
        assert!((t.z - GRAVITY).abs() < 1e-9);
        assert!(m.vel.x > 0.0);
    }

    #[test]
    fn noise_perturbs_a_hover_and_the_controller_holds_it() {
        let lim = MultirotorLimits::default();
        let goal = Vector3::new(0.0, 0.0, 2.0);
        let (mut quiet, mut noisy) = (Multirotor::at(goal), Multirotor::at(goal));
        let still = MultirotorLimits { noise: 0.0, ..lim };
        let mut r = rng();
        let mut worst: f64 = 0.0;
        for _ in 0..2000 {
            quiet.step(quiet.acc_to(goal, &still, 0.01), &still, 0.01, &mut r);
            noisy.step(noisy.acc_to(goal, &lim, 0.01), &lim, 0.01, &mut r);
            worst = worst.max((noisy.pos - goal).norm());
        }
        assert_eq!(quiet.pos, goal, "no noise, no drift");
        assert!(worst > 0.0 && worst < 0.05, "{worst}");
    }
}
