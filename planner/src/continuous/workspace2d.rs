//! A 2D workspace of convex polygons and circles for a disc robot, with point, segment and
//! swept-disc validity (parry for polygons, closed-form distances for circles).

use super::broadphase::CircleGrid;
use crate::error::{Endpoint, PlanError};
use crate::math::parry2d::query::{self, PointQuery};
use crate::math::parry2d::shape::{ConvexPolygon, Segment, Shape};
use crate::math::{Isometry2, Point2, distance_point_segment2};
use std::cell::Cell;

/// A circular obstacle.
#[derive(Clone, Debug, PartialEq)]
pub struct Circle {
    /// The centre.
    pub center: Point2,
    /// The radius (positive).
    pub radius: f64,
}

/// A convex polygonal obstacle, its vertices in counter-clockwise order.
#[derive(Clone, Debug)]
pub struct Polygon {
    shape: ConvexPolygon,
    min: Point2,
    max: Point2,
}

impl Polygon {
    /// Builds a convex polygon from its vertices in either orientation; `None` when the
    /// vertices are fewer than three, not convex or degenerate (collinear, repeated).
    #[must_use]
    pub fn new(vertices: &[Point2]) -> Option<Self> {
        if vertices.len() < 3 || !vertices.iter().all(|p| p.x.is_finite() && p.y.is_finite()) {
            return None;
        }
        let n = vertices.len();
        let turn = |i: usize| {
            let (a, b, c) = (vertices[i], vertices[(i + 1) % n], vertices[(i + 2) % n]);
            (b - a).perp(&(c - b))
        };
        let signs: Vec<f64> = (0..n).map(turn).collect();
        let ccw = signs.iter().all(|&s| s > 0.0);
        let cw = signs.iter().all(|&s| s < 0.0);
        if !ccw && !cw {
            return None;
        }
        // A star polygon turns the same way at every vertex but winds more than once.
        let winding: f64 = (0..n)
            .map(|i| {
                let (a, b, c) = (vertices[i], vertices[(i + 1) % n], vertices[(i + 2) % n]);
                let (u, v) = (b - a, c - b);
                u.perp(&v).atan2(u.dot(&v))
            })
            .sum();
        if (winding.abs() - std::f64::consts::TAU).abs() > 1e-6 {
            return None;
        }
        let mut pts = vertices.to_vec();
        if cw {
            pts.reverse();
        }
        let shape = ConvexPolygon::from_convex_polyline_unmodified(pts)?;
        let min = Point2::new(
            shape
                .points()
                .iter()
                .map(|p| p.x)
                .fold(f64::INFINITY, f64::min),
            shape
                .points()
                .iter()
                .map(|p| p.y)
                .fold(f64::INFINITY, f64::min),
        );
        let max = Point2::new(
            shape
                .points()
                .iter()
                .map(|p| p.x)
                .fold(f64::NEG_INFINITY, f64::max),
            shape
                .points()
                .iter()
                .map(|p| p.y)
                .fold(f64::NEG_INFINITY, f64::max),
        );
        Some(Polygon { shape, min, max })
    }

    /// The vertices, counter-clockwise.
    #[must_use]
    pub fn vertices(&self) -> &[Point2] {
        self.shape.points()
    }

    /// The parry shape.
    #[must_use]
    pub fn shape(&self) -> &ConvexPolygon {
        &self.shape
    }

    /// The distance from `p` to the polygon (0 inside).
    #[must_use]
    pub fn distance_to_point(&self, p: &Point2) -> f64 {
        self.shape
            .distance_to_point(&Isometry2::identity(), p, true)
    }

    fn aabb_distance(&self, p: &Point2) -> f64 {
        let dx = (self.min.x - p.x).max(p.x - self.max.x).max(0.0);
        let dy = (self.min.y - p.y).max(p.y - self.max.y).max(0.0);
        dx.hypot(dy)
    }
}

/// How a straight motion between two valid configurations is checked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MotionCheck {
    /// The swept disc is tested exactly (segment-to-obstacle distance); one check per motion.
    Exact,
    /// States are tested every `resolution` units along the motion, as OMPL's discrete motion
    /// validator does; a thin corner between two states can be missed.
    Discrete {
        /// The largest distance between two tested states (positive).
        resolution: f64,
    },
}

/// A rectangular 2D workspace with obstacles, for a disc robot of a given radius.
#[derive(Clone, Debug)]
pub struct Workspace2d {
    /// The lower-left corner of the bounds.
    pub min: Point2,
    /// The upper-right corner of the bounds.
    pub max: Point2,
    /// The robot's radius (0 for a point robot).
    pub robot_radius: f64,
    /// The circular obstacles.
    pub circles: Vec<Circle>,
    /// The convex polygonal obstacles.
    pub polygons: Vec<Polygon>,
    /// How motions are checked; the default is [`MotionCheck::Exact`].
    pub motion: MotionCheck,
}

