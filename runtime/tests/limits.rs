//! The limits that protect the machine: a range domain is not made until it is enumerated,
//! an enumeration larger than the limit is an error naming the limit, and so is Trans or
//! Final nested deeper than the depth limit.

mod common;
use common::{compile_str, run_err, run_with, trace_of};

#[test]
fn a_huge_range_domain_costs_nothing_until_it_is_enumerated() {
    let p = "domain Huge = 1..9223372036854775807\ndomain All = -9223372036854775807..9223372036854775807\n\
             fluent at: Huge = 5\nfluent seen(h: Huge): bool = false\n\
             action go(h: Huge) { effect { at := h; seen(h) := true; } }\n\
             proc main() { go(at * 1000000000000); report at, \" \", seen(5000000000000); }";
    let c = compile_str(p);
    let (events, r) = run_with(&c, "main", 1, Vec::new());
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(
        trace_of(&events),
        ["go(5000000000000)", "report: 5000000000000 true"]
    );
}

#[test]
fn enumerating_more_than_the_limit_is_an_error_naming_it() {
    let decl = "domain Big = 1..100000000\nfluent n: int = 0\naction a(b: Big) { }\n";
    for body in [
        "pick b in Big { a(b); }",
        "report count b in Big: b > n;",
        "test exists b in Big: b == 7;",
    ] {
        let msg = run_err(&format!("{decl}proc main() {{ {body} }}"));
        assert_eq!(
            msg,
            "enumerating domain `Big` (1..100000000) would visit 100000000 values, more than \
             the enumeration limit of 1000000",
            "{body}"
        );
    }
    // A `for` effect, in an action.
    let p = format!(
        "{decl}fluent m: int = 0\naction all {{ effect {{ for b in Big where b == 1 {{ m := b; }} }} }}\n\
         proc main() {{ all; }}"
    );
    assert!(run_err(&p).contains("the enumeration limit of 1000000"));
    // Raised, the same quantifier runs.
    let p = "domain Two = 1..2000000\nproc main() { report count b in Two: b % 500000 == 0; }";
    assert!(run_err(p).contains("would visit 2000000 values"));
    let mut c = compile_str(p);
    c.prog.limits.enumerate = 2_000_000;
    let (events, r) = run_with(&c, "main", 1, Vec::new());
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(trace_of(&events), ["report: 4"]);
}

/// Runs `main` of `c` on a thread with `stack` bytes of stack, with a budget of `steps`.
fn run_on_stack(
    c: common::Compiled,
    stack: usize,
    steps: u64,
) -> (
    Vec<String>,
    Result<readylog_runtime::Summary, readylog_runtime::RunError>,
) {
    std::thread::Builder::new()
        .stack_size(stack)
        .spawn(move || {
            let state = readylog_runtime::act::initial_state(&c.prog).unwrap();
            let main = c.prog.proc_named("main").unwrap();
            let opts = readylog_runtime::RunOptions {
                max_steps: steps,
                ..readylog_runtime::RunOptions::default()
            };
            let mut world = readylog_runtime::symbolic::Symbolic::new(state.clone(), 1, Vec::new());
            let mut runner = readylog_runtime::Runner::new(&c.prog, &c.sources, main, state, opts);
            let mut actions = Vec::new();
            let r = runner.run(&mut world, &mut |e| {
                if let readylog_runtime::event::Event::Action { action, .. } = e {
                    actions.push(action.clone());
                }
            });
            (actions, r)
        })
        .unwrap()
        .join()
        .unwrap()
}

/// Runs `r(depth)`, a procedure that acts before calling itself again, on a stack of 1 MiB;
/// the second form leaves a `b` behind each call, so its remainder is a sequence `depth`
/// parts long. Recursion over that remainder would need far more than the stack.
fn recursion_that_steps(depth: u32) {
    for (body, per_call) in [("a; r(n - 1);", 1), ("a; r(n - 1); b;", 2)] {
        let p = format!(
            "action a {{ }}\naction b {{ }}\nproc r(n: int) {{ if n > 0 {{ {body} }} }}\n\
             proc main() {{ r({depth}); }}"
        );
        let (done, r) = run_on_stack(compile_str(&p), 1 << 20, 3 * u64::from(depth));
        assert!(r.is_ok(), "{body}: {r:?}");
        assert_eq!(done.len(), per_call * depth as usize, "{body}");
        let last = if per_call == 1 { "a" } else { "b" };
        assert_eq!(done.last().map(String::as_str), Some(last));
    }
}

#[test]
fn online_recursion_a_hundred_thousand_calls_deep_runs_in_a_small_stack() {
    recursion_that_steps(100_000);
}

#[test]
#[ignore = "a million steps, twice; run in release with --ignored"]
fn online_recursion_a_million_calls_deep_runs_in_a_small_stack() {
    recursion_that_steps(1_000_000);
}

/// `r(n)` calls itself `n` times before its first step (an action after the calls).
fn calls_before_a_step(n: u32, depth: u32) -> common::Compiled {
    let mut c = compile_str(&format!(
        "action a {{ }}\nproc r(n: int) {{ if n > 0 {{ r(n - 1); }} a; }}\n\
         proc main() {{ r({n}); }}"
    ));
    c.prog.limits.depth = depth;
    c
}

