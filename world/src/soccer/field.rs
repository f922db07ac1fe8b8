//! The field: 18 x 12 m inside the lines with a 1 m run-off all round (so the scene is
//! 20 x 14 m and the lines run from (1, 1) to (19, 13)), goals 2 m wide, penalty and goal
//! areas, a centre circle. Our goal is on the left (x = 1), theirs on the right (x = 19).

use crate::math::Vector2;
use crate::model::Scene;

/// The run-off outside the lines (m).
pub(crate) const MARGIN: f64 = 1.0;
/// The field's length inside the lines (m).
pub(crate) const LENGTH: f64 = 18.0;
/// The field's width inside the lines (m).
pub(crate) const WIDTH: f64 = 12.0;
/// The goal mouth's width (m).
pub(crate) const GOAL_WIDTH: f64 = 2.0;
/// The goal's depth behind the line (m).
pub(crate) const GOAL_DEPTH: f64 = 0.5;
/// The penalty area's depth (m) and width (m).
pub(crate) const PENALTY: (f64, f64) = (2.0, 5.0);
/// The goal area's depth (m) and width (m).
pub(crate) const GOAL_AREA: (f64, f64) = (0.75, 3.0);
/// The centre circle's radius (m).
pub(crate) const CIRCLE: f64 = 1.5;

/// The lowest x inside the lines.
pub(crate) const X0: f64 = MARGIN;
/// The highest x inside the lines.
pub(crate) const X1: f64 = MARGIN + LENGTH;
/// The lowest y inside the lines.
pub(crate) const Y0: f64 = MARGIN;
/// The highest y inside the lines.
pub(crate) const Y1: f64 = MARGIN + WIDTH;

/// The centre spot.
#[must_use]
pub(crate) fn centre() -> Vector2 {
    Vector2::new(MARGIN + LENGTH / 2.0, MARGIN + WIDTH / 2.0)
}

/// The centre of a goal line: ours (`ours`) on the left, theirs on the right.
#[must_use]
pub(crate) fn goal(ours: bool) -> Vector2 {
    Vector2::new(if ours { X0 } else { X1 }, MARGIN + WIDTH / 2.0)
}

/// Whether `p` is inside the scene (lines plus run-off), shrunk by `r`.
#[must_use]
pub(crate) fn in_scene(p: Vector2, r: f64) -> bool {
    p.x >= r && p.y >= r && p.x <= X1 + MARGIN - r && p.y <= Y1 + MARGIN - r
}

/// `p` clamped into the scene, shrunk by `r`.
#[must_use]
pub(crate) fn clamp_to_scene(p: Vector2, r: f64) -> Vector2 {
    Vector2::new(p.x.clamp(r, X1 + MARGIN - r), p.y.clamp(r, Y1 + MARGIN - r))
}

/// `p` clamped inside the lines, shrunk by `r`.
#[must_use]
pub(crate) fn clamp_to_field(p: Vector2, r: f64) -> Vector2 {
    Vector2::new(p.x.clamp(X0 + r, X1 - r), p.y.clamp(Y0 + r, Y1 - r))
}

/// The scene for replays: field lines, areas, goals, the centre circle.
#[must_use]
pub(crate) fn scene() -> Scene {
    let mut lines = Vec::new();
    let mut rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
        lines.push([[x0, y0], [x1, y0]]);
        lines.push([[x1, y0], [x1, y1]]);
        lines.push([[x1, y1], [x0, y1]]);
        lines.push([[x0, y1], [x0, y0]]);
    };
    rect(X0, Y0, X1, Y1);
    let cy = MARGIN + WIDTH / 2.0;
    for (x, dir) in [(X0, 1.0), (X1, -1.0)] {
        let (pd, pw) = PENALTY;
        rect(
            x.min(x + dir * pd),
            cy - pw / 2.0,
            x.max(x + dir * pd),
            cy + pw / 2.0,
        );
        let (gd, gw) = GOAL_AREA;
        rect(
            x.min(x + dir * gd),
            cy - gw / 2.0,
            x.max(x + dir * gd),
            cy + gw / 2.0,
        );
        let back = x - dir * GOAL_DEPTH;
        rect(
            x.min(back),
            cy - GOAL_WIDTH / 2.0,
            x.max(back),
            cy + GOAL_WIDTH / 2.0,
        );
    }
    let c = centre();
    lines.push([[c.x, Y0], [c.x, Y1]]);
    let n = 32;
    for i in 0..n {
        let a0 = std::f64::consts::TAU * f64::from(i) / f64::from(n);
        let a1 = std::f64::consts::TAU * f64::from(i + 1) / f64::from(n);
        lines.push([
            [c.x + CIRCLE * a0.cos(), c.y + CIRCLE * a0.sin()],
            [c.x + CIRCLE * a1.cos(), c.y + CIRCLE * a1.sin()],
        ]);
    }
    Scene {
        kind: "soccer".into(),
        width: LENGTH + 2.0 * MARGIN,
        height: WIDTH + 2.0 * MARGIN,
        walls: Vec::new(),
        lines,
        labels: Vec::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_field_is_eighteen_by_twelve_inside_a_run_off() {
        let s = scene();
        assert_eq!((s.width, s.height), (20.0, 14.0));
        assert_eq!(X1 - X0, 18.0);
        assert_eq!(Y1 - Y0, 12.0);
        assert_eq!(goal(true), Vector2::new(1.0, 7.0));
        assert!(
            s.lines
                .iter()
                .all(|l| l.iter().all(|p| p[0] >= 0.0 && p[0] <= 20.0))
        );
    }
}
