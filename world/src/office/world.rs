//! The office world's state and its constructor: couriers, people, parcels and doors behind
//! arena handles, the floor, the requests and the run's counters.

use super::body::Body;
use super::config::OfficeConfig;
use super::drone::Drone;
use super::layout::{self, Door, Room};
use super::layout_check;
use super::people::{Person, random_spot};
use super::plan::Planning;
use super::skills::Skill;
use crate::arena::{Arena, Handle};
use crate::body::diff_drive::DiffDrive;
use crate::model::{RobotSpec, SkillDone, WorldEvent};
use crate::nav::floor::{FloorMap, Rect};
use crate::params::SimParams;
use crate::problem::Problems;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::Path;
use std::sync::Mutex;

/// A courier robot.
#[derive(Clone, Debug)]
pub struct Courier {
    /// Its name.
    pub name: String,
    /// Its team.
    pub team: String,
    /// Its body.
    pub body: Body,
    /// The skill in flight.
    pub skill: Option<Skill>,
    /// The end of the last skill, until taken.
    pub done: Option<SkillDone>,
    /// The doors it believes closed (bit i: door i).
    pub belief: u64,
    /// The room it is in or last was in.
    pub here: usize,
    /// The request whose parcel it holds.
    pub carrying: Option<u32>,
    /// The sensed pose (the last noisy fix).
    pub sensed: [f64; 3],
    /// Navigation's pose estimate: odometry between fixes, pulled towards each fix.
    pub est: [f64; 3],
    /// The people and robots its laser saw lately.
    pub tracks: Vec<super::detect::Track>,
    /// The shortest laser range of the last scan (m).
    pub min_range: f64,
    /// The command `(v, omega)` of this control period.
    pub cmd: (f64, f64),
    /// Whether it touched something in the last step.
    pub in_contact: bool,
    /// The last laser scan (m, in beam order).
    pub scan: Vec<f64>,
}

/// A parcel: waiting in a room, or held by a robot.
#[derive(Clone, Debug, PartialEq)]
pub struct Parcel {
    /// Its request.
    pub request: u32,
    /// Where it lies (m), when not held.
    pub p: [f64; 2],
    /// The robot holding it.
    pub holder: Option<usize>,
}

/// How a request ended.
#[derive(Clone, Debug, PartialEq)]
pub enum RequestEnd {
    /// Delivered at this time (s).
    Served(f64),
    /// A courier gave it up, with this reason.
    GivenUp(String),
}

/// A delivery request.
#[derive(Clone, Debug, PartialEq)]
pub struct Request {
    /// Its number (1, 2, ...).
    pub id: u32,
    /// Source room.
    pub from: usize,
    /// Destination room.
    pub to: usize,
    /// When it was made (s).
    pub at: f64,
    /// Its parcel.
    pub parcel: Handle,
    /// How it ended, once it has.
    pub end: Option<RequestEnd>,
}

/// The run's counters.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Counters {
    /// Metres driven by all robots.
    pub distance: f64,
    /// Contacts (a robot touching a wall, door, person or robot; counted once per contact).
    pub collisions: u64,
    /// Contacts with walls or closed doors only.
    pub wall_collisions: u64,
    /// Requests given up.
    pub failures: u64,
    /// Replans because a route turned out closed.
    pub reroutes: u64,
    /// Robot steps spent navigating.
    pub nav_steps: u64,
    /// Of those, steps within the safety margin of a walking person.
    pub margin_violations: u64,
}

/// The office world. See `docs/worlds.md`, section Office.
pub struct OfficeWorld {
    pub(crate) cfg: OfficeConfig,
    pub(crate) params: SimParams,
    pub(crate) map: FloorMap,
    pub(crate) rooms: Vec<Room>,
    pub(crate) doors: Arena<Door>,
    pub(crate) door_ids: Vec<Handle>,
    pub(crate) robots: Arena<Courier>,
    pub(crate) robot_ids: Vec<Handle>,
    pub(crate) people: Arena<Person>,
    pub(crate) parcels: Arena<Parcel>,
    pub(crate) requests: Vec<Request>,
    pub(crate) scheduled: Vec<(f64, usize, usize)>,
    pub(crate) next_scheduled: usize,
    pub(crate) request_rooms: Vec<usize>,
    pub(crate) people_rooms: Vec<usize>,
    pub(crate) rng: ChaCha8Rng,
    pub(crate) time: f64,
    pub(crate) steps: u64,
    pub(crate) events: Vec<WorldEvent>,
    pub(crate) planning: Mutex<Planning>,
    pub(crate) counters: Counters,
    pub(crate) failures: Vec<(u32, String)>,
}

/// An exponential waiting time of `rate` (infinite for rate 0).
pub(crate) fn exp_wait(rng: &mut ChaCha8Rng, rate: f64) -> f64 {
    if rate <= 0.0 {
        return f64::INFINITY;
    }
    let u: f64 = rng.random_range(f64::EPSILON..1.0);
    -u.ln() / rate
}

