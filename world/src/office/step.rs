//! One physics step of the office: requests and doors that are due, people, each robot's
//! controller (at the control rate) and motion, stopped by contacts ([`super::contact`]),
//! then the sensors at theirs.

use super::body::{Body, overlap};
use super::people::{Surroundings, random_spot};
use super::skills::Skill;
use super::world::{OfficeWorld, exp_wait};
use crate::model::SkillDone;
use crate::nav::goto::{Goto, NavEnd, NavStep};
use crate::nav::local::{Mover, Window, choose};
use crate::nav::track::Tracker;
use crate::sensor::noisy_pose;
use rand::Rng;

/// How far (m) the local planner looks for people, robots and closed doors.
const NEAR: f64 = 4.0;

/// The end of goto `g` with outcome `e`: an arrival after a reroute says so.
pub(super) fn goto_end(g: &Goto, e: NavEnd, why: String) -> SkillDone {
    let why = if e == NavEnd::Arrived && !g.reroutes.is_empty() {
        format!("rerouted: {} closed", g.reroutes.join(", "))
    } else {
        why
    };
    end(e.name(), why)
}

pub(super) fn end(outcome: &str, reason: String) -> SkillDone {
    SkillDone {
        outcome: outcome.into(),
        sensed: None,
        reason: (!reason.is_empty()).then_some(reason),
    }
}

impl OfficeWorld {
    /// Advances everything by `dt` (the world's fixed step). The time is computed from the
    /// step count ([`crate::params::step_time`]), never a running sum, so it reads `2.0`
    /// after 200 steps of 10 ms and `244.2` after 24,420.
    pub(crate) fn advance(&mut self, dt: f64) {
        self.steps += 1;
        self.time = crate::params::step_time(self.steps, dt);
        self.requests_due();
        self.doors_due();
        self.step_people(dt);
        let every = |hz: f64| self.params.steps_per(hz);
        let (ctrl, pose, laser) = (
            self.steps % every(self.cfg.nav.control_hz) == 0,
            self.steps % every(self.params.pose_hz) == 0,
            self.steps % every(self.params.laser_hz) == 0,
        );
        for i in 0..self.robot_ids.len() {
            self.finish_due(i);
            if ctrl {
                self.control(i);
            }
            self.move_robot(i, dt);
            self.odometry(i, dt);
            if pose {
                let c = self.robot(i);
                let (sd, st) = (self.cfg.robot.pose_noise, self.cfg.robot.heading_noise);
                let p = noisy_pose(c.body.pose(), sd, st, &mut self.rng);
                self.robot_mut(i).sensed = p;
                self.fix_estimate(i);
            }
            if laser {
                self.sense_laser(i);
                self.detect(i);
            }
        }
    }

    fn step_people(&mut self, dt: f64) {
        let mut people = std::mem::take(&mut self.people);
        let others: Vec<[f64; 2]> = people.iter().map(|(_, p)| p.p).collect();
        let tall = [0.0, self.cfg.people.height + self.cfg.nav.safety_margin];
        let robots: Vec<[f64; 4]> = (0..self.robot_ids.len())
            .filter(|&j| overlap(self.extent(j), tall))
            .map(|j| {
                let [x, y, th] = self.robot(j).body.pose();
                [x, y, self.cfg.robot.radius, th]
            })
            .collect();
        let closed = self.closed_rects();
        let mask = self.closed_mask();
        let pc = &self.cfg.people;
        let (radius, speed, dwell) = (pc.radius, pc.speed, pc.dwell);
        let s = Surroundings {
            map: &self.map,
            closed: &closed,
            others: &others,
            robots: &robots,
            margin: self.cfg.nav.safety_margin,
            radius,
            speed,
            time: self.time,
        };
        for (k, (_, p)) in people.iter_mut().enumerate() {
            if p.route.path.is_empty() {
                if self.time < p.dwell_until {
                    continue;
                }
                let choices: Vec<usize> = self
                    .people_rooms
                    .iter()
                    .copied()
                    .filter(|&r| r != p.room || self.people_rooms.len() == 1)
                    .collect();
                let target = choices[self.rng.random_range(0..choices.len())];
                let spot = random_spot(
                    &self.map,
                    &self.rooms[target],
                    pc.radius + 0.05,
                    &mut self.rng,
                );
                let mut pl = self.planning.lock().unwrap_or_else(|e| e.into_inner());
                match self.plan_with(&mut pl, mask, true, p.p, spot) {
                    Ok(path) => {
                        p.route = Tracker::new(path);
                        p.target = target;
                    }
                    Err(_) => p.dwell_until = self.time + 5.0,
                }
                continue;
            }
            if p.walk(k, &s, dt) {
                p.room = p.target;
                p.route = Tracker::default();
                p.dwell_until = self.time + exp_wait(&mut self.rng, 1.0 / dwell.max(1e-3));
            } else if p.blocked > 3.0 && p.blocked <= 3.0 + 1.5 * dt {
                // Three seconds blocked: another room (the count goes on, see `people`).
                p.route = Tracker::default();
                p.dwell_until = self.time;
            }
            if let Some(r) = self
                .rooms
                .iter()
                .position(|r| r.rect.contains(p.p[0], p.p[1]))
            {
                p.room = r;
            }
        }
        self.people = people;
    }

    fn finish_due(&mut self, i: usize) {
        let due = matches!(self.robot(i).skill, Some(Skill::Timed(_, until)) if until <= self.time + 1e-9);
        if due {
            let Some(Skill::Timed(t, _)) = self.robot_mut(i).skill.take() else {
                unreachable!("checked above")
            };
            let d = self.finish_timed(i, t);
            self.robot_mut(i).done = Some(d);
        }
    }

