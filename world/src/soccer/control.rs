//! Skill controllers: each step, a running skill either ends with an outcome or gives its
//! player a velocity command (and maybe a kick).

use super::SoccerWorld;
use super::ball::{BALL_RADIUS, speed_for};
use super::field::{self, GOAL_WIDTH};
use super::physics::Kick;
use super::player::Side;
use super::skill::{Skill, SkillKind, pass_outcome, shot_outcome};
use crate::body::omni::{OmniCmd, cmd_to, turn_rate_to};
use crate::math::{Vector2, wrap_angle};
use crate::model::SkillDone;

/// Position tolerance of `goto_pose` (m).
const POS_TOL: f64 = 0.1;
/// Heading tolerance of `goto_pose` and `turn_to` (rad).
const HEADING_TOL: f64 = 0.1;
/// How close `dribble_to` must come (m).
const DRIBBLE_TOL: f64 = 0.25;
/// Aim tolerance before a kick (rad).
const AIM_TOL: f64 = 0.05;
/// How far a waiting robot moves to take a ball rolling by (m).
const RECEIVE_RANGE: f64 = 2.0;

/// What a skill does this step.
enum Ctl {
    /// Keep running with this command and maybe a kick.
    Run(OmniCmd, Option<Kick>),
    /// End with this outcome and maybe a reason.
    Done(&'static str, Option<String>),
}

fn done(o: &'static str) -> Ctl {
    Ctl::Done(o, None)
}

fn angle_of(v: Vector2) -> f64 {
    v.y.atan2(v.x)
}

impl SoccerWorld {
    /// Runs every player's skill for this step: ended skills report, the others command.
    pub(crate) fn control_all(&mut self) {
        for i in 0..self.players.len() {
            let Some(mut sk) = self.players[i].skill.take() else {
                self.players[i].cmd = self.idle_cmd(i);
                continue;
            };
            match self.control(i, &mut sk) {
                Ctl::Run(cmd, kick) => {
                    self.players[i].cmd = cmd;
                    if let Some(k) = kick {
                        self.kicked(i, &mut sk, k);
                    }
                    self.players[i].skill = Some(sk);
                }
                Ctl::Done(outcome, reason) => {
                    if outcome == "received" && self.players[i].side == Side::Ours {
                        self.stats.passes_received += 1;
                    }
                    self.players[i].done = Some(SkillDone {
                        outcome: outcome.to_string(),
                        sensed: None,
                        reason,
                    });
                    self.players[i].cmd = self.idle_cmd(i);
                }
            }
        }
    }

    fn kicked(&mut self, i: usize, sk: &mut Skill, k: Kick) {
        self.apply_kick(i, k);
        let ours = self.players[i].side == Side::Ours;
        match &mut sk.kind {
            SkillKind::Pass { kicked, .. } => {
                *kicked = Some(self.time);
                self.stats.passes += u32::from(ours);
            }
            SkillKind::Shoot { kicked, .. } => {
                *kicked = Some(self.time);
                self.stats.shots += u32::from(ours);
            }
            _ => {}
        }
        sk.deadline = self.time + 8.0;
    }

