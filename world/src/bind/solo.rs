//! One robot's program driving a world directly, without threads: the world steps inside
//! [`Environment::advance`]. The other robots of the world stand still. This is how the REPL
//! (and an embedder) runs statements against a scenario's world.

use super::convert::{Symbols, instance_key};
use crate::model::{WVal, WorldEvent, WorldModel};
use crate::params::SimParams;
use readylog_runtime::env::Signature;
use readylog_runtime::ir::Program;
use readylog_runtime::{ActionCall, Environment, Report, RunError, State, act};
use std::collections::HashMap;

/// A world seen by one robot's program.
pub struct SoloEnv {
    world: Box<dyn WorldModel>,
    robot: usize,
    params: SimParams,
    syms: Symbols,
    sensed: HashMap<String, WVal>,
    /// A program-local action in flight ends at this time.
    local_until: Option<f64>,
    busy: bool,
    in_flight: Option<usize>,
    steps: u64,
}

impl SoloEnv {
    /// Robot `robot` of `world`, running `prog`.
    #[must_use]
    pub fn new(
        world: Box<dyn WorldModel>,
        robot: usize,
        params: SimParams,
        prog: &Program,
    ) -> Self {
        SoloEnv {
            world,
            robot,
            params,
            syms: Symbols::of(prog),
            sensed: HashMap::new(),
            local_until: None,
            busy: false,
            in_flight: None,
            steps: 0,
        }
    }

    /// The world.
    #[must_use]
    pub fn world(&self) -> &dyn WorldModel {
        self.world.as_ref()
    }

    /// Writes the world's sensed values for this robot into `state` (before a program starts).
    pub fn sense_into(&mut self, prog: &Program, state: &mut State) -> Result<(), RunError> {
        for r in self.changed_sensed() {
            if let Some(Report::Sensed(f, args, v)) = self.report(prog, r)? {
                state.set(prog, f, &args, v);
            }
        }
        Ok(())
    }

    fn changed_sensed(&mut self) -> Vec<(String, Vec<WVal>, WVal)> {
        let mut out = Vec::new();
        self.world.sense(self.robot, &mut out);
        out.retain(|(n, a, v)| {
            let key = instance_key(n, a);
            let changed = self.sensed.get(&key) != Some(v);
            if changed {
                self.sensed.insert(key, v.clone());
            }
            changed
        });
        out
    }

    fn report(
        &self,
        prog: &Program,
        (name, args, v): (String, Vec<WVal>, WVal),
    ) -> Result<Option<Report>, RunError> {
        self.syms
            .sensed(prog, &name, &args, &v)
            .map_err(|m| RunError::new(format!("the world's `{name}`: {m}")))
    }

    fn exog(&self, prog: &Program, e: WorldEvent) -> Result<Option<Report>, RunError> {
        if e.robot.is_some_and(|r| r != self.robot) {
            return Ok(None);
        }
        self.syms
            .exog(prog, &e.name, &e.args)
            .map_err(|m| RunError::new(format!("the world's `{}`: {m}", e.name)))
    }
}

impl Environment for SoloEnv {
    fn signature(&self) -> Signature {
        Signature::default()
    }

    fn now(&self) -> f64 {
        self.world.time()
    }

    fn start(&mut self, prog: &Program, state: &State, call: &ActionCall) -> Result<(), RunError> {
        let a = &prog.actions[call.action as usize];
        self.in_flight = Some(call.action as usize);
        if a.is_extern {
            let args = self.syms.wvals(&call.args);
            self.world
                .start(self.robot, &a.name, &args)
                .map_err(|m| RunError::new(format!("`{}`: {m}", a.name)))?;
            self.busy = true;
        } else {
            let d = act::duration(prog, state, call.action, &call.args)?;
            self.local_until = Some(self.world.time() + d.max(0.0));
        }
        Ok(())
    }

    fn advance(
        &mut self,
        prog: &Program,
        _state: &State,
        until: Option<f64>,
    ) -> Result<Vec<Report>, RunError> {
        let per_cycle = self.params.steps_per(self.params.cycle_hz);
        let mut out = Vec::new();
        let mut events = Vec::new();
        loop {
            let now = self.world.time();
            if self.local_until.is_some_and(|t| t <= now + 1e-9) {
                self.local_until = None;
                out.push(Report::Done {
                    outcome: None,
                    sensed: None,
                });
            } else if self.busy {
                if let Some(d) = self.world.take_done(self.robot) {
                    self.busy = false;
                    let declared = self
                        .in_flight
                        .and_then(|a| prog.actions.get(a))
                        .is_some_and(|a| a.outcomes.iter().any(|o| o.name == d.outcome));
                    let sensed = d.sensed.map(|v| self.syms.value(&v)).transpose();
                    out.push(Report::Done {
                        outcome: declared.then_some(d.outcome),
                        sensed: sensed.map_err(RunError::new)?,
                    });
                }
            }
            if !out.is_empty() || until.is_some_and(|u| u <= now + 1e-9) {
                return Ok(out);
            }
            self.world.step(self.params.dt);
            self.steps += 1;
            self.world.take_events(&mut events);
            for e in events.drain(..) {
                out.extend(self.exog(prog, e)?);
            }
            if self.steps % per_cycle == 0 {
                for r in self.changed_sensed() {
                    out.extend(self.report(prog, r)?);
                }
            }
        }
    }

    fn halt(&mut self) -> Result<(), RunError> {
        if self.busy {
            self.world.halt(self.robot);
        }
        self.busy = false;
        self.local_until = None;
        Ok(())
    }

    fn next_event(&self) -> Option<f64> {
        Some(f64::INFINITY)
    }
}