/// The rooms `names` (every room when empty) by index; unknown names are problems.
fn room_list(rooms: &[Room], key: &str, names: &[String], p: &mut Problems) -> Vec<usize> {
    if names.is_empty() {
        return (0..rooms.len()).collect();
    }
    let mut out = Vec::new();
    for (i, n) in names.iter().enumerate() {
        match layout_check::room_index(rooms, &format!("{key}[{i}]"), n) {
            Ok(r) => out.push(r),
            Err(m) => p.extend(Problems::from(m)),
        }
    }
    out
}

/// The scheduled requests as (time, from, to), in time order; unknown rooms are problems.
fn schedule(cfg: &OfficeConfig, rooms: &[Room], p: &mut Problems) -> Vec<(f64, usize, usize)> {
    let mut out = Vec::new();
    for (i, s) in cfg.requests.scheduled.iter().enumerate() {
        let key = format!("office.requests.scheduled[{i}]");
        let a = layout_check::room_index(rooms, &format!("{key}.from"), &s.from);
        let b = layout_check::room_index(rooms, &format!("{key}.to"), &s.to);
        match (a, b) {
            (Ok(a), Ok(b)) => out.push((s.at, a, b)),
            (a, b) => {
                for m in [a.err(), b.err()].into_iter().flatten() {
                    p.extend(Problems::from(m));
                }
            }
        }
    }
    out.sort_by(|x, y| x.0.total_cmp(&y.0));
    out
}

impl OfficeWorld {
    /// Builds the world: reads the map (relative to `base_dir`), checks the configuration,
    /// places the robots at their starts and the people in random rooms.
    ///
    /// # Errors
    /// Every problem found, each naming its key (or file and line): values out of range
    /// first; then, with the map read, the rooms, doors, room names and robots.
    pub fn new(
        cfg: &OfficeConfig,
        robots: &[RobotSpec],
        base_dir: &Path,
        params: SimParams,
        seed: u64,
    ) -> Result<OfficeWorld, Problems> {
        let mut p = Problems::default();
        cfg.check(&mut p);
        params.check(&mut p);
        p.into_result()?;
        let map = layout::load_floor(cfg, base_dir)?;
        let (room_cfg, door_cfg, source) = layout::load_layout(cfg, base_dir)?;
        let rooms = layout_check::rooms(&room_cfg, &map, cfg.robot.radius, &source);
        let door_list = layout_check::doors(&door_cfg, cfg, &map, &source);
        let (rooms, door_list) = match (rooms, door_list) {
            (Ok(r), Ok(d)) => (r, d),
            (r, d) => {
                let mut p = r.err().unwrap_or_default();
                p.extend(d.err().unwrap_or_default());
                return Err(p);
            }
        };
        let mut p = Problems::default();
        let request_rooms = room_list(&rooms, "office.requests.rooms", &cfg.requests.rooms, &mut p);
        let people_rooms = room_list(&rooms, "office.people.rooms", &cfg.people.rooms, &mut p);
        let scheduled = schedule(cfg, &rooms, &mut p);
        p.into_result()?;
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut doors = Arena::new();
        let mut door_ids = Vec::new();
        for mut d in door_list {
            let rate = if d.open { d.close_rate } else { d.reopen_rate };
            d.next_flip = exp_wait(&mut rng, rate);
            door_ids.push(doors.insert(d));
        }
        let mut world = OfficeWorld {
            cfg: cfg.clone(),
            params,
            map,
            rooms,
            doors,
            door_ids,
            robots: Arena::new(),
            robot_ids: Vec::new(),
            people: Arena::new(),
            parcels: Arena::new(),
            requests: Vec::new(),
            scheduled,
            next_scheduled: 0,
            request_rooms,
            people_rooms,
            rng,
            time: 0.0,
            steps: 0,
            events: Vec::new(),
            planning: Mutex::new(Planning::default()),
            counters: Counters::default(),
            failures: Vec::new(),
        };
        world.place_robots(robots)?;
        world.place_people();
        Ok(world)
    }

    fn place_robots(&mut self, robots: &[RobotSpec]) -> Result<(), Problems> {
        let mut p = Problems::default();
        super::start::check_starts(self, robots, &mut p);
        p.into_result()?;
        // Doors of `office.closed` were closed before the run: the robots believe them open
        // until they see them.
        let unknown = self.door_ids.iter().enumerate().fold(0u64, |m, (i, h)| {
            let named = self
                .doors
                .get(*h)
                .is_some_and(|d| self.cfg.closed.contains(&d.name));
            if named { m | (1 << i) } else { m }
        });
        let belief = self.closed_mask() & !unknown;
        for spec in robots {
            let body = match spec.model.as_str() {
                "multirotor" => Body::Air(Drone::landed(spec.start)),
                _ => Body::Ground(DiffDrive::new(spec.start, self.cfg.robot.wheels)),
            };
            let [x, y, _] = spec.start;
            let here = self.room_at(x, y).unwrap_or(0);
            let c = Courier {
                name: spec.name.clone(),
                team: spec.team.clone(),
                body,
                skill: None,
                done: None,
                belief,
                here,
                carrying: None,
                sensed: spec.start,
                est: spec.start,
                tracks: Vec::new(),
                min_range: self.cfg.laser.range,
                cmd: (0.0, 0.0),
                in_contact: false,
                scan: Vec::new(),
            };
            let h = self.robots.insert(c);
            self.robot_ids.push(h);
        }
        Ok(())
    }

