//! Integer-range domains hold at run time: fluent values, arguments, results and initial
//! values outside their domain are run-time errors naming what did it, online and in `solve`.

mod common;
use common::{compile_str, exog, run_err, run_with, trace_of};

const FLOORS: &str = "
domain Floor = 1..3
fluent at: Floor = 1
fluent calls: int = 0
";

fn floors(body: &str) -> String {
    format!("{FLOORS}\n{body}")
}

#[test]
fn an_effect_walking_past_the_range_names_the_action_the_fluent_and_the_value() {
    let p = floors("action up { effect { at := at + 1; } }\nproc main() { up; up; up; }");
    let c = compile_str(&p);
    let (events, r) = run_with(&c, "main", 1, Vec::new());
    assert_eq!(trace_of(&events), ["up", "up"]);
    let msg = r.unwrap_err().message;
    assert_eq!(
        msg,
        "`up` sets `at` to 4, outside its domain `Floor` (1..3)"
    );
}

#[test]
fn an_optional_of_a_range_takes_none_but_not_an_integer_outside() {
    let p = floors(
        "fluent target: Floor? = none\naction aim(k: int) { effect { target := k; } }\n\
         action clear { effect { target := none; } }\n\
         proc main() { aim(2); clear; aim(calls - 1); }",
    );
    let msg = run_err(&p);
    assert_eq!(
        msg,
        "`aim` sets `target` to -1, outside its domain `Floor` (1..3)"
    );
}

#[test]
fn sparse_fluents_conditional_and_for_effects_are_checked() {
    // A fluent with an `int` parameter is stored sparsely; a `for` effect goes through the
    // effects interpreter, an `if` effect through the compiled code.
    let p = floors(
        "fluent slot(k: int): Floor = 1\ndomain Two = 1..2\n\
         action fill(k: int) { effect { slot(k) := k; } }\n\
         action each { effect { for i in Two { slot(i) := i * 2; } } }\n\
         action maybe { effect { if calls == 0 { at := calls; } } }\n\
         proc main() { fill(3); fill(5); }\nproc loops() { each; }\nproc cond() { maybe; }",
    );
    assert_eq!(
        run_err(&p),
        "`fill` sets `slot` to 5, outside its domain `Floor` (1..3)"
    );
    let c = compile_str(&p);
    let (_, r) = run_with(&c, "loops", 1, Vec::new());
    let msg = r.unwrap_err().message;
    assert_eq!(
        msg,
        "`each` sets `slot` to 4, outside its domain `Floor` (1..3)"
    );
    let (_, r) = run_with(&c, "cond", 1, Vec::new());
    let msg = r.unwrap_err().message;
    assert_eq!(
        msg,
        "`maybe` sets `at` to 0, outside its domain `Floor` (1..3)"
    );
}

#[test]
fn arguments_of_actions_procedures_and_functions_must_fit_their_domains() {
    let p = floors(
        "action go(f: Floor) { effect { at := f; } }\nfn above(): int = at + 3\n\
         proc visit(f: Floor) { go(f); }\nfn lit(f: Floor): bool = f > 1\n\
         proc main() { go(above()); }\nproc by_proc() { visit(above()); }\n\
         proc by_fn() { if lit(above()) { go(2); } }\nproc fine() { go(above() - 1); }",
    );
    let c = compile_str(&p);
    let err = |proc: &str| run_with(&c, proc, 1, Vec::new()).1.unwrap_err();
    let e = err("main");
    assert_eq!(
        e.message,
        "action `go` is called with `f` = 4, outside its domain `Floor` (1..3)"
    );
    assert!(e.loc.is_some(), "the place of the call");
    assert_eq!(
        err("by_proc").message,
        "procedure `visit` is called with `f` = 4, outside its domain `Floor` (1..3)"
    );
    assert_eq!(
        err("by_fn").message,
        "function `lit` is called with `f` = 4, outside its domain `Floor` (1..3)"
    );
    let (events, r) = run_with(&c, "fine", 1, Vec::new());
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(trace_of(&events), ["go(3)"]);
}

#[test]
fn a_function_result_and_an_initial_value_outside_their_domain_are_errors() {
    let p = floors("fn next(): Floor = at + 5\nproc main() { report next(); }");
    assert_eq!(
        run_err(&p),
        "`next` returns 6, outside its domain `Floor` (1..3)"
    );
    let c = compile_str(&floors(
        "fluent base: int = 7\nfluent start: Floor = base\nproc main() { }",
    ));
    let e = readylog_runtime::act::initial_state(&c.prog).unwrap_err();
    assert_eq!(
        e.message,
        "the initial value of `start` is 7, outside its domain `Floor` (1..3)"
    );
}

#[test]
fn an_exogenous_effect_outside_the_range_names_the_event() {
    let p = floors(
        "exogenous action jump(k: int) { effect { at := at + k; } }\n\
         proc main() { wait_for calls > 0; }",
    );
    let c = compile_str(&p);
    let ev = exog(&c, 1.0, "jump", vec![readylog_runtime::Value::Int(9)]);
    let (_, r) = run_with(&c, "main", 1, vec![ev]);
    let msg = r.unwrap_err().message;
    assert_eq!(
        msg,
        "`jump` sets `at` to 10, outside its domain `Floor` (1..3)"
    );
}

#[test]
fn solve_reports_an_effect_outside_the_range_too() {
    let p = floors(
        "action up { effect { at := at + 1; } }\nreward = at;\n\
         proc main() { solve (horizon: 3) { loop { up; } } }",
    );
    let msg = run_err(&p);
    assert!(
        msg.contains("`up` sets `at` to 4, outside its domain `Floor` (1..3)"),
        "{msg}"
    );
}
