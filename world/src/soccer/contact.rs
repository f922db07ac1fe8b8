//! Contacts between discs (robots and the ball) through parry's contact query, for the
//! robots' pushes and the ball's bounces.

use crate::math::parry2d::query;
use crate::math::parry2d::shape::Ball;
use crate::math::{Isometry2, Vector2};

/// A contact between two discs: the unit normal from the first towards the second, and the
/// distance between their surfaces (negative when they overlap).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DiscContact {
    /// From the first disc's centre towards the second's.
    pub(crate) normal: Vector2,
    /// Between the surfaces (m); negative is a penetration.
    pub(crate) dist: f64,
}

/// The contact of a disc of radius `r1` at `c1` with one of radius `r2` at `c2`, when their
/// surfaces are at most `prediction` apart; concentric discs get the normal +x.
#[must_use]
pub(crate) fn disc_contact(
    c1: Vector2,
    r1: f64,
    c2: Vector2,
    r2: f64,
    prediction: f64,
) -> Option<DiscContact> {
    let p1 = Isometry2::translation(c1.x, c1.y);
    let p2 = Isometry2::translation(c2.x, c2.y);
    // Two balls are always supported by parry's dispatcher.
    let c = query::contact(&p1, &Ball::new(r1), &p2, &Ball::new(r2), prediction).ok()??;
    let n = c.normal1.into_inner();
    let normal = if n.norm_squared() > 0.5 {
        n
    } else {
        Vector2::new(1.0, 0.0)
    };
    Some(DiscContact {
        normal,
        dist: c.dist,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overlapping_discs_have_a_negative_distance_along_the_centre_line() {
        let c = disc_contact(Vector2::zeros(), 0.25, Vector2::new(0.4, 0.0), 0.25, 0.0)
            .expect("they overlap");
        assert!((c.dist + 0.1).abs() < 1e-12, "{c:?}");
        assert!((c.normal - Vector2::new(1.0, 0.0)).norm() < 1e-12);
    }

    #[test]
    fn separated_discs_meet_only_within_the_prediction() {
        let (a, b) = (Vector2::zeros(), Vector2::new(0.0, 0.53));
        assert_eq!(disc_contact(a, 0.25, b, 0.25, 0.0), None);
        let c = disc_contact(a, 0.25, b, 0.25, 0.05).expect("within the prediction");
        assert!((c.dist - 0.03).abs() < 1e-12);
        assert!((c.normal - Vector2::new(0.0, 1.0)).norm() < 1e-12);
    }

    #[test]
    fn concentric_discs_get_a_normal() {
        let c = disc_contact(Vector2::zeros(), 0.25, Vector2::zeros(), 0.1, 0.0).expect("overlap");
        assert!((c.normal.norm() - 1.0).abs() < 1e-12);
        assert!((c.dist + 0.35).abs() < 1e-12);
    }
}
