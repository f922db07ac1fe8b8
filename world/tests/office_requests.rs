//! Requests, parcels and the skills around them: a full delivery, wrong rooms, give_up,
//! events, metrics and the end of a run.

mod office_support;

use office_support::*;
use readylog_world::model::{WVal, WorldEvent, WorldModel};

const ONE_REQUEST: &str = "grasp_success = 1.0\n\
    [requests]\nmax = 5\nscheduled = [{ at = 1.0, from = \"mailroom\", to = \"office3\" }]\n";

fn events(w: &mut impl WorldModel) -> Vec<WorldEvent> {
    let mut out = Vec::new();
    w.take_events(&mut out);
    out
}

#[test]
fn a_scheduled_request_is_delivered() {
    let cfg = config(ONE_REQUEST);
    let mut w = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], 7);
    assert!(!w.finished());
    let d = run_skill(&mut w, 0, "wait", &[WVal::Real(1.5)], 5.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "done");
    let ev = events(&mut w);
    assert_eq!(ev.len(), 1);
    assert_eq!(ev[0].name, "request");
    assert_eq!(ev[0].robot, None);
    assert_eq!(
        ev[0].args,
        vec![WVal::Int(1), room("mailroom"), room("office3")]
    );
    let d = run_skill(&mut w, 0, "drop", &[WVal::Int(1)], 5.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "wrong_room", "not carrying yet");
    let d = run_skill(&mut w, 0, "grab", &[WVal::Int(1)], 5.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "got", "{d:?}");
    let mut s = Vec::new();
    w.sense(0, &mut s);
    assert!(s.contains(&("carrying".into(), vec![], WVal::Int(1))));
    let d = run_skill(&mut w, 0, "goto", &[room("office3")], 200.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "arrived");
    let d = run_skill(&mut w, 0, "drop", &[WVal::Int(1)], 5.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "delivered");
    assert!(w.finished());
    assert_eq!(w.status(), "served 1/1");
    let m = w.metrics();
    let names: Vec<&str> = m.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "requests",
            "served",
            "served_ratio",
            "latency_mean",
            "latency_p95",
            "distance",
            "collisions",
            "failures",
            "reroutes"
        ]
    );
    assert_eq!(m[1].1, 1.0);
    assert!(m[3].1 > 10.0 && m[3].1 == m[4].1);
    assert_eq!(m[6].1, 0.0);
}

#[test]
fn dropping_in_the_wrong_room_leaves_the_parcel_there() {
    let cfg = config(ONE_REQUEST);
    let mut w = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], 7);
    run_skill(&mut w, 0, "wait", &[WVal::Real(1.5)], 5.0, |_| {}).unwrap();
    assert_eq!(
        run_skill(&mut w, 0, "grab", &[WVal::Int(1)], 5.0, |_| {})
            .unwrap()
            .outcome,
        "got"
    );
    let d = run_skill(&mut w, 0, "drop", &[WVal::Int(1)], 5.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "wrong_room");
    assert!(d.reason.unwrap().contains("office3"));
    // It lies where it was dropped: within reach, so it can be grabbed again.
    assert_eq!(
        run_skill(&mut w, 0, "grab", &[WVal::Int(1)], 5.0, |_| {})
            .unwrap()
            .outcome,
        "got"
    );
    assert!(!w.finished());
}

#[test]
fn give_up_counts_a_failure_and_ends_the_request() {
    let cfg = config(ONE_REQUEST);
    let mut w = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], 7);
    run_skill(&mut w, 0, "wait", &[WVal::Real(1.5)], 5.0, |_| {}).unwrap();
    let why = WVal::Text("door locked".into());
    let d = run_skill(&mut w, 0, "give_up", &[WVal::Int(1), why], 5.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "done");
    assert!(w.finished());
    let m = w.metrics();
    assert_eq!(m[7], ("failures".to_string(), 1.0));
    assert_eq!(w.status(), "served 0/1");
}

#[test]
fn grab_out_of_reach_misses() {
    let cfg = config(ONE_REQUEST);
    let mut w = world(&cfg, &[robot("r1", [4.2, 3.0, 0.0])], 7);
    run_skill(&mut w, 0, "wait", &[WVal::Real(1.5)], 5.0, |_| {}).unwrap();
    let d = run_skill(&mut w, 0, "grab", &[WVal::Int(1)], 5.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "missed");
    let d = run_skill(&mut w, 0, "grab", &[WVal::Int(2)], 5.0, |_| {}).unwrap();
    assert_eq!(d.outcome, "missed", "no such request yet");
}

#[test]
fn bad_calls_are_errors_naming_the_problem() {
    let cfg = config("");
    let mut w = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], 7);
    let e = w.start(0, "goto", &[room("attic")]).unwrap_err();
    assert!(e.contains("attic"), "{e}");
    let e = w.start(0, "fly", &[]).unwrap_err();
    assert!(e.contains("fly"), "{e}");
    let e = w.call(0, "path_cost", &[room("lab")]).unwrap_err();
    assert!(e.contains("2 arguments"), "{e}");
}

#[test]
fn functions_answer_from_the_route_table() {
    let cfg = config("");
    let w = world(&cfg, &[robot("r1", [6.4, 10.0, 0.0])], 7);
    let cost = |a: &str, b: &str| {
        w.call(0, "path_cost", &[room(a), room(b)])
            .unwrap()
            .as_f64()
            .unwrap()
    };
    let direct = ((20.2f64 - 6.4).powi(2) + (3.0f64 - 10.0).powi(2)).sqrt();
    let c = cost("mailroom", "office3");
    assert!(c > direct && c < 2.0 * direct, "{c}");
    assert!((cost("office3", "mailroom") - c).abs() < 1.0);
    assert_eq!(cost("lab", "lab"), 0.0);
    let t = w
        .call(0, "travel_time", &[room("mailroom"), room("office3")])
        .unwrap();
    assert!((t.as_f64().unwrap() - c / 0.6).abs() < 1e-9);
    let p = w
        .call(0, "door_open_prob", &[room("mailroom"), room("office3")])
        .unwrap();
    assert_eq!(p, WVal::Real(1.0), "doors never close by default");
    assert_eq!(w.call(0, "grasp_prob", &[]).unwrap(), WVal::Real(0.9));
}
