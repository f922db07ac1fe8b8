//! Omnidirectional drive (soccer robots): a holonomic disc whose velocity in the plane and
//! turn rate are commanded independently, with speed, acceleration and turn-rate limits that
//! saturate the command, and motion noise on the command from the world's seeded RNG.

use crate::math::{Vector2, wrap_angle};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

/// The physical limits of an omnidirectional robot. Every default is an MSL-sized robot.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OmniLimits {
    /// Top speed in the plane (m/s). Default 2.5.
    pub max_speed: f64,
    /// Top linear acceleration (m/s²), braking included. Default 3.0.
    pub max_accel: f64,
    /// Top turn rate (rad/s). Default 6.0.
    pub max_turn_rate: f64,
    /// Top angular acceleration (rad/s²). Default 30.0.
    pub max_turn_accel: f64,
    /// Motion noise: the standard deviation of the error on each axis of the commanded
    /// velocity, as a fraction of the commanded speed (wheel slip). Default 0.03.
    pub noise: f64,
}

impl Default for OmniLimits {
    fn default() -> Self {
        OmniLimits {
            max_speed: 2.5,
            max_accel: 3.0,
            max_turn_rate: 6.0,
            max_turn_accel: 30.0,
            noise: 0.03,
        }
    }
}

/// A velocity command: world-frame velocity (m/s) and turn rate (rad/s).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OmniCmd {
    /// Desired velocity in the world frame (m/s).
    pub vel: Vector2,
    /// Desired turn rate (rad/s).
    pub omega: f64,
}

/// The state of an omnidirectional robot.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OmniBody {
    /// Position (m).
    pub pos: Vector2,
    /// Heading (rad), in (-pi, pi].
    pub theta: f64,
    /// Velocity in the world frame (m/s).
    pub vel: Vector2,
    /// Turn rate (rad/s).
    pub omega: f64,
}

impl OmniBody {
    /// A robot at rest at `(x, y)` heading `theta`.
    #[must_use]
    pub fn at(x: f64, y: f64, theta: f64) -> Self {
        OmniBody {
            pos: Vector2::new(x, y),
            theta: wrap_angle(theta),
            ..OmniBody::default()
        }
    }

    /// Advances by `dt`: the command is perturbed by the motion noise, then saturated (the
    /// change of velocity to `max_accel * dt`, the speed to `max_speed`, likewise the turn
    /// rate), then integrated. The limits hold after every step whatever the command.
    pub fn step<R: Rng>(&mut self, cmd: OmniCmd, lim: &OmniLimits, dt: f64, rng: &mut R) {
        let mut want = cmd.vel;
        if lim.noise > 0.0 {
            let s = lim.noise * want.norm();
            if s > 0.0 {
                let nx: f64 = StandardNormal.sample(rng);
                let ny: f64 = StandardNormal.sample(rng);
                want += Vector2::new(nx, ny) * s;
            }
        }
        let want = clamp_norm(want, lim.max_speed);
        let dv = clamp_norm(want - self.vel, lim.max_accel * dt);
        // Projecting onto the speed disc cannot lengthen the step: the acceleration holds.
        self.vel = clamp_norm(self.vel + dv, lim.max_speed);
        let w = cmd.omega.clamp(-lim.max_turn_rate, lim.max_turn_rate);
        let dw = (w - self.omega).clamp(-lim.max_turn_accel * dt, lim.max_turn_accel * dt);
        self.omega = (self.omega + dw).clamp(-lim.max_turn_rate, lim.max_turn_rate);
        self.pos += self.vel * dt;
        self.theta = wrap_angle(self.theta + self.omega * dt);
    }

    /// The unit vector of the heading.
    #[must_use]
    pub(crate) fn heading(&self) -> Vector2 {
        Vector2::new(self.theta.cos(), self.theta.sin())
    }
}

/// `v` shortened to length `max` when longer.
#[must_use]
pub(crate) fn clamp_norm(v: Vector2, max: f64) -> Vector2 {
    let n = v.norm();
    if n > max && n > 0.0 { v * (max / n) } else { v }
}

/// The command that drives `body` to `target` (and heading `theta`) as fast as the limits
/// allow and stops there: the speed is the one from which braking at `max_accel` stops at
/// the target, capped by `speed`; the turn rate likewise.
#[must_use]
pub fn cmd_to(
    body: &OmniBody,
    target: Vector2,
    theta: f64,
    speed: f64,
    lim: &OmniLimits,
) -> OmniCmd {
    let d = target - body.pos;
    let dist = d.norm();
    let v = (2.0 * lim.max_accel * 0.8 * dist)
        .sqrt()
        .min(speed)
        .min(lim.max_speed);
    let vel = if dist > 1e-9 {
        d * (v / dist)
    } else {
        Vector2::zeros()
    };
    OmniCmd {
        vel,
        omega: turn_rate_to(body.theta, theta, lim),
    }
}

/// The turn rate that turns from `from` to `to` and stops there.
#[must_use]
pub(crate) fn turn_rate_to(from: f64, to: f64, lim: &OmniLimits) -> f64 {
    let e = wrap_angle(to - from);
    let w = (2.0 * lim.max_turn_accel * 0.8 * e.abs())
        .sqrt()
        .min(lim.max_turn_rate);
    w.copysign(e)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn wild_commands_never_break_the_limits() {
        let lim = OmniLimits::default();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut b = OmniBody::at(0.0, 0.0, 0.0);
        let dt = 0.01;
        for i in 0..5000 {
            let k = f64::from(i);
            let cmd = OmniCmd {
                vel: Vector2::new((k * 0.37).sin() * 9.0, (k * 0.11).cos() * 9.0),
                omega: (k * 0.05).sin() * 20.0,
            };
            let (v0, w0) = (b.vel, b.omega);
            b.step(cmd, &lim, dt, &mut rng);
            assert!(b.vel.norm() <= lim.max_speed + 1e-9);
            assert!((b.vel - v0).norm() <= lim.max_accel * dt + 1e-9);
            assert!(b.omega.abs() <= lim.max_turn_rate + 1e-9);
            assert!((b.omega - w0).abs() <= lim.max_turn_accel * dt + 1e-9);
        }
    }

    #[test]
    fn cmd_to_reaches_the_target_and_stops() {
        let lim = OmniLimits::default();
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut b = OmniBody::at(1.0, 1.0, 0.0);
        let goal = Vector2::new(6.0, 4.0);
        for _ in 0..600 {
            let c = cmd_to(&b, goal, 2.0, 9.0, &lim);
            b.step(c, &lim, 0.01, &mut rng);
        }
        assert!((b.pos - goal).norm() < 0.05, "{:?}", b.pos);
        assert!(b.vel.norm() < 0.1);
        assert!((b.theta - 2.0).abs() < 0.02);
    }
}