    fn window_cmd(&self, i: usize, want: (f64, f64)) -> (f64, f64) {
        let c = self.robot(i);
        let [x, y, _] = c.est;
        let movers: Vec<Mover> = self.tracked(i, NEAR);
        let blockers: Vec<_> = self
            .closed_rects()
            .into_iter()
            .filter(|r| r.distance(x, y) < NEAR)
            .collect();
        let Body::Ground(body) = &c.body else {
            return (0.0, 0.0);
        };
        let lim = &body.limits;
        let nav = &self.cfg.nav;
        let w = Window {
            map: &self.map,
            blockers: &blockers,
            movers: &movers,
            pose: c.est,
            vel: body.velocity(),
            radius: self.cfg.robot.radius,
            max: (
                nav.max_speed.min(lim.max_speed()),
                nav.max_omega.min(lim.max_omega()),
            ),
            accel: (
                lim.max_wheel_accel,
                2.0 * lim.max_wheel_accel / lim.wheel_base,
            ),
            period: 1.0 / nav.control_hz,
            wall_margin: nav.wall_margin,
            margin: nav.safety_margin,
        };
        let (v, om) = choose(&w, want);
        // The last resort: never drive on into something the laser sees just ahead.
        if v > 0.0 && self.front_blocked(i) {
            return (0.0, om);
        }
        (v, om)
    }

    fn control(&mut self, i: usize) {
        if matches!(self.robot(i).body, Body::Air(_)) {
            self.control_drone(i);
            return;
        }
        let skill = self.robot_mut(i).skill.take();
        let (skill, cmd, done) = match skill {
            Some(Skill::Goto(g, label)) => self.control_goto(i, g, label),
            Some(Skill::Turn(th)) => {
                let c = self.robot(i);
                let err = crate::math::wrap_angle(th - c.est[2]);
                let nav = self.cfg.nav;
                if err.abs() < nav.heading_tolerance {
                    (None, (0.0, 0.0), Some(end("done", String::new())))
                } else {
                    let om = (3.0 * err).clamp(-nav.max_omega, nav.max_omega);
                    (Some(Skill::Turn(th)), (0.0, om), None)
                }
            }
            other => (other, (0.0, 0.0), None),
        };
        let c = self.robot_mut(i);
        c.skill = skill;
        c.cmd = cmd;
        if done.is_some() {
            c.done = done;
        }
    }

    fn control_goto(
        &mut self,
        i: usize,
        mut g: Box<Goto>,
        label: String,
    ) -> (Option<Skill>, (f64, f64), Option<SkillDone>) {
        let nav = self.cfg.nav;
        let decel = 0.5 * self.cfg.robot.wheels.max_wheel_accel;
        for _ in 0..3 {
            let pose = self.robot(i).est;
            match g.control(self.time, pose, &nav, decel) {
                NavStep::Plan => {
                    if let Err(d) = self.plan_goto(i, &mut g) {
                        return (None, (0.0, 0.0), Some(d));
                    }
                }
                NavStep::Want(v, om) => {
                    let cmd = self.window_cmd(i, (v, om));
                    return (Some(Skill::Goto(g, label)), cmd, None);
                }
                NavStep::End(e, why) => return (None, (0.0, 0.0), Some(goto_end(&g, e, why))),
            }
        }
        (Some(Skill::Goto(g, label)), (0.0, 0.0), None)
    }

    /// Gives goto `g` of robot `i` the plan it asks for; its end (`blocked`) when there is
    /// none.
    pub(super) fn plan_goto(&mut self, i: usize, g: &mut Goto) -> Result<(), SkillDone> {
        let nav = self.cfg.nav;
        let reason = g.replan.clone().unwrap_or_default();
        let belief = self.robot(i).belief;
        match self.replan(i, belief, &reason, g.goal) {
            Ok(path) => {
                if reason.starts_with("door") {
                    self.counters.reroutes += 1;
                }
                g.set_path(path, self.time, &nav);
                Ok(())
            }
            Err(e) => {
                let why = if g.reroutes.is_empty() {
                    format!("no route: {e}")
                } else {
                    format!("no route: {e} ({} closed)", g.reroutes.join(", "))
                };
                Err(end("blocked", why))
            }
        }
    }

    /// A new path for robot `i` from its pose estimate: after no progress, first one around
    /// the people and robots it tracks within 3 m (if there is one), else the plain plan.
    pub(super) fn replan(
        &self,
        i: usize,
        belief: u64,
        reason: &str,
        goal: [f64; 2],
    ) -> Result<Vec<[f64; 2]>, readylog_planner::PlanError> {
        let [x, y, _] = self.robot(i).est;
        // Tracks are taken before the planning lock: `tracked` needs none, but keep the
        // lock's span to the planning itself.
        let standing: Vec<[f64; 3]> = self
            .tracked(i, 3.0)
            .iter()
            .map(|m| [m.p[0], m.p[1], m.r])
            .collect();
        let mut pl = self.planning.lock().unwrap_or_else(|e| e.into_inner());
        if reason == "no progress" {
            let clear = self.cfg.robot.radius + self.cfg.nav.safety_margin;
            if let Ok(p) = self.plan_around(&mut pl, belief, &standing, [x, y], goal, clear) {
                return Ok(p);
            }
        }
        self.plan_with(&mut pl, belief, false, [x, y], goal)
    }
}
