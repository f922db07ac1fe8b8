//! Execution monitoring of `search` plans in an environment whose clock moves on its own:
//! the time breaks a plan only when the plan depends on it.

mod common;
use common::{compile_str, trace_of};
use readylog_runtime::env::{ActionCall, Environment, Report, Signature};
use readylog_runtime::event::Event;
use readylog_runtime::ir::Program;
use readylog_runtime::symbolic::Symbolic;
use readylog_runtime::{RunError, RunOptions, Runner, State, act};

/// The symbolic world, whose clock moves one second more with every action completed
/// (a real robot's actions take time the model does not declare).
struct Clocked {
    inner: Symbolic,
    skew: f64,
}

impl Environment for Clocked {
    fn signature(&self) -> Signature {
        self.inner.signature()
    }

    fn now(&self) -> f64 {
        self.inner.now() + self.skew
    }

    fn start(&mut self, prog: &Program, state: &State, call: &ActionCall) -> Result<(), RunError> {
        self.inner.start(prog, state, call)
    }

    fn advance(
        &mut self,
        prog: &Program,
        state: &State,
        until: Option<f64>,
    ) -> Result<Vec<Report>, RunError> {
        let reports = self
            .inner
            .advance(prog, state, until.map(|u| u - self.skew))?;
        if reports.iter().any(|r| matches!(r, Report::Done { .. })) {
            self.skew += 1.0;
        }
        Ok(reports)
    }

    fn halt(&mut self) -> Result<(), RunError> {
        self.inner.halt()
    }

    fn next_event(&self) -> Option<f64> {
        self.inner.next_event().map(|t| t + self.skew)
    }
}

/// Runs `main` of `text` in the clocked world; its events.
fn run_clocked(text: &str) -> Vec<Event> {
    let c = compile_str(text);
    let state = act::initial_state(&c.prog).expect("initial state");
    let mut world = Clocked {
        inner: Symbolic::new(state.clone(), 1, Vec::new()),
        skew: 0.0,
    };
    let main = c.prog.proc_named("main").expect("main");
    let mut runner = Runner::new(&c.prog, &c.sources, main, state, RunOptions::default());
    let mut events = Vec::new();
    let r = runner.run(&mut world, &mut |e| events.push(e.clone()));
    r.unwrap_or_else(|e| panic!("{}: {events:#?}", e.message));
    events
}

fn replans(events: &[Event]) -> Vec<String> {
    events
        .iter()
        .filter_map(|e| match e {
            Event::Replan { reason, .. } => Some(reason.clone()),
            _ => None,
        })
        .collect()
}

const MODEL: &str = "fluent at: int = 0
action step { effect { at := at + 1; } }";

#[test]
fn a_moving_clock_does_not_break_a_plan_that_never_reads_the_time() {
    let events = run_clocked(&format!(
        "{MODEL}\nproc main() {{ search {{ while at < 4 {{ step; }} }} report \"at \", at, \" at \", now; }}"
    ));
    assert_eq!(replans(&events), Vec::<String>::new(), "{events:#?}");
    assert_eq!(
        trace_of(&events),
        ["step", "step", "step", "step", "report: at 4 at 4.0"]
    );
    let plans = events
        .iter()
        .filter(|e| matches!(e, Event::Plan { .. }))
        .count();
    assert_eq!(plans, 1);
}

#[test]
fn a_moving_clock_breaks_a_plan_that_depends_on_now() {
    let events = run_clocked(&format!(
        "{MODEL}\nproc main() {{ search {{ while at < 4 {{ step; }} test now < 100.0; }} }}"
    ));
    let why = replans(&events);
    assert_eq!(why.len(), 4, "{events:#?}");
    assert!(why.iter().all(|w| w.starts_with("time differs")), "{why:?}");
    assert_eq!(trace_of(&events), ["step"; 4]);
}

#[test]
fn a_changed_fluent_still_breaks_a_plan_whatever_the_clock() {
    // The door closes while the second step is in flight: the plan expected it open, so it
    // replans once because the world differs; the new plan opens the door first, so the
    // step in flight is halted.
    let text = "fluent at: int = 0
         fluent door: bool = true
         exogenous action close_door { effect { door := false; } }
         action step { requires door; duration 1.0; effect { at := at + 1; } }
         action open_door { requires not door; effect { door := true; } }
         proc main() { search { while at < 3 { choose { step; } or { open_door; } } } }";
    let c = compile_str(text);
    let state = act::initial_state(&c.prog).expect("initial state");
    let close = common::exog(&c, 1.5, "close_door", vec![]);
    let mut world = Clocked {
        inner: Symbolic::new(state.clone(), 1, vec![close]),
        skew: 0.0,
    };
    let main = c.prog.proc_named("main").expect("main");
    let mut runner = Runner::new(&c.prog, &c.sources, main, state, RunOptions::default());
    let mut events = Vec::new();
    runner
        .run(&mut world, &mut |e| events.push(e.clone()))
        .unwrap_or_else(|e| panic!("{}: {events:#?}", e.message));
    let why = replans(&events);
    assert_eq!(why.len(), 1, "{events:#?}");
    assert!(why[0].starts_with("the world differs"), "{why:?}");
    assert_eq!(trace_of(&events), ["step", "open_door", "step", "step"]);
    assert!(events.iter().any(|e| matches!(e, Event::Halted { .. })));
}
