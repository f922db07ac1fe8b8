//! Executing `solve` policies online: the mean return over seeds agrees with the planned
//! value, and a world that deviates from every expected outcome makes `solve` plan again.

use readylog_runtime::env::{ActionCall, Environment, Report, Signature};
use readylog_runtime::eval::Ctx;
use readylog_runtime::event::Event;
use readylog_runtime::ir::{Named, Program};
use readylog_runtime::symbolic::{Scheduled, Symbolic};
use readylog_runtime::{RunError, RunOptions, Runner, State, Value, act};
use std::sync::Arc;

const DELIVERY: &str = include_str!("../../programs/classic/grid_delivery.rlg");

mod solve_common;
use solve_common::compiled_with_sources as compiled;

/// The symbolic world, recording its true state after every completed action.
struct Recording {
    inner: Symbolic,
    states: Vec<State>,
}

impl Environment for Recording {
    fn signature(&self) -> Signature {
        self.inner.signature()
    }
    fn now(&self) -> f64 {
        self.inner.now()
    }
    fn start(&mut self, prog: &Program, state: &State, call: &ActionCall) -> Result<(), RunError> {
        self.inner.start(prog, state, call)
    }
    fn advance(
        &mut self,
        prog: &Program,
        state: &State,
        until: Option<f64>,
    ) -> Result<Vec<Report>, RunError> {
        let r = self.inner.advance(prog, state, until)?;
        if r.iter().any(|x| matches!(x, Report::Done { .. })) {
            self.states.push(self.inner.truth().clone());
        }
        Ok(r)
    }
    fn halt(&mut self) -> Result<(), RunError> {
        self.inner.halt()
    }
    fn next_event(&self) -> Option<f64> {
        self.inner.next_event()
    }
}

fn reward(prog: &Program, s: &State) -> f64 {
    let (_, r) = prog.reward.as_ref().expect("a reward");
    Ctx::new(prog, s)
        .eval(r, &mut Vec::new())
        .unwrap()
        .as_f64()
        .unwrap()
}

/// The return of one online run of `main` (a `solve` of horizon 8), and the planned value.
fn one_run(prog: &Program, sources: &readylog_lang::SourceMap, seed: u64) -> (f64, f64) {
    let s0 = act::initial_state(prog).unwrap();
    let mut env = Recording {
        inner: Symbolic::new(s0.clone(), seed, Vec::new()),
        states: Vec::new(),
    };
    let main = prog.proc_named("main").unwrap();
    let mut runner = Runner::new(
        prog,
        sources,
        main,
        s0.clone(),
        RunOptions {
            seed,
            ..RunOptions::default()
        },
    );
    let mut planned = f64::NAN;
    runner
        .run(&mut env, &mut |e| {
            if let Event::Solve { value, .. } = e {
                if planned.is_nan() {
                    planned = *value;
                }
            }
        })
        .unwrap();
    let ret = reward(prog, &s0) + env.states.iter().map(|s| reward(prog, s)).sum::<f64>();
    (ret, planned)
}

/// Runs seeds `1..=n`; asserts every run planned the same value and that the mean return is
/// within 4 standard errors of it. Returns (mean, planned, standard error).
fn mean_return_agrees(n: u64) -> (f64, f64, f64) {
    let (prog, sources) = compiled(DELIVERY);
    let runs: Vec<(f64, f64)> = (1..=n).map(|seed| one_run(&prog, &sources, seed)).collect();
    let planned = runs[0].1;
    assert!(
        runs.iter().all(|r| r.1.to_bits() == planned.to_bits()),
        "every run plans the same value"
    );
    let n = runs.len() as f64;
    let mean = runs.iter().map(|r| r.0).sum::<f64>() / n;
    let var = runs.iter().map(|r| (r.0 - mean).powi(2)).sum::<f64>() / (n - 1.0);
    let se = (var / n).sqrt();
    assert!(
        (mean - planned).abs() < 4.0 * se + 1e-9,
        "mean return {mean} vs planned {planned} (standard error {se})"
    );
    (mean, planned, se)
}

#[test]
fn mean_return_over_200_seeds_agrees_with_the_planned_value() {
    mean_return_agrees(200);
}

/// The long version, for a release build:
/// `cargo test --release -p readylog-runtime --test solve_online -- --ignored --nocapture`.
#[test]
#[ignore = "10,000 online runs; run in release with --ignored"]
fn mean_return_over_10000_seeds_agrees_with_the_planned_value() {
    let (mean, planned, se) = mean_return_agrees(10_000);
    eprintln!("10,000 seeds: mean return {mean}, planned value {planned}, standard error {se}");
}

#[test]
fn an_exogenous_event_breaks_the_policy_and_solve_plans_again() {
    let text = DELIVERY.replace(
        "action drop {",
        "exogenous action parcel_moved(x: Coord, y: Coord) { effect { px := x; py := y; } }\ndomain Coord = 1..4\naction drop {",
    )
    .replace("action pickup {", "action pickup {\n  duration 1.0;")
    .replace("action move(d: Dir) {", "action move(d: Dir) {\n  duration 1.0;");
    let (prog, sources) = compiled(&text);
    let Some(Named::Action(a)) = prog.names.get("parcel_moved").copied() else {
        panic!()
    };
    let ev = Scheduled {
        time: 0.5,
        call: ActionCall {
            action: a,
            args: Arc::from(vec![Value::Int(1), Value::Int(2)]),
        },
    };
    let s0 = act::initial_state(&prog).unwrap();
    let mut env = Symbolic::new(s0.clone(), 1, vec![ev]);
    let main = prog.proc_named("main").unwrap();
    let mut runner = Runner::new(&prog, &sources, main, s0, RunOptions::default());
    let mut events = Vec::new();
    runner
        .run(&mut env, &mut |e| events.push(e.clone()))
        .unwrap();
    let solves = events
        .iter()
        .filter(|e| matches!(e, Event::Solve { .. }))
        .count();
    let replans = events
        .iter()
        .filter(|e| matches!(e, Event::Replan { .. }))
        .count();
    assert!(replans >= 1 && solves >= 2, "{events:#?}");
    assert!(
        events
            .iter()
            .any(|e| matches!(e, Event::Action { action, .. } if action == "pickup"))
    );
}

