//! One configuration's alternatives for `solve`: its transitions with every outcome's
//! probability and successor state worked out, so a memoising solver can reuse them at
//! every horizon that reaches the same (remainder, state).

use crate::code::ActionCode;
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
    /// Empties the outcomes, keeping the dense vectors of their states that nothing else
    /// holds in `spare` for the next successors to reuse.
    pub fn recycle(&mut self, spare: &mut Vec<Arc<[Value]>>) {
        spare.extend(self.outs.drain(..).filter_map(|(_, _, s)| s.into_spare()));
    }

    /// The outcomes of an action alternative (`start..end` of [`Expansion::outs`]).
    pub fn outs_of(&self, range: (u32, u32)) -> &[(Option<usize>, f64, State)] {
        &self.outs[range.0 as usize..range.1 as usize]
    }
}

/// What `stop_or_trans` gave: finality, transitions, and the code of each action
/// transition when known (else looked up).
pub(super) type Found<'a, 'p> = (bool, &'a [Tr], &'a [Option<&'p ActionCode>]);

/// Buffers reused from one expansion to the next.
#[derive(Debug, Default)]
pub(super) struct Bufs {
    /// Dense vectors of states no longer used, for successor states to be written into.
    pub spare: Vec<Arc<[Value]>>,
    /// The frame of the action being asked about or applied.
    pub frame: Vec<Value>,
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

/// Writes into `ex` (cleared first) the expansion of a configuration in state `s` whose
/// `Semantics::stop_or_trans` gave `fin` and the transitions `trs`: every transition with
/// its successors.
pub(super) fn expand<'p>(
    sem: &mut Semantics<'p>,
    (fin, trs, codes): Found<'_, 'p>,
    s: &State,
    ex: &mut Expansion,
    bufs: &mut Bufs,
) -> Result<(), RunError> {
    ex.alts.clear();
    ex.recycle(&mut bufs.spare);
    ex.fin = fin;
    let prog = sem.prog;
    let mut k = 0;
    while let Some(t) = trs.get(k) {
        k += 1;
        match &t.step {
            Step::Action(a, args) => {
                let start = ex.outs.len() as u32;
                let code = match codes.get(k - 1) {
                    Some(c) => *c,
                    None => crate::act::code_of(prog, *a, args),
                };
                let call = crate::act::Call::with_code(prog, *a, args, code);
                outcomes(&call, s, &mut ex.outs, bufs)?;
                let end = ex.outs.len() as u32;
                if end > start {
                    ex.alts.push(Alt::Act {
                        action: *a,
                        args: args.clone(),
                        next: t.next,
                        outs: (start, end),
                    });
                }
            }
            Step::Tau | Step::Report(_) | Step::Cut(_) => ex.alts.push(Alt::Silent(t.next)),
            Step::Wait(..) => {
                if let Some((_, after)) = sem.successors(t, s)?.into_iter().next() {
                    ex.alts.push(Alt::Wait {
                        step: t.step.clone(),
                        after,
                        next: t.next,
                    });
                }
            }
            Step::Chance { p, .. } => {
                // `prob` gives its two sides as consecutive transitions.
                let tails = trs.get(k).map_or(t.next, |u| u.next);
                k += 1;
                ex.alts.push(Alt::Chance {
                    p: *p,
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
    call: &crate::act::Call<'_>,
    s: &State,
    outs: &mut Vec<(Option<usize>, f64, State)>,
    bufs: &mut Bufs,
) -> Result<(), RunError> {
    if call.deterministic() {
        let frame = (&mut bufs.frame, true);
        outs.push((
            None,
            1.0,
            call.apply_reusing(s, None, frame, &mut bufs.spare)?,
        ));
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
    for (k, &(i, p)) in probs[..n].iter().chain(&more).enumerate() {
        let frame = (&mut bufs.frame, k == 0);
        outs.push((
            Some(i),
            p,
            call.apply_reusing(s, Some(i), frame, &mut bufs.spare)?,
        ));
    }
    Ok(())
}
