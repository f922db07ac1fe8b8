//! A player: an omnidirectional body, its team, its kick-off pose and the skill it runs.

use super::skill::Skill;
use crate::body::omni::{OmniBody, OmniCmd};
use crate::math::Vector2;
use crate::model::SkillDone;

/// Which team a player is on: ours (the scenario's robots) or theirs (scripted).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Side {
    /// Our team: defends the left goal (x = 1), attacks the right.
    Ours,
    /// The opponents: defend the right goal, attack the left.
    Theirs,
}

impl Side {
    /// The other team.
    #[must_use]
    pub(crate) fn other(self) -> Side {
        match self {
            Side::Ours => Side::Theirs,
            Side::Theirs => Side::Ours,
        }
    }

    /// The centre of the goal this team attacks.
    #[must_use]
    pub(crate) fn attacked_goal(self) -> Vector2 {
        super::field::goal(self == Side::Theirs)
    }

    /// The centre of the goal this team defends.
    #[must_use]
    pub(crate) fn own_goal(self) -> Vector2 {
        super::field::goal(self == Side::Ours)
    }

    /// +1 when the team attacks towards +x, -1 otherwise.
    #[must_use]
    pub(crate) fn dir(self) -> f64 {
        match self {
            Side::Ours => 1.0,
            Side::Theirs => -1.0,
        }
    }
}

/// One player on the field.
#[derive(Clone, Debug)]
pub(crate) struct Player {
    /// Its name (a member of `Player`).
    pub(crate) name: String,
    /// Its team.
    pub(crate) side: Side,
    /// Whether the built-in tactics drive it (the opponents; ours with `scripted_ours`).
    pub(crate) scripted: bool,
    /// Whether it is its team's goalie (for the tactics).
    pub(crate) goalie: bool,
    /// Its body.
    pub(crate) body: OmniBody,
    /// Where it stands at kick-off: position and heading.
    pub(crate) home: (Vector2, f64),
    /// The skill it runs.
    pub(crate) skill: Option<Skill>,
    /// How its last skill ended, until taken.
    pub(crate) done: Option<SkillDone>,
    /// The command of this step.
    pub(crate) cmd: OmniCmd,
    /// When the tactics think next (s), for scripted players.
    pub(crate) next_think: f64,
    /// Whether it touched another robot in the last step.
    pub(crate) in_contact: bool,
    /// Its speed before the last step (m/s).
    pub(crate) prev_speed: f64,
}

impl Player {
    /// A player at rest at its kick-off pose.
    #[must_use]
    pub(crate) fn new(name: &str, side: Side, home: (Vector2, f64), scripted: bool) -> Self {
        Player {
            name: name.to_string(),
            side,
            scripted,
            goalie: false,
            body: OmniBody::at(home.0.x, home.0.y, home.1),
            home,
            skill: None,
            done: None,
            cmd: OmniCmd::default(),
            next_think: 0.0,
            in_contact: false,
            prev_speed: 0.0,
        }
    }

    /// The point in front of the robot where a held ball sits.
    #[must_use]
    pub(crate) fn ball_spot(&self, radius: f64) -> Vector2 {
        self.body.pos + self.body.heading() * (radius + super::ball::BALL_RADIUS)
    }
}

/// The default kick-off formation of a scripted team of `n` (goalie first), for the side
/// attacking towards -x (theirs); ours mirror it.
#[must_use]
pub(crate) fn formation(n: usize, side: Side) -> Vec<(Vector2, f64)> {
    const SPOTS: [(f64, f64); 5] = [
        (18.4, 7.0),
        (15.0, 5.0),
        (15.0, 9.0),
        (11.5, 7.0),
        (12.5, 3.5),
    ];
    SPOTS
        .iter()
        .take(n)
        .map(|&(x, y)| match side {
            Side::Theirs => (Vector2::new(x, y), std::f64::consts::PI),
            Side::Ours => (Vector2::new(20.0 - x, 14.0 - y), 0.0),
        })
        .collect()
}
