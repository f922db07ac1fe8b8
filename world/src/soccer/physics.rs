//! One physics step: bodies under their commands, robot-robot contacts (parry's contact
//! query, `contact.rs`), the ball (held, lost, rolling, caught or bouncing off robots), kicks.

use super::SoccerWorld;
use super::ball::BALL_RADIUS;
use super::contact::disc_contact;
use super::player::Side;
use super::skill::BallEvent;
use crate::body::omni::clamp_norm;
use crate::math::{Vector2, wrap_angle};
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};

/// How long a kicker cannot catch its own kick (s).
const KICK_COOLDOWN: f64 = 0.3;
/// The half-angle of the front sector in which a robot catches the ball (rad).
const CATCH_ANGLE: f64 = 1.0;
/// How much beyond touching the ball is still caught (m).
const CATCH_SLACK: f64 = 0.03;
/// The speed at which a ball popped loose leaves the robot (m/s).
const LOOSE_SPEED: f64 = 1.5;
/// The dribbler loses the ball outright when it speeds up beyond this multiple of
/// `dribble_speed` (braking with the ball is fine).
const DRIBBLE_OVERSPEED: f64 = 1.25;

/// How far apart (m) two robots must get for their contact to end.
const CONTACT_GAP: f64 = 0.05;

/// A kick a skill asks for: the direction it means (rad) and the speed it means (m/s).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Kick {
    pub(crate) dir: f64,
    pub(crate) speed: f64,
}

impl SoccerWorld {
    /// Moves every body, resolves contacts, moves the ball.
    pub(crate) fn physics_step(&mut self, dt: f64) {
        let r = self.cfg.robot_radius;
        for p in &mut self.players {
            p.prev_speed = p.body.vel.norm();
            p.body.step(p.cmd, &self.lim, dt, &mut self.rng);
            let lo = r;
            let (hx, hy) = (20.0 - r, 14.0 - r);
            let b = &mut p.body;
            p.in_contact = false;
            if b.pos.x < lo || b.pos.x > hx {
                b.pos.x = b.pos.x.clamp(lo, hx);
                b.vel.x = 0.0;
                p.in_contact = true;
            }
            if b.pos.y < lo || b.pos.y > hy {
                b.pos.y = b.pos.y.clamp(lo, hy);
                b.vel.y = 0.0;
                p.in_contact = true;
            }
        }
        self.resolve_contacts();
        match self.ball.owner {
            Some(i) => self.carry_ball(i, dt),
            None => self.free_ball(dt),
        }
        let side = self.ball.last_touch.map(|i| self.players[i].side);
        match side {
            Some(Side::Ours) => self.stats.possession_ours += dt,
            Some(Side::Theirs) => self.stats.possession_theirs += dt,
            None => {}
        }
    }

    /// Discs that overlap (by parry's contact query) are pushed apart and lose the velocity that moves them into each
    /// other (a contact stops a robot); a contact that begins is counted (it ends when the
    /// discs are 5 cm apart).
    fn resolve_contacts(&mut self) {
        let r = self.cfg.robot_radius;
        let n = self.players.len();
        let mut k = 0;
        for i in 0..n {
            for j in i + 1..n {
                let (ci, cj) = (self.players[i].body.pos, self.players[j].body.pos);
                let c = disc_contact(ci, r, cj, r, CONTACT_GAP);
                let touching = c.is_some_and(|c| c.dist < 0.0);
                if let Some(c) = c.filter(|_| touching) {
                    let nrm = c.normal;
                    let push = nrm * (-0.5 * c.dist);
                    let bi = &mut self.players[i].body;
                    bi.pos -= push;
                    let vi = bi.vel.dot(&nrm);
                    if vi > 0.0 {
                        bi.vel -= nrm * vi;
                    }
                    let bj = &mut self.players[j].body;
                    bj.pos += push;
                    let vj = bj.vel.dot(&nrm);
                    if vj < 0.0 {
                        bj.vel -= nrm * vj;
                    }
                    self.players[i].in_contact = true;
                    self.players[j].in_contact = true;
                    if !self.contacts[k] {
                        self.stats.collisions += 1;
                    }
                }
                // A contact lasts until the discs are CONTACT_GAP apart (parry reports
                // contacts within that prediction), so that one push is counted once even
                // when the discs flicker in and out of touch.
                self.contacts[k] = touching || (self.contacts[k] && c.is_some());
                k += 1;
            }
        }
    }

