//! The drone's controller, at the control rate: a goto takes off straight up to the cruise
//! height, follows the global plan's look-ahead point there (slowed or stopped when that
//! would bring it near a wall, a closed door, or within the safety margin of a person, robot
//! or drone at its altitude), then over the goal turns to the heading, waits until the spot
//! below is clear, and lands. Other skills hover in place or land where the drone is.

use super::drone::{climb_to, cruise_towards, yaw_rate_to};
use super::skills::Skill;
use super::step::{end, goto_end};
use super::world::OfficeWorld;
use crate::math::Vector3;
use crate::model::SkillDone;
use crate::nav::goto::{Goto, NavStep, Progress};

/// How far ahead (s) the wished velocity is checked against walls and bodies.
const AHEAD: [f64; 4] = [0.25, 0.5, 0.75, 1.0];
/// What the wished speed is scaled by, in order, until the check passes.
const SCALES: [f64; 4] = [1.0, 0.5, 0.25, 0.0];
/// Within this of the cruise height (m), the drone flies on along the plan.
const CRUISING: f64 = 0.3;

/// A drone's wish: horizontal velocity, climb rate, yaw rate.
type Wish = ([f64; 2], f64, f64);

impl OfficeWorld {
    pub(super) fn control_drone(&mut self, i: usize) {
        let skill = self.robot_mut(i).skill.take();
        let (skill, wish, done) = match skill {
            Some(Skill::Goto(g, label)) => match self.fly_goto(i, g) {
                Ok((g, wish)) => (Some(Skill::Goto(g, label)), wish, None),
                Err(d) => (None, self.settle(i, 0.0), Some(d)),
            },
            Some(Skill::Turn(th)) => {
                let yaw = self.robot(i).est[2];
                if (crate::math::wrap_angle(th - yaw)).abs() < self.cfg.nav.heading_tolerance {
                    (None, self.settle(i, 0.0), Some(end("done", String::new())))
                } else {
                    let w = yaw_rate_to(yaw, th, self.cfg.drone.yaw_rate);
                    (Some(Skill::Turn(th)), self.settle(i, w), None)
                }
            }
            other => (other, self.settle(i, 0.0), None),
        };
        let c = self.robot_mut(i);
        c.skill = skill;
        if done.is_some() {
            c.done = done;
        }
        if let super::body::Body::Air(d) = &mut c.body {
            let (h, vz, w) = wish;
            d.want = Vector3::new(h[0], h[1], vz);
            d.yaw_want = w;
        }
    }

    /// No goto: stay where it is horizontally and land if the spot below is clear, else
    /// hover; yaw at `yaw_rate`.
    fn settle(&self, i: usize, yaw_rate: f64) -> Wish {
        let z = self.robot(i).body.extent(0.0)[0];
        let vz = if self.pad_clear(i) {
            climb_to(z, 0.0, &self.cfg.drone)
        } else {
            0.0
        };
        ([0.0, 0.0], vz, yaw_rate)
    }

