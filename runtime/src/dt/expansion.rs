//! One configuration's alternatives for `solve`: its transitions with every outcome's
//! probability and successor state worked out, so a memoising solver can reuse them at
//! every horizon that reaches the same (remainder, state).

use crate::error::RunError;
use crate::ir::ActionId;
use crate::node::NodeId;
use crate::state::State;
use crate::trans::{Semantics, Step, Tr};
use crate::value::Value;
use std::sync::Arc;

/// A configuration's finality and alternatives, in the order `trans` gives them.
#[derive(Debug, Default)]
pub(super) struct Expansion {
    /// The plan may stop here (the remainder is final, and no `pconc` branch that can step
    /// takes precedence over stopping): stopping is one more alternative.
    pub fin: bool,
    /// The alternatives.
    pub alts: Vec<Alt>,
    /// The outcomes of the actions among them, each action's a range of this list: outcome
    /// index (for stochastic actions), probability, successor state.
    pub outs: Vec<(Option<usize>, f64, State)>,
}

impl Expansion {
    /// The outcomes of an action alternative (`start..end` of [`Expansion::outs`]).
    pub fn outs_of(&self, range: (u32, u32)) -> &[(Option<usize>, f64, State)] {
        &self.outs[range.0 as usize..range.1 as usize]
    }
}

/// One alternative of a configuration.
#[derive(Debug)]
pub(super) enum Alt {
    /// A primitive action with its possible outcomes (never empty).
    Act {
        /// The action.
        action: ActionId,
        /// Its arguments.
        args: Arc<[Value]>,
        /// The remainder after it.
        next: NodeId,
        /// Its outcomes: a range of [`Expansion::outs`].
        outs: (u32, u32),
    },
    /// A silent step (`test`, `report`): the same state, the remainder `next`.
    Silent(NodeId),
    /// `wait_for`: time advances to `after`.
    Wait {
        /// The wait step.
        step: Step,
        /// The state once the condition holds.
        after: State,
        /// The remainder.
        next: NodeId,
    },
    /// `prob p`: heads with probability `p`.
    Chance {
        /// The probability of heads.
        p: f64,
        /// The remainder on heads.
        heads: NodeId,
        /// The remainder on tails.
        tails: NodeId,
    },
}

impl Alt {
    /// Whether the alternative stays at the same horizon (no action).
    pub fn is_silent(&self) -> bool {
        !matches!(self, Alt::Act { .. })
    }
}

/// Writes into `ex` (cleared first) the expansion of `(n, s)`: `is_final`, then every
/// transition with its successors; `trs` is a buffer for the transitions.
pub(super) fn expand(
    sem: &mut Semantics<'_>,
    n: NodeId,
    s: &State,
    trs: &mut Vec<Tr>,
    ex: &mut Expansion,
) -> Result<(), RunError> {
    ex.alts.clear();
    ex.outs.clear();
    trs.clear();
    ex.fin = sem.stop_or_trans(n, s, trs)?;
    let mut trs = trs.drain(..);
    while let Some(t) = trs.next() {
        match t.step {
            Step::Action(a, args) => {
                let start = ex.outs.len() as u32;
                outcomes(sem, a, &args, s, &mut ex.outs)?;
                let end = ex.outs.len() as u32;
                if end > start {
                    ex.alts.push(Alt::Act {
                        action: a,
                        args,
                        next: t.next,
                        outs: (start, end),
                    });
                }
            }
            Step::Tau | Step::Report(_) | Step::Cut(_) => ex.alts.push(Alt::Silent(t.next)),
            Step::Wait(..) => {
                if let Some((_, after)) = sem.successors(&t, s)?.into_iter().next() {
                    ex.alts.push(Alt::Wait {
                        step: t.step,
                        after,
                        next: t.next,
                    });
                }
            }
            Step::Chance { p, .. } => {
                // `prob` gives its two sides as consecutive transitions.
                let tails = trs.next().map_or(t.next, |u| u.next);
                ex.alts.push(Alt::Chance {
                    p,
                    heads: t.next,
                    tails,
                });
            }
        }
    }
    Ok(())
}

/// Appends the possible outcomes of an action with their probabilities and successor
/// states to `outs`.
fn outcomes(
    sem: &Semantics<'_>,
    a: ActionId,
    args: &[Value],
    s: &State,
    outs: &mut Vec<(Option<usize>, f64, State)>,
) -> Result<(), RunError> {
    let prog = sem.prog;
    let call = crate::act::Call::new(prog, a, args);
    if prog.actions[a as usize].outcomes.is_empty() {
        outs.push((None, 1.0, call.apply(s, None)?));
        return Ok(());
    }
    let mut probs = [(0usize, 0.0f64); 8];
    let mut n = 0;
    let mut more = Vec::new();
    call.each_outcome(s, |i, p| {
        if n < probs.len() {
            probs[n] = (i, p);
            n += 1;
        } else {
            more.push((i, p));
        }
    })
    .map_err(|e| RunError::new(format!("{} (state at t = {})", e.message, s.time)))?;
    for &(i, p) in probs[..n].iter().chain(&more) {
        outs.push((Some(i), p, call.apply(s, Some(i))?));
    }
    Ok(())
}
