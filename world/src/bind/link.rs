//! The messages between a robot's program thread and the world's scheduler, and the robot
//! side: an [`Environment`] that forwards to the scheduler and waits for its answer.

use super::convert::{Symbols, instance_key};
use crate::model::WVal;
use readylog_runtime::env::Signature;
use readylog_runtime::event::Event;
use readylog_runtime::ir::{FluentId, Program};
use readylog_runtime::{ActionCall, Environment, Report, RunError, State, Summary, Value, act};
use std::collections::HashMap;
use std::sync::mpsc::{Receiver, Sender};

/// The message a robot's environment gets when the scenario is over.
pub(crate) const STOPPED: &str = "the scenario ended";

/// From a robot to the scheduler.
#[derive(Debug)]
pub(crate) enum ToWorld {
    /// Start a skill (`local: None`) or a program-local action taking `local` seconds.
    Start {
        action: String,
        args: Vec<WVal>,
        local: Option<f64>,
        at: Option<String>,
    },
    /// Wait until something happens or time `until`; `writes` are shared-fluent assignments.
    Advance {
        until: Option<f64>,
        writes: Vec<SharedWrite>,
    },
    /// Stop the action in flight.
    Halt,
    /// A trace event of the program (no answer).
    Event(Event),
    /// The program ended.
    Finished(Result<Option<Summary>, RunError>),
}

/// From the scheduler to a robot.
#[derive(Debug)]
pub(crate) enum ToRobot {
    /// Go on (the first message starts the program).
    Ok,
    /// The skill could not start.
    Failed(String),
    /// What happened, and the time now.
    Reports(f64, Vec<WReport>),
    /// The scenario is over.
    Stop,
}

/// What happened, in the world's terms.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum WReport {
    Done {
        outcome: Option<String>,
        sensed: Option<WVal>,
    },
    Exog(String, Vec<WVal>),
    Sensed(String, Vec<WVal>, WVal),
}

/// One assignment to a shared fluent instance, with the value the writer last knew.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct SharedWrite {
    pub(crate) key: String,
    pub(crate) name: String,
    pub(crate) args: Vec<WVal>,
    pub(crate) value: WVal,
    pub(crate) base: WVal,
}

/// One shared fluent instance as this robot last knew it.
struct SharedSlot {
    fluent: FluentId,
    args: Vec<Value>,
    last: Value,
}

/// A robot's view of the world: forwards every call to the scheduler.
pub(crate) struct RobotEnv {
    robot: usize,
    tx: Sender<(usize, ToWorld)>,
    rx: Receiver<ToRobot>,
    now: f64,
    syms: Symbols,
    sig: Signature,
    shared: Vec<SharedSlot>,
    shared_index: HashMap<String, usize>,
    in_flight: Option<usize>,
    at: Option<String>,
}

impl RobotEnv {
    pub(crate) fn new(
        robot: usize,
        tx: Sender<(usize, ToWorld)>,
        rx: Receiver<ToRobot>,
        prog: &Program,
        state: &State,
        sig: Signature,
    ) -> Self {
        let syms = Symbols::of(prog);
        let shared = super::shared::instances(prog, state);
        let shared_index = shared
            .iter()
            .enumerate()
            .map(|(i, (f, args, _))| {
                let name = &prog.fluents[*f as usize].name;
                (instance_key(name, &syms.wvals(args)), i)
            })
            .collect();
        RobotEnv {
            robot,
            tx,
            rx,
            now: state.time,
            syms,
            sig,
            shared: shared
                .into_iter()
                .map(|(fluent, args, last)| SharedSlot { fluent, args, last })
                .collect(),
            shared_index,
            in_flight: None,
            at: None,
        }
    }

    fn send(&self, m: ToWorld) -> Result<(), RunError> {
        self.tx
            .send((self.robot, m))
            .map_err(|_| RunError::new(STOPPED))
    }

    fn recv(&self) -> Result<ToRobot, RunError> {
        match self.rx.recv() {
            Ok(ToRobot::Stop) | Err(_) => Err(RunError::new(STOPPED)),
            Ok(m) => Ok(m),
        }
    }