impl Workspace2d {
    /// An empty workspace with the given bounds for a robot of radius `robot_radius`.
    #[must_use]
    pub fn new(min: Point2, max: Point2, robot_radius: f64) -> Self {
        Workspace2d {
            min,
            max,
            robot_radius,
            circles: Vec::new(),
            polygons: Vec::new(),
            motion: MotionCheck::Exact,
        }
    }

    /// Adds a circular obstacle.
    #[must_use]
    pub fn with_circle(mut self, center: Point2, radius: f64) -> Self {
        self.circles.push(Circle { center, radius });
        self
    }

    /// Adds a convex polygonal obstacle.
    #[must_use]
    pub fn with_polygon(mut self, polygon: Polygon) -> Self {
        self.polygons.push(polygon);
        self
    }

    /// True when the robot centred at `p` lies inside the bounds (all of its disc).
    #[must_use]
    pub fn in_bounds(&self, p: &Point2) -> bool {
        let r = self.robot_radius;
        p.x >= self.min.x + r
            && p.x <= self.max.x - r
            && p.y >= self.min.y + r
            && p.y <= self.max.y - r
    }

    /// The distance from `p` to the nearest obstacle (infinite without obstacles).
    #[must_use]
    pub fn clearance(&self, p: &Point2) -> f64 {
        let mut best = f64::INFINITY;
        for c in &self.circles {
            best = best.min((p - c.center).norm() - c.radius);
        }
        for poly in &self.polygons {
            if poly.aabb_distance(p) < best {
                best = best.min(poly.distance_to_point(p));
            }
        }
        best.max(0.0)
    }

    /// True when the robot centred at `p` is inside the bounds and touches no obstacle.
    #[must_use]
    pub fn point_valid(&self, p: &Point2) -> bool {
        if !self.in_bounds(p) {
            return false;
        }
        let r = self.robot_radius;
        for c in &self.circles {
            let reach = c.radius + r;
            if (p - c.center).norm_squared() <= reach * reach {
                return false;
            }
        }
        self.polygons
            .iter()
            .all(|poly| poly.aabb_distance(p) > r || poly.distance_to_point(p) > r)
    }

    /// True when the disc swept along the segment from `a` to `b` stays in the bounds and
    /// touches no obstacle (an exact test, independent of any resolution).
    #[must_use]
    pub fn segment_valid_exact(&self, a: &Point2, b: &Point2) -> bool {
        if !self.in_bounds(a) || !self.in_bounds(b) {
            return false;
        }
        let r = self.robot_radius;
        for c in &self.circles {
            if distance_point_segment2(&c.center, a, b) <= c.radius + r {
                return false;
            }
        }
        if self.polygons.is_empty() {
            return true;
        }
        let seg = Segment::new(*a, *b);
        let id = Isometry2::identity();
        let lo = Point2::new(a.x.min(b.x) - r, a.y.min(b.y) - r);
        let hi = Point2::new(a.x.max(b.x) + r, a.y.max(b.y) + r);
        self.polygons.iter().all(|poly| {
            let apart =
                poly.min.x > hi.x || poly.max.x < lo.x || poly.min.y > hi.y || poly.max.y < lo.y;
            apart
                || query::distance(&id, &seg, &id, poly.shape() as &dyn Shape).is_ok_and(|d| d > r)
        })
    }

    /// Checks the workspace's numbers ([`super::sanity::check_2d`]), then the start and
    /// goal of a query: inside the bounds, then free of obstacles.
    pub fn check_endpoints(&self, start: &Point2, goal: &Point2) -> Result<(), PlanError> {
        super::sanity::check_2d(self)?;
        for (p, e) in [(start, Endpoint::Start), (goal, Endpoint::Goal)] {
            if !p.x.is_finite() || !p.y.is_finite() || !self.in_bounds(p) {
                return Err(PlanError::OutsideBounds(e));
            }
        }
        for (p, e) in [(start, Endpoint::Start), (goal, Endpoint::Goal)] {
            if !self.point_valid(p) {
                return Err(PlanError::InCollision(e));
            }
        }
        Ok(())
    }

