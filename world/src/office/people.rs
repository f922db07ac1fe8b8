//! People: each walks to a random spot of a random room on a grid path, dwells there a
//! while, and walks on. A simple crowd: people push away from each other within a metre,
//! never walk into a wall, stop short of a robot (keeping the robots' safety margin), and
//! turn back to another room after three seconds of being blocked.

use super::layout::Room;
use crate::nav::floor::{FloorMap, Rect};
use crate::nav::track::Tracker;
use rand::Rng;
use rand_chacha::ChaCha8Rng;

/// A walking person.
#[derive(Clone, Debug, PartialEq)]
pub struct Person {
    /// Name (`person1`, ...).
    pub name: String,
    /// Position (m).
    pub p: [f64; 2],
    /// Velocity (m/s).
    pub v: [f64; 2],
    /// The room the person is in or last was in.
    pub room: usize,
    /// The route being walked (empty when dwelling).
    pub route: Tracker,
    /// The room walked to.
    pub target: usize,
    /// Until when the person stays put (s).
    pub dwell_until: f64,
    /// How long the person has been blocked (s).
    pub blocked: f64,
    /// When the person next asks for a delivery (s).
    pub next_request: f64,
}

/// What a person's step sees.
pub struct Surroundings<'a> {
    /// The floor.
    pub map: &'a FloorMap,
    /// Closed doors.
    pub closed: &'a [Rect],
    /// The other people's positions (including this one, skipped by index).
    pub others: &'a [[f64; 2]],
    /// Robots as `[x, y, r]`.
    pub robots: &'a [[f64; 3]],
    /// The gap people keep from robots (m).
    pub margin: f64,
    /// Body radius (m).
    pub radius: f64,
    /// Walking speed (m/s).
    pub speed: f64,
}

/// A uniformly random spot of `room` free for a disc of `clear` m, at least 1 m from the
/// room's goal (where robots stop), or the goal itself after 30 tries.
pub fn random_spot(map: &FloorMap, room: &Room, clear: f64, rng: &mut ChaCha8Rng) -> [f64; 2] {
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
    pub fn walk(&mut self, me: usize, s: &Surroundings<'_>, dt: f64) -> bool {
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
        for cand in [v, [s.speed * dx / n, s.speed * dy / n]] {
            let q = [self.p[0] + cand[0] * dt, self.p[1] + cand[1] * dt];
            if self.free_at(q, s) {
                self.p = q;
                self.v = cand;
                self.blocked = 0.0;
                return false;
            }
        }
        self.v = [0.0, 0.0];
        self.blocked += dt;
        false
    }

    fn free_at(&self, q: [f64; 2], s: &Surroundings<'_>) -> bool {
        if s.map.disc_hits(q[0], q[1], s.radius, s.closed) {
            return false;
        }
        s.robots.iter().all(|r| {
            let now = (self.p[0] - r[0]).hypot(self.p[1] - r[1]);
            let then = (q[0] - r[0]).hypot(q[1] - r[1]);
            then - r[2] - s.radius >= s.margin || then > now
        })
    }
}
