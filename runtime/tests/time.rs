//! Time holds at run time: durations are finite numbers, a `wait_for` that can never end is
//! an error (with or without a time limit), and time that stands still while a `wait_for`
//! waits is an error naming the action that takes no time.

mod common;
use common::{compile_str, exog, run_err, run_with, trace_of};
use readylog_runtime::symbolic::Symbolic;
use readylog_runtime::{RunOptions, Runner, act};

/// Runs `main` with the time limit `until`; the error message, if it fails.
fn run_until(program: &str, until: f64) -> Result<Vec<String>, String> {
    let c = compile_str(program);
    let state = act::initial_state(&c.prog).unwrap();
    let main = c.prog.proc_named("main").unwrap();
    let opts = RunOptions {
        until,
        ..RunOptions::default()
    };
    let mut world = Symbolic::new(state.clone(), 1, Vec::new());
    let mut runner = Runner::new(&c.prog, &c.sources, main, state, opts);
    let mut events = Vec::new();
    let r = runner.run(&mut world, &mut |e| events.push(e.clone()));
    r.map(|_| trace_of(&events)).map_err(|e| e.message)
}

#[test]
fn an_infinite_or_nan_duration_is_an_error_naming_the_action() {
    for (d, what) in [
        ("1.0 / z", "is infinite (inf)"),
        ("z / z", "is not a number (NaN)"),
        ("z - 2.0", "is negative (-2)"),
    ] {
        let p = format!(
            "fluent z: real = 0.0\naction slow {{ duration {d}; }}\nproc main() {{ slow; }}"
        );
        for until in [3600.0, f64::INFINITY] {
            let msg = run_until(&p, until).unwrap_err();
            assert_eq!(msg, format!("the duration of `slow` {what}"), "{d}");
        }
    }
}

#[test]
fn a_wait_for_that_nothing_can_change_is_an_error_with_or_without_a_time_limit() {
    for p in [
        "fluent n: int = 0\nproc main() { wait_for n > 0; }",
        // A continuous fluent that does not move cannot end it either.
        "continuous fluent x: real = 0.0\nproc main() { wait_for x > 1.0; }",
        "continuous fluent x: real = 0.0\naction stop { effect { x := linear(2.0, 0.0); } }\n\
         proc main() { stop; wait_for x > 3.0; }",
    ] {
        for until in [10.0, f64::INFINITY] {
            let msg = run_until(p, until).unwrap_err();
            assert!(
                msg.starts_with("no legal execution: the `wait_for` can never become true"),
                "{p} until {until}: {msg}"
            );
        }
    }
}

#[test]
fn a_wait_for_that_time_or_an_event_can_end_still_waits() {
    // Time: `now`, and a moving continuous fluent.
    let late = "continuous fluent x: real = 0.0\naction go { effect { x := linear(0.0, 1.0); } }\n\
                proc main() { go; wait_for x >= 20.0; report now; }";
    assert_eq!(
        run_until(late, f64::INFINITY).unwrap(),
        ["go", "report: 20.0"]
    );
    // Past the time limit the run ends there, as before.
    assert_eq!(run_until(late, 10.0).unwrap(), ["go"]);
    // Moving away forever: with a time limit the run ends at it; without one, an error.
    let away = late.replace("linear(0.0, 1.0)", "linear(0.0, -1.0)");
    assert_eq!(run_until(&away, 10.0).unwrap(), ["go"]);
    let msg = run_until(&away, f64::INFINITY).unwrap_err();
    assert!(
        msg.contains("`--until inf` gives the run no time limit"),
        "{msg}"
    );
    // An exogenous event due.
    let p = "fluent n: int = 0\nexogenous action bump { effect { n := n + 1; } }\n\
             proc main() { wait_for n > 0; report now; }";
    let c = compile_str(p);
    let (events, r) = run_with(&c, "main", 1, vec![exog(&c, 4.0, "bump", vec![])]);
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(trace_of(&events), ["report: 4.0"]);
}

#[test]
fn time_standing_still_beside_a_wait_is_an_error_naming_the_action() {
    let p = "fluent n: int = 0\naction tick { duration 0.0; effect { n := n + 1; } }\n\
             proc main() { conc { wait_for now >= 5.0; } and { loop { tick; } } }";
    for until in [3600.0, f64::INFINITY] {
        let msg = run_until(p, until).unwrap_err();
        assert_eq!(
            msg,
            "time stands still: more than 100000 steps at t = 0.0 while a `wait_for` waits; \
             the last action done, `tick`, takes no time"
        );
    }
    // With a duration, time passes and the wait ends.
    let timed = p
        .replace("duration 0.0", "duration 1.0")
        .replace("loop { tick; }", "while n < 8 { tick; }");
    assert_eq!(run_until(&timed, 3600.0).unwrap().len(), 8);
    // Many instantaneous actions without a wait are not this error.
    let busy = "fluent n: int = 0\naction tick { effect { n := n + 1; } }\n\
                proc main() { while n < 150000 { tick; } report n; }";
    let msg = run_err(busy);
    assert!(msg.contains("budget of 100000 steps"), "{msg}");
}
