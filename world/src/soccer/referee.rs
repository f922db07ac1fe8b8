//! The referee: kick-off at the start and after each goal, goals and balls out, restarts
//! (throw-in, goal kick, corner, simplified to placing the ball) for the team that did not
//! touch the ball last, and play resuming once the team with the restart touches the ball or
//! after `restart_time`.

use super::SoccerWorld;
use super::ball::{BALL_RADIUS, Ball};
use super::field::{self, GOAL_WIDTH, X0, X1, Y0, Y1};
use super::player::Side;
use super::skill::BallEvent;
use crate::math::Vector2;
use crate::model::{WVal, WorldEvent};

/// The state of play.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Our kick-off: only we may touch the ball.
    KickoffOurs,
    /// Their kick-off.
    KickoffTheirs,
    /// Open play.
    Play,
    /// Our restart (throw-in, goal kick, corner).
    RestartOurs,
    /// Their restart.
    RestartTheirs,
}

impl Mode {
    /// The member of domain `Mode`.
    #[must_use]
    pub(crate) fn name(self) -> &'static str {
        match self {
            Mode::KickoffOurs => "kickoff_ours",
            Mode::KickoffTheirs => "kickoff_theirs",
            Mode::Play => "play",
            Mode::RestartOurs => "restart_ours",
            Mode::RestartTheirs => "restart_theirs",
        }
    }

    /// Every member, in the domain's order.
    pub(crate) const ALL: [Mode; 5] = [
        Mode::KickoffOurs,
        Mode::KickoffTheirs,
        Mode::Play,
        Mode::RestartOurs,
        Mode::RestartTheirs,
    ];

    /// The team that alone may touch the ball, outside open play.
    #[must_use]
    pub(crate) fn entitled(self) -> Option<Side> {
        match self {
            Mode::KickoffOurs | Mode::RestartOurs => Some(Side::Ours),
            Mode::KickoffTheirs | Mode::RestartTheirs => Some(Side::Theirs),
            Mode::Play => None,
        }
    }
}

/// The referee's state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Referee {
    /// The mode.
    pub(crate) mode: Mode,
    /// Since when (s).
    pub(crate) since: f64,
    /// Goals: ours, theirs.
    pub(crate) score: [u32; 2],
}

impl Referee {
    /// A referee in `mode` at time 0, no goals.
    #[must_use]
    pub(crate) fn new(mode: Mode) -> Self {
        Referee {
            mode,
            since: 0.0,
            score: [0, 0],
        }
    }

    /// Switches mode at time `t`.
    pub(crate) fn set(&mut self, mode: Mode, t: f64) {
        self.mode = mode;
        self.since = t;
    }
}

/// Where the ball is, for the referee.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum BallCall {
    /// In play.
    In,
    /// Wholly over a goal line between the posts: in the right goal (`true`) or the left.
    Goal(bool),
    /// Wholly over a line elsewhere.
    Out,
}

/// The referee's call on a ball at `p`.
#[must_use]
pub(crate) fn call_ball(p: Vector2) -> BallCall {
    let mouth = (p.y - field::centre().y).abs() < GOAL_WIDTH / 2.0;
    if p.x > X1 + BALL_RADIUS {
        return if mouth {
            BallCall::Goal(true)
        } else {
            BallCall::Out
        };
    }
    if p.x < X0 - BALL_RADIUS {
        return if mouth {
            BallCall::Goal(false)
        } else {
            BallCall::Out
        };
    }
    if p.y < Y0 - BALL_RADIUS || p.y > Y1 + BALL_RADIUS {
        return BallCall::Out;
    }
    BallCall::In
}

/// Where the ball is placed for a restart after it left at `p`, for team `to`: a throw-in
/// 0.5 m inside the touch line, a goal kick 1.5 m in front of the goal, a corner 0.5 m from
/// the corner.
#[must_use]
pub(crate) fn restart_spot(p: Vector2, to: Side) -> Vector2 {
    let cy = field::centre().y;
    let over_goal_line = p.x < X0 || p.x > X1;
    if !over_goal_line {
        let y = if p.y < cy { Y0 + 0.5 } else { Y1 - 0.5 };
        return Vector2::new(p.x.clamp(X0 + 0.5, X1 - 0.5), y);
    }
    let left = p.x < X0;
    // The left goal line is ours: our goal kick, or their corner.
    let defenders = if left { Side::Ours } else { Side::Theirs };
    let x_line = if left { X0 } else { X1 };
    let inward = if left { 1.0 } else { -1.0 };
    if to == defenders {
        Vector2::new(x_line + inward * 1.5, cy)
    } else {
        let y = if p.y < cy { Y0 + 0.5 } else { Y1 - 0.5 };
        Vector2::new(x_line + inward * 0.5, y)
    }
}

