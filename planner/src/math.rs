//! The one geometry module: nalgebra 0.34 and parry 0.25 re-exported with the type aliases
//! every planner (and later `readylog-world`) uses, so the whole workspace shares one version.

pub use nalgebra;
pub use parry2d_f64 as parry2d;
pub use parry3d_f64 as parry3d;

/// A point in the plane.
pub type Point2 = nalgebra::Point2<f64>;
/// A vector in the plane.
pub type Vector2 = nalgebra::Vector2<f64>;
/// A rigid motion of the plane (rotation and translation).
pub type Isometry2 = nalgebra::Isometry2<f64>;
/// A point in space.
pub type Point3 = nalgebra::Point3<f64>;
/// A vector in space.
pub type Vector3 = nalgebra::Vector3<f64>;
/// A rigid motion of space (rotation and translation).
pub type Isometry3 = nalgebra::Isometry3<f64>;

/// The Euclidean length of a polyline in the plane (0 for fewer than two points).
#[must_use]
pub fn length_polyline2(path: &[Point2]) -> f64 {
    path.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// The Euclidean length of a polyline in space (0 for fewer than two points).
#[must_use]
pub fn length_polyline3(path: &[Point3]) -> f64 {
    path.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// The distance from point `p` to the segment from `a` to `b` (works when `a == b`).
#[must_use]
pub fn distance_point_segment2(p: &Point2, a: &Point2, b: &Point2) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).norm()
}

/// The distance from point `p` to the segment from `a` to `b` in space.
#[must_use]
pub fn distance_point_segment3(p: &Point3, a: &Point3, b: &Point3) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * t)).norm()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_point_segment2_covers_ends_and_middle() {
        let a = Point2::new(0.0, 0.0);
        let b = Point2::new(10.0, 0.0);
        assert!((distance_point_segment2(&Point2::new(5.0, 3.0), &a, &b) - 3.0).abs() < 1e-12);
        assert!((distance_point_segment2(&Point2::new(-3.0, 4.0), &a, &b) - 5.0).abs() < 1e-12);
        assert!((distance_point_segment2(&Point2::new(13.0, 4.0), &a, &b) - 5.0).abs() < 1e-12);
        assert!(
            (distance_point_segment2(&Point2::new(1.0, 1.0), &a, &a) - 2f64.sqrt()).abs() < 1e-12
        );
    }

    #[test]
    fn length_polyline2_sums_segments() {
        let p = [
            Point2::new(0.0, 0.0),
            Point2::new(3.0, 4.0),
            Point2::new(3.0, 0.0),
        ];
        assert!((length_polyline2(&p) - 9.0).abs() < 1e-12);
        assert_eq!(length_polyline2(&p[..1]), 0.0);
    }
}
