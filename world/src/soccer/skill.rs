//! The skills a player runs, with their parameters and the little state they keep, and how
//! a kick's outcome is read from what the ball did after it.

use crate::math::Vector2;

/// A skill in flight.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Skill {
    /// What it does.
    pub(crate) kind: SkillKind,
    /// When it started (s).
    pub(crate) started: f64,
    /// When it gives up (s): `timeout`, or its duration for `wait`, `block_goal`, `guard`.
    pub(crate) deadline: f64,
    /// How it was called, for frames: `goto_pose(3.00, 4.00, 0.00)`.
    pub(crate) label: String,
}

/// The skills.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum SkillKind {
    /// `goto_pose(p)`: drive to a pose.
    Goto {
        /// Target position.
        to: Vector2,
        /// Target heading.
        theta: f64,
    },
    /// `turn_to(theta)`: turn on the spot.
    Turn {
        /// Target heading.
        theta: f64,
    },
    /// `intercept_ball()`: get the ball.
    Intercept,
    /// `dribble_to(to)`: carry the ball.
    Dribble {
        /// Target position.
        to: Vector2,
    },
    /// `pass_to(p)`: aim at a team mate, kick, watch the ball.
    Pass {
        /// The receiver, by player index.
        to: usize,
        /// When the ball left (s).
        kicked: Option<f64>,
    },
    /// `shoot()`: aim at the goal, kick hard, watch the ball.
    Shoot {
        /// The point of the goal mouth aimed at, chosen at the start.
        aim: Vector2,
        /// When the ball left (s).
        kicked: Option<f64>,
    },
    /// `wait(d)`: stand, face the ball, take a ball rolling close.
    Wait,
    /// `block_goal(d)`: stand between the ball and the own goal.
    Block,
    /// `guard(p, d)`: stand between player `p` and the own goal.
    Guard {
        /// The player marked, by index.
        who: usize,
    },
}

impl SkillKind {
    /// The skill's name as programs call it.
    #[must_use]
    pub(crate) fn name(&self) -> &'static str {
        match self {
            SkillKind::Goto { .. } => "goto_pose",
            SkillKind::Turn { .. } => "turn_to",
            SkillKind::Intercept => "intercept_ball",
            SkillKind::Dribble { .. } => "dribble_to",
            SkillKind::Pass { .. } => "pass_to",
            SkillKind::Shoot { .. } => "shoot",
            SkillKind::Wait => "wait",
            SkillKind::Block => "block_goal",
            SkillKind::Guard { .. } => "guard",
        }
    }
}

/// Something that happened to the ball, logged with its time so that a kick's outcome can be
/// read from what followed it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum BallEvent {
    /// A player caught it (it now dribbles it), by index.
    Caught(usize),
    /// It bounced off a player, by index.
    Touched(usize),
    /// A goal: in their goal (`true`) or ours.
    Goal(bool),
    /// It left the field.
    Out,
    /// A dribbler lost it, by index.
    Lost(usize),
}

/// What a kick achieved, from the events after it: `Some(outcome)` once decided.
/// `team(i)` tells whether player `i` is on the kicker's team.
#[must_use]
pub(crate) fn pass_outcome(
    after: &[BallEvent],
    receiver: usize,
    team: impl Fn(usize) -> bool,
) -> Option<&'static str> {
    for e in after {
        match *e {
            BallEvent::Caught(j) if j == receiver => return Some("received"),
            BallEvent::Caught(j) | BallEvent::Touched(j) if !team(j) => return Some("intercepted"),
            BallEvent::Caught(_) | BallEvent::Goal(_) | BallEvent::Out => return Some("missed"),
            _ => {}
        }
    }
    None
}

/// A shot's outcome from the events after it (`team` as for [`pass_outcome`]); `ours`
/// tells which goal is attacked.
#[must_use]
pub(crate) fn shot_outcome(
    after: &[BallEvent],
    attacks_right: bool,
    team: impl Fn(usize) -> bool,
) -> Option<&'static str> {
    for e in after {
        match *e {
            BallEvent::Goal(right) if right == attacks_right => return Some("goal"),
            BallEvent::Caught(j) | BallEvent::Touched(j) if !team(j) => return Some("saved"),
            BallEvent::Caught(_) | BallEvent::Goal(_) | BallEvent::Out => return Some("missed"),
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_decisive_event_names_the_outcome() {
        let mates = |j: usize| j < 3;
        let ev = [BallEvent::Touched(1), BallEvent::Caught(2)];
        assert_eq!(pass_outcome(&ev, 2, mates), Some("received"));
        let ev = [BallEvent::Touched(4), BallEvent::Caught(2)];
        assert_eq!(pass_outcome(&ev, 2, mates), Some("intercepted"));
        assert_eq!(pass_outcome(&[BallEvent::Out], 2, mates), Some("missed"));
        assert_eq!(pass_outcome(&[BallEvent::Touched(0)], 2, mates), None);
        let ev = [BallEvent::Touched(3), BallEvent::Goal(true)];
        assert_eq!(shot_outcome(&ev, true, mates), Some("saved"));
        assert_eq!(
            shot_outcome(&[BallEvent::Goal(true)], true, mates),
            Some("goal")
        );
        assert_eq!(
            shot_outcome(&[BallEvent::Goal(false)], true, mates),
            Some("missed")
        );
    }
}
