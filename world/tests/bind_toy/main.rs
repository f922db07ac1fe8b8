//! The binding on a toy world: skills, sensed values, world functions, exogenous events,
//! team-shared claims, determinism.

mod toy;

use readylog_runtime::event::Event;
use readylog_world::bind::{self, LoadError, Observer, RunLimits};
use readylog_world::model::Frame;
use readylog_world::model::WorldModel;
use readylog_world::params::SimParams;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use toy::Toy;

/// The events of a run; with a flag, sets it at the first frame at or after the time.
#[derive(Default)]
struct Log(Vec<String>, Option<(f64, Arc<AtomicBool>)>);

impl Observer for Log {
    fn event(&mut self, robot: &str, e: &Event) {
        self.0.push(format!("{robot} {}", e.to_json()));
    }

    fn frame(&mut self, f: &Frame) {
        if let Some((at, flag)) = &self.1 {
            if f.time >= *at {
                flag.store(true, Ordering::Relaxed);
            }
        }
    }
}

fn program() -> &'static Path {
    Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/bind_toy/courier.rlg"
    ))
}

fn run(
    n: usize,
    requests: Vec<(f64, i64, &'static str, &'static str)>,
    seed: u64,
) -> (Vec<(i64, String)>, Log, bind::Outcome) {
    run_until_cancelled(n, requests, seed, None)
}

/// [`run`], with the run's cancel flag set at the first frame at or after `cancel_at`.
fn run_until_cancelled(
    n: usize,
    requests: Vec<(f64, i64, &'static str, &'static str)>,
    seed: u64,
    cancel_at: Option<f64>,
) -> (Vec<(i64, String)>, Log, bind::Outcome) {
    let world = Toy::new(n, requests);
    let delivered = world.delivered.clone();
    let sig = world.signature();
    let robots = world
        .robot_names()
        .iter()
        .map(
            |name| match bind::load_program(program(), "main", name, "blue", &sig, "toy") {
                Ok(p) => p,
                Err(LoadError::Diagnostics(src, d)) => {
                    panic!(
                        "{}",
                        d.iter().map(|d| d.render(&src, false)).collect::<String>()
                    )
                }
                Err(LoadError::Message(m)) => panic!("{m}"),
            },
        )
        .collect();
    let limits = RunLimits {
        duration: 200.0,
        seed,
        max_steps: 100_000,
        clock: None,
        cancel: cancel_at.map(|_| Arc::new(AtomicBool::new(false))),
    };
    let mut log = Log(Vec::new(), cancel_at.zip(limits.cancel.clone()));
    let out = bind::run(
        Box::new(world),
        robots,
        SimParams::default(),
        limits,
        &mut log,
    )
    .unwrap();
    let d = delivered.lock().unwrap().clone();
    (d, log, out)
}

fn requests() -> Vec<(f64, i64, &'static str, &'static str)> {
    vec![
        (1.0, 1, "b", "c"),
        (1.0, 2, "c", "a"),
        (2.0, 3, "a", "b"),
        (5.0, 4, "b", "a"),
        (5.0, 5, "c", "b"),
    ]
}

#[test]
fn one_courier_serves_every_request_in_turn() {
    let (d, log, out) = run(1, requests(), 1);
    let mut served: Vec<i64> = d.iter().map(|x| x.0).collect();
    served.sort_unstable();
    assert_eq!(served, vec![1, 2, 3, 4, 5], "{:#?}", log.0);
    assert!(out.time < 200.0, "the world finished early: {}", out.time);
    for (_, end) in &out.ends {
        assert!(end.is_ok(), "{end:?}");
    }
}

#[test]
fn a_set_cancel_flag_stops_the_run_at_the_next_world_step() {
    let (d, _, out) = run_until_cancelled(1, requests(), 1, Some(3.0));
    assert!(out.interrupted);
    assert!((3.0..3.5).contains(&out.time), "stopped at {}", out.time);
    assert!(d.len() < 5, "not every request was served: {d:?}");
    let (_, _, whole) = run(1, requests(), 1);
    assert!(!whole.interrupted);
}

#[test]
fn three_couriers_serve_each_request_exactly_once() {
    let (d, log, _) = run(3, requests(), 1);
    let mut served: Vec<i64> = d.iter().map(|x| x.0).collect();
    served.sort_unstable();
    assert_eq!(served, vec![1, 2, 3, 4, 5], "{:#?}", log.0);
    let robots: std::collections::BTreeSet<&str> = d.iter().map(|x| x.1.as_str()).collect();
    assert!(robots.len() > 1, "the work was shared: {d:?}");
    if std::env::var("SHOW").is_ok() {
        eprintln!("{}", log.0.join("\n"));
    }
}

#[test]
fn the_same_seed_gives_the_same_events() {
    let (_, a, _) = run(3, requests(), 7);
    let (_, b, _) = run(3, requests(), 7);
    assert_eq!(a.0, b.0);
}

#[test]
fn a_world_that_lacks_a_declared_skill_is_a_diagnostic() {
    let world = Toy::new(1, vec![]);
    let mut sig = world.signature();
    sig.actions.retain(|a| a.name != "deliver");
    sig.functions.clear();
    match bind::load_program(program(), "main", "r1", "blue", &sig, "toy") {
        Err(LoadError::Diagnostics(src, d)) => {
            let text: String = d.iter().map(|d| d.render(&src, false)).collect();
            assert!(text.contains("E0123"), "{text}");
            assert!(text.contains("no skill `deliver`"), "{text}");
            assert!(text.contains("no function `path_cost`"), "{text}");
        }
        other => panic!("expected diagnostics, got {other:?}"),
    }
}

#[test]
fn one_robot_drives_the_world_without_threads() {
    use readylog_runtime::{RunOptions, Runner, act};
    use readylog_world::bind::SoloEnv;
    let world = Toy::new(1, requests());
    let delivered = world.delivered.clone();
    let sig = world.signature();
    let p = match bind::load_program(program(), "main", "r1", "blue", &sig, "toy") {
        Ok(p) => p,
        Err(e) => panic!("{e:?}"),
    };
    let mut env = SoloEnv::new(Box::new(world), 0, SimParams::default(), &p.prog);
    let mut state = act::initial_state(&p.prog).unwrap();
    env.sense_into(&p.prog, &mut state).unwrap();
    let opts = RunOptions {
        until: 100.0,
        max_steps: 100_000,
        seed: 1,
    };
    let mut runner = Runner::new(&p.prog, &p.sources, p.proc, state, opts);
    let s = runner.run(&mut env, &mut |_| {}).unwrap();
    assert_eq!(s.ended, "time limit");
    let mut served: Vec<i64> = delivered.lock().unwrap().iter().map(|x| x.0).collect();
    served.sort_unstable();
    assert_eq!(served, vec![1, 2, 3, 4, 5]);
    assert!(env.world().status().starts_with("delivered 5"));
}
