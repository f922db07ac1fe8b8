//! Local avoidance by a dynamic window (Fox, Burgard and Thrun, "The Dynamic Window
//! Approach to Collision Avoidance", IEEE RAM 1997): among the speeds reachable within one
//! control period, the one nearest the tracker's wish whose arc keeps off walls and closed
//! doors, with penalties for coming within the safety margin of people and robots.

use super::floor::{FloorMap, Rect};

/// A moving disc the robot must keep clear of (a person, another robot).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Mover {
    /// Centre (m).
    pub(crate) p: [f64; 2],
    /// Velocity (m/s).
    pub(crate) v: [f64; 2],
    /// Radius (m).
    pub(crate) r: f64,
}

/// What the window needs to know.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Window<'a> {
    /// The floor.
    pub(crate) map: &'a FloorMap,
    /// Closed doors near the robot.
    pub(crate) blockers: &'a [Rect],
    /// People and other robots near the robot.
    pub(crate) movers: &'a [Mover],
    /// The robot's pose.
    pub(crate) pose: [f64; 3],
    /// Its current speed and turning rate.
    pub(crate) vel: (f64, f64),
    /// Its radius (m).
    pub(crate) radius: f64,
    /// Top speed and turning rate.
    pub(crate) max: (f64, f64),
    /// Top linear and angular acceleration.
    pub(crate) accel: (f64, f64),
    /// The control period (s).
    pub(crate) period: f64,
    /// The gap to keep from walls beyond the radius, as a soft preference (m).
    pub(crate) wall_margin: f64,
    /// The gap to keep from movers (m).
    pub(crate) margin: f64,
}

/// How far ahead each candidate arc is simulated (s), and in how many steps.
const HORIZON: f64 = 1.2;
const STEPS: usize = 12;
/// The least clearance (m, a lower bound) an arc may keep from walls and closed doors,
/// unless the robot is already nearer and the arc brings it no nearer.
const WALL_GAP: f64 = 0.05;
/// Nearer than this to a wall (m, by the pose estimate, whose error is a few millimetres),
/// an arc must take the robot away from it: one that only keeps the clearance may be one
/// that closes it in truth.
const WALL_FLOOR: f64 = 0.02;
/// Nearer than this to a mover (m, as tracked, within a few centimetres), an arc must take
/// the robot away from it.
const MOVER_FLOOR: f64 = 0.05;
/// Samples of the speed and turning-rate windows.
const NV: usize = 6;
const NW: usize = 11;

fn samples(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..n).map(move |i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
}

/// How far ahead (s) coming within the margin of a mover rules an arc out (beyond, it is
/// only penalised: the prediction of a person's walk is poor).
const FIRM: f64 = 0.6;

/// The score of one arc (lower is better), `None` when it runs into a wall, or within the
/// margin of a mover in the next [`FIRM`] seconds (unless it was already that near and the
/// arc brings it no nearer).
fn score(w: &Window<'_>, v: f64, om: f64, want: (f64, f64), now: &Now<'_>) -> Option<f64> {
    let dt = HORIZON / STEPS as f64;
    // One step of the arc in the body frame, and the heading's turn per step: the arc is
    // followed by rotating the heading vector, with no trigonometry in the loop.
    let (sn, cs) = (om * dt).sin_cos();
    let chord = if (om * dt).abs() < 1e-9 {
        [v * dt, 0.0]
    } else {
        let r = v / om;
        [r * sn, r * (1.0 - cs)]
    };
    let (mut min_wall, mut min_gap) = (f64::INFINITY, f64::INFINITY);
    let [mut x, mut y, _] = w.pose;
    let [mut hx, mut hy] = now.heading;
    for k in 1..=STEPS {
        x += hx * chord[0] - hy * chord[1];
        y += hy * chord[0] + hx * chord[1];
        (hx, hy) = (hx * cs - hy * sn, hx * sn + hy * cs);
        let c = w.map.clearance(x, y, w.blockers) - w.radius;
        if (c < WALL_GAP && c < now.wall - 1e-9) || (c < WALL_FLOOR && c <= now.wall + 1e-3) {
            return None;
        }
        min_wall = min_wall.min(c);
        let t = k as f64 * dt;
        for &(m, gap_now) in &now.near {
            let (dx, dy) = (m.p[0] + m.v[0] * t - x, m.p[1] + m.v[1] * t - y);
            let gap = (dx * dx + dy * dy).sqrt() - w.radius - m.r;
            let closing = (gap < w.margin && gap < gap_now - 1e-9)
                || (gap < MOVER_FLOOR && gap <= gap_now + 1e-3);
            if t <= FIRM && closing {
                return None;
            }
            min_gap = min_gap.min(gap / (1.0 + 0.5 * t));
        }
    }
    let mut cost = ((v - want.0) / w.max.0).powi(2) + 0.5 * ((om - want.1) / w.max.1).powi(2);
    if min_wall < w.wall_margin {
        cost += 0.5 * (w.wall_margin - min_wall) / w.wall_margin;
    }
    if min_gap < w.margin {
        cost += 4.0 * (w.margin - min_gap) / w.margin;
    }
    Some(cost)
}

