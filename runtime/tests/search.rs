//! `search`: lookahead with backtracking, then monitored execution with replanning.

mod common;
use common::{assert_trace, compile_str, exog, run_err, run_main, run_with, trace_of};
use readylog_runtime::event::Event;

#[test]
fn star_inside_search_finds_the_number_of_iterations() {
    let p = |goal: u32| {
        format!(
            "domain Cell = 1..6
             fluent at: Cell = 1
             action right {{ requires at < 6; effect {{ at := at + 1; }} }}
             proc main() {{ search {{ star {{ right; }} test at == {goal}; }} report at; }}"
        )
    };
    assert_trace(&p(4), &["right", "right", "right", "report: 4"]);
}

#[test]
fn star_inside_search_may_take_zero_iterations() {
    let p = "domain Cell = 1..6
             fluent at: Cell = 1
             action right { requires at < 6; effect { at := at + 1; } }
             proc main() { search { star { right; } test at == 1; } report at; }";
    // Zero iterations: search must explore "end here" too.
    assert_trace(p, &["report: 1"]);
}

#[test]
fn star_online_overshoots_and_the_test_blocks() {
    // Online (no search) star runs to the end and the test fails.
    let msg = run_err(
        "domain Cell = 1..6
         fluent at: Cell = 1
         action right { requires at < 6; effect { at := at + 1; } }
         proc main() { star { right; } test at == 4; }",
    );
    assert!(msg.starts_with("no legal execution"), "{msg}");
}

#[test]
fn while_inside_search_backtracks_out_of_dead_ends_without_looping() {
    // The first choice (left) leads away from the goal; moves undo each other, so only the
    // visited set keeps the search finite.
    assert_trace(
        "domain Cell = 1..5
         fluent at: Cell = 3
         action left { requires at > 1; effect { at := at - 1; } }
         action right { requires at < 5; effect { at := at + 1; } }
         proc main() { search { while at != 5 { choose { left; } or { right; } } } }",
        // From 3: left to 2, left to 1 (right to 2 again is cut: visited), back at 2 right
        // to 3 is cut too (the loop at 3 is the configuration the search started from: a
        // remainder has one form), so back at 3 it goes right, right.
        &["right", "right"],
    );
}

#[test]
fn backtracking_crosses_procedure_calls() {
    // DFS order: inc inc inc (3), inc inc add2 (4), inc add2 inc (4), inc add2 add2 (5).
    assert_trace(
        "fluent n: int = 0
         action inc { effect { n := n + 1; } }
         action add2 { effect { n := n + 2; } }
         proc one() { choose { inc; } or { add2; } }
         proc walk(k: int) { if k > 0 { one(); walk(k - 1); } }
         proc main() { search { walk(3); test n == 5; } }",
        &["inc", "add2", "add2"],
    );
    // A pick inside a procedure, decided by a test after the call returns.
    assert_trace(
        "domain Dir = { north, east, south, west }
         fluent heading: Dir = north
         action face(d: Dir) { effect { heading := d; } }
         proc turn() { pick d in Dir { face(d); } }
         proc main() { search { turn(); test heading == south; } }",
        &["face(south)"],
    );
}

#[test]
fn prob_inside_search_explores_both_branches() {
    for first_good in [true, false] {
        let (a, b) = if first_good {
            ("good", "bad")
        } else {
            ("bad", "good")
        };
        let text = format!(
            "fluent ok: bool = false
             action good {{ effect {{ ok := true; }} }}
             action bad {{ }}
             proc main() {{ search {{ prob 0.5 {{ {a}; }} else {{ {b}; }} test ok; }} }}"
        );
        // Whatever the coin, the plan takes the branch that reaches the goal.
        let c = compile_str(&text);
        for seed in 0..4 {
            let (events, r) = run_with(&c, "main", seed, vec![]);
            r.unwrap_or_else(|e| panic!("{}: {events:#?}", e.message));
            assert_eq!(trace_of(&events), ["good"], "{a}/{b} seed {seed}");
        }
    }
}

#[test]
fn search_without_a_plan_has_no_legal_execution() {
    let msg = run_err(
        "fluent n: int = 0
         action inc { requires n < 3; effect { n := n + 1; } }
         proc main() { search { star { inc; } test n == 7; } }",
    );
    assert!(msg.starts_with("no legal execution"), "{msg}");
}

#[test]
fn search_budget_exhaustion_is_an_error_naming_the_budget() {
    let msg = run_err(
        "fluent n: int = 0
         action inc { effect { n := n + 1; } }
         proc main() { search (budget: 10) { while n < 100 { inc; } } }",
    );
    assert!(msg.contains("budget"), "{msg}");
    assert!(msg.contains("10"), "{msg}");
}

const DOOR: &str = "
domain Cell = 1..5
fluent at: Cell = 1
fluent door: bool = true
exogenous action close_door { effect { door := false; } }
action right { requires at < 5 and (at != 3 or door); duration 1; effect { at := at + 1; } }
action open_door { requires not door; effect { door := true; } }
proc main() {
  search { while at < 5 { choose { right; } or { open_door; } } }
  report \"at \", at;
}
";

#[test]
fn an_exogenous_event_invalidating_the_plan_causes_a_replan() {
    let c = compile_str(DOOR);
    // The door closes while the second right is in flight; the planned third right
    // (from 3) is then impossible.
    let (events, r) = run_with(&c, "main", 1, vec![exog(&c, 1.5, "close_door", vec![])]);
    r.unwrap_or_else(|e| panic!("{}: {events:#?}", e.message));
    assert!(
        events.iter().any(|e| matches!(e, Event::Replan { .. })),
        "{events:#?}"
    );
    assert_eq!(
        trace_of(&events),
        [
            "right",
            "right",
            "open_door",
            "right",
            "right",
            "report: at 5"
        ]
    );
}

#[test]
fn a_plan_of_durative_actions_without_events_needs_no_replan() {
    let c = compile_str(DOOR);
    let (events, r) = run_with(&c, "main", 1, vec![]);
    r.unwrap_or_else(|e| panic!("{}: {events:#?}", e.message));
    assert!(
        !events.iter().any(|e| matches!(e, Event::Replan { .. })),
        "{events:#?}"
    );
    assert_eq!(
        trace_of(&events),
        ["right", "right", "right", "right", "report: at 5"]
    );
    let plans = events
        .iter()
        .filter(|e| matches!(e, Event::Plan { .. }))
        .count();
    assert_eq!(plans, 1, "{events:#?}");
}

#[test]
fn blocks_world_from_the_reference_reaches_its_goal() {
    let (events, r) = run_main(
        "domain Block = { a, b, c }
         fluent on(x: Block): Block? = none
         init on(c) = a;
         fn clear(x: Block): bool = not (exists y in Block: on(y) == x)
         fn goal(): bool = on(a) == b and on(b) == c
         action move(x: Block, y: Block) {
           requires x != y and clear(x) and clear(y);
           effect { on(x) := y; }
         }
         action to_table(x: Block) { requires clear(x) and on(x) != none; effect { on(x) := none; } }
         proc main() {
           search (budget: 5000) {
             while not goal() {
               pick x in Block { choose { pick y in Block { move(x, y); } } or { to_table(x); } }
             }
           }
           if goal() { report \"done\"; }
         }",
    );
    r.unwrap_or_else(|e| panic!("{}: {events:#?}", e.message));
    let trace = trace_of(&events);
    assert_eq!(
        trace.last().map(String::as_str),
        Some("report: done"),
        "{trace:?}"
    );
}
