//! Running statements: a run that may pause (breakpoints, `:step`) and go on later, with
//! its trace, the history of what happened, the watched expressions, and Ctrl-C.

use super::session::{Gen, Session};
use super::show;
use readylog_runtime::eval::Ctx;
use readylog_runtime::event::Event;
use readylog_runtime::ir::{Named, ProcId};
use readylog_runtime::online::debug::{Paused, Pauses};
use readylog_runtime::symbolic::Symbolic;
use readylog_runtime::value::{Value, real};
use readylog_runtime::{RunOptions, Runner, State};
use std::sync::Arc;
use std::sync::atomic::Ordering;

self_cell::self_cell!(
    /// A runner that borrows the program it runs (kept alive by the `Arc`).
    pub struct LiveRunner {
        owner: Arc<Gen>,
        #[not_covariant]
        dependent: Runner,
    }
);

/// A statement being run, paused between transitions.
pub struct Live {
    /// What runs (`main`, or the statement typed).
    pub what: String,
    /// The runner and its program.
    pub runner: LiveRunner,
    /// The symbolic world it acts in.
    pub world: Symbolic,
    /// Paused at a breakpoint: going on takes that transition without stopping again.
    pub at_break: bool,
}

impl Session {
    /// Starts procedure `proc` of the current program from the current state and runs it
    /// (`steps` transitions at most); `what` names it in messages.
    pub fn start(&mut self, proc: ProcId, what: String, steps: Option<u64>) {
        self.abandon();
        let seed = self.next_seed();
        let opts = RunOptions {
            until: self.state.time + self.limits.0,
            max_steps: self.limits.1,
            seed,
        };
        let state = self.state.clone();
        let runner = LiveRunner::new(self.compiled.clone(), |g| {
            Runner::new(&g.prog, &g.sources, proc, state.clone(), opts)
        });
        let world = Symbolic::new(state, seed, Vec::new());
        self.live = Some(Live {
            what,
            runner,
            world,
            at_break: false,
        });
        self.drive(steps, None);
    }

    /// The seed of the next run: the one set, then the next ones.
    fn next_seed(&mut self) -> u64 {
        let s = self.seed.0.wrapping_add(self.seed.1);
        self.seed.1 += 1;
        s
    }

    /// Goes on with the paused run: `steps` transitions at most, up to time `until`.
    pub fn resume(&mut self, steps: Option<u64>, until: Option<f64>) {
        if self.live.is_none() {
            return self.complain(
                "nothing is paused: type a statement, or `:run`/`:step` to start `main`",
            );
        }
        let until = until.unwrap_or(self.state.time + self.limits.0);
        self.drive(steps, Some(until));
    }

    /// Runs the live run until it ends or pauses, then reports how.
    fn drive(&mut self, steps: Option<u64>, until: Option<f64>) {
        let Some(live) = self.live.as_mut() else {
            return;
        };
        let resume = std::mem::take(&mut live.at_break);
        self.cancel.store(false, Ordering::SeqCst);
        let pauses = Pauses {
            actions: Vec::new(),
            procs: Vec::new(),
            transitions: steps,
            cancel: Some(self.cancel.clone()),
        };
        let breaks = &self.breaks;
        let (trace, history, watches) = (self.trace, &mut self.history, &mut self.watches);
        let world: &mut dyn readylog_runtime::Environment =
            match self.world.as_mut().and_then(|w| w.env.as_mut()) {
                Some(solo) => solo,
                None => &mut live.world,
            };
        let (result, state, taken) = live.runner.with_dependent_mut(|g, runner| {
            let mut pauses = pauses;
            for b in breaks {
                match g.prog.names.get(b) {
                    Some(Named::Action(a)) => pauses.actions.push(*a),
                    Some(Named::Proc(p)) => pauses.procs.push(*p),
                    _ => {}
                }
            }
            if let Some(t) = until {
                runner.set_until(t);
            }
            let mut sink = |e: &Event| {
                if trace {
                    println!("{}", e.text());
                }
                if matches!(
                    e,
                    Event::Action { .. }
                        | Event::Exog { .. }
                        | Event::Sensed { .. }
                        | Event::Halted { .. }
                ) {
                    history.push(e.clone());
                }
            };
            let mut watch = |s: &State| check_watches(watches, &g.prog, s);
            let r = runner.run_paused(world, &mut sink, &pauses, resume, &mut watch);
            (r, runner.state().clone(), runner.steps_taken())
        });
        self.cancel.store(false, Ordering::SeqCst);
        self.state = state;
        let t = real(self.state.time);
        let what = live.what.clone();
        match result {
            Ok(Paused::Final(s)) => {
                self.live = None;
                println!(
                    "ok: {} after {}, {}, at t = {t}",
                    s.ended,
                    plural(s.actions, "action"),
                    plural(s.steps, "step")
                );
            }
            Ok(Paused::TimeLimit(s)) => {
                let n = plural(s.steps, "step");
                println!("paused at the time limit after {n}, at t = {t} (`:run` goes on)");
            }
            Ok(Paused::Break(at)) => {
                live.at_break = true;
                let at = if self.compiled.prog.proc_named(&at).is_some() {
                    format!("entering `{at}`")
                } else {
                    format!("before `{at}`")
                };
                println!("break: `{what}` paused {at} at t = {t} (`:step`, `:run` go on)");
            }
            Ok(Paused::Steps) => println!("paused at t = {t} ({} so far)", plural(taken, "step")),
            Ok(Paused::Cancelled) => {
                self.live = None;
                println!(
                    "interrupted: `{what}` stopped after {} at t = {t}",
                    plural(taken, "step")
                );
            }
            Err(e) => {
                self.live = None;
                show::failure(&e, &self.compiled.sources);
                self.failed = true;
            }
        }
    }

    /// Sets the state of the session and of a paused run (after an exogenous event).
    pub fn set_state(&mut self, s: State) {
        if let Some(live) = &mut self.live {
            live.runner
                .with_dependent_mut(|_, r| r.set_state(s.clone()));
            let seed = self.seed.0.wrapping_add(self.seed.1);
            self.seed.1 += 1;
            live.world = Symbolic::new(s.clone(), seed, Vec::new());
        }
        check_watches(&mut self.watches, &self.compiled.prog, &s);
        self.state = s;
    }
}

/// Prints every watched expression whose value changed in `s`.
pub fn check_watches(
    watches: &mut [super::session::Watch],
    prog: &readylog_runtime::ir::Program,
    s: &State,
) {
    for w in watches {
        let v = Ctx::new(prog, s)
            .eval(&w.ex, &mut vec![Value::None; w.locals as usize])
            .unwrap_or(Value::None);
        if w.last.as_ref() != Some(&v) {
            println!("watch: {} = {}", w.text, show::value(&v, prog));
            w.last = Some(v);
        }
    }
}

/// `1 step`, `2 steps`.
pub fn plural(n: u64, word: &str) -> String {
    if n == 1 {
        format!("1 {word}")
    } else {
        format!("{n} {word}s")
    }
}
