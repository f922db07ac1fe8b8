//! The `[soccer]` table of a scenario: the opponents, the physics and the noise, every key
//! with a documented default (see `docs/worlds.md`, "Soccer").

use crate::body::omni::OmniLimits;
use crate::problem::Problems;
use serde::Deserialize;

/// The soccer world's parameters. Every field is optional in the scenario.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SoccerConfig {
    /// Number of scripted opponents, 0..=5; the first is their goalie. Default 3.
    pub opponents: usize,
    /// The opponents' skill in [0, 1]: reaction time, shooting range, aim. Default 0.5.
    pub opp_skill: f64,
    /// The opponents' team name. Default `red`.
    pub opp_team: String,
    /// Our team is scripted too (the same built-in tactics as the opponents, mirrored);
    /// skills started by programs are then refused. Default false.
    pub scripted_ours: bool,
    /// Robot radius (m). Default 0.25.
    pub robot_radius: f64,
    /// Top speed (m/s). Default 2.5.
    pub max_speed: f64,
    /// Top acceleration (m/s²). Default 3.0.
    pub max_accel: f64,
    /// Top turn rate (rad/s). Default 6.0.
    pub max_turn_rate: f64,
    /// Motion noise, a fraction of the commanded speed per axis. Default 0.03.
    pub motion_noise: f64,
    /// Top speed while dribbling (m/s). Default 1.5.
    pub dribble_speed: f64,
    /// The ball's rolling friction as a constant deceleration (m/s²). Default 0.5.
    pub ball_decel: f64,
    /// The speed of a shot (m/s) before noise. Default 8.0.
    pub kick_speed: f64,
    /// The speed a pass is meant to have when it reaches the receiver (m/s). Default 2.0.
    pub pass_arrive_speed: f64,
    /// Standard deviation of a kick's direction (rad). Default 0.05.
    pub kick_dir_sigma: f64,
    /// Standard deviation of a kick's speed, a fraction of the intended speed. Default 0.08.
    pub kick_power_sigma: f64,
    /// Rate (per second) at which a dribbling robot loses the ball unchallenged. Default 0.05.
    pub dribble_loss_rate: f64,
    /// Extra rate (per second) of losing the ball while an opponent is within
    /// `tackle_range` of it. Default 2.0.
    pub tackle_rate: f64,
    /// How close (m, from the ball's centre to an opponent's surface) an opponent challenges
    /// the ball. Default 0.3.
    pub tackle_range: f64,
    /// The fastest ball (relative speed, m/s) a robot can catch; a faster one bounces off.
    /// Default 5.0.
    pub catch_speed: f64,
    /// Standard deviation of the pose estimate's position (m). Default 0.02.
    pub pose_sigma: f64,
    /// Standard deviation of the pose estimate's heading (rad). Default 0.01.
    pub heading_sigma: f64,
    /// Standard deviation of a ball observation (m), plus `ball_sigma_per_m` per metre of
    /// distance. Default 0.03.
    pub ball_sigma: f64,
    /// Growth of the ball observation's noise with distance (m per m). Default 0.01.
    pub ball_sigma_per_m: f64,
    /// The camera's range (m). Default 8.0.
    pub camera_range: f64,
    /// The camera's field of view (rad), centred on the heading; a full turn (6.283185) is an
    /// omni camera. Default a full turn.
    pub camera_fov: f64,
    /// Standard deviation of an opponent's estimated position (m). Default 0.05.
    pub opp_sigma: f64,
    /// How long a restart or kick-off waits for the team that has it to touch the ball
    /// before play resumes anyway (s). Default 5.0.
    pub restart_time: f64,
    /// How far the other team keeps from the ball at a restart or kick-off (m). Default 2.0.
    pub restart_distance: f64,
}

impl Default for SoccerConfig {
    fn default() -> Self {
        SoccerConfig {
            opponents: 3,
            opp_skill: 0.5,
            opp_team: "red".into(),
            scripted_ours: false,
            robot_radius: 0.25,
            max_speed: 2.5,
            max_accel: 3.0,
            max_turn_rate: 6.0,
            motion_noise: 0.03,
            dribble_speed: 1.5,
            ball_decel: 0.5,
            kick_speed: 8.0,
            pass_arrive_speed: 2.0,
            kick_dir_sigma: 0.05,
            kick_power_sigma: 0.08,
            dribble_loss_rate: 0.05,
            tackle_rate: 2.0,
            tackle_range: 0.3,
            catch_speed: 5.0,
            pose_sigma: 0.02,
            heading_sigma: 0.01,
            ball_sigma: 0.03,
            ball_sigma_per_m: 0.01,
            camera_range: 8.0,
            camera_fov: std::f64::consts::TAU,
            opp_sigma: 0.05,
            restart_time: 5.0,
            restart_distance: 2.0,
        }
    }
}

