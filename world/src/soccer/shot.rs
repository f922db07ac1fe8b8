//! The chance that a shot scores, from where the shooter is now (`shoot_prob`, the scripted
//! tactics) or from a point it would first dribble to (`shoot_prob_from`, so that a plan can
//! score "dribble there, then shoot").
//!
//! The model: the shooter turns towards each of nine aim points across the goal mouth
//! (keeping the ball against the opponents who reach it meanwhile), kicks at `kick_speed`
//! with the Gaussian direction noise, and the opponents may stop the ball on its way
//! ([`SoccerWorld::lane_clear`]); the best aim point is chosen. A shot from a later point
//! gives the opponents the time the shooter needs to get there, in part ([`HOLD_LEAD`]) to press
//! it and in part ([`LANE_LEAD`]) to close the lane.

use super::SoccerWorld;
use super::ball::BALL_RADIUS;
use super::field::GOAL_WIDTH;
use super::player::Side;
use super::predict::phi;
use crate::math::Vector2;

/// The part of a later shot's lead that the opponents use to close the lane (the goalie
/// keeps to its line between ball and goal, the others follow the ball), fitted.
const LANE_LEAD: f64 = 0.3;

/// The part of a later shot's lead that the opponents use to reach the shooter (most of
/// them follow the ball at a distance rather than run at it), fitted.
const HOLD_LEAD: f64 = 0.3;

/// Where a shot is taken from.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ShotFrom {
    /// The ball's position at the kick.
    pub(crate) pos: Vector2,
    /// The shooter's position while it aims.
    pub(crate) at: Vector2,
    /// The shooter's heading when it starts to aim (rad).
    pub(crate) theta: f64,
    /// How long before it starts to aim the opponents can move (s): 0 for a shot now.
    pub(crate) lead: f64,
    /// Whether the shooter holds the ball while it aims (and may lose it).
    pub(crate) holds: bool,
}

impl SoccerWorld {
    /// The point of the goal mouth player `i` would aim at from where it is, and the chance
    /// a shot there scores.
    pub(crate) fn best_shot(&self, i: usize) -> (Vector2, f64) {
        let from = ShotFrom {
            pos: self.ball.pos,
            at: self.players[i].body.pos,
            theta: self.players[i].body.theta,
            lead: 0.0,
            holds: self.ball.owner == Some(i),
        };
        self.shot_from(i, from)
    }

    /// The chance that player `i` scores when it first dribbles the ball to `to` and shoots
    /// from there (the opponents as they are now, closing in while it dribbles).
    pub(crate) fn shoot_prob_from(&self, i: usize, to: Vector2) -> f64 {
        let b = &self.players[i].body;
        let d = to - self.ball.pos;
        let theta = if d.norm() > 0.3 {
            d.y.atan2(d.x)
        } else {
            b.theta
        };
        let from = ShotFrom {
            pos: to,
            at: to,
            theta,
            lead: d.norm() / self.cfg.dribble_speed,
            holds: true,
        };
        self.shot_from(i, from).1
    }

    /// The best aim point for player `i` shooting as `s` says, and its chance of a goal.
    pub(crate) fn shot_from(&self, i: usize, s: ShotFrom) -> (Vector2, f64) {
        let side = self.players[i].side;
        let g = side.attacked_goal();
        let a = s.pos;
        let half = GOAL_WIDTH / 2.0 - BALL_RADIUS;
        let mut best = (g, 0.0);
        for k in -4..=4 {
            let y = g.y + f64::from(k) * 0.2;
            let aim = Vector2::new(g.x + side.dir() * 0.3, y);
            let d = (aim - a).norm();
            let sigma = (d * self.cfg.kick_dir_sigma).max(1e-6);
            // The lateral error at the goal line, measured along y.
            let cos = ((aim - a).x.abs() / d).max(0.2);
            let lo = (g.y - half - y) * cos / sigma;
            let hi = (g.y + half - y) * cos / sigma;
            let on = phi(hi) - phi(lo);
            let t_aim = self.aim_time_from(s.at, s.theta, aim);
            let hold = if s.holds {
                self.hold_at(side, a, t_aim, HOLD_LEAD * s.lead)
            } else {
                1.0
            };
            let head = (t_aim + LANE_LEAD * s.lead, 0.0);
            let p = hold * on * self.lane_clear(a, aim, self.cfg.kick_speed, side.other(), head);
            if p > best.1 + 1e-12 {
                best = (aim, p);
            }
        }
        best
    }

    /// The chance that a player of `side` keeps the ball at `at` while it turns for `t`
    /// seconds, when the opponents had `lead` seconds to close in before: each presses it
    /// for the part of the turn after it arrives (the nearest fully, the others a quarter).
    pub(crate) fn hold_at(&self, side: Side, at: Vector2, t: f64, lead: f64) -> f64 {
        let reach = self.cfg.robot_radius + BALL_RADIUS + self.cfg.tackle_range;
        let mut press: Vec<f64> = self
            .team(side.other())
            .map(|j| (t - (self.react_time(j, at, reach) - lead).max(0.0)).max(0.0))
            .collect();
        press.sort_by(|a, b| b.total_cmp(a));
        let p: f64 = press
            .iter()
            .enumerate()
            .map(|(k, e)| if k == 0 { *e } else { 0.25 * e })
            .sum();
        (-(self.cfg.dribble_loss_rate * t + self.cfg.tackle_rate * p)).exp()
    }
}