    /// The shared fluent instances this robot changed since it last told the world.
    fn writes(&mut self, prog: &Program, state: &State) -> Vec<SharedWrite> {
        let mut out = Vec::new();
        for slot in &mut self.shared {
            let now = super::shared::read(prog, state, slot.fluent, &slot.args);
            if now != slot.last {
                let name = prog.fluents[slot.fluent as usize].name.clone();
                let args = self.syms.wvals(&slot.args);
                out.push(SharedWrite {
                    key: instance_key(&name, &args),
                    name,
                    args,
                    value: self.syms.wval(&now),
                    base: self.syms.wval(&slot.last),
                });
                slot.last = now;
            }
        }
        out
    }

    /// Whether the action in flight declares outcome `o` (an outcome the program does not
    /// model is left to its `observe` conditions and fallback).
    fn declares(&self, prog: &Program, o: &str) -> bool {
        self.in_flight
            .and_then(|a| prog.actions.get(a))
            .is_some_and(|a| a.outcomes.iter().any(|x| x.name == o))
    }

    fn report(&mut self, prog: &Program, r: WReport) -> Result<Option<Report>, RunError> {
        let bad = |m: String| {
            RunError::new(format!(
                "the world sent a value the program cannot hold: {m}"
            ))
        };
        Ok(match r {
            WReport::Done { outcome, sensed } => Some(Report::Done {
                outcome,
                sensed: sensed
                    .map(|v| self.syms.value(&v))
                    .transpose()
                    .map_err(bad)?,
            }),
            WReport::Exog(name, args) => self.syms.exog(prog, &name, &args).map_err(bad)?,
            WReport::Sensed(name, args, value) => {
                let r = self.syms.sensed(prog, &name, &args, &value).map_err(bad)?;
                if let Some(Report::Sensed(_, _, v)) = &r {
                    if let Some(i) = self.shared_index.get(&instance_key(&name, &args)) {
                        self.shared[*i].last = v.clone();
                    }
                }
                r
            }
        })
    }
}

impl Environment for RobotEnv {
    fn signature(&self) -> Signature {
        self.sig.clone()
    }

    fn now(&self) -> f64 {
        self.now
    }

    fn position(&mut self, at: &str) {
        self.at = Some(at.to_string());
    }

    fn start(&mut self, prog: &Program, state: &State, call: &ActionCall) -> Result<(), RunError> {
        let a = &prog.actions[call.action as usize];
        self.in_flight = Some(call.action as usize);
        let local = if a.is_extern {
            None
        } else {
            Some(act::duration(prog, state, call.action, &call.args)?)
        };
        let at = self.at.take();
        self.send(ToWorld::Start {
            action: a.name.clone(),
            args: self.syms.wvals(&call.args),
            local,
            at,
        })?;
        match self.recv()? {
            ToRobot::Failed(m) => Err(RunError::new(format!("`{}`: {m}", a.name))),
            _ => Ok(()),
        }
    }

    fn advance(
        &mut self,
        prog: &Program,
        state: &State,
        until: Option<f64>,
    ) -> Result<Vec<Report>, RunError> {
        let writes = self.writes(prog, state);
        self.send(ToWorld::Advance { until, writes })?;
        let ToRobot::Reports(now, reports) = self.recv()? else {
            return Ok(Vec::new());
        };
        self.now = now;
        let mut out = Vec::new();
        for r in reports {
            let r = match r {
                WReport::Done { outcome, sensed } => WReport::Done {
                    outcome: outcome.filter(|o| self.declares(prog, o)),
                    sensed,
                },
                r => r,
            };
            out.extend(self.report(prog, r)?);
        }
        Ok(out)
    }

    fn halt(&mut self) -> Result<(), RunError> {
        self.send(ToWorld::Halt)?;
        self.recv().map(|_| ())
    }

    fn next_event(&self) -> Option<f64> {
        Some(f64::INFINITY)
    }
}

/// Sends the program's trace event to the scheduler.
pub(crate) fn forward(tx: &Sender<(usize, ToWorld)>, robot: usize, e: &Event) {
    let _ = tx.send((robot, ToWorld::Event(e.clone())));
}
