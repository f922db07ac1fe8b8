//! A 2D laser scanner: beams spread evenly over a field of view, each cast through the
//! occupancy grid cell by cell (Amanatides and Woo, "A Fast Voxel Traversal Algorithm for
//! Ray Tracing", Eurographics 1987) to the first blocked cell's boundary, and against closed
//! doors (rectangles) and discs (people, robots) exactly; then normal range noise.

use crate::nav::floor::{FloorMap, Rect};
use crate::problem::Problems;
use rand::Rng;
use rand_distr::{Distribution, Normal};
use serde::Deserialize;

/// The scanner (`[office.laser]`), every default documented.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LaserSpec {
    /// How many beams. Default 61.
    pub beams: usize,
    /// The field of view, centred on the heading (rad). Default 4.18879 (240 degrees).
    pub fov: f64,
    /// The longest range (m); beams that hit nothing report it. Default 8.
    pub range: f64,
    /// The standard deviation of each range (m). Default 0.01.
    pub noise: f64,
    /// `obstacle_near` holds when the shortest beam is below this (m). Default 0.6.
    pub near: f64,
    /// The standard deviation (m) of each axis of a detected body's position relative to
    /// the scanner (people and robots in its plane, for navigation). Default 0.02.
    pub detect_noise: f64,
}

impl Default for LaserSpec {
    fn default() -> Self {
        LaserSpec {
            beams: 61,
            fov: 240f64.to_radians(),
            range: 8.0,
            noise: 0.01,
            near: 0.6,
            detect_noise: 0.02,
        }
    }
}

impl LaserSpec {
    /// Checks every value against its documented range; `key` is the table's
    /// (`office.laser`).
    pub fn check(&self, key: &str, p: &mut Problems) {
        p.range(&format!("{key}.beams"), self.beams as f64);
        let fields = [
            ("fov", self.fov),
            ("range", self.range),
            ("noise", self.noise),
            ("near", self.near),
            ("detect_noise", self.detect_noise),
        ];
        for (name, v) in fields {
            p.range(&format!("{key}.{name}"), v);
        }
    }

    /// The bearing of beam `i` relative to the heading (rad).
    #[must_use]
    pub fn bearing(&self, i: usize) -> f64 {
        if self.beams == 1 {
            return 0.0;
        }
        -self.fov / 2.0 + self.fov * i as f64 / (self.beams - 1) as f64
    }
}

/// The distance along the ray from `(x, y)` in direction `(dx, dy)` (unit) to the first
/// blocked cell or the map's edge, at most `max`.
#[must_use]
pub fn cast_grid(map: &FloorMap, x: f64, y: f64, dx: f64, dy: f64, max: f64) -> f64 {
    let (ux, uy) = (x / map.res, y / map.res);
    let (mut cx, mut cy) = (ux.floor() as i64, uy.floor() as i64);
    if !map.grid.is_free_i(cx, cy) {
        return 0.0;
    }
    let step = |d: f64| if d > 0.0 { 1 } else { -1 };
    let (sx, sy) = (step(dx), step(dy));
    let delta = |d: f64| {
        if d == 0.0 {
            f64::INFINITY
        } else {
            1.0 / d.abs()
        }
    };
    let (ddx, ddy) = (delta(dx), delta(dy));
    let first = |u: f64, c: i64, d: f64, dd: f64| {
        if d > 0.0 {
            ((c + 1) as f64 - u) * dd
        } else if d < 0.0 {
            (u - c as f64) * dd
        } else {
            f64::INFINITY
        }
    };
    let (mut tx, mut ty) = (first(ux, cx, dx, ddx), first(uy, cy, dy, ddy));
    let limit = max / map.res;
    loop {
        let t = if tx < ty {
            cx += sx;
            let t = tx;
            tx += ddx;
            t
        } else {
            cy += sy;
            let t = ty;
            ty += ddy;
            t
        };
        if t >= limit {
            return max;
        }
        if !map.grid.is_free_i(cx, cy) {
            return t * map.res;
        }
    }
}

/// The distance along a ray to a rectangle (slab method), `None` when it misses.
#[must_use]
pub fn cast_rect(r: &Rect, x: f64, y: f64, dx: f64, dy: f64) -> Option<f64> {
    let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
    for (o, d, lo, hi) in [(x, dx, r.x0, r.x1), (y, dy, r.y0, r.y1)] {
        if d.abs() < 1e-15 {
            if o < lo || o > hi {
                return None;
            }
        } else {
            let (a, b) = ((lo - o) / d, (hi - o) / d);
            t0 = t0.max(a.min(b));
            t1 = t1.min(a.max(b));
        }
    }
    (t0 <= t1).then_some(t0)
}

/// The distance along a ray to a disc `[cx, cy, r]`, `None` when it misses or is behind.
#[must_use]
pub fn cast_disc(disc: [f64; 3], x: f64, y: f64, dx: f64, dy: f64) -> Option<f64> {
    let (ox, oy) = (x - disc[0], y - disc[1]);
    let b = ox * dx + oy * dy;
    let c = ox * ox + oy * oy - disc[2] * disc[2];
    let disc2 = b * b - c;
    if disc2 < 0.0 {
        return None;
    }
    let t = -b - disc2.sqrt();
    if t >= 0.0 {
        Some(t)
    } else if c <= 0.0 {
        Some(0.0)
    } else {
        None
    }
}

/// One scan from `pose`: a range per beam (m), in beam order, with noise from `rng`
/// (clamped to `[0, range]`).
pub fn scan(
    spec: &LaserSpec,
    map: &FloorMap,
    blockers: &[Rect],
    discs: &[[f64; 3]],
    pose: [f64; 3],
    rng: &mut impl Rng,
    out: &mut Vec<f64>,
) {
    out.clear();
    let noise = (spec.noise > 0.0)
        .then(|| Normal::new(0.0, spec.noise).ok())
        .flatten();
    for i in 0..spec.beams {
        let a = pose[2] + spec.bearing(i);
        let (dx, dy) = (a.cos(), a.sin());
        let mut d = cast_grid(map, pose[0], pose[1], dx, dy, spec.range);
        for r in blockers {
            if let Some(t) = cast_rect(r, pose[0], pose[1], dx, dy) {
                d = d.min(t);
            }
        }
        for &disc in discs {
            if let Some(t) = cast_disc(disc, pose[0], pose[1], dx, dy) {
                d = d.min(t);
            }
        }
        if let Some(n) = &noise {
            d = (d + n.sample(rng)).clamp(0.0, spec.range);
        }
        out.push(d);
    }
}