/// The robot's clearances now: from the walls and from each mover.
struct Now<'a> {
    wall: f64,
    /// The movers that could come within the margin during the horizon, with their gaps.
    near: Vec<(&'a Mover, f64)>,
    heading: [f64; 2],
}

/// The command `(v, omega)` the window chooses given the tracker's wish; braking when every
/// arc is inadmissible.
#[must_use]
pub(crate) fn choose(w: &Window<'_>, want: (f64, f64)) -> (f64, f64) {
    let (v0, om0) = w.vel;
    let (dv, dw) = (w.accel.0 * w.period, w.accel.1 * w.period);
    let (vlo, vhi) = ((v0 - dv).max(0.0), (v0 + dv).min(w.max.0));
    let (wlo, whi) = ((om0 - dw).max(-w.max.1), (om0 + dw).min(w.max.1));
    let now = Now {
        wall: w.map.clearance(w.pose[0], w.pose[1], w.blockers) - w.radius,
        near: w
            .movers
            .iter()
            .map(|m| {
                let gap = (m.p[0] - w.pose[0]).hypot(m.p[1] - w.pose[1]) - w.radius - m.r;
                (m, gap)
            })
            .filter(|(m, gap)| {
                let closing = HORIZON * (w.max.0 + m.v[0].hypot(m.v[1]));
                *gap < w.margin + closing + 0.1
            })
            .collect(),
        heading: [w.pose[2].cos(), w.pose[2].sin()],
    };
    let wish = (
        want.0.clamp(vlo, vhi.max(vlo)),
        want.1.clamp(wlo, whi.max(wlo)),
    );
    let mut best: Option<(f64, (f64, f64))> = None;
    let candidates = samples(vlo, vhi.max(vlo), NV)
        .flat_map(|v| samples(wlo, whi.max(wlo), NW).map(move |om| (v, om)))
        .chain(std::iter::once(wish));
    for (v, om) in candidates {
        if let Some(c) = score(w, v, om, want, &now)
            && best.is_none_or(|(b, _)| c < b)
        {
            best = Some((c, (v, om)));
        }
    }
    best.map_or((vlo, 0.0), |(_, cmd)| cmd)
}

#[cfg(test)]
mod tests {
    use super::*;
    use readylog_planner::grid::Grid;

    fn open_floor() -> FloorMap {
        FloorMap::new(Grid::from_fn(50, 50, |_, _| true), 0.2)
    }

    fn window<'a>(map: &'a FloorMap, movers: &'a [Mover]) -> Window<'a> {
        Window {
            map,
            blockers: &[],
            movers,
            pose: [5.0, 5.0, 0.0],
            vel: (0.5, 0.0),
            radius: 0.25,
            max: (0.8, 2.0),
            accel: (2.0, 10.0),
            period: 0.05,
            wall_margin: 0.1,
            margin: 0.3,
        }
    }

    #[test]
    fn free_space_gives_the_wish() {
        let map = open_floor();
        let (v, om) = choose(&window(&map, &[]), (0.6, 0.0));
        assert!((v - 0.6).abs() < 1e-9 && om.abs() < 1e-9);
    }

    #[test]
    fn a_person_ahead_slows_or_turns_the_robot() {
        let map = open_floor();
        let person = [Mover {
            p: [6.0, 5.0],
            v: [-0.5, 0.0],
            r: 0.25,
        }];
        let (v, om) = choose(&window(&map, &person), (0.6, 0.0));
        assert!(v < 0.6 || om.abs() > 0.1, "{v} {om}");
    }
}
