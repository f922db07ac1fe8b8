//! The courier drone on the delivery floor: it takes off, cruises, lands at the goal; it
//! never exceeds its limits, never overlaps a wall or a closed door, re-routes past a door
//! that closes on its route, and passes over the people walking below.

mod office_support;

use office_support::*;
use readylog_world::model::{RobotSpec, WVal, WorldModel};
use readylog_world::office::OfficeWorld;
use readylog_world::office::drone::THICKNESS;

fn drone(name: &str, start: [f64; 3]) -> RobotSpec {
    RobotSpec {
        model: "multirotor".into(),
        ..robot(name, start)
    }
}

/// Every-step checks of drone 0: speed, acceleration, thrust, altitude between the ground
/// and the ceiling, footprint clear of wall cells (brute force) and of people below its
/// altitude; and what the flight looked like.
#[derive(Default)]
struct Flight {
    last_vel: Option<[f64; 3]>,
    top: f64,
    overflights: u64,
    contacts: u64,
}

impl Flight {
    fn step(&mut self, w: &OfficeWorld) {
        let cfg = &w.config().drone;
        let lim = &cfg.limits;
        let d = w.robot_drone(0).expect("a drone");
        let (p, v) = (d.body.pos, d.body.vel);
        let contact = w.counters().collisions > self.contacts;
        self.contacts = w.counters().collisions;
        assert!(v.norm() <= lim.max_speed + 1e-9, "speed {v:?}");
        if let Some(l) = self.last_vel {
            let dv = (v.x - l[0]).hypot(v.y - l[1]).hypot(v.z - l[2]);
            assert!(contact || dv <= lim.max_accel * 0.01 + 1e-9, "accel {dv}");
        }
        self.last_vel = Some([v.x, v.y, v.z]);
        assert!(
            d.thrust.norm() <= lim.max_thrust + 1e-9,
            "thrust {:?}",
            d.thrust
        );
        assert!(d.thrust.z >= 0.0);
        assert!(
            p.z >= 0.0 && p.z + THICKNESS <= cfg.ceiling + 1e-9,
            "z {}",
            p.z
        );
        self.top = self.top.max(p.z);
        let r = w.config().robot.radius;
        let map = w.floor();
        let (cx, cy) = ((p.x / map.res) as i64, (p.y / map.res) as i64);
        for y in cy - 3..=cy + 3 {
            for x in cx - 3..=cx + 3 {
                if map.grid.is_free_i(x, y) {
                    continue;
                }
                let (x0, y0) = (x as f64 * map.res, y as f64 * map.res);
                let dx = (x0 - p.x).max(p.x - x0 - map.res).max(0.0);
                let dy = (y0 - p.y).max(p.y - y0 - map.res).max(0.0);
                assert!(dx.hypot(dy) >= r, "drone at {p:?} in wall cell {x},{y}");
            }
        }
        let pc = &w.config().people;
        for q in w.people_positions() {
            if (q[0] - p.x).hypot(q[1] - p.y) < r + pc.radius {
                assert!(p.z >= pc.height, "drone at {p:?} in a person at {q:?}");
                self.overflights += 1;
            }
        }
    }
}

#[test]
fn the_drone_takes_off_cruises_and_lands_at_the_goal() {
    let cfg = config("");
    let mut w = world(&cfg, &[drone("d1", [6.4, 10.0, 0.0])], 1);
    let mut f = Flight::default();
    let d = run_skill(&mut w, 0, "goto", &[room("office3")], 200.0, |w| f.step(w)).unwrap();
    assert_eq!(d.outcome, "arrived", "{d:?}");
    let dr = w.robot_drone(0).unwrap();
    assert!(dr.z() <= 0.01, "landed: {}", dr.z());
    assert!(
        f.top >= cfg.drone.cruise_height - 0.05,
        "cruised at {}",
        f.top
    );
    let mut out = Vec::new();
    w.sense(0, &mut out);
    assert!(
        out.iter()
            .any(|(n, _, v)| n == "here" && *v == room("office3"))
    );
    assert_eq!(w.counters().collisions, 0);
    // Same skills as the wheeled courier: a pose with a heading, then a turn.
    let goal = WVal::Pose(14.0, 6.0, -1.5);
    let d = run_skill(&mut w, 0, "goto_pose", &[goal], 200.0, |w| f.step(w)).unwrap();
    assert_eq!(d.outcome, "arrived", "{d:?}");
    let [x, y, th] = w.robot_pose(0);
    assert!(
        (x - 14.0).hypot(y - 6.0) < 0.2 && (th + 1.5).abs() < 0.1,
        "{x} {y} {th}"
    );
    let d = run_skill(&mut w, 0, "turn_to", &[WVal::Real(1.0)], 20.0, |w| {
        f.step(w)
    })
    .unwrap();
    assert_eq!(d.outcome, "done");
    assert!((w.robot_pose(0)[2] - 1.0).abs() < 0.1);
}