    fn control(&self, i: usize, sk: &mut Skill) -> Ctl {
        let timed_out = self.time >= sk.deadline;
        let holds = self.ball.owner == Some(i);
        match sk.kind.clone() {
            SkillKind::Goto { to, theta } => self.ctl_goto(i, to, theta, timed_out),
            SkillKind::Turn { theta } => {
                let b = &self.players[i].body;
                let aligned = wrap_angle(theta - b.theta).abs() < HEADING_TOL * 0.5;
                if (aligned && b.omega.abs() < 0.5) || timed_out {
                    return done("done");
                }
                Ctl::Run(self.hold_cmd(i, theta), None)
            }
            SkillKind::Intercept => self.ctl_intercept(i, sk.started, timed_out),
            SkillKind::Dribble { to } => {
                if !holds {
                    return done("lost");
                }
                if (to - self.players[i].body.pos).norm() < DRIBBLE_TOL {
                    return done("arrived");
                }
                if timed_out {
                    return Ctl::Done("lost", Some("timeout".into()));
                }
                Ctl::Run(self.dribble_cmd(i, to), None)
            }
            SkillKind::Pass { to, kicked } => self.ctl_pass(i, to, kicked, timed_out),
            SkillKind::Shoot { aim, kicked } => self.ctl_shoot(i, aim, kicked, timed_out),
            SkillKind::Wait => {
                if timed_out {
                    return done("done");
                }
                Ctl::Run(self.idle_cmd(i), None)
            }
            SkillKind::Block => {
                if holds {
                    return done("got");
                }
                if timed_out {
                    return done("done");
                }
                Ctl::Run(self.block_cmd(i), None)
            }
            SkillKind::Guard { who } => {
                if holds {
                    return done("got");
                }
                if timed_out {
                    return done("done");
                }
                Ctl::Run(self.guard_cmd(i, who), None)
            }
        }
    }

    fn ctl_goto(&self, i: usize, to: Vector2, theta: f64, timed_out: bool) -> Ctl {
        let b = &self.players[i].body;
        let close = (to - b.pos).norm() < POS_TOL;
        if close && wrap_angle(theta - b.theta).abs() < HEADING_TOL && b.vel.norm() < 0.3 {
            return done("arrived");
        }
        if timed_out {
            return Ctl::Done("timeout", Some("timeout".into()));
        }
        let speed = if self.ball.owner == Some(i) {
            self.cfg.dribble_speed
        } else {
            self.lim.max_speed
        };
        let mut cmd = cmd_to(b, to, theta, speed, &self.lim);
        cmd.vel += self.avoid(i, cmd.vel);
        Ctl::Run(cmd, None)
    }

    fn ctl_intercept(&self, i: usize, started: f64, timed_out: bool) -> Ctl {
        if self.ball.owner == Some(i) {
            return done("got");
        }
        for e in self.events_after(started) {
            use super::skill::BallEvent as E;
            match e {
                E::Caught(j) => {
                    return Ctl::Done(
                        "lost",
                        Some(format!("{} got the ball", self.players[j].name)),
                    );
                }
                E::Out | E::Goal(_) => {
                    return Ctl::Done("lost", Some("the ball left the field".into()));
                }
                _ => {}
            }
        }
        if timed_out {
            return Ctl::Done("timeout", Some("timeout".into()));
        }
        Ctl::Run(self.intercept_cmd(i), None)
    }

    fn ctl_pass(&self, i: usize, to: usize, kicked: Option<f64>, timed_out: bool) -> Ctl {
        let side = self.players[i].side;
        let mates = |j: usize| self.players[j].side == side;
        if let Some(t) = kicked {
            if let Some(o) = pass_outcome(&self.events_after(t), to, mates) {
                return done(o);
            }
            if self.ball_stopped() || timed_out {
                return Ctl::Done("missed", Some("the ball stopped".into()));
            }
            return Ctl::Run(self.idle_face_ball(i), None);
        }
        if self.ball.owner != Some(i) {
            return Ctl::Done("missed", Some("not holding the ball".into()));
        }
        if timed_out {
            return Ctl::Done("missed", Some("timeout".into()));
        }
        let target = self.players[to].body.pos;
        let d = (target - self.ball.pos).norm();
        let speed =
            speed_for(d, self.cfg.pass_arrive_speed, self.cfg.ball_decel).min(self.cfg.kick_speed);
        self.aim_and_kick(i, target, speed)
    }