impl SoccerConfig {
    /// Checks every value against its documented range (keys `soccer.*`) and against the
    /// others: dribbling no faster than running, a pass slower than a shot.
    pub fn check(&self, p: &mut Problems) {
        let fields = [
            ("opponents", self.opponents as f64),
            ("opp_skill", self.opp_skill),
            ("robot_radius", self.robot_radius),
            ("max_speed", self.max_speed),
            ("max_accel", self.max_accel),
            ("max_turn_rate", self.max_turn_rate),
            ("motion_noise", self.motion_noise),
            ("dribble_speed", self.dribble_speed),
            ("ball_decel", self.ball_decel),
            ("kick_speed", self.kick_speed),
            ("pass_arrive_speed", self.pass_arrive_speed),
            ("kick_dir_sigma", self.kick_dir_sigma),
            ("kick_power_sigma", self.kick_power_sigma),
            ("dribble_loss_rate", self.dribble_loss_rate),
            ("tackle_rate", self.tackle_rate),
            ("tackle_range", self.tackle_range),
            ("catch_speed", self.catch_speed),
            ("pose_sigma", self.pose_sigma),
            ("heading_sigma", self.heading_sigma),
            ("ball_sigma", self.ball_sigma),
            ("ball_sigma_per_m", self.ball_sigma_per_m),
            ("camera_range", self.camera_range),
            ("camera_fov", self.camera_fov),
            ("opp_sigma", self.opp_sigma),
            ("restart_time", self.restart_time),
            ("restart_distance", self.restart_distance),
        ];
        for (name, v) in fields {
            p.range(&format!("soccer.{name}"), v);
        }
        if self.opp_team.is_empty() {
            p.push(
                "soccer.opp_team",
                "`soccer.opp_team` must not be empty",
                None,
            );
        }
        if self.dribble_speed > self.max_speed {
            let message = format!(
                "`soccer.dribble_speed` = {} must not exceed `soccer.max_speed` = {}",
                self.dribble_speed, self.max_speed
            );
            p.push("soccer.dribble_speed", message, None);
        }
        if self.pass_arrive_speed >= self.kick_speed {
            let message = format!(
                "`soccer.pass_arrive_speed` = {} must be below `soccer.kick_speed` = {}",
                self.pass_arrive_speed, self.kick_speed
            );
            p.push("soccer.pass_arrive_speed", message, None);
        }
    }

    /// Checks every value; see [`SoccerConfig::check`].
    ///
    /// # Errors
    /// Every problem found.
    pub fn validate(&self) -> Result<(), Problems> {
        let mut p = Problems::default();
        self.check(&mut p);
        p.into_result()
    }

    /// The robots' physical limits (both teams).
    #[must_use]
    pub fn limits(&self) -> OmniLimits {
        OmniLimits {
            max_speed: self.max_speed,
            max_accel: self.max_accel,
            max_turn_rate: self.max_turn_rate,
            noise: self.motion_noise,
            ..OmniLimits::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid_and_bad_values_name_their_key() {
        assert!(SoccerConfig::default().validate().is_ok());
        let c = SoccerConfig {
            ball_decel: -1.0,
            ..SoccerConfig::default()
        };
        assert!(
            c.validate()
                .unwrap_err()
                .to_string()
                .contains("soccer.ball_decel")
        );
        let c = SoccerConfig {
            opponents: 9,
            ..SoccerConfig::default()
        };
        assert!(
            c.validate()
                .unwrap_err()
                .to_string()
                .contains("soccer.opponents")
        );
    }

    #[test]
    fn unknown_keys_are_refused() {
        let e = toml::from_str::<SoccerConfig>("oponents = 2").unwrap_err();
        assert!(e.to_string().contains("oponents"), "{e}");
        let c: SoccerConfig = toml::from_str("opponents = 2\nkick_dir_sigma = 0.1").unwrap();
        assert_eq!(c.opponents, 2);
        assert_eq!(c.kick_dir_sigma, 0.1);
    }
}
