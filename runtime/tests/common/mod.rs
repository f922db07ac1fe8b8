//! Shared helpers: compile a program from a string and run a procedure on the symbolic
//! environment, collecting its events.

#![allow(
    dead_code,
    reason = "each test file uses a different subset of the helpers"
)]

use readylog_lang::check::{check, load};
use readylog_runtime::event::Event;
use readylog_runtime::ir::{Named, Program};
use readylog_runtime::symbolic::{Scheduled, Symbolic};
use readylog_runtime::{ActionCall, RunError, RunOptions, Runner, Summary, Value, act, compile};
use std::sync::Arc;

/// A compiled program with its sources.
pub struct Compiled {
    /// The IR.
    pub prog: Program,
    /// The file texts.
    pub sources: readylog_lang::SourceMap,
}

/// Loads, checks (asserting no diagnostics) and compiles `text`.
pub fn compile_str(text: &str) -> Compiled {
    let (loaded, diags) = load("test.rlg", text.to_string(), &mut |_| {
        Err("no imports".into())
    });
    assert!(diags.is_empty(), "load diagnostics: {diags:?}\n{text}");
    let (env, diags) = check(&loaded);
    assert!(diags.is_empty(), "check diagnostics: {diags:?}\n{text}");
    let prog = compile(&loaded, &env);
    Compiled {
        prog,
        sources: loaded.sources,
    }
}

/// An exogenous event `name(args)` at `time`.
pub fn exog(c: &Compiled, time: f64, name: &str, args: Vec<Value>) -> Scheduled {
    let Some(Named::Action(action)) = c.prog.names.get(name) else {
        panic!("no action `{name}`");
    };
    Scheduled {
        time,
        call: ActionCall {
            action: *action,
            args: Arc::from(args),
        },
    }
}

/// Runs `proc` with `seed` and the exogenous `schedule`; all events and the result.
pub fn run_with(
    c: &Compiled,
    proc: &str,
    seed: u64,
    schedule: Vec<Scheduled>,
) -> (Vec<Event>, Result<Summary, RunError>) {
    let proc = c.prog.proc_named(proc).expect("no such procedure");
    let state = act::initial_state(&c.prog).expect("initial state");
    let opts = RunOptions {
        until: 3600.0,
        max_steps: 100_000,
        seed,
    };
    let mut world = Symbolic::new(state.clone(), seed, schedule);
    let mut runner = Runner::new(&c.prog, &c.sources, proc, state, opts);
    let mut events = Vec::new();
    let r = runner.run(&mut world, &mut |e| events.push(e.clone()));
    (events, r)
}

/// Runs `main` of `program` with seed 1 and no exogenous events.
pub fn run_main(program: &str) -> (Vec<Event>, Result<Summary, RunError>) {
    run_with(&compile_str(program), "main", 1, Vec::new())
}

/// The action names (`move(east)`) and reports (`report: text`) of a run, in order.
pub fn trace_of(events: &[Event]) -> Vec<String> {
    events
        .iter()
        .filter_map(|e| match e {
            Event::Action { action, .. } => Some(action.clone()),
            Event::Report { text, .. } => Some(format!("report: {text}")),
            _ => None,
        })
        .collect()
}

/// Runs `main` (it must end normally) and checks its actions and reports.
#[track_caller]
pub fn assert_trace(program: &str, expected: &[&str]) {
    let (events, r) = run_main(program);
    if let Err(e) = &r {
        panic!("run failed: {}\nevents: {events:#?}", e.message);
    }
    assert_eq!(trace_of(&events), expected, "events: {events:#?}");
}

/// Runs `main`, which must fail; returns the error message.
#[track_caller]
pub fn run_err(program: &str) -> String {
    let (events, r) = run_main(program);
    match r {
        Ok(s) => panic!("expected a failure, got {s:?}\nevents: {events:#?}"),
        Err(e) => e.message,
    }
}
