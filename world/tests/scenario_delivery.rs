//! The shipped delivery scenarios end to end through the library: every request served once,
//! no collisions; with two wheeled couriers, and with a drone and a wheeled courier.

use readylog_runtime::event::Event;
use readylog_world::bind::Observer;
use readylog_world::model::Frame;
use readylog_world::scenario::Scenario;
use std::path::Path;

#[derive(Default)]
struct Log {
    lines: Vec<String>,
    frames: usize,
}

impl Observer for Log {
    fn event(&mut self, robot: &str, e: &Event) {
        self.lines.push(format!("{robot} {}", e.text()));
    }
    fn frame(&mut self, _f: &Frame) {
        self.frames += 1;
    }
}

fn scenario(name: &str) -> Scenario {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../programs/delivery")
        .join(name);
    Scenario::load(&p).unwrap_or_else(|e| panic!("{e}"))
}

fn metric(m: &[(String, f64)], name: &str) -> f64 {
    m.iter()
        .find(|x| x.0 == name)
        .map(|x| x.1)
        .unwrap_or(f64::NAN)
}

#[test]
fn the_default_delivery_scenario_serves_every_request() {
    serves_every_request("delivery.toml");
}

#[test]
fn the_drone_scenario_serves_every_request() {
    serves_every_request("drone.toml");
}

fn serves_every_request(file: &str) {
    let sc = scenario(file);
    let mut log = Log::default();
    let out = match sc.run(None, None, &mut log) {
        Ok(r) => r.unwrap(),
        Err(e) => panic!("{e:?}"),
    };
    if std::env::var("SHOW").is_ok() {
        eprintln!("{}", log.lines.join("\n"));
        eprintln!("{:?}", out.metrics);
    }
    for (r, end) in &out.ends {
        assert!(end.is_ok(), "{r}: {end:?}\n{}", log.lines.join("\n"));
    }
    assert_eq!(
        metric(&out.metrics, "served_ratio"),
        1.0,
        "{:?}\n{}",
        out.metrics,
        log.lines.join("\n")
    );
    assert_eq!(metric(&out.metrics, "collisions"), 0.0, "{:?}", out.metrics);
    assert!(log.frames > 10);
}
