//! The built-in tactics of a scripted team (the opponents; ours too with `scripted_ours`):
//! the field player first to the ball goes for it, dribbles towards the goal and shoots
//! within range, passing when pressed; the others hold positions that follow the ball; the
//! goalie blocks and takes slow balls in its penalty area; at the other team's restarts
//! everyone keeps `restart_distance` from the ball. The skill level `opp_skill` in [0, 1]
//! sets how often a player re-decides (every 0.4 - 0.3 * skill s) and its shooting range
//! (4 + 4 * skill m).

use super::SoccerWorld;
use super::field::{self, PENALTY};
use super::player::Side;
use super::skill::{Skill, SkillKind};
use crate::math::Vector2;

impl SoccerWorld {
    /// Lets every scripted player whose time has come choose its skill.
    pub(crate) fn think_all(&mut self) {
        let period = self.think_period();
        for i in 0..self.players.len() {
            let p = &self.players[i];
            if !p.scripted || self.time < p.next_think {
                continue;
            }
            if p.skill
                .as_ref()
                .is_some_and(|s| matches!(s.kind, SkillKind::Pass { .. } | SkillKind::Shoot { .. }))
            {
                continue;
            }
            let kind = self.tactic(i);
            let same = p.skill.as_ref().is_some_and(|s| s.kind == kind);
            if !same {
                let label = self.label(&kind);
                self.players[i].skill = Some(Skill {
                    kind,
                    started: self.time,
                    deadline: self.time + 30.0,
                    label,
                });
            }
            self.players[i].done = None;
            self.players[i].next_think = self.time + period;
        }
    }

    /// How often a scripted player re-decides (s): `0.4 - 0.3 * opp_skill`.
    pub(crate) fn think_period(&self) -> f64 {
        0.4 - 0.3 * self.cfg.opp_skill
    }

    fn tactic(&self, i: usize) -> SkillKind {
        let p = &self.players[i];
        let side = p.side;
        let mode = self.referee.mode;
        let theirs_restart = mode.entitled() == Some(side.other());
        if p.goalie {
            return self.goalie_tactic(i, theirs_restart);
        }
        if theirs_restart {
            return self.keep_away(i);
        }
        if self.ball.owner == Some(i) {
            return self.on_ball(i);
        }
        if self.chaser(side) == Some(i) {
            return SkillKind::Intercept;
        }
        self.support(i)
    }

    fn goalie_tactic(&self, i: usize, theirs_restart: bool) -> SkillKind {
        let side = self.players[i].side;
        if self.ball.owner == Some(i) {
            let mate = self
                .team(side)
                .filter(|&j| j != i)
                .max_by(|&a, &b| self.pass_prob(i, a).total_cmp(&self.pass_prob(i, b)));
            return match mate {
                Some(to) => SkillKind::Pass { to, kicked: None },
                None => self.on_ball(i),
            };
        }
        let g = side.own_goal();
        let in_box = (self.ball.pos.x - g.x).abs() < PENALTY.0
            && (self.ball.pos.y - g.y).abs() < PENALTY.1 / 2.0;
        let slow = self.ball.owner.is_none() && self.ball.vel.norm() < 1.0;
        if in_box && slow && !theirs_restart && self.first_to_ball(side, true) == Some(i) {
            return SkillKind::Intercept;
        }
        SkillKind::Block
    }

    /// With the ball: shoot within range, pass when pressed and a team mate is free,
    /// dribble towards the goal otherwise.
    fn on_ball(&self, i: usize) -> SkillKind {
        let p = &self.players[i];
        let side = p.side;
        let goal = side.attacked_goal();
        let range = 4.0 + 4.0 * self.cfg.opp_skill;
        let (aim, prob) = self.best_shot(i);
        if (goal - p.body.pos).norm() < range && prob > 0.15 {
            return SkillKind::Shoot { aim, kicked: None };
        }
        let pressed = self
            .team(side.other())
            .any(|j| (self.players[j].body.pos - p.body.pos).norm() < 1.0);
        if pressed {
            let best = self
                .team(side)
                .filter(|&j| j != i && !self.players[j].goalie)
                .map(|j| (self.pass_prob(i, j), j))
                .max_by(|a, b| a.0.total_cmp(&b.0));
            if let Some((pp, to)) = best {
                if pp > 0.5 {
                    return SkillKind::Pass { to, kicked: None };
                }
            }
        }
        let step = (goal - p.body.pos)
            .try_normalize(1e-9)
            .unwrap_or(Vector2::x())
            * 2.0;
        SkillKind::Dribble {
            to: field::clamp_to_field(p.body.pos + step, 0.5),
        }
    }

    /// The field player of `side` who gets to the ball first (ties to the lower index).
    fn chaser(&self, side: Side) -> Option<usize> {
        self.first_to_ball(side, false)
    }

    /// The player of `side` with the least intercept time, goalie included or not.
    pub(crate) fn first_to_ball(&self, side: Side, with_goalie: bool) -> Option<usize> {
        self.team(side)
            .filter(|&j| with_goalie || !self.players[j].goalie)
            .map(|j| (self.intercept(j).0, j))
            .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)))
            .map(|(_, j)| j)
    }

    /// A spot that follows the ball from the kick-off position.
    fn support(&self, i: usize) -> SkillKind {
        let p = &self.players[i];
        let c = field::centre();
        let (home, _) = p.home;
        let spot = Vector2::new(
            home.x + 0.6 * (self.ball.pos.x - c.x),
            home.y + 0.3 * (self.ball.pos.y - home.y),
        );
        let spot = field::clamp_to_field(spot, 0.5);
        let face = (self.ball.pos - spot).y.atan2((self.ball.pos - spot).x);
        SkillKind::Goto {
            to: round_spot(spot),
            theta: (face * 10.0).round() / 10.0,
        }
    }

    /// At the other team's restart: the usual spot, pushed out to `restart_distance`.
    fn keep_away(&self, i: usize) -> SkillKind {
        let SkillKind::Goto { to, theta } = self.support(i) else {
            unreachable!("support is a goto")
        };
        let keep = self.cfg.restart_distance + 0.5;
        let off = to - self.ball.pos;
        let to = if off.norm() < keep {
            let dir = off
                .try_normalize(1e-9)
                .unwrap_or(Vector2::new(-self.players[i].side.dir(), 0.0));
            field::clamp_to_scene(self.ball.pos + dir * keep, 0.5)
        } else {
            to
        };
        SkillKind::Goto {
            to: round_spot(to),
            theta,
        }
    }
}

/// A spot rounded to 10 cm, so that a re-decision to the same spot keeps the skill going.
fn round_spot(v: Vector2) -> Vector2 {
    Vector2::new((v.x * 10.0).round() / 10.0, (v.y * 10.0).round() / 10.0)
}
