//! Trans/Final per construct, online, against hand-computed traces.

mod common;
use common::{assert_trace, run_err};

const COUNTER: &str = "
domain Dir = { north, east, south, west }
fluent n: int = 0
action inc { effect { n := n + 1; } }
action dec { requires n > 0; effect { n := n - 1; } }
action go(d: Dir) { }
action say(k: int) { }
";

fn with_counter(body: &str) -> String {
    format!("{COUNTER}\n{body}")
}

#[test]
fn sequence_runs_in_order() {
    assert_trace(
        &with_counter("proc main() { go(east); inc; go(north); }"),
        &["go(east)", "inc", "go(north)"],
    );
}

#[test]
fn test_passes_silently_and_blocks_when_false() {
    assert_trace(
        &with_counter("proc main() { inc; test n == 1; go(west); }"),
        &["inc", "go(west)"],
    );
    let msg = run_err(&with_counter("proc main() { inc; test n == 2; go(west); }"));
    assert!(msg.starts_with("no legal execution"), "{msg}");
}

#[test]
fn if_else_if_chain_selects_by_the_current_state() {
    let p = |n0: i32| {
        with_counter(&format!(
            "proc main() {{ while n < {n0} {{ inc; }} \
             if n > 5 {{ say(3); }} else if n > 2 {{ say(2); }} else {{ say(1); }} }}"
        ))
    };
    assert_trace(&p(1), &["inc", "say(1)"]);
    assert_trace(&p(3), &["inc", "inc", "inc", "say(2)"]);
    assert_trace(&p(6), &["inc", "inc", "inc", "inc", "inc", "inc", "say(3)"]);
    // No else: nil.
    assert_trace(
        &with_counter("proc main() { if n > 0 { say(1); } say(2); }"),
        &["say(2)"],
    );
}

#[test]
fn while_reevaluates_its_condition() {
    assert_trace(
        &with_counter("proc main() { while n < 3 { inc; go(south); } say(n); }"),
        &[
            "inc",
            "go(south)",
            "inc",
            "go(south)",
            "inc",
            "go(south)",
            "say(3)",
        ],
    );
    // A while whose condition is false at the start is final.
    assert_trace(
        &with_counter("proc main() { while n > 0 { dec; } say(0); }"),
        &["say(0)"],
    );
}

#[test]
fn loop_with_a_test_exit_ends_when_its_body_is_final() {
    // The body is final once n >= 3 (the `if` selects the empty else), so the loop is.
    assert_trace(
        &with_counter("proc main() { loop { if n < 3 { inc; } } say(n); }"),
        &["inc", "inc", "inc", "say(3)"],
    );
}

#[test]
fn a_blocked_loop_in_conc_has_no_legal_execution() {
    // A loop is never final: once its body blocks, the conc is stuck (no hang).
    let msg = run_err(&with_counter(
        "action cap { requires n < 3; effect { n := n + 1; } }
         proc main() { conc { loop { cap; } } and { test n >= 3; } }",
    ));
    assert!(msg.starts_with("no legal execution"), "{msg}");
}

#[test]
fn choose_takes_the_first_branch_that_can_step() {
    assert_trace(
        &with_counter("proc main() { choose { dec; } or { go(east); } or { inc; } }"),
        &["go(east)"],
    );
    assert_trace(
        &with_counter("proc main() { inc; choose { dec; } or { go(east); } }"),
        &["inc", "dec"],
    );
    // An empty-stepping first branch (test false) is skipped.
    assert_trace(
        &with_counter("proc main() { choose { test n > 0; say(1); } or { say(2); } }"),
        &["say(2)"],
    );
}

