//! The numbers a planner can compute with. Every coordinate, radius and size must be finite
//! and at most [`COORD_LIMIT`] in magnitude, so that no squared distance overflows (beyond
//! about 1.3e154 a squared extent is infinite, nearest-neighbour pruning and steering stop
//! working and the planners ran forever); the bounds must have a positive extent; a discrete
//! motion check may test at most [`MAX_STATES_ACROSS`] states across the diagonal. Every
//! planner checks this first (through `check_endpoints`); a workspace that fails is
//! [`PlanError::BadWorkspace`].

use super::workspace2d::{MotionCheck, Workspace2d};
use super::workspace3d::Workspace3d;
use crate::error::PlanError;

/// The largest magnitude of a coordinate, radius or size: three squared differences of
/// two such numbers stay below `f64::MAX`.
pub const COORD_LIMIT: f64 = 1e150;

/// The most states a discrete motion check may test across the bounds' diagonal.
pub const MAX_STATES_ACROSS: f64 = 1e6;

fn bad(reason: String) -> PlanError {
    PlanError::BadWorkspace(reason)
}

/// Checks that every number of `what` is finite and within [`COORD_LIMIT`].
fn numbers(what: &str, xs: &[f64]) -> Result<(), PlanError> {
    match xs
        .iter()
        .find(|x| !(x.is_finite() && x.abs() <= COORD_LIMIT))
    {
        Some(x) => Err(bad(format!(
            "{what} has the number {x:e}; numbers must be finite and at most 1e150 in magnitude"
        ))),
        None => Ok(()),
    }
}

fn extent(min: &[f64], max: &[f64]) -> Result<(), PlanError> {
    if min.iter().zip(max).all(|(a, b)| b > a) {
        Ok(())
    } else {
        Err(bad(
            "the bounds' max must be above their min in every coordinate".into(),
        ))
    }
}

fn radius(what: &str, r: f64) -> Result<(), PlanError> {
    numbers(what, &[r])?;
    if r < 0.0 {
        return Err(bad(format!("{what} is negative ({r})")));
    }
    Ok(())
}

/// Checks a 2D workspace; see the module's documentation.
///
/// # Errors
/// [`PlanError::BadWorkspace`] saying what is wrong.
pub fn check_2d(ws: &Workspace2d) -> Result<(), PlanError> {
    let (min, max) = ([ws.min.x, ws.min.y], [ws.max.x, ws.max.y]);
    numbers("the bounds", &[min, max].concat())?;
    extent(&min, &max)?;
    radius("the robot's radius", ws.robot_radius)?;
    for c in &ws.circles {
        numbers("a circle", &[c.center.x, c.center.y])?;
        radius("a circle's radius", c.radius)?;
    }
    for p in &ws.polygons {
        let xs: Vec<f64> = p.vertices().iter().flat_map(|v| [v.x, v.y]).collect();
        numbers("a polygon", &xs)?;
    }
    if let MotionCheck::Discrete { resolution } = ws.motion {
        let diagonal = (ws.max - ws.min).norm();
        let fine = diagonal / MAX_STATES_ACROSS;
        if !(resolution.is_finite() && resolution >= fine) {
            return Err(bad(format!(
                "the motion-check resolution {resolution} is finer than the diagonal ({diagonal}) / 10^6"
            )));
        }
    }
    Ok(())
}

/// Checks a 3D workspace; see the module's documentation.
///
/// # Errors
/// [`PlanError::BadWorkspace`] saying what is wrong.
pub fn check_3d(ws: &Workspace3d) -> Result<(), PlanError> {
    let (min, max) = (
        [ws.min.x, ws.min.y, ws.min.z],
        [ws.max.x, ws.max.y, ws.max.z],
    );
    numbers("the bounds", &[min, max].concat())?;
    extent(&min, &max)?;
    radius("the robot's radius", ws.robot_radius)?;
    for b in &ws.boxes {
        numbers(
            "a box",
            &[b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z],
        )?;
    }
    for s in &ws.spheres {
        numbers("a sphere", &[s.center.x, s.center.y, s.center.z])?;
        radius("a sphere's radius", s.radius)?;
    }
    for c in &ws.cylinders {
        numbers("a cylinder", &[c.base.x, c.base.y, c.base.z, c.height])?;
        radius("a cylinder's radius", c.radius)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Point2, Point3};

    #[test]
    fn huge_or_non_finite_numbers_and_empty_bounds_are_refused() {
        let ok = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(10.0, 10.0), 0.5);
        assert_eq!(check_2d(&ok), Ok(()));
        let huge = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(1e160, 1e160), 0.0);
        assert!(matches!(check_2d(&huge), Err(PlanError::BadWorkspace(_))));
        let nan = ok.clone().with_circle(Point2::new(f64::NAN, 1.0), 1.0);
        assert!(check_2d(&nan).is_err());
        let flat = Workspace2d::new(Point2::new(0.0, 0.0), Point2::new(10.0, 0.0), 0.0);
        assert!(check_2d(&flat).is_err());
        let mut fine = ok.clone();
        fine.motion = MotionCheck::Discrete { resolution: 1e-9 };
        assert!(check_2d(&fine).is_err());
        fine.motion = MotionCheck::Discrete { resolution: 0.01 };
        assert_eq!(check_2d(&fine), Ok(()));
    }

    #[test]
    fn three_dimensions_too() {
        let ok = Workspace3d::new(Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 1.0, 1.0), 0.1);
        assert_eq!(check_3d(&ok), Ok(()));
        let huge = Workspace3d::new(
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(1e155, 1.0, 1.0),
            0.1,
        );
        assert!(check_3d(&huge).is_err());
    }
}
