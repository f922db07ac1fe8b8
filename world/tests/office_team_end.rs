//! Three couriers run to the scenario's time limit and the run ends there: a program waiting
//! past the limit at the last step was once answered with that same instant forever, so the
//! run spun at full CPU and never returned. And the whole run serves every request: a courier
//! once stayed idle in office4's doorway, and another could never deliver there.

use readylog_world::bind::Observer;
use readylog_world::scenario::Scenario;
use std::path::Path;
use std::sync::mpsc;
use std::time::Duration;

struct Quiet;

impl Observer for Quiet {}

fn run_team(until: f64) -> Vec<(String, f64)> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/delivery/team.toml");
    let sc = Scenario::load(&p).unwrap_or_else(|e| panic!("{e}"));
    let out = match sc.run(None, Some(until), &mut Quiet) {
        Ok(r) => r.unwrap_or_else(|e| panic!("{e:?}")),
        Err(e) => panic!("{e:?}"),
    };
    out.metrics
}

fn metric(m: &[(String, f64)], name: &str) -> f64 {
    m.iter()
        .find(|x| x.0 == name)
        .map(|x| x.1)
        .unwrap_or(f64::NAN)
}

#[test]
fn a_three_courier_run_ends_at_its_time_limit() {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(metric(&run_team(20.0), "requests"));
    });
    // A hang guard, not a timing: the run takes well under a second of simulation work.
    let requests = rx
        .recv_timeout(Duration::from_secs(120))
        .expect("the three-courier run did not end at its 20 s limit");
    assert_eq!(requests, 2.0, "two requests arrive before 20 s");
}

#[test]
fn three_couriers_serve_all_twenty_requests_none_left_idle_in_a_doorway() {
    // Seed 1 (the scenario's): before couriers parked at the goal point when idle, courier2
    // waited in office4's doorway from 374 s and courier3 was stuck behind it to the end.
    let m = run_team(600.0);
    assert_eq!(metric(&m, "served"), 20.0, "{m:?}");
    assert_eq!(metric(&m, "collisions"), 0.0, "{m:?}");
}
