//! A long run collects what it can no longer reach (remainders, frames, plans, policies)
//! and makes the same trace as a run that keeps everything.

mod common;

use common::{Compiled, compile_str, exog};
use readylog_runtime::event::Event;
use readylog_runtime::symbolic::Symbolic;
use readylog_runtime::{RunOptions, Runner, act};

/// Executing `solve` policies (stochastic outcomes), `search` plans, frames of `let` and
/// `pick`, a `whenever` interrupting the loop on exogenous events, hundreds of rounds.
const LONG: &str = "
domain Job = 1..5
fluent n: int = 0
fluent done(j: Job): bool = false
fluent served: int = 0
fluent alarm: bool = false
action work(j: Job) {
  requires not done(j);
  outcome ok prob 0.8 { done(j) := true; served := served + 1; }
  outcome slip prob 0.2 { }
}
action reset_all { effect { for j in Job { done(j) := false; } } }
action tick {
  duration 0.5;
  effect { n := n + 1; }
}
action ring { effect { alarm := false; } }
exogenous action bell { effect { alarm := true; } }
reward = served;
proc main() {
  pconc {
    whenever alarm { ring; }
  } then {
    while n < 400 {
      let k = n % 5 + 1;
      if not exists j in Job: not done(j) { reset_all; }
      solve (horizon: 3) {
        pick j in Job where not done(j) { work(j); }
      }
      if exists j in Job: not done(j) and j != k {
        search {
          pick j in Job where not done(j) and j != k { work(j); }
        }
      }
      tick;
    }
  }
}
";

/// The run's events as text, and the size of its tables at the end.
fn run(c: &Compiled, collect_above: usize) -> (Vec<String>, usize) {
    let proc = c.prog.proc_named("main").unwrap();
    let state = act::initial_state(&c.prog).unwrap();
    let bells = [3.0, 50.0, 120.5, 199.0]
        .iter()
        .map(|t| exog(c, *t, "bell", Vec::new()))
        .collect();
    let mut world = Symbolic::new(state.clone(), 7, bells);
    let opts = RunOptions {
        until: 3600.0,
        max_steps: 100_000,
        seed: 7,
    };
    let mut runner = Runner::new(&c.prog, &c.sources, proc, state, opts);
    runner.collect_above(collect_above);
    let mut events = Vec::new();
    let r = runner.run(&mut world, &mut |e: &Event| {
        events.push(e.to_json().to_string())
    });
    assert!(r.is_ok(), "{:?}", r.err().map(|e| e.message));
    (events, runner.semantics().table_size())
}

#[test]
fn a_run_that_collects_makes_the_same_trace_in_bounded_tables() {
    let c = compile_str(LONG);
    let (kept, all) = run(&c, usize::MAX);
    let (collected, small) = run(&c, 200);
    assert!(kept.len() > 1_500, "a long run: {} events", kept.len());
    assert_eq!(kept, collected, "collection changed the run");
    assert!(kept.iter().filter(|e| e.contains("\"ring\"")).count() == 4);
    // Without collection the tables grow with the run; with it they stay near what one
    // round of the loop needs.
    assert!(all > 2_000, "the tables grow: {all}");
    assert!(small < 600, "collected tables: {small} (without: {all})");
    eprintln!("tables: {all} entries kept, {small} collected");
}