    /// The fraction of the bounds' area covered by obstacles, estimated on a `n` by `n` grid
    /// of cell centres (a point robot's view).
    #[must_use]
    pub fn blocked_fraction(&self, n: usize) -> f64 {
        let mut blocked = 0usize;
        let (w, h) = (self.max.x - self.min.x, self.max.y - self.min.y);
        for i in 0..n {
            for j in 0..n {
                let p = Point2::new(
                    self.min.x + (i as f64 + 0.5) * w / n as f64,
                    self.min.y + (j as f64 + 0.5) * h / n as f64,
                );
                if self.clearance(&p) <= 0.0 {
                    blocked += 1;
                }
            }
        }
        blocked as f64 / (n * n) as f64
    }
}

/// Counts of the validity checks a planner made.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CheckCounts {
    /// Single-state validity checks (including those inside discrete motion checks).
    pub points: u64,
    /// Motion (segment) validity checks.
    pub motions: u64,
}

/// A workspace together with counters of the checks made through it.
#[derive(Debug)]
pub struct Checker<'a> {
    /// The workspace checked against.
    pub ws: &'a Workspace2d,
    grid: CircleGrid,
    points: Cell<u64>,
    motions: Cell<u64>,
}

impl<'a> Checker<'a> {
    /// A checker with zeroed counters.
    #[must_use]
    pub fn new(ws: &'a Workspace2d) -> Self {
        Checker {
            ws,
            grid: CircleGrid::new(ws, 32),
            points: Cell::new(0),
            motions: Cell::new(0),
        }
    }

    /// Checks one state, counting it.
    #[must_use]
    pub fn point_valid(&self, p: &Point2) -> bool {
        self.points.set(self.points.get() + 1);
        let ws = self.ws;
        if !ws.in_bounds(p) {
            return false;
        }
        let r = ws.robot_radius;
        for &i in self.grid.candidates(p) {
            let c = &ws.circles[i as usize];
            let reach = c.radius + r;
            if (p - c.center).norm_squared() <= reach * reach {
                return false;
            }
        }
        ws.polygons
            .iter()
            .all(|poly| poly.aabb_distance(p) > r || poly.distance_to_point(p) > r)
    }

    /// Checks the motion from `a` (assumed valid) to `b` by the workspace's [`MotionCheck`].
    #[must_use]
    pub fn motion_valid(&self, a: &Point2, b: &Point2) -> bool {
        self.motions.set(self.motions.get() + 1);
        match self.ws.motion {
            MotionCheck::Exact => self.ws.segment_valid_exact(a, b),
            MotionCheck::Discrete { resolution } => {
                if !self.point_valid(b) {
                    return false;
                }
                // The interior states coarse to fine (odd multiples of halving strides), as
                // OMPL's discrete validator bisects: the same states as a sweep, but a
                // collision midway is found sooner.
                let steps = ((b - a).norm() / resolution).ceil() as u64;
                let mut stride = steps.next_power_of_two() / 2;
                while stride >= 1 {
                    let mut i = stride;
                    while i < steps {
                        if !self.point_valid(&(a + (b - a) * (i as f64 / steps as f64))) {
                            return false;
                        }
                        i += 2 * stride;
                    }
                    stride /= 2;
                }
                true
            }
        }
    }

    /// True when every segment of `path` is a valid motion.
    #[must_use]
    pub fn path_valid(&self, path: &[Point2]) -> bool {
        path.windows(2).all(|w| self.motion_valid(&w[0], &w[1]))
    }

