//! Path smoothing: random shortcutting (as OMPL's `shortcutPath`), greedy shortcutting, and
//! natural cubic spline interpolation checked for collisions and curvature.

use super::workspace2d::{CheckCounts, Checker, MotionCheck, Workspace2d};
use crate::math::Point2;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::fmt;

/// A smoothed path and the checks it cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Smoothed {
    /// The new path, same endpoints as the input.
    pub path: Vec<Point2>,
    /// Validity checks made while smoothing.
    pub checks: CheckCounts,
}

/// Joins the farthest visible waypoint from each waypoint in turn (deterministic).
#[must_use]
pub fn shortcut_greedy(ws: &Workspace2d, path: &[Point2]) -> Smoothed {
    let ck = Checker::new(ws);
    if path.len() < 3 {
        return Smoothed {
            path: path.to_vec(),
            checks: ck.counts(),
        };
    }
    let mut out = vec![path[0]];
    let mut i = 0;
    while i + 1 < path.len() {
        let mut j = path.len() - 1;
        while j > i + 1 && !ck.motion_valid(&path[i], &path[j]) {
            j -= 1;
        }
        out.push(path[j]);
        i = j;
    }
    Smoothed {
        path: out,
        checks: ck.counts(),
    }
}

fn point_at(path: &[Point2], cum: &[f64], s: f64) -> (usize, Point2) {
    let i = cum
        .partition_point(|&c| c <= s)
        .saturating_sub(1)
        .min(path.len() - 2);
    let seg = cum[i + 1] - cum[i];
    let t = if seg > 0.0 {
        ((s - cum[i]) / seg).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (i, path[i] + (path[i + 1] - path[i]) * t)
}

/// Random shortcutting: `attempts` times, joins two random points along the path when the
/// straight motion between them is valid and shorter. Seeded; the length never grows.
#[must_use]
pub fn shortcut_random(ws: &Workspace2d, path: &[Point2], seed: u64, attempts: u32) -> Smoothed {
    let ck = Checker::new(ws);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut cur = path.to_vec();
    for _ in 0..attempts {
        if cur.len() < 3 {
            break;
        }
        let mut cum = vec![0.0];
        for w in cur.windows(2) {
            cum.push(cum[cum.len() - 1] + (w[1] - w[0]).norm());
        }
        let total = cum[cum.len() - 1];
        let (mut a, mut b) = (rng.random::<f64>() * total, rng.random::<f64>() * total);
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        let ((i, p), (j, q)) = (point_at(&cur, &cum, a), point_at(&cur, &cum, b));
        if i == j || (q - p).norm() >= b - a - 1e-9 || !ck.motion_valid(&p, &q) {
            continue;
        }
        // Under discrete motion checks a piece of a valid segment is checked at other states
        // than the whole was, so the two cut pieces are checked too.
        if matches!(ws.motion, MotionCheck::Discrete { .. })
            && !(ck.motion_valid(&cur[i], &p) && ck.motion_valid(&q, &cur[j + 1]))
        {
            continue;
        }
        let mut next = cur[..=i].to_vec();
        for x in [p, q] {
            if next.last().is_none_or(|l| (l - x).norm() > 1e-9) {
                next.push(x);
            }
        }
        for x in &cur[j + 1..] {
            if next.last().is_none_or(|l| (l - x).norm() > 1e-9) {
                next.push(*x);
            }
        }
        cur = next;
    }
    Smoothed {
        path: cur,
        checks: ck.counts(),
    }
}

/// Why a spline could not replace a path.
#[derive(Clone, Debug, PartialEq)]
pub enum SplineError {
    /// Every refinement of the spline still collided.
    Collision,
    /// The spline is free but bends more sharply than allowed.
    Curvature {
        /// The largest curvature found (1 / radius).
        found: f64,
    },
}

impl fmt::Display for SplineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SplineError::Collision => f.write_str("the spline through the path collides"),
            SplineError::Curvature { found } => {
                write!(f, "the spline's curvature {found:.3} exceeds the limit")
            }
        }
    }
}

impl std::error::Error for SplineError {}

/// A natural cubic spline through points, parameterised by chord length.
#[derive(Clone, Debug)]
pub struct CubicSpline {
    s: Vec<f64>,
    pts: Vec<Point2>,
    /// Second derivatives at the knots.
    m: Vec<Point2>,
}

impl CubicSpline {
    /// The spline through `pts` (at least two distinct consecutive points), `None` otherwise.
    #[must_use]
    pub fn new(pts: &[Point2]) -> Option<Self> {
        let n = pts.len();
        if n < 2 {
            return None;
        }
        let mut s = vec![0.0];
        for w in pts.windows(2) {
            let d = (w[1] - w[0]).norm();
            if d <= 1e-12 {
                return None;
            }
            s.push(s[s.len() - 1] + d);
        }
        // Tridiagonal system for the second derivatives (natural ends: m0 = m(n-1) = 0).
        let mut m = vec![Point2::origin(); n];
        if n > 2 {
            let h: Vec<f64> = (0..n - 1).map(|i| s[i + 1] - s[i]).collect();
            let k = n - 2;
            let mut diag: Vec<f64> = (0..k).map(|i| 2.0 * (h[i] + h[i + 1])).collect();
            let mut rhs: Vec<Point2> = (0..k)
                .map(|i| {
                    let a = (pts[i + 2] - pts[i + 1]) / h[i + 1] - (pts[i + 1] - pts[i]) / h[i];
                    Point2::from(a * 6.0)
                })
                .collect();
            for i in 1..k {
                let w = h[i] / diag[i - 1];
                diag[i] -= w * h[i];
                let prev = rhs[i - 1].coords;
                rhs[i] -= prev * w;
            }
            for i in (0..k).rev() {
                let next = if i + 1 < k {
                    m[i + 2].coords * h[i + 1]
                } else {
                    Point2::origin().coords
                };
                m[i + 1] = Point2::from((rhs[i].coords - next) / diag[i]);
            }
        }
        Some(CubicSpline {
            s,
            pts: pts.to_vec(),
            m,
        })
    }