    fn ctl_shoot(&self, i: usize, aim: Vector2, kicked: Option<f64>, timed_out: bool) -> Ctl {
        let side = self.players[i].side;
        let mates = |j: usize| self.players[j].side == side;
        if let Some(t) = kicked {
            if let Some(o) = shot_outcome(&self.events_after(t), side == Side::Ours, mates) {
                return done(o);
            }
            if self.ball_stopped() || timed_out {
                return Ctl::Done("missed", Some("the ball stopped".into()));
            }
            return Ctl::Run(self.idle_face_ball(i), None);
        }
        if self.ball.owner != Some(i) {
            return Ctl::Done("missed", Some("not holding the ball".into()));
        }
        if timed_out {
            return Ctl::Done("missed", Some("timeout".into()));
        }
        self.aim_and_kick(i, aim, self.cfg.kick_speed)
    }

    fn ball_stopped(&self) -> bool {
        self.ball.owner.is_none() && self.ball.vel.norm() < 0.05
    }

    /// Turn (with the ball) until the heading points from the robot at `target`, then kick.
    fn aim_and_kick(&self, i: usize, target: Vector2, speed: f64) -> Ctl {
        let b = &self.players[i].body;
        let want = angle_of(target - b.pos);
        let err = wrap_angle(want - b.theta);
        if err.abs() < AIM_TOL && b.omega.abs() < 1.0 && b.vel.norm() < 0.5 {
            let kick = Kick {
                dir: b.theta,
                speed,
            };
            return Ctl::Run(self.hold_cmd(i, want), Some(kick));
        }
        Ctl::Run(self.hold_cmd(i, want), None)
    }

    /// Brake to a stop and turn to `theta`.
    fn hold_cmd(&self, i: usize, theta: f64) -> OmniCmd {
        let b = &self.players[i].body;
        OmniCmd {
            vel: Vector2::zeros(),
            omega: turn_rate_to(b.theta, theta, &self.lim),
        }
    }

    fn idle_face_ball(&self, i: usize) -> OmniCmd {
        let b = &self.players[i].body;
        self.hold_cmd(i, angle_of(self.ball.pos - b.pos))
    }

    /// A robot with nothing to do (or waiting) faces the ball and moves to take a free ball
    /// whose path passes within [`RECEIVE_RANGE`] of it.
    pub(crate) fn idle_cmd(&self, i: usize) -> OmniCmd {
        let b = &self.players[i].body;
        let face = angle_of(self.ball.pos - b.pos);
        if self.ball.owner.is_some() || self.ball.vel.norm() < 0.3 {
            return self.hold_cmd(i, face);
        }
        if self
            .referee
            .mode
            .entitled()
            .is_some_and(|s| s != self.players[i].side)
        {
            return self.hold_cmd(i, face);
        }
        let rest = self.ball.rest_point(self.cfg.ball_decel);
        let q = closest_on_segment(b.pos, self.ball.pos, rest);
        let approaching = (b.pos - self.ball.pos).dot(&self.ball.vel) > 0.0;
        if approaching && (q - b.pos).norm() < RECEIVE_RANGE {
            return cmd_to(b, q, face, self.lim.max_speed, &self.lim);
        }
        self.hold_cmd(i, face)
    }

    /// Drive to where the ball can first be reached, facing it.
    fn intercept_cmd(&self, i: usize) -> OmniCmd {
        let b = &self.players[i].body;
        let (_, q) = self.intercept(i);
        let face = angle_of(self.ball.pos - b.pos);
        let reach = self.cfg.robot_radius + BALL_RADIUS;
        let target = match self.ball.owner {
            // Press the holder: stand at the ball on our side of it.
            Some(_) => {
                let away = (b.pos - self.ball.pos)
                    .try_normalize(1e-9)
                    .unwrap_or(Vector2::x());
                self.ball.pos + away * reach
            }
            None => q,
        };
        let mut cmd = cmd_to(b, target, face, self.lim.max_speed, &self.lim);
        // A ball at rest is approached at speed, to arrive and catch it.
        if self.ball.owner.is_none() && (target - b.pos).norm() < reach + 0.3 {
            let v = (self.ball.pos - b.pos)
                .try_normalize(1e-9)
                .unwrap_or(Vector2::x());
            cmd.vel = v * 0.8;
        }
        cmd
    }

