//! goto past a courier that stands still, navigating from sensed data: round it where the
//! corridor leaves room, and, where it fills a doorway, a bounded wait that ends `stuck`
//! with a reason instead of blocking forever.

mod office_support;

use office_support::*;
use readylog_world::model::WorldModel;

#[test]
fn a_courier_standing_in_the_corridor_is_passed() {
    let cfg = config("");
    // r2 stands in the middle of the south corridor (y 5-7 m), on r1's route from the
    // mailroom to office3; it is given nothing to do.
    let robots = [robot("r1", [6.4, 10.0, 0.0]), robot("r2", [10.5, 6.0, 0.0])];
    let mut w = world(&cfg, &robots, 5);
    let mut nearest = f64::INFINITY;
    let d = run_skill(&mut w, 0, "goto", &[room("office3")], 200.0, |w| {
        let (a, b) = (w.robot_pose(0), w.robot_pose(1));
        nearest = nearest.min((a[0] - b[0]).hypot(a[1] - b[1]));
    })
    .expect("ends");
    assert_eq!(d.outcome, "arrived", "{d:?}");
    assert_eq!(w.counters().collisions, 0);
    let r = w.config().robot.radius;
    // It went by (the corridor's width apart at most), never touching.
    assert!(
        nearest > 2.0 * r && nearest < 1.0,
        "passed {nearest} m centre to centre"
    );
    let [x, y, _] = w.robot_pose(1);
    assert!((x - 10.5).hypot(y - 6.0) < 1e-9, "the standing one moved");
}

#[test]
fn a_courier_filling_a_doorway_makes_the_goto_stuck_in_bounded_time() {
    let cfg = config("");
    // r2 stands just inside office4's door (x 27.6-28.8 m at y 4.8-5.0), where a courier
    // halted on entering the room once waited: the 1.2 m opening leaves 0.35 m each side.
    let robots = [
        robot("r1", [25.2, 8.3, -1.57]),
        robot("r2", [28.19, 4.6, -1.57]),
    ];
    let mut w = world(&cfg, &robots, 6);
    let d = run_skill(&mut w, 0, "goto", &[room("office4")], 120.0, |_| {})
        .expect("a goto into a filled doorway ends within 120 s");
    assert_eq!(d.outcome, "stuck", "{d:?}");
    let why = d.reason.unwrap_or_default();
    assert!(why.starts_with("no progress"), "{why}");
    assert_eq!(w.counters().collisions, 0);
    assert!(w.time() < 60.0, "ended at {} s", w.time());
}
