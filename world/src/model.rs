//! What every world kind offers, in its own terms: names and plain values, no program ids.
//! [`crate::bind`] translates between these and a compiled program.

use serde::Serialize;

/// A value crossing between a world and a program.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum WVal {
    /// `bool`
    Bool(bool),
    /// `int`
    Int(i64),
    /// `real`
    Real(f64),
    /// `text`
    Text(String),
    /// A member of a domain, by name (a room, a robot, a request slot is an `Int`).
    Sym(String),
    /// `vec2`
    Vec2(f64, f64),
    /// `pose(x, y, theta)`
    Pose(f64, f64, f64),
    /// `none` (an optional without a value)
    None,
    /// `list<T>`
    List(Vec<WVal>),
}

impl WVal {
    /// The number, for `Int` and `Real`.
    #[must_use]
    pub fn as_f64(&self) -> Option<f64> {
        match self {
            WVal::Int(i) => Some(*i as f64),
            WVal::Real(r) => Some(*r),
            _ => None,
        }
    }

    /// The name, for `Sym`.
    #[must_use]
    pub fn as_sym(&self) -> Option<&str> {
        match self {
            WVal::Sym(s) => Some(s),
            _ => None,
        }
    }
}

/// A named thing with typed parameters. Types are spelled as in the language: `bool`, `int`,
/// `real`, `text`, `vec2`, `pose`, a domain name, `T?`, `list<T>`.
#[derive(Clone, Debug, PartialEq)]
pub struct Sig {
    /// Its name.
    pub name: String,
    /// Its parameters' types.
    pub params: Vec<String>,
    /// The value type (fluents, functions) or `None` (actions, events).
    pub ty: Option<String>,
    /// For actions: the outcome names the world reports (besides `halted`).
    pub outcomes: Vec<String>,
}

impl Sig {
    /// A signature from string slices.
    #[must_use]
    pub fn new(name: &str, params: &[&str], ty: Option<&str>, outcomes: &[&str]) -> Self {
        Sig {
            name: name.to_string(),
            params: params.iter().map(|s| (*s).to_string()).collect(),
            ty: ty.map(str::to_string),
            outcomes: outcomes.iter().map(|s| (*s).to_string()).collect(),
        }
    }
}

/// Everything a world offers to programs.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WorldSignature {
    /// Domains with their members in order (`Robot`, `Room`, `Player`...).
    pub domains: Vec<(String, Vec<String>)>,
    /// Skills: actions the world executes.
    pub actions: Vec<Sig>,
    /// Sensed fluents the world writes.
    pub sensed: Vec<Sig>,
    /// Functions the world computes.
    pub functions: Vec<Sig>,
    /// Exogenous events the world causes.
    pub exogenous: Vec<Sig>,
}

/// How a skill ended.
#[derive(Clone, Debug, PartialEq)]
pub struct SkillDone {
    /// The outcome's name (as documented in `docs/worlds.md`), `halted` never appears here.
    pub outcome: String,
    /// For a sensing skill, the value sensed.
    pub sensed: Option<WVal>,
    /// Why it failed, for a failure outcome (`unreachable`, `stuck`, `timeout`, ...).
    pub reason: Option<String>,
}

/// An exogenous event the world caused.
#[derive(Clone, Debug, PartialEq)]
pub struct WorldEvent {
    /// The robot it is for, or `None` for every robot whose program declares it.
    pub robot: Option<usize>,
    /// The exogenous action's name.
    pub name: String,
    /// Its arguments.
    pub args: Vec<WVal>,
}

/// The kind of a drawn body.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum BodyKind {
    /// A robot running a program.
    Robot,
    /// A scripted robot (the opponent team).
    Scripted,
    /// The ball.
    Ball,
    /// A walking person.
    Person,
    /// A parcel.
    Parcel,
}

/// One body at one instant, for traces and replays.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct BodyFrame {
    /// Its name.
    pub name: String,
    /// What it is.
    pub kind: BodyKind,
    /// Position x (m).
    pub x: f64,
    /// Position y (m).
    pub y: f64,
    /// Heading (rad).
    pub theta: f64,
    /// Radius (m).
    pub radius: f64,
    /// Its team, for robots.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub team: Option<String>,
    /// The skill it is running, for robots.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub action: Option<String>,
    /// Its planned path, for robots that navigate.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub path: Vec<[f64; 2]>,
    /// Where its program is (`file:line` of the action in flight), filled in by the binding.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub program: Option<String>,
}