#[test]
fn a_report_in_the_body_of_solve_is_made_when_the_policy_reaches_it() {
    let text = "
fluent n: int = 0
action inc { effect { n := n + 1; } }
reward = n;
proc main() {
  solve (horizon: 2) {
    inc;
    report \"after one\", n;
    inc;
  }
  report \"done\", n;
}";
    let (prog, sources) = compiled(text);
    let s0 = act::initial_state(&prog).unwrap();
    let mut env = Symbolic::new(s0.clone(), 1, Vec::new());
    let main = prog.proc_named("main").unwrap();
    let mut runner = Runner::new(&prog, &sources, main, s0, RunOptions::default());
    let mut seen = Vec::new();
    runner
        .run(&mut env, &mut |e| match e {
            Event::Action { action, .. } => seen.push(action.clone()),
            Event::Report { text, .. } => seen.push(text.clone()),
            _ => {}
        })
        .unwrap();
    assert_eq!(seen, ["inc", "after one 1", "inc", "done 2"]);
}

/// The delivery program with a parcel that an exogenous event moves at `times`, planned with
/// `opts` added to its `solve`: the events of the run, or its error.
fn moved_parcel_run(times: &[f64], opts: &str) -> Result<Vec<Event>, RunError> {
    moved_parcel_runner(times, opts).map(|(events, _)| events)
}

/// [`moved_parcel_run`], with the number of plans the run made.
fn moved_parcel_runner(times: &[f64], opts: &str) -> Result<(Vec<Event>, u64), RunError> {
    let text = DELIVERY
        .replace(
            "action drop {",
            "exogenous action parcel_moved(x: Coord, y: Coord) { effect { px := x; py := y; } }\ndomain Coord = 1..4\naction drop {",
        )
        .replace("action pickup {", "action pickup {\n  duration 1.0;")
        .replace("action move(d: Dir) {", "action move(d: Dir) {\n  duration 1.0;")
        .replace("solve (horizon: 8)", &format!("solve (horizon: 8{opts})"));
    let (prog, sources) = compiled(&text);
    let Some(Named::Action(a)) = prog.names.get("parcel_moved").copied() else {
        panic!()
    };
    let spots = [(1, 2), (2, 1), (1, 3), (3, 1)];
    let evs = times
        .iter()
        .zip(spots.iter().cycle())
        .map(|(t, (x, y))| Scheduled {
            time: *t,
            call: ActionCall {
                action: a,
                args: Arc::from(vec![Value::Int(*x), Value::Int(*y)]),
            },
        })
        .collect();
    let s0 = act::initial_state(&prog).unwrap();
    let mut env = Symbolic::new(s0.clone(), 1, evs);
    let main = prog.proc_named("main").unwrap();
    let mut runner = Runner::new(&prog, &sources, main, s0, RunOptions::default());
    let mut events = Vec::new();
    runner.run(&mut env, &mut |e| events.push(e.clone()))?;
    Ok((events, runner.semantics().plans_made()))
}

#[test]
fn a_break_found_while_an_action_is_halted_is_planned_once() {
    // Each moved parcel halts the action under way; the check for preemption plans again,
    // and the next step follows that plan instead of planning once more.
    let (events, plans) = moved_parcel_runner(&[0.5, 1.5, 2.5], "").unwrap();
    let halted = events
        .iter()
        .filter(|e| matches!(e, Event::Halted { .. }))
        .count();
    let solves = events
        .iter()
        .filter(|e| matches!(e, Event::Solve { .. }))
        .count();
    assert!(halted >= 2, "{events:#?}");
    // Four plans are reported (the first, and three made again). One more is made at 0.5 s
    // only to look: the event does not preempt the first action, so nothing follows it.
    // Were the halted breaks planned twice, there would be seven.
    assert_eq!(solves, 4, "{events:#?}");
    assert_eq!(plans, 5);
}

#[test]
fn planning_again_is_bounded_by_the_replanning_budget() {
    let times = [0.5, 1.5, 2.5];
    let replans = |events: &[Event]| {
        events
            .iter()
            .filter(|e| matches!(e, Event::Replan { .. }))
            .count()
    };
    // Within the default budget every break is planned again.
    let events = moved_parcel_run(&times, "").unwrap();
    assert_eq!(replans(&events), 3, "{events:#?}");
    // With a budget of two, the third break fails the `solve`, saying why.
    let err = moved_parcel_run(&times, ", replans: 2").unwrap_err();
    assert!(
        err.message.contains("replanning budget of 2 is used up")
            && err.message.contains("differs from every outcome"),
        "{err:?}"
    );
    assert!(moved_parcel_run(&times[..2], ", replans: 2").is_ok());
}
