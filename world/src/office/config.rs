//! The `[office]` table of a scenario: the floor, its rooms and doors, people, requests,
//! probabilities and the robots' parameters. Every field with a default documents it.

use super::drone::DroneConfig;
use crate::body::diff_drive::DiffDriveLimits;
use crate::nav::NavConfig;
use crate::problem::Problems;
use crate::sensor::LaserSpec;
use serde::Deserialize;

/// The office world's configuration.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OfficeConfig {
    /// The floor: a Moving AI `.map` file (path relative to the scenario); its last row is
    /// y = 0. Required.
    pub map: String,
    /// The side of a map cell (m). Default 0.2.
    #[serde(default = "d_resolution")]
    pub resolution: f64,
    /// A TOML file (relative to the scenario) holding `[[rooms]]` and `[[doors]]` tables, used
    /// when this table has none of its own. Default none.
    #[serde(default)]
    pub layout: Option<String>,
    /// The named rooms, in the order of the `Room` domain.
    #[serde(default)]
    pub rooms: Vec<RoomConfig>,
    /// The doors, in the order of the `Door` domain.
    #[serde(default)]
    pub doors: Vec<DoorConfig>,
    /// Doors closed at the start whatever the layout says (names); the robots believe them
    /// open until they see them (so a route through one is re-planned). Default none.
    #[serde(default)]
    pub closed: Vec<String>,
    /// The people who walk about.
    #[serde(default)]
    pub people: PeopleConfig,
    /// The delivery requests.
    #[serde(default)]
    pub requests: RequestsConfig,
    /// The couriers' bodies.
    #[serde(default)]
    pub robot: RobotConfig,
    /// Navigation.
    #[serde(default)]
    pub nav: NavConfig,
    /// The drones (robots of `model = "multirotor"`).
    #[serde(default)]
    pub drone: DroneConfig,
    /// The laser scanner.
    #[serde(default)]
    pub laser: LaserSpec,
    /// The probability that `grab` gets a parcel within reach. Default 0.9.
    #[serde(default = "d_grasp")]
    pub grasp_success: f64,
    /// The probability that `open_door` opens a closed door. Default 0.8.
    #[serde(default = "d_open")]
    pub open_success: f64,
    /// The rate (1/s) at which an open door closes, for doors that set none. Default 0.
    #[serde(default)]
    pub door_close_rate: f64,
    /// The rate (1/s) at which a closed door reopens, for doors that set none. Default 1/60.
    #[serde(default = "d_reopen")]
    pub door_reopen_rate: f64,
    /// How near (m) a robot must be to a door's centre to see whether it is open. Default 3.
    #[serde(default = "d_sense")]
    pub door_sense_range: f64,
    /// How near (m) a parcel or door must be for `grab` and `open_door`. Default 1.2.
    #[serde(default = "d_reach")]
    pub reach: f64,
}

/// A named room.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoomConfig {
    /// Its name (a member of `Room`).
    pub name: String,
    /// Its extent `[x0, y0, x1, y1]` (m).
    pub rect: [f64; 4],
    /// Where `goto` takes a robot and where parcels wait `[x, y]` (m), inside `rect`.
    pub goal: [f64; 2],
}

/// A door: the free map cells whose centres lie in `rect` are blocked while it is closed.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DoorConfig {
    /// Its name (a member of `Door`).
    pub name: String,
    /// The doorway `[x0, y0, x1, y1]` (m).
    pub rect: [f64; 4],
    /// Whether it is open at the start. Default true.
    #[serde(default = "d_true")]
    pub open: bool,
    /// Its closing rate (1/s); default the table's `door_close_rate`.
    #[serde(default)]
    pub close_rate: Option<f64>,
    /// Its reopening rate (1/s); default the table's `door_reopen_rate`.
    #[serde(default)]
    pub reopen_rate: Option<f64>,
}

/// People walking between rooms.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PeopleConfig {
    /// How many. Default 0.
    pub count: usize,
    /// Walking speed (m/s). Default 0.9.
    pub speed: f64,
    /// Body radius (m). Default 0.25.
    pub radius: f64,
    /// How tall they are (m): a drone passes over a person only above this. Default 1.8.
    pub height: f64,
    /// The rooms they walk between; default every room.
    pub rooms: Vec<String>,
    /// Mean time (s) spent in a room before walking on (exponential). Default 20.
    pub dwell: f64,
    /// Requests each person makes per second (Poisson), from the room the person is in to
    /// another room of `requests.rooms`. Default 0.
    pub request_rate: f64,
}