    fn place_people(&mut self) {
        let pc = self.cfg.people.clone();
        for k in 0..pc.count {
            let room = self.people_rooms[self.rng.random_range(0..self.people_rooms.len())];
            let p = random_spot(
                &self.map,
                &self.rooms[room],
                pc.radius + 0.05,
                &mut self.rng,
            );
            let dwell = exp_wait(&mut self.rng, 1.0 / pc.dwell.max(1e-3));
            let next_request = exp_wait(&mut self.rng, pc.request_rate);
            self.people.insert(Person {
                name: format!("person{}", k + 1),
                p,
                v: [0.0, 0.0],
                room,
                route: Default::default(),
                target: room,
                dwell_until: dwell,
                blocked: 0.0,
                next_request,
                yield_until: 0.0,
            });
        }
    }

    /// The doors closed now, as a bit mask.
    pub(crate) fn closed_mask(&self) -> u64 {
        self.door_ids
            .iter()
            .enumerate()
            .filter(|(_, h)| self.doors.get(**h).is_some_and(|d| !d.open))
            .fold(0, |m, (i, _)| m | (1 << i))
    }

    /// The closed doors' rectangles.
    pub(crate) fn closed_rects(&self) -> Vec<Rect> {
        self.doors
            .iter()
            .filter(|(_, d)| !d.open)
            .map(|(_, d)| d.rect)
            .collect()
    }

    /// The room containing a point.
    pub(crate) fn room_at(&self, x: f64, y: f64) -> Option<usize> {
        self.rooms.iter().position(|r| r.rect.contains(x, y))
    }

    /// Door `i`.
    pub(crate) fn door(&self, i: usize) -> &Door {
        self.doors
            .get(self.door_ids[i])
            .expect("doors are never removed")
    }

    /// Robot `i`.
    pub(crate) fn robot(&self, i: usize) -> &Courier {
        self.robots
            .get(self.robot_ids[i])
            .expect("robots are never removed")
    }

    /// Robot `i`, mutably.
    pub(crate) fn robot_mut(&mut self, i: usize) -> &mut Courier {
        self.robots
            .get_mut(self.robot_ids[i])
            .expect("robots are never removed")
    }

    /// Robot `i`'s true pose `[x, y, theta]`.
    #[must_use]
    pub fn robot_pose(&self, i: usize) -> [f64; 3] {
        self.robot(i).body.pose()
    }

    /// Robot `i`'s wheel speeds `[left, right]` (m/s); `[0, 0]` for a drone.
    #[must_use]
    pub fn robot_wheels(&self, i: usize) -> [f64; 2] {
        match &self.robot(i).body {
            Body::Ground(b) => b.wheels,
            Body::Air(_) => [0.0, 0.0],
        }
    }

    /// Robot `i`'s drone body, if it flies.
    #[must_use]
    pub fn robot_drone(&self, i: usize) -> Option<&Drone> {
        self.robot(i).body.drone()
    }

    /// Opens or closes door `name` now (a scripted event), raising `door_opened` or
    /// `door_closed` when its state changes.
    ///
    /// # Errors
    /// An unknown door.
    pub fn set_door_open(&mut self, name: &str, open: bool) -> Result<(), String> {
        let d = (0..self.door_ids.len())
            .find(|&i| self.door(i).name == name)
            .ok_or_else(|| format!("unknown door `{name}`"))?;
        if self.door(d).open != open {
            self.flip_door(d);
        }
        Ok(())
    }

    /// Whether door `name` is open now (`None` for an unknown door).
    #[must_use]
    pub fn door_is_open(&self, name: &str) -> Option<bool> {
        self.doors
            .iter()
            .find(|(_, d)| d.name == name)
            .map(|(_, d)| d.open)
    }

    /// The floor.
    #[must_use]
    pub fn floor(&self) -> &FloorMap {
        &self.map
    }

    /// The configuration in force.
    #[must_use]
    pub fn config(&self) -> &OfficeConfig {
        &self.cfg
    }

    /// The run's counters so far.
    #[must_use]
    pub fn counters(&self) -> &Counters {
        &self.counters
    }

    /// The people, in slot order.
    #[must_use]
    pub fn people(&self) -> Vec<&Person> {
        self.people.iter().map(|(_, p)| p).collect()
    }

    /// The people's positions.
    #[must_use]
    pub fn people_positions(&self) -> Vec<[f64; 2]> {
        self.people.iter().map(|(_, p)| p.p).collect()
    }

    /// Robot `i`'s last laser scan (ranges in beam order, m).
    #[must_use]
    pub fn last_scan(&self, i: usize) -> &[f64] {
        &self.robot(i).scan
    }
}
