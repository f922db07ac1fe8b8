//! A reward that is not a number: the error names the state it was evaluated in.

use crate::error::RunError;
use crate::ir::Program;
use crate::state::State;
use crate::value::Shown;

/// At most this many fluents are named in the error.
const SHOWN: usize = 12;

/// The error for a reward that evaluated to NaN in `s`.
pub(super) fn nan_reward(prog: &Program, s: &State) -> RunError {
    RunError::new(format!(
        "the reward is NaN (not a number) in the state {}",
        describe(prog, s)
    ))
    .with_hint("a reward must be a number in every state `solve` reaches: guard divisions such as `x / y` and functions such as `sqrt` or `log` against the values that give NaN")
}

/// The state's time and its fluents without parameters, as `name = value`.
fn describe(prog: &Program, s: &State) -> String {
    let mut parts = vec![format!("at time {}", s.time)];
    let plain = prog
        .fluents
        .iter()
        .filter(|f| f.arity == 0 && f.dense.is_some());
    let total = plain.clone().count();
    for f in plain.take(SHOWN) {
        let v = &s.dense_values()[f.base];
        let shown = Shown {
            value: v,
            symbols: &prog.symbols,
        };
        parts.push(format!("{} = {shown}", f.name));
    }
    if total > SHOWN {
        parts.push(format!("and {} more fluents", total - SHOWN));
    }
    parts.join(", ")
}
