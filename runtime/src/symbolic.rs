//! The symbolic environment: the program's own action models are the truth.
//!
//! Outcomes are sampled by the declared probabilities from the run's seeded RNG;
//! exogenous events come from a schedule; all timing is simulated.

use crate::act;
use crate::env::{ActionCall, Environment, Report, Signature};
use crate::error::RunError;
use crate::ir::{FluentId, Program};
use crate::state::State;
use crate::value::Value;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// An exogenous event scheduled at a time.
#[derive(Clone, Debug, PartialEq)]
pub struct Scheduled {
    /// When it happens.
    pub time: f64,
    /// The event.
    pub call: ActionCall,
}

struct InFlight {
    call: ActionCall,
    done_at: f64,
    outcome: Option<usize>,
}

/// The symbolic environment.
pub struct Symbolic {
    truth: State,
    rng: ChaCha8Rng,
    schedule: Vec<Scheduled>,
    next: usize,
    flight: Option<InFlight>,
}

impl Symbolic {
    /// A symbolic world starting in `initial`, with a seed and scheduled events (sorted by
    /// time here; events at one time keep their order).
    #[must_use]
    pub fn new(initial: State, seed: u64, mut schedule: Vec<Scheduled>) -> Self {
        schedule.sort_by(|a, b| a.time.total_cmp(&b.time));
        Symbolic {
            truth: initial,
            rng: ChaCha8Rng::seed_from_u64(seed),
            schedule,
            next: 0,
            flight: None,
        }
    }

    /// The world's true state.
    #[must_use]
    pub fn truth(&self) -> &State {
        &self.truth
    }

    fn sample(&mut self, choices: &[(usize, f64)]) -> Option<usize> {
        let total: f64 = choices.iter().map(|c| c.1).sum();
        let mut x = self.rng.random::<f64>() * total;
        for (i, p) in choices {
            if x < *p {
                return Some(*i);
            }
            x -= p;
        }
        choices.last().map(|c| c.0)
    }
}

impl Environment for Symbolic {
    fn signature(&self) -> Signature {
        Signature::default()
    }

    fn now(&self) -> f64 {
        self.truth.time
    }

    fn start(&mut self, prog: &Program, _state: &State, call: &ActionCall) -> Result<(), RunError> {
        let a = call.action;
        let outcome = if prog.actions[a as usize].outcomes.is_empty() {
            None
        } else {
            let choices = act::outcomes(prog, &self.truth, a, &call.args)?;
            let pick = self.sample(&choices);
            if pick.is_none() {
                return Err(RunError::new(format!(
                    "no outcome of `{}` is possible",
                    prog.actions[a as usize].name
                )));
            }
            pick
        };
        let done_at = self.truth.time + act::duration(prog, &self.truth, a, &call.args)?;
        self.flight = Some(InFlight {
            call: call.clone(),
            done_at,
            outcome,
        });
        Ok(())
    }

    fn advance(
        &mut self,
        prog: &Program,
        _state: &State,
        until: Option<f64>,
    ) -> Result<Vec<Report>, RunError> {
        let event_at = self.next_event();
        let done_at = self.flight.as_ref().map(|f| f.done_at);
        let earliest = [event_at, done_at, until]
            .into_iter()
            .flatten()
            .fold(f64::INFINITY, f64::min);
        if !earliest.is_finite() {
            return Ok(Vec::new());
        }
        if event_at.is_some_and(|t| t <= earliest && done_at.is_none_or(|d| t < d)) {
            let ev = self.schedule[self.next].clone();
            self.next += 1;
            self.truth.time = self.truth.time.max(ev.time);
            let mut s = act::apply(prog, &self.truth, ev.call.action, &ev.call.args, None)?;
            s.time = self.truth.time;
            self.truth = s;
            return Ok(vec![Report::Exog(ev.call)]);
        }
        if done_at.is_some_and(|d| d <= earliest) {
            let f = self
                .flight
                .take()
                .ok_or_else(|| RunError::new("no action in flight"))?;
            let mut s = act::apply(prog, &self.truth, f.call.action, &f.call.args, f.outcome)?;
            s.time = f.done_at;
            let action = &prog.actions[f.call.action as usize];
            let sensed = match &action.senses {
                Some((fl, args)) => {
                    let ctx = crate::eval::Ctx::new(prog, &s);
                    let mut frame = f.call.args.to_vec();
                    frame.resize(action.locals as usize, crate::value::Value::None);
                    let args = ctx.args(args, &mut frame)?;
                    Some(no_value(prog, *fl, &action.name, ctx.fluent(*fl, &args)?)?)
                }
                None => None,
            };
            self.truth = s;
            let outcome = f.outcome.map(|i| action.outcomes[i].name.clone());
            return Ok(vec![Report::Done { outcome, sensed }]);
        }
        self.truth.time = self.truth.time.max(earliest);
        Ok(Vec::new())
    }

    fn halt(&mut self) -> Result<(), RunError> {
        self.flight = None;
        Ok(())
    }

    fn next_event(&self) -> Option<f64> {
        self.schedule.get(self.next).map(|e| e.time)
    }
}

/// The symbolic environment senses the model's value: `none` for a fluent whose type has no
/// `none` (declared without a value, and nothing set it) is an error naming the fluent and
/// the action, not a value that fails later as "a condition evaluated to None".
fn no_value(prog: &Program, fl: FluentId, action: &str, v: Value) -> Result<Value, RunError> {
    let f = &prog.fluents[fl as usize];
    if !matches!(v, Value::None) || f.optional {
        return Ok(v);
    }
    Err(RunError::new(format!(
        "`{action}` senses `{}`, which has no value: the symbolic environment senses the \
         model's value, and `{}` was declared without one and nothing has set it",
        f.name, f.name
    ))
    .with_hint(format!(
        "give it an initial value (`... {}: T = value`), or sense it from a real environment \
         with `--env`",
        f.name
    )))
}
