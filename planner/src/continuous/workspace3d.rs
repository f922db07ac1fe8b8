//! A 3D workspace of axis-aligned boxes (buildings), spheres and vertical cylinders (poles)
//! for a spherical robot, with point validity by closed-form distances and exact
//! swept-sphere segment validity (parry for boxes and cylinders).

use crate::error::{Endpoint, PlanError};
use crate::math::parry3d::query;
use crate::math::parry3d::shape::{Cuboid, Cylinder, Segment, Shape};
use crate::math::{Isometry3, Point3, Vector3, distance_point_segment3};
use std::cell::Cell;

/// An axis-aligned box.
#[derive(Clone, Debug, PartialEq)]
pub struct Box3 {
    /// The lower corner.
    pub min: Point3,
    /// The upper corner.
    pub max: Point3,
}

/// A sphere.
#[derive(Clone, Debug, PartialEq)]
pub struct Sphere {
    /// The centre.
    pub center: Point3,
    /// The radius.
    pub radius: f64,
}

/// A vertical cylinder standing on `base`.
#[derive(Clone, Debug, PartialEq)]
pub struct VCylinder {
    /// The centre of the bottom disc.
    pub base: Point3,
    /// The radius.
    pub radius: f64,
    /// The height.
    pub height: f64,
}

impl Box3 {
    fn distance(&self, p: &Point3) -> f64 {
        let d = Vector3::new(
            (self.min.x - p.x).max(p.x - self.max.x).max(0.0),
            (self.min.y - p.y).max(p.y - self.max.y).max(0.0),
            (self.min.z - p.z).max(p.z - self.max.z).max(0.0),
        );
        d.norm()
    }
}

impl VCylinder {
    fn distance(&self, p: &Point3) -> f64 {
        let radial = ((p.x - self.base.x).hypot(p.y - self.base.y) - self.radius).max(0.0);
        let axial = (self.base.z - p.z)
            .max(p.z - self.base.z - self.height)
            .max(0.0);
        radial.hypot(axial)
    }
}

/// A box-shaped 3D workspace with obstacles, for a sphere robot.
#[derive(Clone, Debug)]
pub struct Workspace3d {
    /// The lower corner of the bounds.
    pub min: Point3,
    /// The upper corner of the bounds.
    pub max: Point3,
    /// The robot's radius.
    pub robot_radius: f64,
    /// Boxes.
    pub boxes: Vec<Box3>,
    /// Spheres.
    pub spheres: Vec<Sphere>,
    /// Vertical cylinders.
    pub cylinders: Vec<VCylinder>,
    checks: Cell<u64>,
}

impl Workspace3d {
    /// An empty workspace.
    #[must_use]
    pub fn new(min: Point3, max: Point3, robot_radius: f64) -> Self {
        Workspace3d {
            min,
            max,
            robot_radius,
            boxes: Vec::new(),
            spheres: Vec::new(),
            cylinders: Vec::new(),
            checks: Cell::new(0),
        }
    }

    /// Validity checks (points and segments) made so far.
    #[must_use]
    pub fn checks(&self) -> u64 {
        self.checks.get()
    }

    /// True when the robot's sphere at `p` is inside the bounds.
    #[must_use]
    pub fn in_bounds(&self, p: &Point3) -> bool {
        let r = self.robot_radius;
        (0..3).all(|i| p[i] >= self.min[i] + r && p[i] <= self.max[i] - r)
    }

    /// The distance from `p` to the nearest obstacle (infinite without obstacles).
    #[must_use]
    pub fn clearance(&self, p: &Point3) -> f64 {
        let b = self.boxes.iter().map(|b| b.distance(p));
        let s = self
            .spheres
            .iter()
            .map(|s| ((p - s.center).norm() - s.radius).max(0.0));
        let c = self.cylinders.iter().map(|c| c.distance(p));
        b.chain(s).chain(c).fold(f64::INFINITY, f64::min)
    }

    /// True when the robot at `p` is inside the bounds and touches no obstacle.
    #[must_use]
    pub fn point_valid(&self, p: &Point3) -> bool {
        self.checks.set(self.checks.get() + 1);
        self.in_bounds(p) && self.clearance(p) > self.robot_radius
    }

