//! `solve` through its fast paths (effects written over unboxed integers, the reward as a
//! number, a successor that is the expanding state taking its reward once): the errors the
//! fast paths hand back to the ordinary code keep their messages, and the statistics count
//! what they counted before.

mod solve_common;

use readylog_runtime::dt::{Policies, Solver};
use readylog_runtime::trans::Semantics;
use solve_common::{compiled, config, plan_err};

#[test]
fn an_assignment_outside_a_range_domain_found_while_planning_names_the_action() {
    let text = "domain Floor = 1..3
                fluent at: Floor = 1
                action up { effect { at := at + 1; } }
                proc climb() { loop { up; } }";
    let msg = plan_err(text, "climb", 4);
    assert!(msg.contains("`up`") && msg.contains("`at`"), "{msg}");
}

#[test]
fn an_overflowing_effect_found_while_planning_is_an_overflow_error() {
    let text = "fluent n: int = 9223372036854775806
                action inc {
                  outcome ok prob 0.5 { n := n + 1; }
                  outcome stay prob 0.5 { }
                }
                reward = if n > 0 then 1 else 0;
                proc count() { loop { inc; } }";
    let msg = plan_err(text, "count", 3);
    assert!(msg.contains("integer overflow"), "{msg}");
}

#[test]
fn a_reward_that_fails_in_a_state_reached_is_its_error() {
    let text = "fluent n: int = 0
                action inc { outcome ok prob 0.5 { n := n + 1; } outcome stay prob 0.5 { } }
                reward = 1 div (2 - n);
                proc count() { loop { inc; } }";
    let msg = plan_err(text, "count", 3);
    assert!(msg.contains("division by zero"), "{msg}");
}

/// Without memo every state reached by an action has its reward taken once, so the rewards
/// counted are the configurations expanded but the root, outcomes without effects included.
#[test]
fn without_memo_every_state_reached_counts_one_reward() {
    let prog = compiled(
        "domain Dir = { left, right }
         fluent x: int = 0
         fluent seen: bool = false
         action go(d: Dir) {
           requires x > -3 and x < 3;
           outcome moved prob 0.7 { x := if d == left then x - 1 else x + 1; }
           outcome stuck prob 0.3 { }
         }
         action look { outcome saw prob 0.5 { seen := true; } outcome missed prob 0.5 { } }
         reward = if seen and x == 2 then 10 else -1;
         proc walk() { loop { choose { go(left); } or { go(right); } or { look; } } }",
    );
    for h in 1..6 {
        let mut sem = Semantics::new(&prog);
        let node = sem.call_node(prog.proc_named("walk").unwrap(), Vec::new());
        let s0 = readylog_runtime::act::initial_state(&prog).unwrap();
        let mut policies = Policies::default();
        let sol = Solver::new(&mut sem, &mut policies, config(&prog, h, false, 1.0))
            .solve(node, &s0)
            .unwrap();
        assert_eq!(sol.stats.rewards, sol.stats.nodes, "horizon {h}");
    }
}