/// A door at one instant.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DoorFrame {
    /// Its name.
    pub name: String,
    /// One end (m).
    pub a: [f64; 2],
    /// The other end (m).
    pub b: [f64; 2],
    /// Whether it is open.
    pub open: bool,
}

/// The world at one instant, for traces and replays.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Frame {
    /// Simulated time (s).
    pub time: f64,
    /// Every body, in a fixed order.
    pub bodies: Vec<BodyFrame>,
    /// Every door.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub doors: Vec<DoorFrame>,
    /// The score (ours, theirs), in soccer.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub score: Option<[u32; 2]>,
}

/// A label placed in the scene (a room's name).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Label {
    /// The text.
    pub text: String,
    /// Where (m).
    pub at: [f64; 2],
}

/// What does not move, for replays and snapshots.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Scene {
    /// `office` or `soccer`.
    pub kind: String,
    /// Extent in x (m), from 0.
    pub width: f64,
    /// Extent in y (m), from 0.
    pub height: f64,
    /// Obstacles as closed polygons (walls, furniture).
    pub walls: Vec<Vec<[f64; 2]>>,
    /// Lines drawn on the floor (field markings, goals).
    pub lines: Vec<[[f64; 2]; 2]>,
    /// Labels (room names).
    pub labels: Vec<Label>,
}

/// A world kind: a simulator of one robot setting, stepped at a fixed `dt`.
///
/// Robots are numbered in the scenario's order. Every method is deterministic given the
/// world's seed; the world owns its one RNG.
pub trait WorldModel: Send {
    /// What the world offers.
    fn signature(&self) -> WorldSignature;
    /// The robots' names, by number.
    fn robot_names(&self) -> Vec<String>;
    /// Starts skill `action` for `robot`; an error names what is wrong with the call.
    fn start(&mut self, robot: usize, action: &str, args: &[WVal]) -> Result<(), String>;
    /// Stops `robot`'s skill in flight (its outcome is `halted`; no `SkillDone` follows).
    fn halt(&mut self, robot: usize);
    /// Advances the world by `dt` seconds.
    fn step(&mut self, dt: f64);
    /// The simulated time (s).
    fn time(&self) -> f64;
    /// The end of `robot`'s skill, once, when it has ended.
    fn take_done(&mut self, robot: usize) -> Option<SkillDone>;
    /// `robot`'s sensed fluent instances as last measured: name, arguments, value.
    fn sense(&self, robot: usize, out: &mut Vec<(String, Vec<WVal>, WVal)>);
    /// The exogenous events since the last call, in the order they happened.
    fn take_events(&mut self, out: &mut Vec<WorldEvent>);
    /// Evaluates world function `name` for `robot`.
    fn call(&self, robot: usize, name: &str, args: &[WVal]) -> Result<WVal, String>;
    /// The static scene.
    fn scene(&self) -> Scene;
    /// The world now.
    fn frame(&self) -> Frame;
    /// The run's metrics so far, by name, in a fixed order.
    fn metrics(&self) -> Vec<(String, f64)>;
    /// A one-line status (simulated time is added by the caller): score or requests served.
    fn status(&self) -> String;
    /// Whether the world has nothing left to do (every request served and none to come).
    /// The run then ends as soon as no program can act by itself (see [`crate::bind::run`]);
    /// it also ends at the scenario's duration.
    fn finished(&self) -> bool;
}

/// A robot as a scenario declares it, handed to a world kind's constructor.
#[derive(Clone, Debug, PartialEq, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// Its name (a member of the world's `Robot` domain).
    pub name: String,
    /// Its motion model: `diff_drive`, `omni` or `multirotor`.
    #[serde(default = "default_model")]
    pub model: String,
    /// Start pose `[x, y, theta]` (m, m, rad).
    pub start: [f64; 3],
    /// Its team (soccer; couriers share one team unless told otherwise).
    #[serde(default = "default_team")]
    pub team: String,
    /// The program it runs (path relative to the scenario file).
    pub program: String,
    /// The procedure it runs.
    #[serde(default = "default_proc")]
    pub proc: String,
}

fn default_model() -> String {
    "diff_drive".into()
}

fn default_team() -> String {
    "blue".into()
}

fn default_proc() -> String {
    "main".into()
}