    /// True when the sphere swept from `a` to `b` stays inside the bounds and free (exact).
    #[must_use]
    pub fn segment_valid(&self, a: &Point3, b: &Point3) -> bool {
        self.checks.set(self.checks.get() + 1);
        if !self.in_bounds(a) || !self.in_bounds(b) {
            return false;
        }
        let r = self.robot_radius;
        if self
            .spheres
            .iter()
            .any(|s| distance_point_segment3(&s.center, a, b) <= s.radius + r)
        {
            return false;
        }
        let seg = Segment::new(*a, *b);
        let id = Isometry3::identity();
        let lo = a.inf(b) - Vector3::repeat(r);
        let hi = a.sup(b) + Vector3::repeat(r);
        let apart = |mn: &Point3, mx: &Point3| (0..3).any(|i| mn[i] > hi[i] || mx[i] < lo[i]);
        for bx in &self.boxes {
            if apart(&bx.min, &bx.max) {
                continue;
            }
            let half = (bx.max - bx.min) / 2.0;
            let at =
                Isometry3::translation(bx.min.x + half.x, bx.min.y + half.y, bx.min.z + half.z);
            let cuboid = Cuboid::new(half);
            if query::distance(&id, &seg, &at, &cuboid as &dyn Shape).is_ok_and(|d| d <= r) {
                return false;
            }
        }
        for c in &self.cylinders {
            let (mn, mx) = (
                Point3::new(c.base.x - c.radius, c.base.y - c.radius, c.base.z),
                Point3::new(
                    c.base.x + c.radius,
                    c.base.y + c.radius,
                    c.base.z + c.height,
                ),
            );
            if apart(&mn, &mx) {
                continue;
            }
            // parry's cylinders stand along y; turn y onto z.
            let rot = nalgebra::UnitQuaternion::from_axis_angle(
                &Vector3::x_axis(),
                std::f64::consts::FRAC_PI_2,
            );
            let at = Isometry3::from_parts(
                nalgebra::Translation3::new(c.base.x, c.base.y, c.base.z + c.height / 2.0),
                rot,
            );
            let cyl = Cylinder::new(c.height / 2.0, c.radius);
            if query::distance(&id, &seg, &at, &cyl as &dyn Shape).is_ok_and(|d| d <= r) {
                return false;
            }
        }
        true
    }

    /// Checks the workspace's numbers ([`super::sanity::check_3d`]), then the start and
    /// goal of a query.
    pub fn check_endpoints(&self, start: &Point3, goal: &Point3) -> Result<(), PlanError> {
        super::sanity::check_3d(self)?;
        for (p, e) in [(start, Endpoint::Start), (goal, Endpoint::Goal)] {
            if !(0..3).all(|i| p[i].is_finite()) || !self.in_bounds(p) {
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
}

/// A fixed city block: `[0,100] x [0,100] x [0,40]`, a 4 x 4 grid of buildings 15 m square
/// with streets 10 m wide, heights from 12 to 36 m, a lamp pole (radius 0.4, 8 m) at every
/// street crossing, and six tethered balloons (spheres); robot radius 0.5.
#[must_use]
pub fn city_block() -> Workspace3d {
    let mut ws = Workspace3d::new(
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(100.0, 100.0, 40.0),
        0.5,
    );
    for i in 0..4 {
        for j in 0..4 {
            let (x, y) = (10.0 + 25.0 * f64::from(i), 10.0 + 25.0 * f64::from(j));
            let height = 12.0 + f64::from((i * 7 + j * 5) % 5) * 6.0;
            ws.boxes.push(Box3 {
                min: Point3::new(x, y, 0.0),
                max: Point3::new(x + 15.0, y + 15.0, height),
            });
        }
    }
    for i in 0..5 {
        for j in 0..5 {
            let base = Point3::new(5.0 + 25.0 * f64::from(i), 5.0 + 25.0 * f64::from(j), 0.0);
            ws.cylinders.push(VCylinder {
                base,
                radius: 0.4,
                height: 8.0,
            });
        }
    }
    for (k, (x, y, z)) in [
        (30.0, 55.0, 20.0),
        (55.0, 30.0, 15.0),
        (80.0, 80.0, 38.0),
        (17.0, 42.0, 30.0),
        (68.0, 5.0, 10.0),
        (42.0, 92.0, 25.0),
    ]
    .into_iter()
    .enumerate()
    {
        ws.spheres.push(Sphere {
            center: Point3::new(x, y, z),
            radius: 1.5 + 0.5 * k as f64,
        });
    }
    ws
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_checks_see_boxes_cylinders_and_spheres() {
        let mut ws = Workspace3d::new(
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(10.0, 10.0, 10.0),
            0.5,
        );
        ws.boxes.push(Box3 {
            min: Point3::new(4.0, 4.0, 0.0),
            max: Point3::new(6.0, 6.0, 5.0),
        });
        ws.cylinders.push(VCylinder {
            base: Point3::new(2.0, 8.0, 0.0),
            radius: 0.5,
            height: 4.0,
        });
        ws.spheres.push(Sphere {
            center: Point3::new(8.0, 2.0, 5.0),
            radius: 1.0,
        });
        let p = |x, y, z| Point3::new(x, y, z);
        assert!(
            !ws.segment_valid(&p(1.0, 5.0, 2.0), &p(9.0, 5.0, 2.0)),
            "through the box"
        );
        assert!(
            ws.segment_valid(&p(1.0, 5.0, 5.6), &p(9.0, 5.0, 5.6)),
            "over the box"
        );
        assert!(
            !ws.segment_valid(&p(1.0, 5.0, 5.4), &p(9.0, 5.0, 5.4)),
            "grazing the roof"
        );
        assert!(
            !ws.segment_valid(&p(0.8, 8.0, 2.0), &p(3.5, 8.0, 2.0)),
            "through the pole"
        );
        assert!(
            ws.segment_valid(&p(0.8, 8.0, 4.6), &p(3.5, 8.0, 4.6)),
            "over the pole"
        );
        assert!(
            !ws.segment_valid(&p(6.5, 2.0, 5.0), &p(9.0, 2.0, 5.0)),
            "through the sphere"
        );
        assert!(
            !ws.point_valid(&p(2.0, 8.0, 4.3)),
            "on top of the pole, within the radius"
        );
    }
}
