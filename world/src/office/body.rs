//! A courier's body: a differential-drive disc on the ground, or a drone. Both have a
//! footprint disc of `office.robot.radius` and a vertical extent, so contacts and sensing
//! are 2D discs plus an overlap of altitudes.

use super::drone::{Drone, THICKNESS};
use crate::body::diff_drive::DiffDrive;

/// A courier's body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Body {
    /// A wheeled base (`model = "diff_drive"`).
    Ground(DiffDrive),
    /// A courier drone (`model = "multirotor"`).
    Air(Drone),
}

impl Body {
    /// The footprint's pose `[x, y, heading]`.
    #[must_use]
    pub(crate) fn pose(&self) -> [f64; 3] {
        match self {
            Body::Ground(b) => b.pose,
            Body::Air(d) => d.pose(),
        }
    }

    /// The altitudes it occupies `[bottom, top)` (m); a ground robot is `ground_height` tall.
    #[must_use]
    pub(crate) fn extent(&self, ground_height: f64) -> [f64; 2] {
        match self {
            Body::Ground(_) => [0.0, ground_height],
            Body::Air(d) => [d.z(), d.z() + THICKNESS],
        }
    }

    /// The drone, if it is one.
    #[must_use]
    pub(crate) fn drone(&self) -> Option<&Drone> {
        match self {
            Body::Air(d) => Some(d),
            Body::Ground(_) => None,
        }
    }
}

/// Whether two altitude ranges overlap.
#[must_use]
pub(crate) fn overlap(a: [f64; 2], b: [f64; 2]) -> bool {
    a[0] < b[1] && b[0] < a[1]
}
