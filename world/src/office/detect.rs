//! What navigation knows, from sensed data only: the pose estimate (odometry between fixes,
//! pulled towards each noisy pose fix) and tracks of the people and robots it detects
//! (within the laser's range and field of view, at altitudes overlapping its own, not
//! hidden by walls or closed doors),
//! measured relative to the robot with noise, placed with the pose estimate, their velocity
//! from successive sightings.

use super::body::{Body, overlap};
use super::world::OfficeWorld;
use crate::body::diff_drive::integrate_arc;
use crate::math::wrap_angle;
use crate::nav::local::Mover;
use crate::sensor::laser::{cast_grid, cast_rect};
use rand_distr::{Distribution, Normal};

/// How much of a pose fix's difference from the estimate the estimate takes.
const FIX_GAIN: f64 = 0.1;
/// How much of a new velocity measurement a track takes (after its first, taken whole).
const VEL_GAIN: f64 = 0.4;
/// A track older than this (s) is forgotten.
const FORGET: f64 = 0.25;
/// A beam within this of the heading (rad) that hits something not on the map nearer than
/// the radius plus [`BUMPER`] stops forward motion.
const FRONT: f64 = 0.6;
/// See [`FRONT`] (m).
const BUMPER: f64 = 0.1;

/// A body the laser saw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Track {
    /// Which: people `0..n`, then robots `n + j`.
    pub(crate) who: usize,
    /// Where it was seen (m, by the pose estimate).
    pub(crate) p: [f64; 2],
    /// Its estimated velocity (m/s).
    pub(crate) v: [f64; 2],
    /// Its radius (m).
    pub(crate) r: f64,
    /// When (s).
    pub(crate) at: f64,
    /// How many sightings in a row.
    pub(crate) seen: u32,
}

impl OfficeWorld {
    /// Advances robot `i`'s pose estimate by its odometry over `dt`: the wheels' speeds
    /// (without the slip, which odometry cannot see), or a drone's velocity and yaw rate.
    pub(crate) fn odometry(&mut self, i: usize, dt: f64) {
        let yaw_rate = self.cfg.drone.yaw_rate;
        let c = self.robot_mut(i);
        c.est = match &c.body {
            Body::Ground(b) => integrate_arc(c.est, b.wheels.map(|w| w * dt), b.limits.wheel_base),
            Body::Air(d) => {
                let w = d.yaw_want.clamp(-yaw_rate, yaw_rate);
                let v = d.body.vel;
                [
                    c.est[0] + v.x * dt,
                    c.est[1] + v.y * dt,
                    wrap_angle(c.est[2] + w * dt),
                ]
            }
        };
    }

    /// Pulls robot `i`'s estimate towards its new pose fix.
    pub(crate) fn fix_estimate(&mut self, i: usize) {
        let c = self.robot_mut(i);
        let (e, f) = (c.est, c.sensed);
        c.est = [
            e[0] + FIX_GAIN * (f[0] - e[0]),
            e[1] + FIX_GAIN * (f[1] - e[1]),
            wrap_angle(e[2] + FIX_GAIN * wrap_angle(f[2] - e[2])),
        ];
    }

    /// One sweep's detections for robot `i` (at the laser rate): updates its tracks.
    pub(crate) fn detect(&mut self, i: usize) {
        let pose = self.robot(i).body.pose();
        let est = self.robot(i).est;
        // The bodies it could touch: those whose altitudes overlap its own.
        let ext = self.extent(i);
        let cuts = |e: [f64; 2]| overlap(ext, e);
        let mut seen: Vec<(usize, [f64; 2], f64)> = Vec::new();
        if cuts([0.0, self.cfg.people.height]) {
            let pr = self.cfg.people.radius;
            seen.extend(
                self.people
                    .iter()
                    .enumerate()
                    .map(|(k, (_, p))| (k, p.p, pr)),
            );
        }
        let n = self.people.len();
        for j in (0..self.robot_ids.len()).filter(|&j| j != i && cuts(self.extent(j))) {
            let [x, y, _] = self.robot(j).body.pose();
            seen.push((n + j, [x, y], self.cfg.robot.radius));
        }
        seen.retain(|&(_, q, r)| self.visible(pose, q, r));
        let noise = Normal::new(0.0, self.cfg.laser.detect_noise).ok();
        let (now, old) = (self.time, std::mem::take(&mut self.robot_mut(i).tracks));
        let mut tracks = Vec::with_capacity(seen.len());
        for (who, q, r) in seen {
            // Measured in the robot's frame, placed by the estimate.
            let (dx, dy) = (q[0] - pose[0], q[1] - pose[1]);
            let (s, c) = (est[2] - pose[2]).sin_cos();
            let mut draw = || noise.map_or(0.0, |d| d.sample(&mut self.rng));
            let rel = [c * dx - s * dy + draw(), s * dx + c * dy + draw()];
            let p = [est[0] + rel[0], est[1] + rel[1]];
            let (v, seen) = match old.iter().find(|t| t.who == who) {
                Some(t) if now - t.at > 1e-9 => {
                    let raw = [
                        (p[0] - t.p[0]) / (now - t.at),
                        (p[1] - t.p[1]) / (now - t.at),
                    ];
                    let gain = if t.seen == 1 { 1.0 } else { VEL_GAIN };
                    let v = [0, 1].map(|k| t.v[k] + gain * (raw[k] - t.v[k]));
                    (v, t.seen + 1)
                }
                _ => ([0.0, 0.0], 1),
            };
            tracks.push(Track {
                who,
                p,
                v,
                r,
                at: now,
                seen,
            });
        }
        // A body unseen this sweep is kept a little while (predicted on), then forgotten.
        for t in old {
            if now - t.at < FORGET && !tracks.iter().any(|k| k.who == t.who) {
                tracks.push(t);
            }
        }
        self.robot_mut(i).tracks = tracks;
    }

