//! Executing a `solve` policy re-checks its markers: a `test` that no longer holds in the
//! state the world reported breaks the policy, and `solve` plans again from there; a plan
//! made again that cannot succeed is a failure of the `solve`, not a plan waited on forever.

use readylog_runtime::event::Event;
use readylog_runtime::ir::Named;
use readylog_runtime::symbolic::Symbolic;
use readylog_runtime::{RunError, RunOptions, Runner, Value, act};

mod solve_common;
use solve_common::compiled_with_sources as compiled;

/// A program whose model believes the light is on; `body` is the body of its `solve`.
fn program(body: &str) -> String {
    format!(
        "sensed fluent light: bool = true
         fluent done: bool = false
         action look senses light;
         action go {{ effect {{ done := true; }} }}
         action idle {{ effect {{ }} }}
         reward = if done then 10 else 0;
         proc walk() {{ solve (horizon: 3) {{ {body} }} }}
         proc main() {{ walk(); }}"
    )
}

/// Runs `main` in a symbolic world where the light is really off; the events and the result.
fn run_with_light_off(text: &str) -> (Vec<Event>, Result<(), RunError>) {
    let (prog, sources) = compiled(text);
    let s0 = act::initial_state(&prog).unwrap();
    let Some(Named::Fluent(light)) = prog.names.get("light").copied() else {
        panic!("no light")
    };
    let mut truth = s0.clone();
    assert!(truth.set(&prog, light, &[], Value::Bool(false)));
    let mut env = Symbolic::new(truth, 1, Vec::new());
    let main = prog.proc_named("main").unwrap();
    let mut runner = Runner::new(&prog, &sources, main, s0, RunOptions::default());
    let mut events = Vec::new();
    let r = runner
        .run(&mut env, &mut |e| events.push(e.clone()))
        .map(|_| ());
    (events, r)
}

fn actions(events: &[Event]) -> Vec<String> {
    events
        .iter()
        .filter_map(|e| match e {
            Event::Action { action, .. } => Some(action.clone()),
            _ => None,
        })
        .collect()
}

fn replans(events: &[Event]) -> Vec<String> {
    events
        .iter()
        .filter_map(|e| match e {
            Event::Replan { reason, .. } => Some(reason.clone()),
            _ => None,
        })
        .collect()
}

#[test]
fn a_test_that_fails_when_executed_breaks_the_policy_and_solve_plans_again() {
    let (events, r) = run_with_light_off(&program("look; choose { test light; go; } or { idle; }"));
    r.unwrap();
    // Planned with the light on: look, then the test, then go. Looking finds it off, so the
    // test fails: the policy is broken there and the new plan idles instead of going.
    assert_eq!(actions(&events), ["look", "idle"], "{events:#?}");
    assert_eq!(
        replans(&events),
        ["a `test` the policy relies on no longer holds"]
    );
    let solves = events
        .iter()
        .filter(|e| matches!(e, Event::Solve { .. }))
        .count();
    assert_eq!(solves, 2, "{events:#?}");
}

#[test]
fn a_marker_that_still_holds_is_followed_without_planning_again() {
    let text = program("look; choose { test not light; idle; } or { go; }");
    let (events, r) = run_with_light_off(&text);
    r.unwrap();
    // Planned with the light on, the policy goes; nothing it relies on fails.
    assert_eq!(actions(&events), ["look", "go"], "{events:#?}");
    assert!(replans(&events).is_empty(), "{events:#?}");
}

#[test]
fn a_replanned_policy_that_cannot_succeed_fails_the_solve_naming_its_procedure() {
    let (events, r) = run_with_light_off(&program("look; test light; go;"));
    let e = r.expect_err("the solve fails");
    assert!(e.message.contains("`solve`"), "{e:?}");
    assert!(e.message.contains("success probability 0"), "{e:?}");
    assert_eq!(
        e.backtrace.last().map(String::as_str),
        Some("walk"),
        "{e:?}"
    );
    // The run stops at the broken policy instead of planning it again at every wake.
    let solves = events
        .iter()
        .filter(|e| matches!(e, Event::Solve { .. }))
        .count();
    assert_eq!(solves, 1, "{events:#?}");
    assert_eq!(actions(&events), ["look"], "{events:#?}");
}
