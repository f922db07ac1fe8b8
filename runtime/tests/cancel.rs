//! `Runner::cancel_when`: a set flag stops a run before its next step, with the summary so far.

mod common;
use common::compile_str;
use readylog_runtime::event::Event;
use readylog_runtime::symbolic::Symbolic;
use readylog_runtime::{RunOptions, Runner, act};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

const FOREVER: &str = "
fluent ticks: int = 0
action tick { duration 1; effect { ticks := ticks + 1; } }
proc main() { while true { tick; } }
";

#[test]
fn a_flag_set_during_the_run_stops_it_at_the_next_step_with_the_summary_so_far() {
    let c = compile_str(FOREVER);
    let proc = c.prog.proc_named("main").expect("main");
    let state = act::initial_state(&c.prog).expect("initial state");
    let mut world = Symbolic::new(state.clone(), 1, Vec::new());
    let mut runner = Runner::new(&c.prog, &c.sources, proc, state, RunOptions::default());
    let flag = Arc::new(AtomicBool::new(false));
    runner.cancel_when(Arc::clone(&flag));
    let mut actions = 0;
    let summary = runner
        .run(&mut world, &mut |e| {
            if matches!(e, Event::Action { .. }) {
                actions += 1;
                if actions == 3 {
                    flag.store(true, Ordering::Relaxed);
                }
            }
        })
        .expect("an interrupted run is not a failure");
    assert_eq!(summary.ended, "interrupted");
    assert_eq!(summary.actions, 3);
    assert_eq!(summary.time, 3.0);
}
