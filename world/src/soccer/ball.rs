//! The ball: radius 0.11 m, rolling friction as a constant deceleration `a` (the speed falls
//! by `a` per second in a straight line until the ball stops: from speed `v` it rolls
//! `v² / 2a` metres in `v / a` seconds, integrated exactly in every step), bounces off robots
//! (their contact found by parry, `contact.rs`).

use super::contact::disc_contact;
use crate::math::Vector2;

/// The ball's radius (m).
pub(crate) const BALL_RADIUS: f64 = 0.11;

/// The coefficient of restitution of a ball bouncing off a robot.
pub(crate) const RESTITUTION: f64 = 0.4;

/// The ball's state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Ball {
    /// Position (m).
    pub(crate) pos: Vector2,
    /// Velocity (m/s).
    pub(crate) vel: Vector2,
    /// The player holding it (dribbling), by index.
    pub(crate) owner: Option<usize>,
    /// The last player to touch it, by index.
    pub(crate) last_touch: Option<usize>,
    /// The player who kicked it last and when (s): a kicker cannot catch its own kick at once.
    pub(crate) kick: Option<(usize, f64)>,
}

impl Ball {
    /// A ball at rest at `pos`, touched by no one.
    #[must_use]
    pub(crate) fn at(pos: Vector2) -> Self {
        Ball {
            pos,
            vel: Vector2::zeros(),
            owner: None,
            last_touch: None,
            kick: None,
        }
    }

    /// Rolls a free ball for `dt` under the constant deceleration `decel`, exactly.
    pub(crate) fn roll(&mut self, decel: f64, dt: f64) {
        let s = self.vel.norm();
        if s <= 0.0 {
            return;
        }
        let dir = self.vel / s;
        if s > decel * dt {
            self.pos += dir * (s * dt - 0.5 * decel * dt * dt);
            self.vel = dir * (s - decel * dt);
        } else {
            self.pos += dir * (s * s / (2.0 * decel));
            self.vel = Vector2::zeros();
        }
    }

    /// Where the free ball will be after `t` seconds if nothing touches it.
    #[must_use]
    pub(crate) fn predict(&self, decel: f64, t: f64) -> Vector2 {
        self.pos + self.vel * roll_fraction(self.vel.norm(), decel, t)
    }

    /// Where the free ball will stop if nothing touches it.
    #[must_use]
    pub(crate) fn rest_point(&self, decel: f64) -> Vector2 {
        let s = self.vel.norm();
        if s <= 0.0 {
            return self.pos;
        }
        self.pos + self.vel * (s / (2.0 * decel))
    }

    /// Bounces the ball off a disc at `centre` of radius `r` moving at `vel`: the ball is put
    /// back at contact distance and its relative normal velocity reversed and damped.
    /// Returns whether it bounced (it was moving into the disc).
    pub(crate) fn bounce_off_disc(&mut self, centre: Vector2, r: f64, vel: Vector2) -> bool {
        let Some(c) = disc_contact(centre, r, self.pos, BALL_RADIUS, 0.0) else {
            return false;
        };
        if c.dist >= 0.0 {
            return false;
        }
        let n = c.normal;
        self.pos = centre + n * (r + BALL_RADIUS);
        let rel = self.vel - vel;
        let vn = rel.dot(&n);
        if vn < 0.0 {
            self.vel -= n * ((1.0 + RESTITUTION) * vn);
            return true;
        }
        false
    }
}

/// The distance a ball at speed `s` rolls in `t` seconds, divided by `s` (so that
/// `pos + vel * roll_fraction` is its position then).
#[must_use]
pub(crate) fn roll_fraction(s: f64, decel: f64, t: f64) -> f64 {
    if s <= 0.0 {
        return 0.0;
    }
    let stop = s / decel;
    let t = t.min(stop);
    (s * t - 0.5 * decel * t * t) / s
}

/// The time a ball kicked at speed `s` needs to roll `d` metres, or `None` if it stops short.
#[must_use]
pub(crate) fn time_to_roll(s: f64, decel: f64, d: f64) -> Option<f64> {
    let disc = s * s - 2.0 * decel * d;
    if disc < 0.0 {
        return None;
    }
    Some((s - disc.sqrt()) / decel)
}

/// The speed to kick a ball so that it still has speed `arrive` after `d` metres.
#[must_use]
pub(crate) fn speed_for(d: f64, arrive: f64, decel: f64) -> f64 {
    (arrive * arrive + 2.0 * decel * d).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rolling_ball_stops_where_the_friction_law_says() {
        let mut b = Ball::at(Vector2::new(0.0, 0.0));
        b.vel = Vector2::new(3.0, 4.0);
        let a = 0.5;
        let mut t: f64 = 0.0;
        while b.vel.norm() > 0.0 {
            b.roll(a, 0.01);
            t += 0.01;
        }
        // 5 m/s at 0.5 m/s²: 25 m in 10 s.
        assert!((b.pos.norm() - 25.0).abs() < 1e-9, "{}", b.pos.norm());
        assert!((t - 10.0).abs() < 0.011);
        assert!((time_to_roll(5.0, a, 25.0).unwrap() - 10.0).abs() < 1e-6);
        assert!(time_to_roll(5.0, a, 26.0).is_none());
    }

    #[test]
    fn a_ball_bounces_off_a_resting_disc() {
        let mut b = Ball::at(Vector2::new(0.3, 0.0));
        b.vel = Vector2::new(-2.0, 0.0);
        assert!(b.bounce_off_disc(Vector2::zeros(), 0.25, Vector2::zeros()));
        assert!((b.vel.x - 2.0 * RESTITUTION).abs() < 1e-12);
        assert!((b.pos.x - 0.36).abs() < 1e-12);
    }
}