    fn fly_goto(&mut self, i: usize, mut g: Box<Goto>) -> Result<(Box<Goto>, Wish), SkillDone> {
        let (nav, cfg) = (self.cfg.nav, self.cfg.drone);
        let [x, y, yaw] = self.robot(i).est;
        let z = self.robot(i).body.extent(0.0)[0];
        for _ in 0..3 {
            match g.progress(self.time, [x, y], &nav) {
                Progress::Step(NavStep::Plan) => self.plan_goto(i, &mut g)?,
                Progress::Step(NavStep::End(e, why)) => return Err(goto_end(&g, e, why)),
                Progress::Step(NavStep::Want(..)) => unreachable!("progress never wishes"),
                Progress::AtGoal => {
                    // Hold over the goal (at most 0.5 m/s), turn, then land.
                    let to = |t: f64| (cfg.limits.gain * t).clamp(-0.5, 0.5);
                    let h = [to(g.goal[0] - x), to(g.goal[1] - y)];
                    let target = g.heading.unwrap_or(yaw);
                    let aligned =
                        crate::math::wrap_angle(target - yaw).abs() < nav.heading_tolerance;
                    let w = yaw_rate_to(yaw, target, cfg.yaw_rate);
                    let landed = z <= 0.01 && self.robot_speed(i) < 0.05;
                    if aligned && landed {
                        return Err(goto_end(
                            &g,
                            crate::nav::goto::NavEnd::Arrived,
                            String::new(),
                        ));
                    }
                    let vz = if aligned && self.pad_clear(i) {
                        climb_to(z, 0.0, &cfg)
                    } else {
                        0.0
                    };
                    return Ok((g, (h, vz, w)));
                }
                Progress::Track(carrot, remaining) => {
                    let vz = climb_to(z, cfg.cruise_height, &cfg);
                    if z < cfg.cruise_height - CRUISING {
                        return Ok((g, ([0.0, 0.0], vz, 0.0)));
                    }
                    let h = self.clear_velocity(i, cruise_towards([x, y], carrot, remaining, &cfg));
                    let w = if h[0].hypot(h[1]) > 0.1 {
                        yaw_rate_to(yaw, h[1].atan2(h[0]), cfg.yaw_rate)
                    } else {
                        0.0
                    };
                    return Ok((g, (h, vz, w)));
                }
            }
        }
        Ok((g, ([0.0, 0.0], 0.0, 0.0)))
    }

    /// Robot `i`'s speed (m/s, 3D for a drone).
    fn robot_speed(&self, i: usize) -> f64 {
        self.robot(i)
            .body
            .drone()
            .map_or(0.0, |d| d.body.vel.norm())
    }

    /// Whether nothing stands or lands within the safety margin below drone `i`.
    fn pad_clear(&self, i: usize) -> bool {
        let [x, y, _] = self.robot(i).body.pose();
        let (r, margin) = (self.cfg.robot.radius, self.cfg.nav.safety_margin);
        let pr = self.cfg.people.radius;
        let person = self
            .people
            .iter()
            .any(|(_, p)| (p.p[0] - x).hypot(p.p[1] - y) < r + pr + margin);
        let robot = (0..self.robot_ids.len()).any(|j| {
            let [ox, oy, _] = self.robot(j).body.pose();
            j != i
                && self.extent(j)[0] < self.extent(i)[0]
                && (ox - x).hypot(oy - y) < 2.0 * r + margin
        });
        !person && !robot
    }

    /// The wished horizontal velocity `h` of drone `i`, scaled down until flying it for up
    /// to a second (from its pose estimate) keeps off walls and closed doors and keeps the
    /// safety margin from the people, robots and drones its laser tracks (those its plane
    /// cuts: at cruise, other drones), unless it is already nearer and gets no nearer.
    fn clear_velocity(&self, i: usize, h: [f64; 2]) -> [f64; 2] {
        let [x, y, _] = self.robot(i).est;
        let (r, margin) = (self.cfg.robot.radius, self.cfg.nav.safety_margin);
        let closed = self.closed_rects();
        let bodies: Vec<([f64; 2], [f64; 2], f64)> = self
            .tracked(i, 4.0)
            .iter()
            .map(|m| (m.p, m.v, m.r))
            .collect();
        let gap_at = |q: [f64; 2], b: &([f64; 2], [f64; 2], f64), t: f64| {
            let (bx, by) = (b.0[0] + b.1[0] * t, b.0[1] + b.1[1] * t);
            (q[0] - bx).hypot(q[1] - by) - r - b.2
        };
        let ok = |k: f64| {
            AHEAD.iter().all(|&t| {
                let q = [x + k * h[0] * t, y + k * h[1] * t];
                let walls = !self.map.disc_hits(q[0], q[1], r + 0.05, &closed);
                walls
                    && bodies.iter().all(|b| {
                        let (now, then) = (gap_at([x, y], b, 0.0), gap_at(q, b, t));
                        then >= margin || then >= now
                    })
            })
        };
        let k = SCALES
            .into_iter()
            .find(|&k| k == 0.0 || ok(k))
            .unwrap_or(0.0);
        [k * h[0], k * h[1]]
    }
}
