//! Running online with pauses, for a REPL or a debugger: breakpoints on actions and
//! procedures, a number of transitions, and a cancel flag set from another thread.
//!
//! The cycle is [`Runner::run`]'s, one transition at a time, with the checks in between.

use super::Runner;
use crate::env::Environment;
use crate::error::RunError;
use crate::event::{Event, call_text};
use crate::ir::{ActionId, ProcId};
use crate::state::State;
use crate::trans::{Step, Tr};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// What pauses a run started with [`Runner::run_paused`].
#[derive(Clone, Debug, Default)]
pub struct Pauses {
    /// Pause before any of these actions is done.
    pub actions: Vec<ActionId>,
    /// Pause when any of these procedures is about to be entered.
    pub procs: Vec<ProcId>,
    /// Pause after this many transitions (`None`: run to the end).
    pub transitions: Option<u64>,
    /// Stop as soon as this is set (checked before every transition; not cleared here).
    pub cancel: Option<Arc<AtomicBool>>,
}

/// Why [`Runner::run_paused`] returned.
#[derive(Clone, Debug, PartialEq)]
pub enum Paused {
    /// The program reached a final configuration (the `end` event was given to the sink).
    Final(crate::online::Summary),
    /// The simulated time passed the run's limit.
    TimeLimit(crate::online::Summary),
    /// A breakpoint: what is about to happen (`move(north)`, or `deliver` for a procedure).
    Break(String),
    /// The requested number of transitions were taken.
    Steps,
    /// The cancel flag was set.
    Cancelled,
}

