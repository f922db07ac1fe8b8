//! The world functions programs plan with, computed from the current geometry and the
//! configured noise: travel and intercept times, the chance that a pass, shot or dribble
//! works, and a free spot to stand in.
//!
//! The models: a player reaches a point accelerating at `max_accel` up to `max_speed` after
//! a reaction time; an opponent stops a kicked ball if it can reach the ball's path before the
//! ball passes (a logistic of the time margin, scale [`MARGIN_SCALE`], the aiming time as a
//! head start; for passes half of it and [`MARGIN_SHIFT`] of slack, fitted to outcomes); a
//! kick lands within the target's reach with the Gaussian direction noise; a dribbler keeps
//! the ball for the dribble's duration at `dribble_loss_rate`, and each opponent who can reach
//! its path presses it for at most [`PRESS_CAP`] at `tackle_rate` (the strongest fully, the
//! others a quarter). `tests/soccer_calibration.rs` measures the fit.

use super::SoccerWorld;
use super::ball::{BALL_RADIUS, speed_for, time_to_roll};
use super::field;
use super::player::Side;
use crate::math::{Point2, Vector2, distance_point_segment2};

/// The scale of the logistic of an interception's time margin (s).
pub(crate) const MARGIN_SCALE: f64 = 0.15;
/// The slack an interceptor of a pass needs beyond its modelled time (s), fitted (shots
/// need none).
pub(crate) const MARGIN_SHIFT: f64 = 0.2;
/// The fraction of a pass's aiming time that interceptors use to close in, fitted (all of
/// it for shots).
const HEAD_START: f64 = 0.5;
/// How long an opponent who reaches a dribbler's path effectively tackles it (s), fitted.
pub(crate) const PRESS_CAP: f64 = 0.35;
/// How far a receiver standing still can reach sideways for a pass (m) at most.
const RECEIVER_REACH: f64 = 1.5;
/// The chance that a robot standing in a kick's path stops it (it may step away while the
/// kicker aims), fitted.
const IN_PATH: f64 = 0.7;
/// The chance that a pass the lane model gives to an opponent is really stopped (the
/// interceptor may arrive a little late or let it bounce on), fitted: without it, passes
/// rated below 0.2 were received 27% of the time.
const PASS_STOP: f64 = 0.75;
/// Samples along a lane.
const LANE_SAMPLES: usize = 12;

/// The standard normal distribution function.
#[must_use]
pub(crate) fn phi(x: f64) -> f64 {
    // Abramowitz and Stegun 7.1.26 on erf.
    let z = x.abs() / std::f64::consts::SQRT_2;
    let t = 1.0 / (1.0 + 0.327_591_1 * z);
    let poly = t
        * (0.254_829_592
            + t * (-0.284_496_736
                + t * (1.421_413_741 + t * (-1.453_152_027 + t * 1.061_405_429))));
    let erf = 1.0 - poly * (-z * z).exp();
    if x >= 0.0 {
        0.5 * (1.0 + erf)
    } else {
        0.5 * (1.0 - erf)
    }
}

fn logistic(x: f64) -> f64 {
    1.0 / (1.0 + (-x).exp())
}

impl SoccerWorld {
    /// The time player `i` needs to bring its centre within `reach` of `q` (s).
    pub(crate) fn travel_time(&self, i: usize, q: Vector2, reach: f64) -> f64 {
        let b = &self.players[i].body;
        let d = (q - b.pos).norm() - reach;
        if d <= 0.0 {
            return 0.0;
        }
        let (a, vmax) = (self.lim.max_accel, self.lim.max_speed);
        let v0 = (b.vel.dot(&((q - b.pos) / (d + reach)))).clamp(-vmax, vmax);
        let t1 = (vmax - v0) / a;
        let d1 = 0.5 * (v0 + vmax) * t1;
        if d <= d1 {
            (-v0 + (v0 * v0 + 2.0 * a * d).sqrt()) / a
        } else {
            t1 + (d - d1) / vmax
        }
    }

    /// The time player `j` needs to notice a kick and get within `reach` of `q`: no
    /// reaction time for a player already there (the ball just runs into it).
    pub(crate) fn react_time(&self, j: usize, q: Vector2, reach: f64) -> f64 {
        let t = self.travel_time(j, q, reach);
        t + self.reaction().min(t)
    }