impl SoccerWorld {
    /// The referee's part of a step: goals, balls out, the end of kick-offs and restarts.
    pub(crate) fn referee_step(&mut self) {
        match call_ball(self.ball.pos) {
            BallCall::Goal(right) => self.goal(right),
            BallCall::Out => self.ball_out(),
            BallCall::In => self.resume_play_when_due(),
        }
    }

    fn resume_play_when_due(&mut self) {
        let r = self.referee;
        let Some(side) = r.mode.entitled() else {
            return;
        };
        let touched = self
            .ball
            .last_touch
            .is_some_and(|i| self.players[i].side == side);
        if touched || self.time - r.since >= self.cfg.restart_time {
            self.referee.set(Mode::Play, self.time);
        }
    }

    fn goal(&mut self, right: bool) {
        self.note(BallEvent::Goal(right));
        let for_us = right;
        self.referee.score[usize::from(!for_us)] += 1;
        self.events.push(WorldEvent {
            robot: None,
            name: "goal_scored".into(),
            args: vec![WVal::Bool(for_us)],
        });
        self.kickoff(if for_us { Side::Theirs } else { Side::Ours });
    }

    fn ball_out(&mut self) {
        self.note(BallEvent::Out);
        let last = self.ball.last_touch.map(|i| self.players[i].side);
        // The team that did not touch it last; a ball no one touched goes to ours.
        let to = last.map_or(Side::Ours, Side::other);
        let spot = restart_spot(self.ball.pos, to);
        self.ball = Ball::at(spot);
        let mode = if to == Side::Ours {
            Mode::RestartOurs
        } else {
            Mode::RestartTheirs
        };
        self.referee.set(mode, self.time);
        self.events.push(WorldEvent {
            robot: None,
            name: "ball_out".into(),
            args: vec![],
        });
    }

    /// A kick-off for `side`: the ball on the centre spot, every player at its kick-off pose.
    pub(crate) fn kickoff(&mut self, side: Side) {
        self.ball = Ball::at(field::centre());
        for p in &mut self.players {
            p.body = crate::body::omni::OmniBody::at(p.home.0.x, p.home.0.y, p.home.1);
        }
        let mode = if side == Side::Ours {
            Mode::KickoffOurs
        } else {
            Mode::KickoffTheirs
        };
        self.referee.set(mode, self.time);
        self.events.push(WorldEvent {
            robot: None,
            name: "kickoff".into(),
            args: vec![],
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_goals_are_called() {
        assert_eq!(call_ball(Vector2::new(10.0, 7.0)), BallCall::In);
        assert_eq!(call_ball(Vector2::new(19.2, 7.5)), BallCall::Goal(true));
        assert_eq!(call_ball(Vector2::new(0.8, 6.5)), BallCall::Goal(false));
        assert_eq!(call_ball(Vector2::new(19.2, 9.0)), BallCall::Out);
        assert_eq!(call_ball(Vector2::new(5.0, 0.8)), BallCall::Out);
        // On the line is in.
        assert_eq!(call_ball(Vector2::new(5.0, 1.0)), BallCall::In);
    }

    #[test]
    fn restarts_are_placed_by_kind() {
        // Throw-in.
        assert_eq!(
            restart_spot(Vector2::new(4.0, 0.7), Side::Ours),
            Vector2::new(4.0, 1.5)
        );
        // Over our goal line: our goal kick or their corner.
        assert_eq!(
            restart_spot(Vector2::new(0.7, 3.0), Side::Ours),
            Vector2::new(2.5, 7.0)
        );
        assert_eq!(
            restart_spot(Vector2::new(0.7, 3.0), Side::Theirs),
            Vector2::new(1.5, 1.5)
        );
    }
}
