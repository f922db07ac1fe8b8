//! People: each walks to a random spot of a random room on a grid path, dwells there a
//! while, and walks on. A simple crowd: people push away from each other within a metre,
//! never walk into a wall, stop short of a robot (keeping the robots' safety margin) and
//! step back for two seconds to make room for a robot that has blocked them for a second,
//! turn back to another room after three seconds of being blocked, and squeeze past robots
//! (touching none) after eight.

use super::layout::Room;
use crate::nav::floor::{FloorMap, Rect};
use crate::nav::track::Tracker;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// A walking person.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Person {
    /// Name (`person1`, ...).
    pub(crate) name: String,
    /// Position (m).
    pub(crate) p: [f64; 2],
    /// Velocity (m/s).
    pub(crate) v: [f64; 2],
    /// The room the person is in or last was in.
    pub(crate) room: usize,
    /// The route being walked (empty when dwelling).
    pub(crate) route: Tracker,
    /// The room walked to.
    pub(crate) target: usize,
    /// Until when the person stays put (s).
    pub(crate) dwell_until: f64,
    /// How long the person has been blocked (s).
    pub(crate) blocked: f64,
    /// When the person next asks for a delivery (s).
    pub(crate) next_request: f64,
    /// Until when the person steps back to make room for a robot (s).
    pub(crate) yield_until: f64,
}

/// What a person's step sees.
pub(crate) struct Surroundings<'a> {
    /// The floor.
    pub(crate) map: &'a FloorMap,
    /// Closed doors.
    pub(crate) closed: &'a [Rect],
    /// The other people's positions (including this one, skipped by index).
    pub(crate) others: &'a [[f64; 2]],
    /// Robots as `[x, y, r, heading]`.
    pub(crate) robots: &'a [[f64; 4]],
    /// The gap people keep from robots (m).
    pub(crate) margin: f64,
    /// Body radius (m).
    pub(crate) radius: f64,
    /// Walking speed (m/s).
    pub(crate) speed: f64,
    /// The time now (s).
    pub(crate) time: f64,
}

/// What people keep from robots beyond the robots' safety margin (m).
const BUFFER: f64 = 0.05;
/// Seconds blocked by a robot before a person steps back, and for how long.
const PATIENCE: f64 = 1.0;
const YIELD: f64 = 2.0;
/// Seconds blocked after which a person gives up keeping the margin from robots.
const JAM: f64 = 8.0;
/// The gap (m) a person squeezing past a robot still keeps: a hair, so that rounding never
/// makes the two discs overlap.
const SQUEEZE: f64 = 1e-3;

/// `v` turned by `a` radians.
fn turned(v: [f64; 2], a: f64) -> [f64; 2] {
    let (s, c) = a.sin_cos();
    [c * v[0] - s * v[1], s * v[0] + c * v[1]]
}

/// A uniformly random spot of `room` free for a disc of `clear` m, at least 1 m from the
/// room's goal (where robots stop), or the goal itself after 30 tries.
pub(crate) fn random_spot(
    map: &FloorMap,
    room: &Room,
    clear: f64,
    rng: &mut ChaCha8Rng,
) -> [f64; 2] {
    let r = &room.rect;
    for _ in 0..30 {
        let x = rng.random_range(r.x0..r.x1);
        let y = rng.random_range(r.y0..r.y1);
        let far = (x - room.goal[0]).hypot(y - room.goal[1]) > 1.0;
        if far && !map.disc_hits(x, y, clear, &[]) {
            return [x, y];
        }
    }
    room.goal
}