    /// A held ball sits in front of its robot; it may be lost (per second at
    /// `dribble_loss_rate`, plus `tackle_rate` for each opponent within `tackle_range`), or at
    /// once when the robot speeds up too fast with it.
    fn carry_ball(&mut self, i: usize, dt: f64) {
        let r = self.cfg.robot_radius;
        let p = &self.players[i];
        let spot = p.ball_spot(r);
        let side = p.side;
        let body = p.body;
        let mut rate = self.cfg.dribble_loss_rate;
        let mut tackler: Option<Vector2> = None;
        for q in self.team(side.other()) {
            let o = &self.players[q].body;
            if (o.pos - spot).norm() - r < self.cfg.tackle_range + BALL_RADIUS {
                rate += self.cfg.tackle_rate;
                tackler = Some(o.pos);
            }
        }
        let speed = body.vel.norm();
        let overspeed = speed > self.cfg.dribble_speed * DRIBBLE_OVERSPEED && speed > p.prev_speed;
        let lose = overspeed || self.rng.random::<f64>() < 1.0 - (-rate * dt).exp();
        self.ball.pos = spot;
        let lever = spot - body.pos;
        self.ball.vel = body.vel + Vector2::new(-lever.y, lever.x) * body.omega;
        if lose {
            let away = match tackler {
                Some(t) => (spot - t).try_normalize(1e-9).unwrap_or(body.heading()),
                None => body.heading(),
            };
            let a = wrap_angle(away.y.atan2(away.x) + (self.rng.random::<f64>() - 0.5) * 1.5);
            self.ball.vel = body.vel + Vector2::new(a.cos(), a.sin()) * LOOSE_SPEED;
            self.ball.owner = None;
            self.ball.kick = Some((i, self.time));
            self.note(BallEvent::Lost(i));
        }
    }

    /// A free ball rolls, then meets the robots it reaches: caught by one that may catch it,
    /// bouncing off the others.
    fn free_ball(&mut self, dt: f64) {
        self.ball.roll(self.cfg.ball_decel, dt);
        let r = self.cfg.robot_radius;
        let mut order: Vec<(f64, usize)> = (0..self.players.len())
            .map(|i| ((self.players[i].body.pos - self.ball.pos).norm(), i))
            .filter(|(d, _)| *d < r + BALL_RADIUS + CATCH_SLACK)
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        for (_, i) in order {
            if self.can_catch(i) {
                self.ball.owner = Some(i);
                self.ball.last_touch = Some(i);
                self.ball.kick = None;
                self.ball.pos = self.players[i].ball_spot(r);
                self.note(BallEvent::Caught(i));
                return;
            }
            let b = self.players[i].body;
            let cooling = self
                .ball
                .kick
                .is_some_and(|(k, t)| k == i && self.time - t < KICK_COOLDOWN);
            if !cooling && self.ball.bounce_off_disc(b.pos, r, b.vel) {
                self.ball.last_touch = Some(i);
                self.note(BallEvent::Touched(i));
            }
        }
    }

    /// Whether player `i` catches the free ball touching it: the referee lets its team
    /// touch the ball, it did not just kick it, the ball is in its front sector and slow
    /// enough relative to it.
    fn can_catch(&self, i: usize) -> bool {
        let p = &self.players[i];
        if self.referee.mode.entitled().is_some_and(|s| s != p.side) {
            return false;
        }
        if self
            .ball
            .kick
            .is_some_and(|(k, t)| k == i && self.time - t < KICK_COOLDOWN)
        {
            return false;
        }
        let to_ball = self.ball.pos - p.body.pos;
        let off = wrap_angle(to_ball.y.atan2(to_ball.x) - p.body.theta);
        off.abs() <= CATCH_ANGLE && (self.ball.vel - p.body.vel).norm() <= self.cfg.catch_speed
    }

    /// Kicks the ball held by player `i`: the direction and speed get Gaussian noise
    /// (`kick_dir_sigma` rad, `kick_power_sigma` of the speed), the robot's velocity adds.
    pub(crate) fn apply_kick(&mut self, i: usize, k: Kick) {
        if self.ball.owner != Some(i) {
            return;
        }
        let nd: f64 = StandardNormal.sample(&mut self.rng);
        let np: f64 = StandardNormal.sample(&mut self.rng);
        let dir = k.dir + nd * self.cfg.kick_dir_sigma;
        let speed = (k.speed * (1.0 + np * self.cfg.kick_power_sigma))
            .clamp(0.1, 1.25 * self.cfg.kick_speed);
        let body = self.players[i].body;
        self.ball.vel = clamp_norm(body.vel, 1.0) + Vector2::new(dir.cos(), dir.sin()) * speed;
        self.ball.owner = None;
        self.ball.last_touch = Some(i);
        self.ball.kick = Some((i, self.time));
    }
}
