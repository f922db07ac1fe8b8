//! The courier drone: a multirotor point mass ([`crate::body::multirotor`]) with a yaw, its
//! parameters (`[office.drone]`) and its flight law. The controller (at the control rate)
//! sets a wished velocity; every physics step the body accelerates towards it within the
//! multirotor's limits. A goto climbs to the cruise height, follows the global plan there,
//! and lands at the goal.

use crate::body::multirotor::{Multirotor, MultirotorLimits};
use crate::math::{Vector3, wrap_angle};
use crate::problem::Problems;
use serde::Deserialize;

/// How tall the drone's body is (m): it occupies altitudes `[z, z + THICKNESS]`.
pub const THICKNESS: f64 = 0.2;

/// The drone's parameters (`[office.drone]`), every default documented.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DroneConfig {
    /// The altitude it cruises at (m, its underside). Default 2.5: above people of the
    /// default height (1.8 m) with the default safety margin (0.3 m) to spare.
    pub cruise_height: f64,
    /// Its top horizontal speed along the plan (m/s). Default 1.2.
    pub cruise_speed: f64,
    /// Its top climbing and descending speed (m/s). Default 0.8.
    pub climb_speed: f64,
    /// Its top yaw rate (rad/s). Default 1.5.
    pub yaw_rate: f64,
    /// The ceiling (m): the drone's top never goes above it. Default 3.0.
    pub ceiling: f64,
    /// The point mass's limits (`[office.drone.limits]`; floor 0 is the ground).
    pub limits: MultirotorLimits,
}

impl Default for DroneConfig {
    fn default() -> Self {
        DroneConfig {
            cruise_height: 2.5,
            cruise_speed: 1.2,
            climb_speed: 0.8,
            yaw_rate: 1.5,
            ceiling: 3.0,
            limits: MultirotorLimits::default(),
        }
    }
}

impl DroneConfig {
    /// Checks every value against its documented range, the body under the ceiling and
    /// the speeds within the point mass's; `key` is the table's (`office.drone`).
    pub fn check(&self, key: &str, p: &mut Problems) {
        let fields = [
            ("cruise_height", self.cruise_height),
            ("cruise_speed", self.cruise_speed),
            ("climb_speed", self.climb_speed),
            ("yaw_rate", self.yaw_rate),
            ("ceiling", self.ceiling),
        ];
        for (name, v) in fields {
            p.range(&format!("{key}.{name}"), v);
        }
        self.limits.check(&format!("{key}.limits"), p);
        if self.cruise_height + THICKNESS > self.ceiling {
            p.push(
                &format!("{key}.cruise_height"),
                format!(
                    "`{key}.cruise_height` + {THICKNESS} m (the body) must be at most `ceiling` \
                     ({}), not {}",
                    self.ceiling, self.cruise_height
                ),
                Some("lower `cruise_height` or raise `ceiling`".into()),
            );
        }
        let top = self.cruise_speed.hypot(self.climb_speed);
        if top > self.limits.max_speed {
            p.push(
                &format!("{key}.cruise_speed"),
                format!(
                    "`{key}.cruise_speed` and `climb_speed` together ({top:.2} m/s) exceed \
                     `limits.max_speed` ({})",
                    self.limits.max_speed
                ),
                Some("slow the drone down or raise `limits.max_speed`".into()),
            );
        }
    }

    /// Checks every value; see [`DroneConfig::check`].
    ///
    /// # Errors
    /// Every problem found, with keys under `office.drone`.
    pub fn validate(&self) -> Result<(), Problems> {
        let mut p = Problems::default();
        self.check("office.drone", &mut p);
        p.into_result()
    }
}

/// A drone: the point mass, its yaw, and the wishes of the last control period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drone {
    /// Position (z up, 0 on the ground) and velocity.
    pub body: Multirotor,
    /// Heading (rad).
    pub yaw: f64,
    /// The wished velocity (m/s).
    pub want: Vector3,
    /// The wished yaw rate (rad/s).
    pub yaw_want: f64,
    /// The thrust per unit mass of the last step (m/s²).
    pub thrust: Vector3,
}

impl Drone {
    /// A drone on the ground at `[x, y, yaw]`.
    #[must_use]
    pub fn landed(start: [f64; 3]) -> Self {
        Drone {
            body: Multirotor::at(Vector3::new(start[0], start[1], 0.0)),
            yaw: start[2],
            want: Vector3::zeros(),
            yaw_want: 0.0,
            thrust: Vector3::zeros(),
        }
    }

