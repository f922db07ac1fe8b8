//! A noisy pose: the true pose plus independent normal errors in x, y and heading.

use crate::math::wrap_angle;
use rand::Rng;
use rand_distr::{Distribution, Normal};

/// The pose as sensed: `pose` plus normal noise of deviation `sd_xy` (m) on each of x and y
/// and `sd_theta` (rad) on the heading; exact when both are 0.
pub(crate) fn noisy_pose(
    pose: [f64; 3],
    sd_xy: f64,
    sd_theta: f64,
    rng: &mut impl Rng,
) -> [f64; 3] {
    let mut draw = |sd: f64| {
        if sd > 0.0 {
            Normal::new(0.0, sd).map_or(0.0, |n| n.sample(rng))
        } else {
            0.0
        }
    };
    let (ex, ey, et) = (draw(sd_xy), draw(sd_xy), draw(sd_theta));
    [pose[0] + ex, pose[1] + ey, wrap_angle(pose[2] + et)]
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn zero_noise_is_exact_and_noise_has_the_deviation() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        assert_eq!(
            noisy_pose([1.0, 2.0, 0.5], 0.0, 0.0, &mut rng),
            [1.0, 2.0, 0.5]
        );
        let n = 4000;
        let var: f64 = (0..n)
            .map(|_| (noisy_pose([0.0, 0.0, 0.0], 0.1, 0.0, &mut rng)[0]).powi(2))
            .sum::<f64>()
            / f64::from(n);
        assert!((var.sqrt() - 0.1).abs() < 0.01, "{}", var.sqrt());
    }
}