    /// The time a player needs to react to a kick (s): the tactics re-decide every
    /// `0.4 - 0.3 * opp_skill` s, half that on average, plus 0.1 s.
    pub(crate) fn reaction(&self) -> f64 {
        0.1 + 0.5 * self.think_period()
    }

    /// The time player `i` needs to turn its heading towards `target` before a kick (s).
    pub(crate) fn aim_time(&self, i: usize, target: Vector2) -> f64 {
        let b = &self.players[i].body;
        self.aim_time_from(b.pos, b.theta, target)
    }

    /// The time a robot at `pos` heading `theta` needs to turn towards `target` (s).
    pub(crate) fn aim_time_from(&self, pos: Vector2, theta: f64, target: Vector2) -> f64 {
        let d = target - pos;
        let err = crate::math::wrap_angle(d.y.atan2(d.x) - theta).abs();
        let w = self.lim.max_turn_rate;
        // Accelerating and braking at the angular limit, capped at the top rate.
        let a = self.lim.max_turn_accel * 0.8;
        let t = if err < w * w / a {
            2.0 * (err / a).sqrt()
        } else {
            err / w + w / a
        };
        t + 0.05
    }

    /// When and where player `i` can first get the ball (it follows the friction law until
    /// the player reaches it; a held ball is reached where it is).
    pub(crate) fn intercept(&self, i: usize) -> (f64, Vector2) {
        let reach = self.cfg.robot_radius + BALL_RADIUS;
        if self.ball.owner == Some(i) {
            return (0.0, self.ball.pos);
        }
        if self.ball.owner.is_some() || self.ball.vel.norm() < 1e-6 {
            return (self.travel_time(i, self.ball.pos, reach), self.ball.pos);
        }
        let mut last = self.ball.pos;
        for k in 0..=120 {
            let t = f64::from(k) * 0.05;
            let q = self.ball.predict(self.cfg.ball_decel, t);
            if !field::in_scene(q, 0.0) {
                break;
            }
            last = q;
            if self.travel_time(i, q, reach) <= t {
                return (t, q);
            }
        }
        (self.travel_time(i, last, reach), last)
    }

    /// The chance that no player of team `defenders` stops a ball kicked from `a` towards
    /// `b` at speed `speed` before it gets there, when the defenders have `head_start`
    /// seconds to move before the kick (while the kicker aims) and need `slack` seconds more
    /// than modelled; a robot standing in the path stops the ball with [`IN_PATH`]. The last
    /// tenth of the lane belongs to the receiver.
    pub(crate) fn lane_clear(
        &self,
        a: Vector2,
        b: Vector2,
        speed: f64,
        defenders: Side,
        (head_start, slack): (f64, f64),
    ) -> f64 {
        let len = (b - a).norm();
        if len < 1e-6 {
            return 1.0;
        }
        let reach = self.cfg.robot_radius + BALL_RADIUS;
        let mut clear = 1.0;
        let end = Point2::from(a + (b - a) * 0.9);
        for j in self.team(defenders) {
            // A robot already standing in the ball's path stops it.
            let o = Point2::from(self.players[j].body.pos);
            let mut worst: f64 = if distance_point_segment2(&o, &Point2::from(a), &end) < reach {
                IN_PATH
            } else {
                0.0
            };
            for k in 1..=LANE_SAMPLES {
                let u = 0.9 * k as f64 / LANE_SAMPLES as f64;
                let q = a + (b - a) * u;
                let tb = time_to_roll(speed, self.cfg.ball_decel, len * u).unwrap_or(f64::INFINITY);
                let to = self.react_time(j, q, reach);
                let margin = tb + head_start - to - slack;
                worst = worst.max(logistic(margin / MARGIN_SCALE));
            }
            clear *= 1.0 - worst;
        }
        clear
    }

    /// Where the ball starts from for player `i`: the ball when it holds it, else the ball
    /// wherever it is.
    fn kick_origin(&self) -> Vector2 {
        self.ball.pos
    }

