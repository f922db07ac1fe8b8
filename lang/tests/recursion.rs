//! Recursion without a step (E0124): which calls are reached before any step, and which are
//! guarded or come after a step. The rendered diagnostics are golden files
//! (`tests/diagnostics/recursion_*.rlg`); these cases pin down the rule.

use readylog_lang::Code;
use readylog_lang::check::check_source;

/// Declarations every case may use.
const PRELUDE: &str = "fluent n: int = 0\naction a\naction b(k: int)\ndomain D = { d1, d2 }\n";

/// The messages of the E0124 diagnostics of `procs` (after the prelude); every other
/// diagnostic fails the test.
fn cycles(procs: &str) -> Vec<String> {
    let text = format!("{PRELUDE}{procs}\n");
    let (_, diags) = check_source("t.rlg", text);
    let (found, other): (Vec<_>, Vec<_>) = diags
        .into_iter()
        .partition(|d| d.code == Code::StepFreeRecursion);
    assert!(other.is_empty(), "{procs}: {other:?}");
    found.into_iter().map(|d| d.message).collect()
}

#[test]
fn guarded_or_stepped_recursion_checks_clean() {
    for legal in [
        // The guarded form: a condition, left to the run-time guard.
        "proc f(k: int) { if k > 0 { f(k - 1); } else { a; } }",
        // After an action, a `test`, a `let`, a `report`, a `wait_for`, a `prob`.
        "proc f() { a; f(); }",
        "proc f(k: int) { test k < 10; f(k + 1); }",
        "proc f(k: int) { choose { b(k); } or { test k < 10; f(k + 1); } }",
        "proc f() { let x = n; f(); }",
        "proc f() { report n; f(); }",
        "proc f() { wait_for n > 0; f(); }",
        "proc f() { prob 0.5 { f(); } else { a; } }",
        // Under `pick`, `while`, `whenever`, `if`.
        "proc f() { pick x in D { f(); } }",
        "proc f() { while n < 3 { f(); } }",
        "proc f() { pconc { whenever n > 0 { f(); } } then { a; } }",
        "proc f() { if n > 0 { f(); } }",
        // After a call of a procedure that always steps, and after `fail`.
        "proc g() { a; }\nproc f() { g(); f(); }",
        "proc f() { fail; f(); }",
        // Mutual recursion with a step between.
        "proc f() { g(); }\nproc g() { a; f(); }",
        // A `whenever` never finishes by itself: what follows it is never reached.
        "proc f() { whenever n > 0 { a; } f(); }",
    ] {
        assert_eq!(cycles(legal), Vec::<String>::new(), "{legal}");
    }
}

#[test]
fn recursion_reached_before_any_step_is_an_error() {
    for (illegal, cycle) in [
        ("proc f() { f(); }", "f -> f"),
        ("proc f() { choose { a; } or { f(); } }", "f -> f"),
        ("proc f() { conc { a; } and { f(); } }", "f -> f"),
        ("proc f() { pconc { f(); } then { a; } }", "f -> f"),
        ("proc f() { with_ctrl n > 0 { f(); } }", "f -> f"),
        ("proc f() { star { f(); } }", "f -> f"),
        ("proc f() { loop { f(); } }", "f -> f"),
        ("proc f() { search { f(); } }", "f -> f"),
        ("proc f() { solve (horizon: 2) { f(); } }", "f -> f"),
        // Past statements that may finish without a step.
        ("proc f() { nil; f(); }", "f -> f"),
        ("proc f() { star { a; } f(); }", "f -> f"),
        ("proc f() { if n > 0 { a; } f(); }", "f -> f"),
        ("proc f() { if n > 0 { a; } else { nil; } f(); }", "f -> f"),
        ("proc f() { while n > 0 { a; } f(); }", "f -> f"),
        ("proc f() { choose { a; } or { nil; } f(); }", "f -> f"),
        (
            "proc f() { conc { nil; } and { star { a; } } f(); }",
            "f -> f",
        ),
        (
            "proc f() { pconc { whenever n > 0 { a; } } then { nil; } f(); }",
            "f -> f",
        ),
        ("proc idle() { }\nproc f() { idle(); f(); }", "f -> f"),
        (
            "proc g() { choose { a; } or { nil; } }\nproc f() { g(); f(); }",
            "f -> f",
        ),
        // Through other procedures, reported once at the call that closes the cycle.
        ("proc f() { g(); }\nproc g() { f(); }", "f -> g -> f"),
        (
            "proc f() { g(); }\nproc g() { h(); }\nproc h() { choose { a; } or { f(); } }",
            "f -> g -> h -> f",
        ),
    ] {
        let found = cycles(illegal);
        assert_eq!(found.len(), 1, "{illegal}: {found:?}");
        assert!(
            found[0].ends_with(&format!("step: {cycle}")),
            "{illegal}: {found:?}"
        );
    }
}

#[test]
fn each_cycle_is_reported_once() {
    // Two unguarded self-calls: one cycle. A self-call and a cycle through another
    // procedure: two.
    assert_eq!(cycles("proc f() { choose { f(); } or { f(); } }").len(), 1);
    let both = cycles("proc f() { choose { f(); } or { g(); } }\nproc g() { f(); }");
    assert_eq!(both.len(), 2, "{both:?}");
}

#[test]
fn a_long_chain_of_procedures_is_checked_in_linear_time() {
    // 10,000 procedures each calling the next before any step, closed into one cycle: the
    // search for cycles is Tarjan's, with an explicit stack (the times are in the benchmark).
    let n = 10_000;
    let mut text = String::new();
    for i in 0..n {
        text.push_str(&format!("proc p{i}() {{ p{}(); }}\n", (i + 1) % n));
    }
    let found = cycles(&text);
    assert_eq!(found.len(), 1);
    assert!(found[0].starts_with("procedure `p0` can call itself again"));
}
