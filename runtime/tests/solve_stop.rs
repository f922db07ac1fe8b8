//! `solve` weighs stopping against going on (DTGolog's bestDo over `nil # (δ; δ*)`): a
//! configuration that may stop and may also step compares R(s) with P = 1 against every
//! step, ties to stopping; `pconc` branches that can step take precedence over stopping; a
//! loop without an action is valued as stopping there. Every case is planned with and
//! without memoisation (which must agree exactly) and, where it has one, against an
//! explicit-state reference written here.

mod common;
mod solve_common;

use readylog_runtime::event::Event;
use solve_common::{Plan, same_policy};

/// Plans with and without memo; asserts they agree exactly (values and policies).
fn both(text: &str, proc: &str, h: u32) -> Plan {
    let (a, b) = solve_common::plan_both(text, proc, h, 1.0);
    assert_eq!(a.value.to_bits(), b.value.to_bits(), "{proc} H={h}: values");
    assert_eq!(a.success.to_bits(), b.success.to_bits(), "{proc} H={h}");
    assert!(
        same_policy(&a.policies, a.root, &b.policies, b.root),
        "{proc} H={h}: memo and no-memo policies differ"
    );
    a
}

/// The actions of the policy along its first branches, then `fail` or `horizon` if it ends
/// so.
fn actions(p: &Plan, text: &str) -> Vec<String> {
    use readylog_runtime::dt::PolicyNode;
    let prog = solve_common::compiled(text);
    let mut out = Vec::new();
    let mut at = p.root;
    loop {
        match &p.policies.nodes[at as usize] {
            PolicyNode::Act {
                action, branches, ..
            } => {
                out.push(prog.actions[*action as usize].name.clone());
                at = branches[0].next;
            }
            PolicyNode::Marker(n) | PolicyNode::Wait { next: n, .. } => at = *n,
            PolicyNode::Chance { heads, .. } => at = *heads,
            PolicyNode::Stop => return out,
            PolicyNode::Fail => return [out, vec!["fail".into()]].concat(),
            PolicyNode::Horizon => return [out, vec!["horizon".into()]].concat(),
        }
    }
}

const WORK: &str = "
fluent battery: int = 10
fluent done: bool = false
action work { requires battery > 0; effect { battery := battery - 1; done := true; } }
reward leaves = if done then 100 + battery else 0;
proc body() { star { work; } }
";

#[test]
fn star_stops_after_the_one_work_that_pays() {
    // docs/language.md section 2.6: one `work` is worth 100 + 9; a second costs battery.
    let p = both(WORK, "body", 1);
    assert_eq!((p.value, p.success), (109.0, 1.0));
    assert_eq!(actions(&p, WORK), ["work", "horizon"]);
    for h in 2..=4 {
        let p = both(WORK, "body", h);
        assert_eq!((p.value, p.success), (109.0, 1.0), "H={h}");
        assert_eq!(actions(&p, WORK), ["work"], "H={h}");
    }
}

const COUNT: &str = "
fluent n: int = 0
action inc { effect { n := n + 1; } }
reward = n;
proc one() { choose { nil; } or { inc; } }
proc many() { star { inc; } }
proc never() { star { inc; } test n < 0; }
";

#[test]
fn choose_between_stopping_and_a_step_takes_the_step_that_pays() {
    let p = both(COUNT, "one", 3);
    assert_eq!((p.value, p.success), (1.0, 1.0));
    assert_eq!(actions(&p, COUNT), ["inc"]);
}

#[test]
fn star_is_bounded_by_the_horizon() {
    // 0 + 1 + 2 + 3 + 4 + 5: the reward of every visited state.
    let p = both(COUNT, "many", 5);
    assert_eq!((p.value, p.success), (15.0, 1.0));
    assert_eq!(
        actions(&p, COUNT),
        ["inc"; 5]
            .iter()
            .chain(&["horizon"])
            .copied()
            .collect::<Vec<_>>()
    );
}

#[test]
fn stopping_is_not_offered_where_the_remainder_cannot_end() {
    // `test n < 0` never holds: no execution ends, and the horizon cut still counts as
    // success (DTGolog), with the reward of every state on the way.
    let p = both(COUNT, "never", 2);
    assert_eq!((p.value, p.success), (3.0, 1.0));
}

/// A small MDP where stopping competes with a risky step: `bet` wins 3 with probability
/// 0.5 and loses 4 otherwise; `save` adds 1 for sure but only twice.
const BET: &str = "
fluent cash: int = 0
fluent saves: int = 2
action bet {
  outcome win prob 0.5 { cash := cash + 3; }
  outcome lose prob 0.5 { cash := cash - 4; }
}
action save { requires saves > 0; effect { cash := cash + 1; saves := saves - 1; } }
reward leaves = cash;
proc body() { star { choose { bet; } or { save; } } }
";

