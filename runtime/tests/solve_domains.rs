//! `solve` on small hand-built MDPs, each against an explicit-state expectimax written here:
//! probabilities that depend on the state, outcomes that are impossible (their mass is lost,
//! not renormalised), ties (the first alternative wins), success probability before value,
//! `reward leaves`, the interleavings of `conc`, and bad probabilities found while planning.
//! Every case is planned with and without memoisation, which must agree bit for bit.

mod solve_common;

use solve_common::{Plan, same_policy};

/// DTGolog's choice among alternatives given as (Q, P): P > 0 first, then the higher Q, ties
/// to the first. `None` when there is none.
fn best(alts: impl IntoIterator<Item = (f64, f64)>) -> Option<(f64, f64)> {
    let mut best: Option<(f64, f64)> = None;
    for (q, p) in alts {
        best = Some(match best {
            None => (q, p),
            Some(b) => {
                let wins = match (p > 0.0, b.1 > 0.0) {
                    (true, false) => true,
                    (false, true) => false,
                    _ => q > b.0,
                };
                if wins { (q, p) } else { b }
            }
        });
    }
    best
}

/// The expected value and success probability of a list of (probability, (V, P)).
fn expect(outs: &[(f64, (f64, f64))]) -> (f64, f64) {
    outs.iter()
        .fold((0.0, 0.0), |(q, p), (pr, (v, s))| (q + pr * v, p + pr * s))
}

/// Plans with and without memo; asserts they agree exactly (values and policies).
fn both(text: &str, proc: &str, h: u32) -> Plan {
    let (a, b) = solve_common::plan_both(text, proc, h, 1.0);
    assert_eq!(a.value.to_bits(), b.value.to_bits(), "{proc} H={h}: values");
    assert_eq!(
        a.success.to_bits(),
        b.success.to_bits(),
        "{proc} H={h}: success"
    );
    assert!(
        same_policy(&a.policies, a.root, &b.policies, b.root),
        "{proc} H={h}: memo and no-memo policies differ"
    );
    a
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9
}

const FUEL: &str = "
fluent x: int = 0
fluent fuel: int = 3

// The chance of going fast grows with the fuel left.
action go {
  requires fuel > 0;
  outcome fast prob 0.1 * fuel { x := x + 2; fuel := fuel - 1; }
  outcome slow prob 1.0 - 0.1 * fuel { x := x + 1; fuel := fuel - 1; }
}

// Drifting back is impossible at x = 0: then half the mass is lost.
action coast {
  outcome drift prob 0.5 requires x > 0 { x := x - 1; }
  outcome stay prob 0.5 { }
}

reward = if x >= 4 then 10 else x - fuel;

proc body() {
  loop {
    choose { go; } or { coast; }
  }
}
";

fn fuel_reward(x: i64, fuel: i64) -> f64 {
    if x >= 4 { 10.0 } else { (x - fuel) as f64 }
}

/// (V, P) of `body` in (x, fuel) with `h` actions left.
fn fuel_ref(x: i64, fuel: i64, h: u32) -> (f64, f64) {
    let r = fuel_reward(x, fuel);
    if h == 0 {
        return (r, 1.0);
    }
    // V of a successor reached by an action is its own V (its reward included).
    let v = |x, f| fuel_ref(x, f, h - 1);
    let mut alts = Vec::new();
    if fuel > 0 {
        let fast = 0.1 * fuel as f64;
        alts.push(expect(&[
            (fast, v(x + 2, fuel - 1)),
            (1.0 - fast, v(x + 1, fuel - 1)),
        ]));
    }
    let mut coast = Vec::new();
    if x > 0 {
        coast.push((0.5, v(x - 1, fuel)));
    }
    coast.push((0.5, v(x, fuel)));
    alts.push(expect(&coast));
    match best(alts) {
        Some((q, p)) => (r + q, p),
        None => (r, 0.0),
    }
}

