//! Path tracking by a look-ahead point (pure pursuit, Coulter 1992): the robot steers
//! towards the point a fixed distance further along the path than its own projection,
//! turns on the spot when that point is far off its heading, and slows for the goal.

use crate::math::wrap_angle;

/// Where along a path the robot is.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Tracker {
    /// The path (m).
    pub(crate) path: Vec<[f64; 2]>,
    /// The segment the robot's projection lies on (never decreases).
    pub(crate) seg: usize,
}

fn project(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> (f64, [f64; 2]) {
    let (abx, aby) = (b[0] - a[0], b[1] - a[1]);
    let len2 = abx * abx + aby * aby;
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * abx + (p[1] - a[1]) * aby) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = [a[0] + t * abx, a[1] + t * aby];
    ((p[0] - q[0]).hypot(p[1] - q[1]), q)
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

impl Tracker {
    /// A tracker at the start of `path`.
    #[must_use]
    pub(crate) fn new(path: Vec<[f64; 2]>) -> Self {
        Tracker { path, seg: 0 }
    }

    /// The look-ahead point for a robot at `p` and the path length left from its projection.
    pub(crate) fn carrot(&mut self, p: [f64; 2], lookahead: f64) -> ([f64; 2], f64) {
        let n = self.path.len();
        if n < 2 {
            let g = self.path.first().copied().unwrap_or(p);
            return (g, dist(p, g));
        }
        // The nearest projection on this or the next two segments.
        let mut best = (f64::INFINITY, self.seg, self.path[self.seg]);
        for s in self.seg..(self.seg + 3).min(n - 1) {
            let (d, q) = project(p, self.path[s], self.path[s + 1]);
            if d < best.0 - 1e-9 {
                best = (d, s, q);
            }
        }
        self.seg = best.1;
        let mut at = best.2;
        let mut left = lookahead;
        let mut carrot = None;
        for s in self.seg..n - 1 {
            let b = self.path[s + 1];
            let d = dist(at, b);
            if carrot.is_none() {
                if d >= left {
                    let t = left / d;
                    carrot = Some([at[0] + t * (b[0] - at[0]), at[1] + t * (b[1] - at[1])]);
                } else {
                    left -= d;
                }
            }
            at = b;
        }
        let remaining: f64 = dist(best.2, self.path[self.seg + 1])
            + self.path[self.seg + 1..]
                .windows(2)
                .map(|w| dist(w[0], w[1]))
                .sum::<f64>();
        (carrot.unwrap_or(self.path[n - 1]), remaining)
    }
}

/// The tracker's wish `(v, omega)` towards `carrot` from `pose`, with `remaining` metres
/// to the goal: turn on the spot beyond 0.8 rad off, else steer proportionally and slow
/// with the heading error and for the goal (`decel` m/s^2).
#[must_use]
pub(crate) fn pursue(
    pose: [f64; 3],
    carrot: [f64; 2],
    remaining: f64,
    max: (f64, f64),
    decel: f64,
) -> (f64, f64) {
    let bearing = (carrot[1] - pose[1]).atan2(carrot[0] - pose[0]);
    let alpha = wrap_angle(bearing - pose[2]);
    let om = (2.5 * alpha).clamp(-max.1, max.1);
    if alpha.abs() > 0.8 {
        return (0.0, om);
    }
    let v = max.0 * (1.0 - 0.8 * alpha.abs() / 0.8);
    let v = v.min((2.0 * decel * remaining).sqrt()).max(0.0);
    (v, om)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_carrot_runs_ahead_around_a_corner() {
        let mut t = Tracker::new(vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]);
        let (c, left) = t.carrot([0.8, 0.05], 0.5);
        assert!((c[0] - 1.0).abs() < 1e-9 && (c[1] - 0.3).abs() < 1e-9);
        assert!((left - 1.2).abs() < 1e-9);
        let (c, _) = t.carrot([1.0, 0.9], 0.5);
        assert_eq!(c, [1.0, 1.0]);
        assert_eq!(t.seg, 1);
    }

    #[test]
    fn a_carrot_behind_turns_on_the_spot() {
        let (v, om) = pursue([0.0, 0.0, 0.0], [-1.0, 0.1], 2.0, (0.8, 2.0), 0.5);
        assert_eq!(v, 0.0);
        assert!(om.abs() > 1.0);
    }
}