    /// The checks counted so far.
    #[must_use]
    pub fn counts(&self) -> CheckCounts {
        CheckCounts {
            points: self.points.get(),
            motions: self.motions.get(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, y0: f64, x1: f64, y1: f64) -> Polygon {
        let v = [
            Point2::new(x0, y0),
            Point2::new(x1, y0),
            Point2::new(x1, y1),
            Point2::new(x0, y1),
        ];
        Polygon::new(&v).unwrap()
    }

    #[test]
    fn polygon_new_rejects_non_convex_and_accepts_clockwise() {
        let dart = [
            Point2::new(0.0, 0.0),
            Point2::new(4.0, 0.0),
            Point2::new(1.0, 1.0),
            Point2::new(0.0, 4.0),
        ];
        assert!(Polygon::new(&dart).is_none());
        let cw = [
            Point2::new(0.0, 0.0),
            Point2::new(0.0, 1.0),
            Point2::new(1.0, 0.0),
        ];
        let p = Polygon::new(&cw).unwrap();
        assert_eq!(p.vertices()[0], Point2::new(1.0, 0.0));
        let line = [
            Point2::new(0.0, 0.0),
            Point2::new(1.0, 1.0),
            Point2::new(2.0, 2.0),
        ];
        assert!(Polygon::new(&line).is_none());
    }

    #[test]
    fn swept_disc_hits_a_corner_that_the_endpoints_miss() {
        let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(10.0, 10.0), 0.5)
            .with_polygon(square(4.0, 4.0, 6.0, 6.0));
        let (a, b) = (Point2::new(2.0, 7.3), Point2::new(7.3, 2.0));
        assert!(ws.point_valid(&a) && ws.point_valid(&b));
        assert!(!ws.segment_valid_exact(&a, &b));
        let (c, d) = (Point2::new(1.0, 6.6), Point2::new(9.0, 6.6));
        assert!(ws.segment_valid_exact(&c, &d));
        let (e, f) = (Point2::new(1.0, 6.4), Point2::new(9.0, 6.4));
        assert!(!ws.segment_valid_exact(&e, &f));
    }

    #[test]
    fn circle_segment_check_uses_robot_radius() {
        let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(10.0, 10.0), 1.0)
            .with_circle(Point2::new(5.0, 5.0), 1.0);
        assert!(ws.segment_valid_exact(&Point2::new(1.0, 7.01), &Point2::new(9.0, 7.01)));
        assert!(!ws.segment_valid_exact(&Point2::new(1.0, 6.99), &Point2::new(9.0, 6.99)));
        assert!(
            !ws.point_valid(&Point2::new(0.5, 5.0)),
            "disc leaves the bounds"
        );
    }

    #[test]
    fn discrete_motion_check_counts_states() {
        let mut ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(10.0, 10.0), 0.0);
        ws.motion = MotionCheck::Discrete { resolution: 1.0 };
        let ck = Checker::new(&ws);
        assert!(ck.motion_valid(&Point2::new(0.0, 0.0), &Point2::new(9.5, 0.0)));
        assert_eq!(
            ck.counts(),
            CheckCounts {
                points: 10,
                motions: 1
            }
        );
    }

    #[test]
    fn checker_with_broad_phase_agrees_with_the_workspace() {
        let w = crate::continuous::world::random_circles_world(5, 60);
        let mut ws = w.workspace.with_polygon(square(40.0, 40.0, 55.0, 48.0));
        ws.robot_radius = 0.8;
        let ck = Checker::new(&ws);
        for i in 0..20_000 {
            let p = Point2::new(
                f64::from(i % 200) * 0.51 - 1.0,
                f64::from(i / 200) * 1.03 - 1.0,
            );
            assert_eq!(ck.point_valid(&p), ws.point_valid(&p), "{p:?}");
        }
    }

    #[test]
    fn discrete_check_finds_a_midway_collision_first_and_agrees_with_a_sweep() {
        let mut ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(100.0, 10.0), 0.0)
            .with_circle(Point2::new(50.0, 5.0), 1.0);
        ws.motion = MotionCheck::Discrete { resolution: 0.5 };
        let ck = Checker::new(&ws);
        assert!(!ck.motion_valid(&Point2::new(1.0, 5.0), &Point2::new(99.0, 5.0)));
        // A sweep from the start would test 96 states before reaching the circle.
        assert!(
            ck.counts().points <= 10,
            "coarse to fine finds it early: {:?}",
            ck.counts()
        );
        let sweep = |a: Point2, b: Point2| {
            let steps = ((b - a).norm() / 0.5).ceil() as u64;
            (1..=steps).all(|i| ws.point_valid(&(a + (b - a) * (i as f64 / steps as f64))))
        };
        for i in 0..400 {
            let a = Point2::new(f64::from(i % 20) * 5.0 + 0.3, f64::from(i % 7) * 1.4 + 0.2);
            let b = Point2::new(
                99.0 - f64::from(i % 13) * 7.0,
                f64::from(i % 11) * 0.9 + 0.1,
            );
            assert_eq!(ck.motion_valid(&a, &b), sweep(a, b), "{a:?} {b:?}");
        }
    }

    #[test]
    fn check_endpoints_reports_bounds_before_collision() {
        let ws = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(10.0, 10.0), 0.0)
            .with_circle(Point2::new(5.0, 5.0), 1.0);
        let inside = Point2::new(5.0, 5.0);
        let free = Point2::new(1.0, 1.0);
        let out = Point2::new(11.0, 1.0);
        assert_eq!(
            ws.check_endpoints(&out, &inside),
            Err(PlanError::OutsideBounds(Endpoint::Start))
        );
        assert_eq!(
            ws.check_endpoints(&free, &inside),
            Err(PlanError::InCollision(Endpoint::Goal))
        );
        assert_eq!(ws.check_endpoints(&free, &free), Ok(()));
    }
}