#[test]
fn state_dependent_probabilities_and_impossible_outcomes_match_the_reference() {
    for h in 1..=7 {
        let got = both(FUEL, "body", h);
        let (v, p) = fuel_ref(0, 3, h);
        assert!(close(got.value, v), "H={h}: {} vs {v}", got.value);
        assert!(close(got.success, p), "H={h}: {} vs {p}", got.success);
    }
    // From x = 0 with no fuel only `coast` is possible, and only its `stay` outcome: the
    // success probability halves with every step.
    let empty = FUEL.replace("fluent fuel: int = 3", "fluent fuel: int = 0");
    let got = both(&empty, "body", 3);
    assert!(close(got.success, 0.125), "{}", got.success);
    assert!(close(got.value, fuel_ref(0, 0, 3).0));
}

const TIES: &str = "
fluent n: int = 0
action a { effect { n := n + 1; } }
action b { effect { n := n + 1; } }
action big { effect { n := n + 100; } }
reward = n;
proc ab() { choose { a; } or { b; } }
proc ba() { choose { b; } or { a; } }
proc risky() { choose { big; fail; } or { a; } }
proc doomed() { choose { big; fail; } or { a; fail; } }
";

#[test]
fn ties_go_to_the_first_alternative() {
    let got = both(TIES, "ab", 3);
    assert_eq!(got.first_action(), Some("a".to_string()));
    assert!(close(got.value, 1.0) && close(got.success, 1.0));
    let got = both(TIES, "ba", 3);
    assert_eq!(got.first_action(), Some("b".to_string()));
}

#[test]
fn a_positive_success_probability_beats_a_higher_value() {
    let got = both(TIES, "risky", 3);
    assert_eq!(got.first_action(), Some("a".to_string()));
    assert!(close(got.value, 1.0) && close(got.success, 1.0));
    // Both fail: the higher value wins, with success probability 0 and the reward counted.
    let got = both(TIES, "doomed", 3);
    assert_eq!(got.first_action(), Some("big".to_string()));
    assert!(close(got.value, 100.0) && got.success == 0.0);
}

const LEAVES: &str = "
fluent x: int = 1
action inc {
  outcome up prob 0.6 { x := x + 1; }
  outcome down prob 0.4 { x := x - 2; }
}
action dbl { effect { x := x * 2; } }
reward leaves = x * x - 3 * x;
proc body() { loop { choose { inc; } or { dbl; } } }
";

/// `reward leaves`: only the states where the plan ends count.
fn leaves_ref(x: i64, h: u32) -> (f64, f64) {
    if h == 0 {
        return (((x * x) - 3 * x) as f64, 1.0);
    }
    let inc = expect(&[
        (0.6, leaves_ref(x + 1, h - 1)),
        (0.4, leaves_ref(x - 2, h - 1)),
    ]);
    let dbl = leaves_ref(x * 2, h - 1);
    best([inc, dbl]).expect("two alternatives")
}

#[test]
fn reward_leaves_counts_only_where_the_plan_ends() {
    for h in 1..=6 {
        let got = both(LEAVES, "body", h);
        let (v, p) = leaves_ref(1, h);
        assert!(close(got.value, v), "H={h}: {} vs {v}", got.value);
        assert!(close(got.success, p));
    }
    // With the reward in every state, every visited state counts, and the value differs.
    let every = LEAVES.replace("reward leaves", "reward");
    let (v, _) = every_ref(1, 4);
    assert!(close(both(&every, "body", 4).value, v));
    assert!(!close(v, leaves_ref(1, 4).0));
}

/// The same domain with the reward collected in every visited state.
fn every_ref(x: i64, h: u32) -> (f64, f64) {
    let r = ((x * x) - 3 * x) as f64;
    if h == 0 {
        return (r, 1.0);
    }
    let inc = expect(&[
        (0.6, every_ref(x + 1, h - 1)),
        (0.4, every_ref(x - 2, h - 1)),
    ]);
    let (q, p) = best([inc, every_ref(x * 2, h - 1)]).expect("two alternatives");
    (r + q, p)
}

