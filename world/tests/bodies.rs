//! The omnidirectional and multirotor bodies under arbitrary commands: the limits hold in
//! every step, and the setpoint controllers arrive.

use proptest::prelude::*;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use readylog_world::body::multirotor::{Multirotor, MultirotorLimits};
use readylog_world::body::omni::{OmniBody, OmniCmd, OmniLimits, cmd_to};
use readylog_world::math::{Vector2, Vector3};

proptest! {
    #[test]
    fn omni_limits_hold_for_any_commands(
        cmds in prop::collection::vec((-20.0..20.0f64, -20.0..20.0f64, -40.0..40.0f64), 1..200),
        seed in 0u64..1000,
    ) {
        let lim = OmniLimits::default();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut b = OmniBody::at(0.0, 0.0, 0.0);
        for (vx, vy, w) in cmds {
            let (v0, w0) = (b.vel, b.omega);
            b.step(OmniCmd { vel: Vector2::new(vx, vy), omega: w }, &lim, 0.01, &mut rng);
            prop_assert!(b.vel.norm() <= lim.max_speed + 1e-9);
            prop_assert!((b.vel - v0).norm() <= lim.max_accel * 0.01 + 1e-9);
            prop_assert!(b.omega.abs() <= lim.max_turn_rate + 1e-9);
            prop_assert!((b.omega - w0).abs() <= lim.max_turn_accel * 0.01 + 1e-9);
            prop_assert!(b.theta.abs() <= std::f64::consts::PI + 1e-12);
        }
    }

    #[test]
    fn omni_reaches_any_pose_on_the_field(
        x in 0.5..19.5f64, y in 0.5..13.5f64, th in -3.1..3.1f64,
    ) {
        let lim = OmniLimits { noise: 0.0, ..OmniLimits::default() };
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let mut b = OmniBody::at(10.0, 7.0, 0.0);
        let goal = Vector2::new(x, y);
        for _ in 0..1500 {
            b.step(cmd_to(&b, goal, th, lim.max_speed, &lim), &lim, 0.01, &mut rng);
        }
        prop_assert!((b.pos - goal).norm() < 0.02);
        prop_assert!(readylog_world::math::wrap_angle(b.theta - th).abs() < 0.02);
    }

    #[test]
    fn multirotor_limits_hold_and_it_arrives(
        x in -20.0..20.0f64, y in -20.0..20.0f64, z in 0.0..15.0f64,
    ) {
        let lim = MultirotorLimits::default();
        let mut rng = ChaCha8Rng::seed_from_u64((x.to_bits() ^ y.to_bits()) % 1000);
        let mut m = Multirotor::at(Vector3::new(0.0, 0.0, 1.0));
        let goal = Vector3::new(x, y, z);
        for _ in 0..3000 {
            let v0 = m.vel;
            let thrust = m.step(m.acc_to(goal, &lim, 0.01), &lim, 0.01, &mut rng);
            prop_assert!(thrust.norm() <= lim.max_thrust + 1e-9);
            prop_assert!(thrust.z >= 0.0);
            prop_assert!(m.vel.norm() <= lim.max_speed + 1e-9);
            prop_assert!((m.vel - v0).norm() <= lim.max_accel * 0.01 + 1e-9);
            prop_assert!(m.pos.z >= lim.floor);
        }
        prop_assert!((m.pos - goal).norm() < 0.05, "{:?}", m.pos);
    }
}
