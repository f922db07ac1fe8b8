//! goto on the delivery floor: between rooms, between random free poses among walking
//! people, re-routing past closed doors; never through a wall, never over the limits.

mod office_support;

use office_support::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use readylog_world::model::{WVal, WorldModel};
use readylog_world::office::OfficeWorld;

#[test]
fn goto_from_the_mailroom_to_office3_arrives() {
    let cfg = config("");
    let mut w = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], 1);
    let mut checks = Checks::new(&w);
    let d = run_skill(&mut w, 0, "goto", &[room("office3")], 200.0, |w| {
        checks.step(w);
    })
    .expect("ends");
    assert_eq!(d.outcome, "arrived", "{d:?}");
    let mut out = Vec::new();
    w.sense(0, &mut out);
    assert!(
        out.iter()
            .any(|(n, _, v)| n == "here" && *v == room("office3"))
    );
    assert_eq!(w.counters().collisions, 0);
}

#[test]
fn goto_pose_ends_at_the_pose_and_heading() {
    let cfg = config("");
    let mut w = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], 2);
    let goal = WVal::Pose(14.0, 6.0, -1.5);
    let d = run_skill(&mut w, 0, "goto_pose", &[goal], 200.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "arrived", "{d:?}");
    let [x, y, th] = w.robot_pose(0);
    assert!((x - 14.0).hypot(y - 6.0) < 0.2, "{x} {y}");
    assert!((th + 1.5).abs() < 0.1, "{th}");
    let d = run_skill(&mut w, 0, "turn_to", &[WVal::Real(1.0)], 20.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "done");
    assert!((w.robot_pose(0)[2] - 1.0).abs() < 0.1);
}

#[test]
fn a_door_closed_on_the_route_is_passed_by_another() {
    let cfg = config("");
    // From the lab's north-west corner towards office3 (south): the short way is the lab's
    // south door; it closes as the robot sets out, so the robot must go round by the north.
    let mut w = world(&cfg, &[robot("r1", [12.0, 11.5, 0.0])], 3);
    w.start(0, "goto", &[room("office3")]).unwrap();
    for _ in 0..50 {
        w.step(0.01);
    }
    w.set_door_open("d_lab_s", false).unwrap();
    let mut done = None;
    for _ in 0..30_000 {
        w.step(0.01);
        if let Some(d) = w.take_done(0) {
            done = Some(d);
            break;
        }
    }
    let d = done.expect("ends");
    assert_eq!(d.outcome, "arrived", "{d:?}");
    assert_eq!(d.reason.as_deref(), Some("rerouted: d_lab_s closed"));
    assert_eq!(w.counters().reroutes, 1);
    assert_eq!(w.counters().collisions, 0);
    let mut out = Vec::new();
    w.sense(0, &mut out);
    let belief = out
        .iter()
        .find(|(n, a, _)| n == "door_open" && a[0] == WVal::Sym("d_lab_s".into()));
    assert_eq!(belief.unwrap().2, WVal::Bool(false));
}

#[test]
fn every_route_closed_is_blocked() {
    let cfg = config("");
    let mut w = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], 4);
    w.set_door_open("d_mailroom_s", false).unwrap();
    w.set_door_open("d_mailroom_n", false).unwrap();
    let mut ev = Vec::new();
    w.take_events(&mut ev);
    assert_eq!(ev.len(), 2);
    assert_eq!(ev[0].name, "door_closed");
    let d = run_skill(&mut w, 0, "goto", &[room("office3")], 60.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "blocked", "{d:?}");
    assert!(d.reason.unwrap().starts_with("no route"));
    let p = w.call(0, "door_open_prob", &[room("mailroom"), room("office3")]);
    // Closed doors reopen at 1/60 per second: a small chance by the time it gets there.
    let p = p.unwrap().as_f64().unwrap();
    assert!(p > 0.0 && p < 0.2, "{p}");
    let d = run_skill(
        &mut w,
        0,
        "open_door",
        &[WVal::Sym("d_lab_s".into())],
        10.0,
        |_| {},
    );
    assert_eq!(d.unwrap().outcome, "failed", "out of reach");
}

/// Every-step checks: wheels within their limits, no overlap with a wall (brute force over
/// the blocked cells near the robot), no jump longer than the top speed allows.
struct Checks {
    last: Vec<([f64; 3], [f64; 2])>,
    contacts: u64,
}

impl Checks {
    fn new(w: &OfficeWorld) -> Self {
        let n = w.robot_names().len();
        Checks {
            last: (0..n)
                .map(|i| (w.robot_pose(i), w.robot_wheels(i)))
                .collect(),
            contacts: 0,
        }
    }