impl Runner<'_> {
    /// Runs like [`Runner::run`] until the program ends or something in `pauses` stops it.
    /// With `resume`, breakpoints are not checked before the first transition (the one a
    /// previous call stopped at). `watch` sees the state after every transition and wait.
    pub fn run_paused(
        &mut self,
        env: &mut dyn Environment,
        sink: &mut dyn FnMut(&Event),
        pauses: &Pauses,
        resume: bool,
        watch: &mut dyn FnMut(&State),
    ) -> Result<Paused, RunError> {
        let mut taken = 0u64;
        let mut check_breaks = !resume;
        loop {
            if pauses
                .cancel
                .as_ref()
                .is_some_and(|c| c.load(Ordering::Relaxed))
            {
                return Ok(Paused::Cancelled);
            }
            if pauses.transitions.is_some_and(|n| taken >= n) {
                return Ok(Paused::Steps);
            }
            if self.steps >= self.opts.max_steps {
                return Err(RunError::new(format!(
                    "the run used up its budget of {} steps",
                    self.opts.max_steps
                ))
                .with_hint("raise it with `--max-steps N`"));
            }
            if self.state.time > self.opts.until {
                return Ok(Paused::TimeLimit(self.summary("time limit")));
            }
            let mut trs = Vec::new();
            self.sem.trans(self.node, &self.state, &mut trs)?;
            self.flush_notes(sink);
            if let Some(i) = trs.iter().position(|t| !matches!(t.step, Step::Wait(..))) {
                if check_breaks {
                    if let Some(what) = self.breakpoint(&trs[i], pauses) {
                        return Ok(Paused::Break(what));
                    }
                }
                let i = self.choose(&trs, i);
                self.instant
                    .step(self.prog(), self.state.time, &trs, &trs[i])?;
                self.take(trs[i].clone(), env, sink)?;
                taken += 1;
                check_breaks = true;
                watch(&self.state);
                continue;
            }
            if trs.is_empty() && self.sem.is_final(self.node, &self.state)? {
                let s = self.summary("final");
                sink(&Event::End {
                    time: s.time,
                    steps: s.steps,
                    actions: s.actions,
                });
                return Ok(Paused::Final(s));
            }
            if !self.wait(&trs, env, sink)? {
                return Err(self.stuck(&trs));
            }
            watch(&self.state);
        }
    }

    /// Moves the run's time limit (simulated seconds).
    pub fn set_until(&mut self, until: f64) {
        self.opts.until = until;
        self.sem.time_limit = until;
    }

    /// The transitions taken so far.
    #[must_use]
    pub fn steps_taken(&self) -> u64 {
        self.steps
    }

    /// The breakpoint the transition `t` is about to hit, if any.
    fn breakpoint(&mut self, t: &Tr, pauses: &Pauses) -> Option<String> {
        let prog = self.prog();
        if let Step::Action(a, args) = &t.step {
            if pauses.actions.contains(a) {
                return Some(call_text(&prog.actions[*a as usize].name, args, prog));
            }
        }
        if pauses.procs.is_empty() {
            return None;
        }
        let mut entered = Vec::new();
        let _ = self.frontier(self.node, &mut entered, 0);
        entered.into_iter().find(|name| {
            pauses
                .procs
                .iter()
                .any(|p| prog.procs[*p as usize].name == *name)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::online::RunOptions;
    use crate::symbolic::Symbolic;
    use readylog_lang::check::{check, load};

    const PROGRAM: &str = "fluent x: int = 0\n\
        action inc { effect { x := x + 1; } }\n\
        action dec { effect { x := x - 1; } }\n\
        proc down() { dec; }\n\
        proc main() { inc; inc; down(); inc; }\n";

    fn compiled() -> (crate::ir::Program, readylog_lang::SourceMap) {
        let (loaded, _) = load("t.rlg", PROGRAM.to_string(), &mut |_| Err("no".into()));
        let (env, diags) = check(&loaded);
        assert!(diags.is_empty(), "{diags:?}");
        (crate::compile(&loaded, &env), loaded.sources)
    }

    fn actions(events: &[Event]) -> Vec<String> {
        events
            .iter()
            .filter_map(|e| match e {
                Event::Action { action, .. } => Some(action.clone()),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn a_procedure_breakpoint_stops_before_its_first_action_and_resumes() {
        let (prog, sources) = compiled();
        let s = crate::act::initial_state(&prog).unwrap();
        let main = prog.proc_named("main").unwrap();
        let mut r = Runner::new(&prog, &sources, main, s.clone(), RunOptions::default());
        let mut world = Symbolic::new(s, 1, Vec::new());
        let pauses = Pauses {
            procs: vec![prog.proc_named("down").unwrap()],
            ..Pauses::default()
        };
        let mut events = Vec::new();
        let mut sink = |e: &Event| events.push(e.clone());
        let first = r.run_paused(&mut world, &mut sink, &pauses, false, &mut |_| {});
        assert_eq!(first, Ok(Paused::Break("down".into())));
        let rest = r.run_paused(&mut world, &mut sink, &pauses, true, &mut |_| {});
        assert!(matches!(rest, Ok(Paused::Final(_))), "{rest:?}");
        assert_eq!(actions(&events), ["inc", "inc", "dec", "inc"]);
    }

    #[test]
    fn an_action_breakpoint_and_a_step_count_pause_the_run() {
        let (prog, sources) = compiled();
        let s = crate::act::initial_state(&prog).unwrap();
        let main = prog.proc_named("main").unwrap();
        let mut r = Runner::new(&prog, &sources, main, s.clone(), RunOptions::default());
        let mut world = Symbolic::new(s, 1, Vec::new());
        let dec = match prog.names["dec"] {
            crate::ir::Named::Action(a) => a,
            _ => unreachable!(),
        };
        let at_dec = Pauses {
            actions: vec![dec],
            ..Pauses::default()
        };
        let mut sink = |_: &Event| {};
        let got = r.run_paused(&mut world, &mut sink, &at_dec, false, &mut |_| {});
        assert_eq!(got, Ok(Paused::Break("dec".into())));
        let one = Pauses {
            transitions: Some(1),
            ..at_dec
        };
        let mut seen = Vec::new();
        let got = r.run_paused(&mut world, &mut sink, &one, true, &mut |s| {
            seen.push(s.clone());
        });
        assert_eq!(got, Ok(Paused::Steps));
        assert_eq!(seen.len(), 1);
        assert_eq!(r.steps_taken(), 3);
    }

    #[test]
    fn a_set_cancel_flag_stops_before_the_next_transition() {
        let (prog, sources) = compiled();
        let s = crate::act::initial_state(&prog).unwrap();
        let main = prog.proc_named("main").unwrap();
        let mut r = Runner::new(&prog, &sources, main, s.clone(), RunOptions::default());
        let mut world = Symbolic::new(s, 1, Vec::new());
        let flag = Arc::new(AtomicBool::new(true));
        let pauses = Pauses {
            cancel: Some(flag),
            ..Pauses::default()
        };
        let got = r.run_paused(&mut world, &mut |_| {}, &pauses, false, &mut |_| {});
        assert_eq!(got, Ok(Paused::Cancelled));
        assert_eq!(r.steps_taken(), 0);
    }
}