const CONC: &str = "
fluent log: int = 0
action a1 { effect { log := log * 10 + 1; } }
action a2 { effect { log := log * 10 + 2; } }
action b1 {
  outcome ok prob 0.3 { log := log * 10 + 3; }
  outcome no prob 0.7 { log := log * 10 + 4; }
}
reward = if log % 7 == 0 then 10 else log % 5;
proc body() { conc { a1; a2; } and { b1; } }
";

fn conc_reward(log: i64) -> f64 {
    if log % 7 == 0 { 10.0 } else { (log % 5) as f64 }
}

/// The interleavings of `a1; a2` with `b1`: `i` actions of the first branch done, `j` of
/// the second; the first branch's steps come first.
fn conc_ref(log: i64, i: u32, j: u32, h: u32) -> (f64, f64) {
    let r = conc_reward(log);
    if h == 0 || (i == 2 && j == 1) {
        return (r, 1.0);
    }
    let mut alts = Vec::new();
    if i < 2 {
        let next = log * 10 + i64::from(i) + 1;
        alts.push(expect(&[(1.0, conc_ref(next, i + 1, j, h - 1))]));
    }
    if j < 1 {
        alts.push(expect(&[
            (0.3, conc_ref(log * 10 + 3, i, j + 1, h - 1)),
            (0.7, conc_ref(log * 10 + 4, i, j + 1, h - 1)),
        ]));
    }
    let (q, p) = best(alts).expect("an alternative");
    (r + q, p)
}

#[test]
fn conc_inside_solve_chooses_among_the_interleavings() {
    for h in 1..=4 {
        let got = both(CONC, "body", h);
        let (v, p) = conc_ref(0, 0, 0, h);
        assert!(close(got.value, v), "H={h}: {} vs {v}", got.value);
        assert!(close(got.success, p));
    }
}

#[test]
fn a_probability_outside_zero_one_found_while_planning_names_the_action() {
    let text = "
fluent k: int = 1
action grow {
  outcome yes prob 0.4 * k { k := k + 1; }
  outcome no prob 1.0 - 0.4 * k { }
}
proc body() { loop { grow; } }
";
    let err = solve_common::plan_err(text, "body", 4);
    assert!(
        err.contains("`grow`") && err.contains("outside [0, 1]"),
        "{err}"
    );
    let text = text.replace("1.0 - 0.4 * k", "0.5");
    let err = solve_common::plan_err(&text, "body", 4);
    assert!(err.contains("`grow`") && err.contains("sum to"), "{err}");
}

#[test]
fn constant_probabilities_that_do_not_sum_to_one_are_still_an_error_while_planning() {
    // Probabilities that are constants once the action is specialised to its arguments
    // (`grow(a)`) are worked out once; invalid ones must still fail while planning.
    let text = "
domain D = { a, b }
fluent k: int = 1
action grow(d: D) {
  outcome yes prob (if d == a then 0.5 else 0.4) { k := k + 1; }
  outcome no prob 0.6 { }
}
proc body() { loop { grow(a); } }
";
    let err = solve_common::plan_err(text, "body", 2);
    assert!(err.contains("`grow`") && err.contains("sum to"), "{err}");
    let err = solve_common::plan_err(&text.replace("0.5", "1.5"), "body", 2);
    assert!(err.contains("outside [0, 1]"), "{err}");
    // Valid once specialised: the value is the reference's (k counts the successes).
    let ok = text.replace("grow(a)", "grow(b)") + "reward = k;";
    let got = both(&ok, "body", 2);
    // V = R(s0) + E[R(s1)] + E[R(s2)] = 1 + 1.4 + 1.8.
    assert!(close(got.value, 4.2), "{}", got.value);
    assert!(close(got.success, 1.0));
}

#[test]
fn a_loop_without_an_action_fails_where_the_body_may_not_stop() {
    // The loop comes back to itself without an action: valued as stopping there, which the
    // body may not do (a `loop` whose body is a `test` is never final), so P = 0.
    let text = "
fluent n: int = 0
action a { effect { n := n + 1; } }
reward = 1;
proc body() { loop { test n >= 0; } }
";
    let p = both(text, "body", 3);
    assert_eq!((p.value, p.success), (1.0, 0.0));
}