    fn step(&mut self, w: &OfficeWorld) {
        let lim = w.config().robot.wheels;
        let r = w.config().robot.radius;
        let map = w.floor();
        // A contact stops the wheels at once (counted in `collisions`); otherwise they obey
        // the acceleration limit.
        let contact = w.counters().collisions > self.contacts;
        self.contacts = w.counters().collisions;
        for (i, last) in self.last.iter_mut().enumerate() {
            let (p, wh) = (w.robot_pose(i), w.robot_wheels(i));
            for k in 0..2 {
                assert!(wh[k].abs() <= lim.max_wheel_speed + 1e-12, "speed {wh:?}");
                let dv = (wh[k] - last.1[k]).abs();
                assert!(
                    contact || dv <= lim.max_wheel_accel * 0.01 + 1e-12,
                    "accel {dv}"
                );
            }
            let jump = (p[0] - last.0[0]).hypot(p[1] - last.0[1]);
            assert!(jump <= lim.max_wheel_speed * 0.01 * (1.0 + 6.0 * lim.noise) + 1e-12);
            let (cx, cy) = ((p[0] / map.res) as i64, (p[1] / map.res) as i64);
            for y in cy - 3..=cy + 3 {
                for x in cx - 3..=cx + 3 {
                    if map.grid.is_free_i(x, y) {
                        continue;
                    }
                    let (x0, y0) = (x as f64 * map.res, y as f64 * map.res);
                    let dx = (x0 - p[0]).max(p[0] - x0 - map.res).max(0.0);
                    let dy = (y0 - p[1]).max(p[1] - y0 - map.res).max(0.0);
                    assert!(dx.hypot(dy) >= r, "robot {i} at {p:?} in wall cell {x},{y}");
                }
            }
            *last = (p, wh);
        }
    }
}

/// A random pose whose disc (plus the wall margin) is clear of walls.
fn free_pose(w: &OfficeWorld, rng: &mut ChaCha8Rng) -> [f64; 3] {
    let map = w.floor();
    let clear = w.config().robot.radius + w.config().nav.wall_margin + 0.05;
    loop {
        let x = rng.random_range(0.0..map.width_m());
        let y = rng.random_range(0.0..map.height_m());
        if !map.disc_hits(x, y, clear, &[]) {
            return [x, y, rng.random_range(-3.0..3.0)];
        }
    }
}

/// Runs `n` gotos between random free poses with `people` walking; returns (successes,
/// wall contacts, margin violation ratio) and checks every step.
fn random_gotos(n: usize, people: usize, seed: u64) -> (usize, u64, f64) {
    let (ok, walls, ratio, contacts) = random_gotos_all(n, people, seed);
    eprintln!("{n} gotos: {contacts} contacts in all");
    (ok, walls, ratio)
}

fn random_gotos_all(n: usize, people: usize, seed: u64) -> (usize, u64, f64, u64) {
    let cfg = config(&format!("[people]\ncount = {people}\ndwell = 5.0\n"));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let probe = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], seed);
    let start = free_pose(&probe, &mut rng);
    let mut w = world(&cfg, &[robot("r1", start)], seed);
    let mut checks = Checks::new(&w);
    let mut ok = 0;
    for k in 0..n {
        let [x, y, th] = free_pose(&w, &mut rng);
        let d = run_skill(
            &mut w,
            0,
            "goto_pose",
            &[WVal::Pose(x, y, th)],
            400.0,
            |w| checks.step(w),
        );
        match d {
            Some(d) if d.outcome == "arrived" => ok += 1,
            other => eprintln!(
                "goto {k} to ({x:.2}, {y:.2}): {other:?} at {:?}, people at {:?}",
                w.robot_pose(0),
                w.people_positions()
            ),
        }
    }
    let c = w.counters();
    let ratio = c.margin_violations as f64 / c.nav_steps.max(1) as f64;
    (ok, c.wall_collisions, ratio, c.collisions)
}

#[test]
fn thirty_random_gotos_among_people_all_arrive() {
    let (ok, walls, ratio) = random_gotos(30, 4, 11);
    eprintln!("30 gotos: {ok} arrived, {walls} wall contacts, margin violated {ratio:.4}");
    assert_eq!(ok, 30);
    assert_eq!(walls, 0);
    assert!(ratio <= 0.01, "{ratio}");
}

/// The benchmark's statistic: `cargo test --release -p readylog-world --test office_goto
/// -- --ignored --nocapture`.
#[test]
#[ignore = "1000 gotos: run in release with --ignored"]
fn a_thousand_random_gotos() {
    let (ok, walls, ratio) = random_gotos(1000, 4, 12);
    eprintln!(
        "1000 gotos: {ok} arrived ({:.1}%), {walls} wall contacts, margin kept in {:.2}% of steps",
        ok as f64 / 10.0,
        100.0 * (1.0 - ratio)
    );
    assert!(ok >= 990);
    assert_eq!(walls, 0);
    assert!(ratio <= 0.01);
}