    fn dribble_cmd(&self, i: usize, to: Vector2) -> OmniCmd {
        let b = &self.players[i].body;
        let want = angle_of(to - b.pos);
        let err = wrap_angle(want - b.theta);
        let speed = self.cfg.dribble_speed * err.cos().max(0.0).powi(4);
        let mut cmd = cmd_to(b, to, want, speed, &self.lim);
        cmd.vel += self.avoid(i, cmd.vel) * 0.5;
        cmd
    }

    /// The goalie's spot: on the segment from behind the goal centre to the ball, 0.4 m out
    /// from the line, or where a ball moving at the goal will cross that line.
    fn block_cmd(&self, i: usize) -> OmniCmd {
        // A goalie reads a kick's direction only after the reaction time; until then it
        // keeps to the line between the ball and the goal.
        let reacting = self
            .ball
            .kick
            .is_some_and(|(_, t)| self.time - t < self.reaction());
        let side = self.players[i].side;
        let g = side.own_goal();
        let out = side.dir();
        let x_k = g.x + out * 0.4;
        let bp = self.ball.pos;
        let bv = self.ball.vel;
        let y = if !reacting && bv.x * out < -0.5 && (bp.x - x_k) * out > 0.0 {
            bp.y + bv.y * (x_k - bp.x) / bv.x
        } else {
            let back = Vector2::new(g.x - out * 0.5, g.y);
            let dx = bp.x - back.x;
            if dx * out > 0.9 {
                back.y + (bp.y - back.y) * ((x_k - back.x) / dx)
            } else {
                bp.y
            }
        };
        let half = GOAL_WIDTH / 2.0 - 0.1;
        let spot = Vector2::new(x_k, y.clamp(g.y - half, g.y + half));
        let b = &self.players[i].body;
        cmd_to(b, spot, angle_of(bp - b.pos), self.lim.max_speed, &self.lim)
    }

    fn guard_cmd(&self, i: usize, who: usize) -> OmniCmd {
        let side = self.players[i].side;
        let o = self.players[who].body.pos;
        let g = side.own_goal();
        let spot = o + (g - o).try_normalize(1e-9).unwrap_or(Vector2::x()) * 1.0;
        let spot = field::clamp_to_scene(spot, self.cfg.robot_radius);
        let b = &self.players[i].body;
        let mut cmd = cmd_to(
            b,
            spot,
            angle_of(self.ball.pos - b.pos),
            self.lim.max_speed,
            &self.lim,
        );
        cmd.vel += self.avoid(i, cmd.vel);
        cmd
    }

    /// A sideways push away from robots in the way of velocity `v` (1.2 m ahead).
    fn avoid(&self, i: usize, v: Vector2) -> Vector2 {
        let speed = v.norm();
        if speed < 0.2 {
            return Vector2::zeros();
        }
        let me = self.players[i].body.pos;
        let dir = v / speed;
        let mut push = Vector2::zeros();
        for (j, p) in self.players.iter().enumerate() {
            if j == i {
                continue;
            }
            let rel = p.body.pos - me;
            let ahead = rel.dot(&dir);
            let side = dir.x * rel.y - dir.y * rel.x;
            let clearance = 2.0 * self.cfg.robot_radius + 0.15;
            if ahead > 0.0 && ahead < 1.2 && side.abs() < clearance {
                let left = Vector2::new(-dir.y, dir.x);
                let away = if side > 0.0 { -left } else { left };
                push += away * speed * (1.0 - ahead / 1.2);
            }
        }
        push
    }
}

fn closest_on_segment(p: Vector2, a: Vector2, b: Vector2) -> Vector2 {
    let ab = b - a;
    let l2 = ab.norm_squared();
    if l2 < 1e-12 {
        return a;
    }
    a + ab * ((p - a).dot(&ab) / l2).clamp(0.0, 1.0)
}
