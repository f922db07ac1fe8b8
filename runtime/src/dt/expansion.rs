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
#[derive(Debug)]
pub(super) struct Expansion {
    /// The remainder is final here: the plan stops.
    pub fin: bool,
    /// The alternatives (none when final).
    pub alts: Vec<Alt>,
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
        /// Outcome index (for stochastic actions), probability, successor state.
        outs: Vec<(Option<usize>, f64, State)>,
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

/// The expansion of `(n, s)`: `is_final`, then every transition with its successors;
/// `trs` is a buffer for the transitions, cleared first.
pub(super) fn expand(
    sem: &mut Semantics<'_>,
    n: NodeId,
    s: &State,
    trs: &mut Vec<Tr>,
) -> Result<Expansion, RunError> {
    if sem.is_final(n, s)? {
        return Ok(Expansion {
            fin: true,
            alts: Vec::new(),
        });
    }
    trs.clear();
    sem.trans(n, s, trs)?;
    let mut alts = Vec::with_capacity(trs.len());
    let mut i = 0;
    while i < trs.len() {
        let t = &trs[i];
        i += 1;
        match &t.step {
            Step::Action(a, args) => {
                let outs = outcomes(sem, *a, args, s)?;
                if !outs.is_empty() {
                    alts.push(Alt::Act {
                        action: *a,
                        args: args.clone(),
                        next: t.next,
                        outs,
                    });
                }
            }
            Step::Tau | Step::Report(_) => alts.push(Alt::Silent(t.next)),
            Step::Wait(..) => {
                if let Some((_, after)) = sem.successors(t, s)?.into_iter().next() {
                    alts.push(Alt::Wait {
                        step: t.step.clone(),
                        after,
                        next: t.next,
                    });
                }
            }
            Step::Chance { p, .. } => {
                // `prob` gives its two sides as consecutive transitions.
                let tails = trs.get(i).map_or(t.next, |u: &Tr| u.next);
                i += 1;
                alts.push(Alt::Chance {
                    p: *p,
                    heads: t.next,
                    tails,
                });
            }
        }
    }
    Ok(Expansion { fin: false, alts })
}

/// The possible outcomes of an action with their probabilities and successor states.
fn outcomes(
    sem: &Semantics<'_>,
    a: ActionId,
    args: &[Value],
    s: &State,
) -> Result<Vec<(Option<usize>, f64, State)>, RunError> {
    let prog = sem.prog;
    let call = crate::act::Call::new(prog, a, args);
    if prog.actions[a as usize].outcomes.is_empty() {
        return Ok(vec![(None, 1.0, call.apply(s, None)?)]);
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
    let mut outs = Vec::with_capacity(n + more.len());
    for &(i, p) in probs[..n].iter().chain(&more) {
        outs.push((Some(i), p, call.apply(s, Some(i))?));
    }
    Ok(outs)
}
