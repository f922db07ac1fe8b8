//! Three couriers run to the scenario's time limit and the run ends there: a program waiting
//! past the limit at the last step was once answered with that same instant forever, so the
//! run spun at full CPU and never returned.

use readylog_world::bind::Observer;
use readylog_world::scenario::Scenario;
use std::path::Path;
use std::sync::mpsc;
use std::time::Duration;

struct Quiet;

impl Observer for Quiet {}

fn run_team(until: f64) -> f64 {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../programs/delivery/team.toml");
    let sc = Scenario::load(&p).unwrap_or_else(|e| panic!("{e}"));
    let out = match sc.run(None, Some(until), &mut Quiet) {
        Ok(r) => r.unwrap_or_else(|e| panic!("{e:?}")),
        Err(e) => panic!("{e:?}"),
    };
    out.metrics
        .iter()
        .find(|m| m.0 == "requests")
        .map(|m| m.1)
        .unwrap_or(f64::NAN)
}

#[test]
fn a_three_courier_run_ends_at_its_time_limit() {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(run_team(20.0));
    });
    // A hang guard, not a timing: the run takes well under a second of simulation work.
    let requests = rx
        .recv_timeout(Duration::from_secs(120))
        .expect("the three-courier run did not end at its 20 s limit");
    assert_eq!(requests, 2.0, "two requests arrive before 20 s");
}
