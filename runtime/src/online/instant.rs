//! Time must advance: the transitions an online run takes at one simulated instant while a
//! `wait_for` waits are counted, and more than [`crate::limits::Limits::instant`] of them is an error naming
//! the last action done meanwhile (an action of zero duration in a loop beside a wait for
//! time would otherwise run until the step budget, never letting the wait end).

use crate::error::RunError;
use crate::event::call_text;
use crate::ir::{ActionId, Program};
use crate::trans::{Step, Tr};
use crate::value::Value;
use std::sync::Arc;

/// The instant a run is at and what it did there.
#[derive(Debug, Default)]
pub(crate) struct Instant {
    /// The simulated time of the instant.
    time: f64,
    /// Transitions taken at it while a `wait_for` waited.
    steps: u64,
    /// The last action done at it, with its arguments.
    last: Option<(ActionId, Arc<[Value]>)>,
}

impl Instant {
    /// Counts transition `t`, about to be taken at `time` from the transitions `trs`; an
    /// error when it is one too many.
    pub(crate) fn step(
        &mut self,
        prog: &Program,
        time: f64,
        trs: &[Tr],
        t: &Tr,
    ) -> Result<(), RunError> {
        if time.to_bits() != self.time.to_bits() {
            *self = Instant {
                time,
                ..Instant::default()
            };
        }
        if let Step::Action(a, args) = &t.step {
            self.last = Some((*a, args.clone()));
        }
        if !trs.iter().any(|t| matches!(t.step, Step::Wait(..))) {
            self.steps = 0;
            return Ok(());
        }
        self.steps += 1;
        if self.steps <= prog.limits.instant {
            return Ok(());
        }
        let last = self
            .last
            .as_ref()
            .map(|(a, args)| call_text(&prog.actions[*a as usize].name, args, prog));
        Err(prog.limits.time_stands_still(time, last.as_deref()))
    }
}