    /// Its footprint's pose `[x, y, yaw]`.
    #[must_use]
    pub fn pose(&self) -> [f64; 3] {
        [self.body.pos.x, self.body.pos.y, self.yaw]
    }

    /// Its altitude (m, its underside).
    #[must_use]
    pub fn z(&self) -> f64 {
        self.body.pos.z
    }

    /// One physics step of `dt`: accelerate towards the wished velocity within `cfg`'s
    /// limits, and yaw at the wished rate within `yaw_rate`.
    pub fn step<R: rand::Rng>(&mut self, cfg: &DroneConfig, dt: f64, rng: &mut R) {
        let acc = (self.want - self.body.vel) / dt;
        self.thrust = self.body.step(acc, &cfg.limits, dt, rng);
        let w = self.yaw_want.clamp(-cfg.yaw_rate, cfg.yaw_rate);
        self.yaw = wrap_angle(self.yaw + w * dt);
    }

    /// Stops at once where it is (a contact).
    pub fn stop(&mut self) {
        self.body.vel = Vector3::zeros();
        self.want = Vector3::zeros();
    }
}

/// The yaw rate that turns `yaw` to `target` (proportional, within `max`).
#[must_use]
pub fn yaw_rate_to(yaw: f64, target: f64, max: f64) -> f64 {
    (3.0 * wrap_angle(target - yaw)).clamp(-max, max)
}

/// The climb rate towards altitude `target` from `z` (proportional, within `climb`).
#[must_use]
pub fn climb_to(z: f64, target: f64, cfg: &DroneConfig) -> f64 {
    (cfg.limits.gain * (target - z)).clamp(-cfg.climb_speed, cfg.climb_speed)
}

/// The horizontal velocity towards `carrot` from `p` with `remaining` metres to go: the
/// cruise speed, less near the goal so that the drone can brake at half its acceleration.
#[must_use]
pub fn cruise_towards(
    p: [f64; 2],
    carrot: [f64; 2],
    remaining: f64,
    cfg: &DroneConfig,
) -> [f64; 2] {
    let (dx, dy) = (carrot[0] - p[0], carrot[1] - p[1]);
    let d = dx.hypot(dy);
    if d < 1e-9 {
        return [0.0, 0.0];
    }
    let brake = (cfg.limits.max_accel * remaining.max(0.0)).sqrt();
    let speed = cfg
        .cruise_speed
        .min(brake)
        .min(cfg.limits.gain * d.max(remaining));
    [speed * dx / d, speed * dy / d]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_hovering_drone_climbs_to_cruise_within_its_limits() {
        use rand::SeedableRng;
        let mut cfg = DroneConfig::default();
        cfg.limits.noise = 0.0;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let mut d = Drone::landed([1.0, 2.0, 0.0]);
        for _ in 0..800 {
            let v0 = d.body.vel;
            d.want = Vector3::new(0.0, 0.0, climb_to(d.z(), cfg.cruise_height, &cfg));
            d.step(&cfg, 0.01, &mut rng);
            assert!((d.body.vel - v0).norm() <= cfg.limits.max_accel * 0.01 + 1e-9);
            assert!(d.thrust.norm() <= cfg.limits.max_thrust + 1e-9);
            assert!(d.z() + THICKNESS <= cfg.ceiling + 1e-9);
        }
        assert!((d.z() - cfg.cruise_height).abs() < 0.01, "{}", d.z());
        assert_eq!(d.pose()[..2], [1.0, 2.0]);
    }

    #[test]
    fn cruising_slows_for_the_goal_and_the_config_is_checked() {
        let cfg = DroneConfig::default();
        let far = cruise_towards([0.0, 0.0], [0.5, 0.0], 10.0, &cfg);
        assert!((far[0] - cfg.cruise_speed).abs() < 1e-12 && far[1] == 0.0);
        let near = cruise_towards([0.0, 0.0], [0.05, 0.0], 0.05, &cfg);
        assert!(near[0] > 0.0 && near[0] < 0.5, "{near:?}");
        assert!(cfg.validate().is_ok());
        let low = DroneConfig {
            ceiling: 2.0,
            ..cfg
        };
        assert!(low.validate().unwrap_err().to_string().contains("ceiling"));
    }
}