#[test]
fn calls_before_any_step_deeper_than_the_limit_are_an_error_naming_it() {
    // Final of a call looks into every call below it, so such a program costs the square
    // of its depth: a limit of 400 keeps the test fast and names the limit all the same.
    let depth = 400;
    // Within the limit it runs (on a small stack: the stack grows as needed).
    let (done, r) = run_on_stack(calls_before_a_step(depth - 10, depth), 128 * 1024, 100_000);
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(done.len(), depth as usize - 9);
    let (_, r) = run_on_stack(calls_before_a_step(depth + 10, depth), 128 * 1024, 100_000);
    let e = r.unwrap_err();
    assert_eq!(
        e.message,
        format!(
            "the program is nested deeper than the depth limit of {depth} procedure calls and \
             concurrent branches"
        )
    );
    assert!(e.hint.unwrap().contains("--max-depth N"));
    // Raised, it runs.
    let (done, r) = run_on_stack(
        calls_before_a_step(depth + 10, depth + 100),
        128 * 1024,
        100_000,
    );
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(done.len(), depth as usize + 11);
}

#[test]
fn concurrent_branches_nested_by_recursion_are_within_the_depth_limit() {
    let p = |n: u32| {
        format!(
            "action a {{ }}\nproc r(n: int) {{ if n > 0 {{ conc {{ a; }} and {{ r(n - 1); }} }} }}\n\
             proc main() {{ r({n}); }}"
        )
    };
    let (done, r) = run_on_stack(compile_str(&p(200)), 128 * 1024, 100_000);
    assert!(r.is_ok(), "{r:?}");
    assert_eq!(done.len(), 200);
    let (_, r) = run_on_stack(compile_str(&p(100_000)), 128 * 1024, 100_000);
    assert!(r.unwrap_err().message.contains("depth limit"));
}

#[test]
fn the_depth_guard_is_back_at_zero_after_its_error() {
    // After the error every level it entered has been left again: the same semantics gives
    // a shallow program its transitions, and fails a deep one at the same depth again.
    let c = calls_before_a_step(1, 300);
    let r = c.prog.proc_named("r").unwrap();
    let s = readylog_runtime::act::initial_state(&c.prog).unwrap();
    let mut sem = readylog_runtime::trans::Semantics::new(&c.prog);
    let limit = c.prog.limits.depth as i64;
    let mut trans = |n: i64| {
        let node = sem.call_node(r, vec![readylog_runtime::Value::Int(n)]);
        let mut out = Vec::new();
        sem.trans(node, &s, &mut out).map(|()| out.len())
    };
    for _ in 0..3 {
        assert!(trans(limit + 5).is_err());
        assert_eq!(trans(3), Ok(1));
        // The body of `r(n)` enters n calls of `r`: the deepest that fits is n = limit.
        assert_eq!(trans(limit), Ok(1));
        assert!(trans(limit + 1).is_err());
    }
}

/// The stack one level of procedure calls takes in Trans (bytes), measured by a function of
/// the world called at every level, on a stack so large that it never grows.
fn stack_per_level() -> usize {
    use std::sync::{Arc, Mutex};
    let mut c = compile_str(
        "extern fn probe(n: int): bool\naction a { }\n\
         proc r(n: int) { if probe(n) and n > 0 { r(n - 1); } a; }\nproc main() { r(400); }",
    );
    let seen: Arc<Mutex<Vec<(i64, usize)>>> = Arc::default();
    let log = seen.clone();
    let f = c.prog.fns.iter().position(|f| f.name == "probe").unwrap();
    c.prog.fns[f].native = Some(readylog_runtime::ir::Native(Arc::new(move |args| {
        if let [readylog_runtime::Value::Int(n)] = args {
            let left = stacker::remaining_stack().unwrap_or(0);
            log.lock().unwrap().push((*n, left));
        }
        Ok(readylog_runtime::Value::Bool(true))
    })));
    let (_, r) = run_on_stack(c, 256 << 20, 10_000);
    assert!(r.is_ok(), "{r:?}");
    let seen = seen.lock().unwrap();
    // The first look at each level, in the first step (which enters all 400 levels).
    let at = |n: i64| seen.iter().find(|(m, _)| *m == n).unwrap().1;
    (at(400) - at(0)) / 400
}

#[test]
fn the_stack_red_zone_holds_a_level_with_room_to_spare() {
    use readylog_runtime::limits::STACK_RED_ZONE;
    let per_level = stack_per_level();
    eprintln!("stack per level of calls: {per_level} bytes");
    assert!(per_level > 0);
    // A level between two checks takes at most a tenth of the red zone; the rest is for
    // what the deepest level evaluates (expressions, a `search` or `solve` body).
    assert!(
        per_level * 10 <= STACK_RED_ZONE,
        "a level of {per_level} bytes is more than a tenth of {STACK_RED_ZONE}"
    );
}
