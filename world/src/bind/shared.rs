//! Shared fluents: the instances a robot holds, and the team's table in the world, where an
//! assignment becomes visible to teammates one cycle later.

use super::link::SharedWrite;
use crate::model::WVal;
use readylog_lang::ast::FluentKind;
use readylog_runtime::eval::Ctx;
use readylog_runtime::ir::{FluentId, Program};
use readylog_runtime::{State, Value};
use std::collections::HashMap;

/// Every instance of every shared fluent of `prog` (their parameters range over finite
/// domains), with its value in `state`.
#[must_use]
pub(crate) fn instances(prog: &Program, state: &State) -> Vec<(FluentId, Vec<Value>, Value)> {
    let mut out = Vec::new();
    for (f, fl) in prog.fluents.iter().enumerate() {
        if fl.kind != FluentKind::Shared {
            continue;
        }
        let mut tuples: Vec<Vec<Value>> = vec![Vec::new()];
        if let Some(doms) = &fl.dense {
            for d in doms {
                let dom = &prog.domains[*d as usize];
                tuples = tuples
                    .into_iter()
                    .flat_map(|t| {
                        dom.iter().map(move |m| {
                            let mut t = t.clone();
                            t.push(m);
                            t
                        })
                    })
                    .collect();
            }
        } else if fl.arity > 0 {
            continue;
        }
        for args in tuples {
            let v = read(prog, state, f as FluentId, &args);
            out.push((f as FluentId, args, v));
        }
    }
    out
}

/// The value of one fluent instance in `state` (its default when never assigned).
#[must_use]
pub(crate) fn read(prog: &Program, state: &State, f: FluentId, args: &[Value]) -> Value {
    match state.get(prog, f, args) {
        Some(v) => v.clone(),
        None => Ctx::new(prog, state)
            .default(f, args)
            .unwrap_or(Value::None),
    }
}

/// A team's shared fluents as the world holds them.
#[derive(Debug, Default)]
pub(crate) struct Table {
    values: HashMap<(String, String), WVal>,
}

/// What a write did.
#[derive(Debug, PartialEq)]
pub(crate) enum Applied {
    /// Accepted: teammates learn the value at their next cycle.
    Accepted,
    /// Refused: another robot changed the instance since the writer last saw it; the writer
    /// learns the team's value at its next cycle.
    Refused(WVal),
}

impl Table {
    /// Applies robot's write for `team`, first come first served within a cycle.
    pub(crate) fn write(&mut self, team: &str, w: &SharedWrite) -> Applied {
        let key = (team.to_string(), w.key.clone());
        match self.values.get(&key) {
            Some(cur) if *cur != w.base && *cur != w.value => Applied::Refused(cur.clone()),
            _ => {
                self.values.insert(key, w.value.clone());
                Applied::Accepted
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(value: &str, base: WVal) -> SharedWrite {
        SharedWrite {
            key: "claimed[Int(3)]".into(),
            name: "claimed".into(),
            args: vec![WVal::Int(3)],
            value: WVal::Sym(value.into()),
            base,
        }
    }

    #[test]
    fn second_claim_of_a_cycle_is_refused() {
        let mut t = Table::default();
        assert_eq!(t.write("blue", &write("c1", WVal::None)), Applied::Accepted);
        assert_eq!(
            t.write("blue", &write("c2", WVal::None)),
            Applied::Refused(WVal::Sym("c1".into()))
        );
        // Another team has its own table.
        assert_eq!(t.write("red", &write("c2", WVal::None)), Applied::Accepted);
        // The owner may change it again.
        assert_eq!(
            t.write("blue", &write("c3", WVal::Sym("c1".into()))),
            Applied::Accepted
        );
    }
}
