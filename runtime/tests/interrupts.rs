//! `pconc`/`whenever` with exogenous events and durative actions, `wait_for` over
//! continuous fluents, `prob` and stochastic outcomes online.

mod common;
use common::{compile_str, exog, run_with, trace_of};
use readylog_runtime::event::Event;

const ALARM: &str = "
fluent alarm: bool = false
fluent served: int = 0
exogenous action smoke { effect { alarm := true; } }
action ring { requires alarm; effect { alarm := false; } }
action serve { duration 5; effect { served := served + 1; } }
action go_east { }
action go_west { }
proc main() {
  pconc { whenever alarm { ring; } }
  then { go_east; while served < 3 { serve; } go_west; }
}
";

#[test]
fn whenever_fires_mid_sequence_and_halts_the_lower_action_in_flight() {
    let c = compile_str(ALARM);
    // serve runs over [0, 5], then [5, 10]; smoke at 7 comes while the second is in flight.
    let (events, r) = run_with(&c, "main", 1, vec![exog(&c, 7.0, "smoke", vec![])]);
    let summary = r.unwrap_or_else(|e| panic!("{}: {events:#?}", e.message));
    assert_eq!(summary.ended, "final");
    let halted: Vec<&Event> = events
        .iter()
        .filter(|e| matches!(e, Event::Halted { .. }))
        .collect();
    assert_eq!(halted.len(), 1, "{events:#?}");
    let Event::Halted { time, action } = halted[0] else {
        unreachable!()
    };
    assert_eq!(action, "serve");
    assert_eq!(*time, 7.0);
    let trace = trace_of(&events);
    // The halted serve is not a completed action; served reaches 3 with three more.
    assert_eq!(
        trace,
        ["go_east", "serve", "ring", "serve", "serve", "go_west"],
        "{events:#?}"
    );
    // ring happened at the time of the event.
    let ring = events
        .iter()
        .find_map(|e| match e {
            Event::Action { time, action, .. } if action == "ring" => Some(*time),
            _ => None,
        })
        .expect("ring");
    assert_eq!(ring, 7.0);
    // The exogenous event is in the trace before the ring.
    let exog_at = events
        .iter()
        .position(|e| matches!(e, Event::Exog { action, .. } if action == "smoke"))
        .expect("exog event");
    let ring_at = events
        .iter()
        .position(|e| matches!(e, Event::Action { action, .. } if action == "ring"))
        .expect("ring");
    assert!(exog_at < ring_at);
}

#[test]
fn without_the_event_the_interrupt_never_fires() {
    let c = compile_str(ALARM);
    let (events, r) = run_with(&c, "main", 1, vec![]);
    assert_eq!(r.expect("runs").ended, "final");
    assert_eq!(
        trace_of(&events),
        ["go_east", "serve", "serve", "serve", "go_west"]
    );
    assert!(!events.iter().any(|e| matches!(e, Event::Halted { .. })));
}

#[test]
fn wait_for_over_a_linear_fluent_resumes_at_the_crossing_exactly() {
    let c = compile_str(
        "continuous fluent x: real = 0.0
         action start { effect { x := linear(0.0, 2.0); } }
         action mark { }
         proc main() { start; wait_for x >= 7.0; mark; report now; }",
    );
    let (events, r) = run_with(&c, "main", 1, vec![]);
    r.unwrap_or_else(|e| panic!("{}: {events:#?}", e.message));
    assert_eq!(trace_of(&events), ["start", "mark", "report: 3.5"]);
    let mark = events
        .iter()
        .find_map(|e| match e {
            Event::Action { time, action, .. } if action == "mark" => Some(*time),
            _ => None,
        })
        .expect("mark");
    assert_eq!(mark, 3.5);
    assert!(
        events
            .iter()
            .any(|e| matches!(e, Event::Wait { until, .. } if *until == 3.5)),
        "{events:#?}"
    );
}

#[test]
fn wait_for_that_never_holds_ends_the_run_not_a_hang() {
    let c = compile_str(
        "continuous fluent x: real = 0.0
         proc main() { wait_for x >= 7.0; }",
    );
    // It returns (an error, or the run stops at the time limit), never "final".
    let (_, r) = run_with(&c, "main", 1, vec![]);
    assert!(!matches!(&r, Ok(s) if s.ended == "final"), "{r:?}");
}

#[test]
fn prob_online_follows_the_seeded_coin_and_reports_it() {
    let c = compile_str(
        "action win { }
         action lose { }
         proc main() { prob 0.5 { win; } else { lose; } }",
    );
    let mut wins = 0;
    for seed in 0..200 {
        let (events, r) = run_with(&c, "main", seed, vec![]);
        r.expect("runs");
        let chance = events
            .iter()
            .find_map(|e| match e {
                Event::Chance { first, .. } => Some(*first),
                _ => None,
            })
            .expect("a chance event");
        let expected = if chance { "win" } else { "lose" };
        assert_eq!(trace_of(&events), [expected]);
        wins += usize::from(chance);
    }
    assert!((60..=140).contains(&wins), "{wins} of 200");
}

#[test]
fn stochastic_outcomes_follow_the_declared_probabilities() {
    let c = compile_str(
        "fluent ok: bool = false
         action try_it { outcome good prob 0.8 { ok := true; } outcome bad prob 0.2 { } }
         action yes { }
         action no { }
         proc main() { try_it; if ok { yes; } else { no; } }",
    );
    let n = 2000;
    let mut good = 0;
    for seed in 0..n {
        let (events, r) = run_with(&c, "main", seed, vec![]);
        r.expect("runs");
        let outcome = events
            .iter()
            .find_map(|e| match e {
                Event::Action { outcome, .. } => outcome.clone(),
                _ => None,
            })
            .expect("an outcome");
        let trace = trace_of(&events);
        match outcome.as_str() {
            "good" => {
                good += 1;
                assert_eq!(trace, ["try_it", "yes"]);
            }
            "bad" => assert_eq!(trace, ["try_it", "no"]),
            o => panic!("outcome {o}"),
        }
    }
    let f = f64::from(good) / f64::from(n as u32);
    assert!((f - 0.8).abs() <= 0.03, "frequency {f}");
}