    /// Whether a disc `(q, r)` is within the laser's range and field of view from `pose`,
    /// with no wall or closed door in front of its near side.
    fn visible(&self, pose: [f64; 3], q: [f64; 2], r: f64) -> bool {
        let spec = &self.cfg.laser;
        let (dx, dy) = (q[0] - pose[0], q[1] - pose[1]);
        let d = dx.hypot(dy);
        if d - r > spec.range || d < 1e-9 {
            return false;
        }
        let bearing = wrap_angle(dy.atan2(dx) - pose[2]);
        if bearing.abs() > spec.fov / 2.0 {
            return false;
        }
        let (ux, uy) = (dx / d, dy / d);
        let near = (d - r).max(0.0);
        cast_grid(&self.map, pose[0], pose[1], ux, uy, near) >= near
            && self
                .closed_rects()
                .iter()
                .all(|b| cast_rect(b, pose[0], pose[1], ux, uy).is_none_or(|t| t >= near))
    }

    /// Whether robot `i`'s last scan shows, ahead of it, something the map does not: a beam
    /// within [`FRONT`] of the heading shorter than the radius plus [`BUMPER`] and shorter
    /// than the walls and closed doors along it (by the pose estimate).
    pub(crate) fn front_blocked(&self, i: usize) -> bool {
        let c = self.robot(i);
        let spec = &self.cfg.laser;
        let short = self.cfg.robot.radius + BUMPER;
        let closed = self.closed_rects();
        c.scan.iter().enumerate().any(|(k, &d)| {
            let b = spec.bearing(k);
            if b.abs() > FRONT || d >= short {
                return false;
            }
            let a = c.est[2] + b;
            let (ux, uy) = (a.cos(), a.sin());
            let mut wall = cast_grid(&self.map, c.est[0], c.est[1], ux, uy, spec.range);
            for r in &closed {
                if let Some(t) = cast_rect(r, c.est[0], c.est[1], ux, uy) {
                    wall = wall.min(t);
                }
            }
            d < wall - BUMPER
        })
    }

    /// Robot `i`'s tracks within `reach` m of its estimate, predicted to now, as movers.
    pub(crate) fn tracked(&self, i: usize, reach: f64) -> Vec<Mover> {
        let c = self.robot(i);
        c.tracks
            .iter()
            .map(|t| {
                let dt = self.time - t.at;
                Mover {
                    p: [t.p[0] + t.v[0] * dt, t.p[1] + t.v[1] * dt],
                    v: t.v,
                    r: t.r,
                }
            })
            .filter(|m| (m.p[0] - c.est[0]).hypot(m.p[1] - c.est[1]) < reach)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use crate::model::{RobotSpec, WorldModel};
    use crate::office::{OfficeConfig, OfficeWorld};
    use crate::params::SimParams;
    use std::path::PathBuf;

    fn world(people: usize) -> OfficeWorld {
        let text = format!(
            "map = \"office.map\"\nlayout = \"office_rooms.toml\"\n[people]\ncount = {people}\n"
        );
        let cfg: OfficeConfig = toml::from_str(&text).unwrap();
        let r = RobotSpec {
            name: "r1".into(),
            model: "diff_drive".into(),
            start: [5.0, 10.0, 0.0],
            team: "blue".into(),
            program: "courier.rlg".into(),
            proc: "main".into(),
        };
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../programs/delivery");
        OfficeWorld::new(&cfg, &[r], &dir, SimParams::default(), 4).unwrap()
    }

    #[test]
    fn the_estimate_follows_the_robot_and_only_visible_people_are_tracked() {
        let mut w = world(2);
        let hs: Vec<_> = w.people.iter().map(|(h, _)| h).collect();
        // One person ahead in the mailroom, one behind its north wall (in the corridor).
        w.people.get_mut(hs[0]).unwrap().p = [7.0, 10.0];
        w.people.get_mut(hs[1]).unwrap().p = [5.5, 14.0];
        // The first scan (at step 10), the robot facing east.
        for _ in 0..10 {
            w.step(0.01);
        }
        let tracks = &w.robot(0).tracks;
        assert!(
            tracks.iter().all(|t| t.who != 1),
            "seen through a wall: {tracks:?}"
        );
        let m = w.tracked(0, 8.0)[0];
        let p0 = w.people.get(hs[0]).unwrap().p;
        assert!(
            (m.p[0] - p0[0]).hypot(m.p[1] - p0[1]) < 0.2,
            "{m:?} vs {p0:?}"
        );
        // Driving, the estimate stays within a few centimetres of the truth.
        w.start(0, "goto", &[crate::model::WVal::Sym("office3".into())])
            .unwrap();
        let mut worst: f64 = 0.0;
        for _ in 0..1000 {
            w.step(0.01);
            let (t, e) = (w.robot(0).body.pose(), w.robot(0).est);
            worst = worst.max((t[0] - e[0]).hypot(t[1] - e[1]));
        }
        assert!(worst < 0.05, "estimate off by {worst}");
        assert!(w.counters().distance > 2.0);
    }
}