#[test]
fn a_door_closed_on_the_drones_route_is_passed_by_another() {
    let cfg = config("");
    let mut w = world(&cfg, &[drone("d1", [12.0, 11.5, 0.0])], 3);
    let mut f = Flight::default();
    w.start(0, "goto", &[room("office3")]).unwrap();
    for _ in 0..50 {
        w.step(0.01);
        f.step(&w);
    }
    w.set_door_open("d_lab_s", false).unwrap();
    let mut done = None;
    for _ in 0..30_000 {
        w.step(0.01);
        f.step(&w);
        if let Some(d) = w.take_done(0) {
            done = Some(d);
            break;
        }
    }
    let d = done.expect("ends");
    assert_eq!(d.outcome, "arrived", "{d:?}");
    assert_eq!(d.reason.as_deref(), Some("rerouted: d_lab_s closed"));
    assert_eq!(w.counters().collisions, 0);
}

#[test]
fn the_drone_passes_over_people_without_touching_anyone() {
    let cfg = config(
        "[people]\ncount = 10\ndwell = 2.0\nrooms = [\"mailroom\", \"office3\", \"lab\", \"kitchen\"]\n",
    );
    let mut w = world(&cfg, &[drone("d1", [6.4, 10.0, 0.0])], 5);
    let mut f = Flight::default();
    for (k, to) in [
        "office3", "kitchen", "lab", "mailroom", "office3", "kitchen",
    ]
    .iter()
    .enumerate()
    {
        let d = run_skill(&mut w, 0, "goto", &[room(to)], 300.0, |w| f.step(w)).unwrap();
        assert_eq!(d.outcome, "arrived", "leg {k} to {to}: {d:?}");
    }
    let c = w.counters();
    assert_eq!(c.collisions, 0);
    // Taking off and landing among people, the margin is kept in 99% of steps or more.
    let ratio = c.margin_violations as f64 / c.nav_steps as f64;
    eprintln!(
        "{} of {} steps within the margin",
        c.margin_violations, c.nav_steps
    );
    assert!(ratio <= 0.01, "{ratio}");
    assert!(f.overflights > 0, "flew over nobody");
}

#[test]
fn a_cruise_height_under_the_ceiling_is_checked_and_models_are_named() {
    let cfg = config("[drone]\ncruise_height = 2.9\n");
    let robots = [drone("d1", [6.4, 10.0, 0.0])];
    let e = OfficeWorld::new(&cfg, &robots, &delivery_dir(), Default::default(), 1).err();
    let e = e.unwrap();
    assert_eq!(e.0[0].key, "office.drone.cruise_height", "{e}");
    assert!(
        e.to_string()
            .contains("`office.drone.cruise_height` + 0.2 m"),
        "{e}"
    );
    let mut bad = robot("r1", [6.4, 10.0, 0.0]);
    bad.model = "omni".into();
    let e = OfficeWorld::new(&config(""), &[bad], &delivery_dir(), Default::default(), 1).err();
    assert!(
        e.unwrap()
            .to_string()
            .contains("`diff_drive` or `multirotor`")
    );
}

#[test]
fn two_drone_runs_with_one_seed_are_bit_identical() {
    let run = || {
        let cfg = config("[people]\ncount = 4\ndwell = 2.0\n");
        let robots = [drone("d1", [6.4, 10.0, 0.0]), robot("r1", [8.0, 11.0, 3.0])];
        let mut w = world(&cfg, &robots, 9);
        w.start(0, "goto", &[room("kitchen")]).unwrap();
        w.start(1, "goto", &[room("office3")]).unwrap();
        let mut bits = Vec::new();
        for _ in 0..3000 {
            w.step(0.01);
            let p = w.robot_drone(0).unwrap().body.pos;
            bits.extend([p.x, p.y, p.z].map(f64::to_bits));
            bits.extend(w.robot_pose(1).map(f64::to_bits));
        }
        bits
    };
    assert!(run() == run(), "drone trajectories differ");
}