    /// The total chord-length parameter.
    #[must_use]
    pub fn span(&self) -> f64 {
        self.s[self.s.len() - 1]
    }

    /// Position, first and second derivative at parameter `u` in `[0, span]`.
    #[must_use]
    pub fn eval(&self, u: f64) -> (Point2, Point2, Point2) {
        let i = self
            .s
            .partition_point(|&c| c <= u)
            .saturating_sub(1)
            .min(self.pts.len() - 2);
        let h = self.s[i + 1] - self.s[i];
        let (a, b) = ((self.s[i + 1] - u) / h, (u - self.s[i]) / h);
        let (p0, p1, m0, m1) = (
            self.pts[i].coords,
            self.pts[i + 1].coords,
            self.m[i].coords,
            self.m[i + 1].coords,
        );
        let pos = p0 * a + p1 * b + (m0 * (a * a * a - a) + m1 * (b * b * b - b)) * (h * h / 6.0);
        let d1 = (p1 - p0) / h + (m1 * (3.0 * b * b - 1.0) - m0 * (3.0 * a * a - 1.0)) * (h / 6.0);
        let d2 = m0 * a + m1 * b;
        (Point2::from(pos), Point2::from(d1), Point2::from(d2))
    }

    /// The curvature at `u`.
    #[must_use]
    pub fn curvature(&self, u: f64) -> f64 {
        let (_, d1, d2) = self.eval(u);
        let speed = d1.coords.norm();
        if speed < 1e-12 {
            f64::INFINITY
        } else {
            (d1.x * d2.y - d1.y * d2.x).abs() / speed.powi(3)
        }
    }
}

/// Replaces a path by a sampled cubic spline through its waypoints, every `step` units of
/// chord length, checking every sampled segment for collision and the curvature at every
/// sample against `max_curvature`. Where a piece collides, the waypoints around it are
/// refined (segment midpoints added) and the spline refitted, up to `refinements` times.
pub fn spline_path(
    ws: &Workspace2d,
    path: &[Point2],
    step: f64,
    max_curvature: f64,
    refinements: u32,
) -> Result<Smoothed, SplineError> {
    let ck = Checker::new(ws);
    let mut knots: Vec<Point2> = Vec::new();
    for p in path {
        if knots.last().is_none_or(|l| (l - p).norm() > 1e-9) {
            knots.push(*p);
        }
    }
    for _ in 0..=refinements {
        let Some(sp) = CubicSpline::new(&knots) else {
            return Ok(Smoothed {
                path: knots,
                checks: ck.counts(),
            });
        };
        let n = (sp.span() / step.max(1e-6)).ceil().max(1.0) as usize;
        let us: Vec<f64> = (0..=n).map(|i| sp.span() * i as f64 / n as f64).collect();
        let samples: Vec<Point2> = us.iter().map(|&u| sp.eval(u).0).collect();
        let bad: Vec<usize> = (0..n)
            .filter(|&i| {
                !(ck.point_valid(&samples[i]) && ck.motion_valid(&samples[i], &samples[i + 1]))
            })
            .collect();
        if bad.is_empty() {
            let found = us.iter().map(|&u| sp.curvature(u)).fold(0.0, f64::max);
            if found > max_curvature {
                return Err(SplineError::Curvature { found });
            }
            return Ok(Smoothed {
                path: samples,
                checks: ck.counts(),
            });
        }
        // Refine the knot intervals the colliding samples fall in, and their neighbours.
        let mut refine = vec![false; knots.len() - 1];
        for &i in &bad {
            let k =
                sp.s.partition_point(|&c| c <= us[i])
                    .saturating_sub(1)
                    .min(knots.len() - 2);
            let hi = (k + 1).min(knots.len() - 2);
            refine[k.saturating_sub(1)..=hi].fill(true);
        }
        let mut next = vec![knots[0]];
        for (j, w) in knots.windows(2).enumerate() {
            if refine[j] {
                next.push(crate::math::nalgebra::center(&w[0], &w[1]));
            }
            next.push(w[1]);
        }
        knots = next;
    }
    Err(SplineError::Collision)
}

/// The shortcut pipeline the command line uses: greedy, then 100 random attempts (seeded).
#[must_use]
pub fn shortcut(ws: &Workspace2d, path: &[Point2], seed: u64) -> Smoothed {
    let g = shortcut_greedy(ws, path);
    let r = shortcut_random(ws, &g.path, seed, 100);
    let checks = CheckCounts {
        points: g.checks.points + r.checks.points,
        motions: g.checks.motions + r.checks.motions,
    };
    Smoothed {
        path: r.path,
        checks,
    }
}
