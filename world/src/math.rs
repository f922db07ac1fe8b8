//! The geometry of the world: the planner's one math module re-exported (nalgebra and parry),
//! plus the few helpers the world adds.

pub use readylog_planner::math::*;

/// The angle `a` wrapped to (-pi, pi].
#[must_use]
pub fn wrap_angle(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let mut r = a.rem_euclid(t);
    if r > std::f64::consts::PI {
        r -= t;
    }
    r
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_angle_stays_in_range() {
        assert!((wrap_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap_angle(-0.5) + 0.5).abs() < 1e-12);
        assert!(wrap_angle(7.0).abs() <= std::f64::consts::PI);
    }
}