impl Person {
    /// One step of `dt`: walk along the route (if any), pushed by the crowd, stopping short
    /// of walls and robots. Returns true when the route's end was reached.
    pub(crate) fn walk(&mut self, me: usize, s: &Surroundings<'_>, dt: f64) -> bool {
        if s.time < self.yield_until {
            // Yielding counts as being blocked: long enough, and the person turns back.
            self.blocked += dt;
            self.give_way(s, dt);
            return false;
        }
        if self.route.path.len() < 2 {
            self.v = [0.0, 0.0];
            return false;
        }
        let (carrot, left) = self.route.carrot(self.p, 0.5);
        if left < 0.15 {
            self.v = [0.0, 0.0];
            return true;
        }
        let (dx, dy) = (carrot[0] - self.p[0], carrot[1] - self.p[1]);
        let n = dx.hypot(dy).max(1e-9);
        let mut v = [s.speed * dx / n, s.speed * dy / n];
        for (j, q) in s.others.iter().enumerate() {
            let (ox, oy) = (self.p[0] - q[0], self.p[1] - q[1]);
            let d = ox.hypot(oy);
            if j != me && d < 1.0 && d > 1e-9 {
                let push = 0.6 * s.speed * (1.0 - d);
                v[0] += push * ox / d;
                v[1] += push * oy / d;
            }
        }
        let sp = v[0].hypot(v[1]);
        if sp > s.speed {
            v = [v[0] * s.speed / sp, v[1] * s.speed / sp];
        }
        let straight = [s.speed * dx / n, s.speed * dy / n];
        // With the crowd's push, without it, then turned ever more to slide past a corner.
        let turns = [0.6, -0.6, 1.2, -1.2].map(|a| turned(straight, a));
        // Blocked long (a jam in a doorway), a person squeezes past robots, touching none.
        let gap = if self.blocked > JAM {
            SQUEEZE
        } else {
            s.margin + BUFFER
        };
        for cand in [v, straight].into_iter().chain(turns) {
            if cand[0].hypot(cand[1]) < 0.2 * s.speed {
                continue;
            }
            let q = [self.p[0] + cand[0] * dt, self.p[1] + cand[1] * dt];
            if self.free_at(q, s, gap) {
                self.p = q;
                self.v = cand;
                self.blocked = 0.0;
                return false;
            }
        }
        self.v = [0.0, 0.0];
        self.blocked += dt;
        if self.blocked > PATIENCE && self.near_robot(s, 2.0 * s.margin + 0.5) {
            self.yield_until = s.time + YIELD;
        }
        false
    }

    fn near_robot(&self, s: &Surroundings<'_>, gap: f64) -> bool {
        s.robots
            .iter()
            .any(|r| (self.p[0] - r[0]).hypot(self.p[1] - r[1]) - r[2] - s.radius < gap)
    }

    /// Steps out of the way of the nearest robot within a metre and a half, at half speed:
    /// sideways off its heading line (either side) if that is clear of walls, else straight
    /// away from it, else turned ever more from straight away.
    fn give_way(&mut self, s: &Surroundings<'_>, dt: f64) {
        let nearest = s
            .robots
            .iter()
            .map(|r| ((self.p[0] - r[0]).hypot(self.p[1] - r[1]), r))
            .filter(|(d, _)| *d < 1.5 && *d > 1e-9)
            .min_by(|a, b| a.0.total_cmp(&b.0));
        self.v = [0.0, 0.0];
        let Some((d, r)) = nearest else {
            return;
        };
        let sp = 0.5 * s.speed;
        let rel = [(self.p[0] - r[0]) / d, (self.p[1] - r[1]) / d];
        let h = [r[3].cos(), r[3].sin()];
        let along = rel[0] * h[0] + rel[1] * h[1];
        let mut side = [rel[0] - along * h[0], rel[1] - along * h[1]];
        let n = side[0].hypot(side[1]);
        side = if n < 0.1 {
            [-h[1], h[0]]
        } else {
            [side[0] / n, side[1] / n]
        };
        let away = [sp * rel[0], sp * rel[1]];
        let side = [sp * side[0], sp * side[1]];
        let candidates = [side, [-side[0], -side[1]], away]
            .into_iter()
            .chain([0.8, -0.8, 1.6, -1.6].map(|a| turned(away, a)));
        for v in candidates {
            let q = [self.p[0] + v[0] * dt, self.p[1] + v[1] * dt];
            if self.free_at(q, s, s.margin + BUFFER) {
                self.p = q;
                self.v = v;
                return;
            }
        }
    }

    /// Whether `q` is clear of walls and keeps `gap` from every robot (or moves away from it).
    fn free_at(&self, q: [f64; 2], s: &Surroundings<'_>, gap: f64) -> bool {
        if s.map.disc_hits(q[0], q[1], s.radius, s.closed) {
            return false;
        }
        s.robots.iter().all(|r| {
            let now = (self.p[0] - r[0]).hypot(self.p[1] - r[1]);
            let then = (q[0] - r[0]).hypot(q[1] - r[1]);
            then - r[2] - s.radius >= gap || then > now
        })
    }
}