impl Default for PeopleConfig {
    fn default() -> Self {
        PeopleConfig {
            count: 0,
            speed: 0.9,
            radius: 0.25,
            height: 1.8,
            rooms: Vec::new(),
            dwell: 20.0,
            request_rate: 0.0,
        }
    }
}

/// Delivery requests.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RequestsConfig {
    /// The most requests a run creates (the size of a program's `Req` domain). Default 20.
    pub max: u32,
    /// Requests at fixed times.
    pub scheduled: Vec<ScheduledRequest>,
    /// The destinations of Poisson requests; default every room.
    pub rooms: Vec<String>,
}

impl Default for RequestsConfig {
    fn default() -> Self {
        RequestsConfig {
            max: 20,
            scheduled: Vec::new(),
            rooms: Vec::new(),
        }
    }
}

/// A request at a fixed time.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScheduledRequest {
    /// When (s).
    pub at: f64,
    /// The room the parcel waits in.
    pub from: String,
    /// The room it goes to.
    pub to: String,
}

/// The couriers' bodies.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RobotConfig {
    /// Body radius (m), of wheeled robots and drones alike. Default 0.25.
    pub radius: f64,
    /// How tall a wheeled robot is (m): a drone passes over one only above this, and the
    /// laser scans at half this height. Default 0.5.
    pub height: f64,
    /// The standard deviation of the sensed position (m). Default 0.02.
    pub pose_noise: f64,
    /// The standard deviation of the sensed heading (rad). Default 0.01.
    pub heading_noise: f64,
    /// The wheels (`[office.robot.wheels]`).
    pub wheels: DiffDriveLimits,
}

impl Default for RobotConfig {
    fn default() -> Self {
        RobotConfig {
            radius: 0.25,
            height: 0.5,
            pose_noise: 0.02,
            heading_noise: 0.01,
            wheels: DiffDriveLimits::default(),
        }
    }
}

/// The rooms and doors of a `layout` file.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Layout {
    /// The rooms.
    #[serde(default)]
    pub rooms: Vec<RoomConfig>,
    /// The doors.
    #[serde(default)]
    pub doors: Vec<DoorConfig>,
}

fn d_resolution() -> f64 {
    0.2
}
fn d_grasp() -> f64 {
    0.9
}
fn d_open() -> f64 {
    0.8
}
fn d_reopen() -> f64 {
    1.0 / 60.0
}
fn d_sense() -> f64 {
    3.0
}
fn d_reach() -> f64 {
    1.2
}
fn d_true() -> bool {
    true
}

impl OfficeConfig {
    /// Checks every plain value against its documented range (keys `office.*`); the floor,
    /// rooms, doors (with their rates) and robots are checked when the world is built,
    /// against the map.
    pub fn check(&self, p: &mut Problems) {
        let fields = [
            ("resolution", self.resolution),
            ("grasp_success", self.grasp_success),
            ("open_success", self.open_success),
            ("door_close_rate", self.door_close_rate),
            ("door_reopen_rate", self.door_reopen_rate),
            ("door_sense_range", self.door_sense_range),
            ("reach", self.reach),
        ];
        for (name, v) in fields {
            p.range(&format!("office.{name}"), v);
        }
        self.people.check(p);
        self.requests.check(p);
        self.robot.check(p);
        self.nav.check("office.nav", p);
        self.drone.check("office.drone", p);
        self.laser.check("office.laser", p);
    }

    /// Checks the plain values; see [`OfficeConfig::check`].
    ///
    /// # Errors
    /// Every value out of its range.
    pub fn validate(&self) -> Result<(), Problems> {
        let mut p = Problems::default();
        self.check(&mut p);
        p.into_result()
    }
}

impl PeopleConfig {
    fn check(&self, p: &mut Problems) {
        let fields = [
            ("count", self.count as f64),
            ("speed", self.speed),
            ("radius", self.radius),
            ("height", self.height),
            ("dwell", self.dwell),
            ("request_rate", self.request_rate),
        ];
        for (name, v) in fields {
            p.range(&format!("office.people.{name}"), v);
        }
    }
}

impl RequestsConfig {
    fn check(&self, p: &mut Problems) {
        p.range("office.requests.max", f64::from(self.max));
        for (i, s) in self.scheduled.iter().enumerate() {
            p.range(&format!("office.requests.scheduled[{i}].at"), s.at);
        }
    }
}

impl RobotConfig {
    fn check(&self, p: &mut Problems) {
        let fields = [
            ("radius", self.radius),
            ("height", self.height),
            ("pose_noise", self.pose_noise),
            ("heading_noise", self.heading_noise),
        ];
        for (name, v) in fields {
            p.range(&format!("office.robot.{name}"), v);
        }
        self.wheels.check("office.robot.wheels", p);
    }
}