    /// The chance that a pass from player `i` to player `to` is received (0 when `to` is not
    /// a team mate).
    pub(crate) fn pass_prob(&self, i: usize, to: usize) -> f64 {
        if i == to || self.players[to].side != self.players[i].side {
            return 0.0;
        }
        let a = self.kick_origin();
        let b = self.players[to].body.pos;
        let d = (b - a).norm();
        let speed =
            speed_for(d, self.cfg.pass_arrive_speed, self.cfg.ball_decel).min(self.cfg.kick_speed);
        let flight = time_to_roll(speed, self.cfg.ball_decel, d).unwrap_or(10.0);
        let side = self.players[i].side;
        let catch = self.cfg.robot_radius * 0.84 + BALL_RADIUS;
        let lateral = catch
            + (self.lim.max_speed * (flight - self.reaction()).max(0.0) * 0.5).min(RECEIVER_REACH);
        let sigma = (d * self.cfg.kick_dir_sigma).max(1e-6);
        let on_target = 2.0 * phi(lateral / sigma) - 1.0;
        let arrive = (speed * speed - 2.0 * self.cfg.ball_decel * d)
            .max(0.0)
            .sqrt();
        let catchable = if arrive > self.cfg.catch_speed {
            0.3
        } else {
            1.0
        };
        let aim = self.aim_time(i, b);
        let head = (HEAD_START * aim, MARGIN_SHIFT);
        let stopped = PASS_STOP * (1.0 - self.lane_clear(a, b, speed, side.other(), head));
        self.hold_prob(i, aim) * on_target * catchable * (1.0 - stopped)
    }

    /// The chance that player `i` dribbles the ball to `to` without losing it.
    pub(crate) fn dribble_prob(&self, i: usize, to: Vector2) -> f64 {
        let p = &self.players[i];
        let d = (to - p.body.pos).norm();
        let speed = self.cfg.dribble_speed;
        let t_total = d / speed + 0.3;
        let reach = self.cfg.robot_radius + BALL_RADIUS + self.cfg.tackle_range;
        let mut exposures: Vec<f64> = Vec::new();
        for j in self.team(p.side.other()) {
            let mut first = None;
            for k in 0..=20 {
                let t = t_total * f64::from(k) / 20.0;
                let q = p.body.pos + (to - p.body.pos) * (f64::from(k) / 20.0);
                if self.react_time(j, q, reach) <= t {
                    first = Some(t);
                    break;
                }
            }
            exposures.push(first.map_or(0.0, |t| (t_total - t + 0.3).min(PRESS_CAP)));
        }
        exposures.sort_by(|a, b| b.total_cmp(a));
        let press: f64 = exposures
            .iter()
            .enumerate()
            .map(|(k, e)| if k == 0 { *e } else { 0.25 * e })
            .sum();
        (-(self.cfg.dribble_loss_rate * t_total + self.cfg.tackle_rate * press)).exp()
    }

    /// The chance that player `i` keeps the ball while it turns on the spot to aim for `t`
    /// seconds, pressed by the opponents who reach it meanwhile for the rest of that time (1
    /// when it does not hold the ball).
    pub(crate) fn hold_prob(&self, i: usize, t: f64) -> f64 {
        if self.ball.owner != Some(i) {
            return 1.0;
        }
        self.hold_at(self.players[i].side, self.ball.pos, t, 0.0)
    }

    /// A spot near `near` for player `i` to stand in: inside the field, far from opponents,
    /// with a clear lane from the ball.
    pub(crate) fn free_spot(&self, i: usize, near: Vector2) -> Vector2 {
        let side = self.players[i].side;
        let mut best = (f64::NEG_INFINITY, field::clamp_to_field(near, 0.5));
        for gx in -5i32..=5 {
            for gy in -5i32..=5 {
                let c = near + Vector2::new(f64::from(gx), f64::from(gy)) * 0.5;
                if (c - near).norm() > 2.5 || c != field::clamp_to_field(c, 0.5) {
                    continue;
                }
                let space = self
                    .team(side.other())
                    .map(|j| (self.players[j].body.pos - c).norm())
                    .fold(3.0, f64::min);
                let d = (c - self.ball.pos).norm();
                let s = speed_for(d, self.cfg.pass_arrive_speed, self.cfg.ball_decel)
                    .min(self.cfg.kick_speed);
                let lane = self.lane_clear(self.ball.pos, c, s, side.other(), (0.0, MARGIN_SHIFT));
                let score = space + 2.0 * lane - 0.4 * (c - near).norm();
                if score > best.0 + 1e-12 {
                    best = (score, c);
                }
            }
        }
        best.1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phi_is_the_normal_cdf() {
        assert!((phi(0.0) - 0.5).abs() < 1e-7);
        assert!((phi(1.96) - 0.975).abs() < 1e-4);
        assert!((phi(-1.0) - 0.158_655).abs() < 1e-4);
    }
}