#[test]
fn pick_takes_the_first_value_in_domain_order() {
    assert_trace(
        &with_counter("proc main() { pick d in Dir { go(d); } }"),
        &["go(north)"],
    );
    assert_trace(
        &with_counter("proc main() { pick d in Dir where d != north and d != east { go(d); } }"),
        &["go(south)"],
    );
    // The first value whose body can step: k = 1 would need dec (blocked at n = 0).
    assert_trace(
        &with_counter(
            "domain K = 1..3
             proc main() { pick k in K { if k == 1 { dec; } else { say(k); } } }",
        ),
        &["say(2)"],
    );
    // A list.
    assert_trace(
        &with_counter("proc main() { pick k in [7, 5] { say(k); } }"),
        &["say(7)"],
    );
}

#[test]
fn star_online_prefers_another_iteration() {
    assert_trace(
        &with_counter(
            "action cap { requires n < 2; effect { n := n + 1; } }
             proc main() { star { cap; } say(n); }",
        ),
        &["cap", "cap", "say(2)"],
    );
}

#[test]
fn procedures_recursive_and_call_by_value() {
    assert_trace(
        &with_counter(
            "proc count_down(k: int) { if k > 0 { say(k); count_down(k - 1); } }
             proc main() { count_down(3); }",
        ),
        &["say(3)", "say(2)", "say(1)"],
    );
    // The argument is evaluated once, at the call: k stays 0 while n grows.
    assert_trace(
        &with_counter(
            "proc twice(k: int) { inc; say(k); inc; say(k); }
             proc main() { twice(n); say(n); }",
        ),
        &["inc", "say(0)", "inc", "say(0)", "say(2)"],
    );
}

#[test]
fn let_keeps_its_value_and_report_is_silent() {
    assert_trace(
        &with_counter(
            "proc main() { inc; let before = n; inc; report \"was \", before, \" now \", n; say(before); }",
        ),
        &["inc", "inc", "report: was 1 now 2", "say(1)"],
    );
}

#[test]
fn fail_and_no_legal_execution() {
    let msg = run_err(&with_counter("proc main() { go(east); fail; }"));
    assert!(msg.starts_with("no legal execution"), "{msg}");
    let msg = run_err(&with_counter("proc main() { dec; }"));
    assert!(msg.starts_with("no legal execution"), "{msg}");
    assert_trace(
        &with_counter("proc main() { choose { fail; } or { nil; } say(1); }"),
        &["say(1)"],
    );
}

#[test]
fn conc_first_branch_that_can_step_takes_each_step() {
    // From the language reference: the consumer is first but blocked until produced.
    assert_trace(
        "fluent produced: int = 0
         fluent consumed: int = 0
         action produce { requires produced < 3; effect { produced := produced + 1; } }
         action consume { requires consumed < produced; effect { consumed := consumed + 1; } }
         proc main() {
           conc { while consumed < 3 { consume; } } and { while produced < 3 { produce; } }
         }",
        &[
            "produce", "consume", "produce", "consume", "produce", "consume",
        ],
    );
    // The first branch runs to its end before the second when never blocked.
    assert_trace(
        &with_counter("proc main() { conc { say(1); say(2); } and { say(3); } }"),
        &["say(1)", "say(2)", "say(3)"],
    );
}

#[test]
fn pconc_blocked_high_priority_branch_lets_the_lower_run() {
    assert_trace(
        &with_counter(
            "proc main() {
               pconc { test n >= 2; say(100); } then { while n < 4 { inc; } }
             }",
        ),
        &["inc", "inc", "say(100)", "inc", "inc"],
    );
}

#[test]
fn with_ctrl_blocks_while_its_condition_is_false() {
    assert_trace(
        &with_counter(
            "fluent ctrl: bool = false
             action grant { effect { ctrl := true; } }
             action revoke { effect { ctrl := false; } }
             proc main() {
               conc { with_ctrl ctrl { say(1); say(2); } }
               and { go(north); grant; go(south); }
             }",
        ),
        &["go(north)", "grant", "say(1)", "say(2)", "go(south)"],
    );
    let msg = run_err(&with_counter(
        "fluent ctrl: bool = false proc main() { with_ctrl ctrl { say(1); } }",
    ));
    assert!(msg.starts_with("no legal execution"), "{msg}");
}