/// bestDo of `star { choose { bet } or { save } }` with leaf rewards: stop (ties win),
/// then bet, then save, in that order.
fn reference(cash: i64, saves: i64, h: u32) -> f64 {
    let stop = cash as f64;
    if h == 0 {
        return stop;
    }
    let bet = 0.5 * reference(cash + 3, saves, h - 1) + 0.5 * reference(cash - 4, saves, h - 1);
    let mut best = stop;
    if bet > best {
        best = bet;
    }
    if saves > 0 {
        let save = reference(cash + 1, saves - 1, h - 1);
        if save > best {
            best = save;
        }
    }
    best
}

#[test]
fn stopping_against_stochastic_steps_matches_the_reference() {
    for h in 1..=6 {
        let p = both(BET, "body", h);
        let want = reference(0, 2, h);
        assert!(
            (p.value - want).abs() < 1e-9,
            "H={h}: {} vs {want}",
            p.value
        );
        assert_eq!(p.success, 1.0);
    }
    // Two sure saves are worth 2; betting loses 0.5 on average.
    assert_eq!(both(BET, "body", 4).value, 2.0);
}

const LOOPS: &str = "
fluent n: int = 0
action inc { effect { n := n + 1; } }
reward = n;
proc coin() { star { prob 0.5 { inc; } } }
proc while_star() { while true { star { inc; } } }
";

#[test]
fn a_loop_without_an_action_is_valued_as_stopping_there() {
    // The tails branch comes back to the `star` itself at the same horizon: it is worth what
    // stopping is worth (0 here). At H = 2 the value is 0.5 * (1 + 1): heads gives 1, and
    // at H = 1 flipping again is worth 0.5 * 2 against 0 for stopping.
    let p = both(LOOPS, "coin", 2);
    assert_eq!((p.value, p.success), (1.0, 1.0));
    let p = both(LOOPS, "coin", 1);
    assert_eq!((p.value, p.success), (0.5, 1.0));
}

#[test]
fn a_while_whose_body_may_end_may_stop_while_its_condition_holds() {
    // ConGolog's Final(while c do d) = not c or Final(d): with the reward n, going on pays.
    let p = both(LOOPS, "while_star", 3);
    assert_eq!(p.value, 6.0);
    // With the reward -n, stopping at once is best.
    let neg = LOOPS.replace("reward = n;", "reward = -n;");
    let p = both(&neg, "while_star", 3);
    assert_eq!((p.value, p.success), (0.0, 1.0));
    assert!(actions(&p, &neg).is_empty());
}

const ALARM: &str = "
fluent alarm: bool = true
fluent n: int = 0
action ring { effect { alarm := false; } }
action inc { effect { n := n + 1; } }
reward leaves = if alarm then 0 else -5;
proc body() { pconc { whenever alarm { ring; } } then { star { inc; } } }
";

#[test]
fn a_pconc_branch_that_can_step_takes_precedence_over_stopping() {
    // Stopping at once would be worth 0, but the enabled interrupt comes first.
    let p = both(ALARM, "body", 3);
    assert_eq!((p.value, p.success), (-5.0, 1.0));
    assert_eq!(actions(&p, ALARM), ["ring"]);
    // Without the alarm, the lower branch competes with stopping: stopping wins the tie.
    let calm = ALARM.replace("alarm: bool = true", "alarm: bool = false");
    let p = both(&calm, "body", 3);
    assert_eq!((p.value, p.success), (-5.0, 1.0));
    assert!(actions(&p, &calm).is_empty());
}

#[test]
fn a_policy_done_at_the_horizon_says_the_rest_is_dropped() {
    let text = "
fluent n: int = 0
action inc { effect { n := n + 1; } }
reward = n;
proc main() {
  solve (horizon: 2) { while true { inc; } }
  solve (horizon: 2) { star { inc; } }
  report n;
}";
    let c = common::compile_str(text);
    let (events, end) = common::run_with(&c, "main", 1, Vec::new());
    let end = end.unwrap();
    let cuts: Vec<usize> = events
        .iter()
        .filter_map(|e| match e {
            Event::Cut { line, .. } => Some(*line),
            _ => None,
        })
        .collect();
    // Only the `while` is cut: the `star` may end at its horizon.
    assert_eq!(cuts, [6]);
    assert_eq!(end.cuts, 1);
    assert_eq!(common::trace_of(&events).last().unwrap(), "report: 4");
}

#[test]
fn a_linear_plan_twenty_thousand_actions_deep_does_not_overflow_the_stack() {
    let text = "
fluent n: int = 0
action inc { effect { n := n + 1; } }
reward leaves = n;
proc body() { while n < 20000 { inc; } }
";
    let p = both(text, "body", 20_000);
    assert_eq!((p.value, p.success), (20_000.0, 1.0));
}
