//! Effects that are plain writes into dense slots (`rx := rx + 1`, `px := rx`,
//! `holding := true`), computed over unboxed integers and written directly.
//!
//! An effect list has this form when every effect assigns a dense fluent without parameters
//! either a constant or an operand of `code/ints.rs` (a local, a slot or a constant, plus or
//! minus a constant). The writes run while every operand is an `int`, no sum overflows and
//! every value lies in its fluent's range domain; otherwise nothing is decided and the
//! ordinary compiled effects run, giving the value or the error. They write the same slots
//! (every effect of the list is unconditional), computed in the same state, so what the
//! writes wrote before giving up is written again.

use super::ints::{Term, local, term, value};
use crate::eval::Ctx;
use crate::ir::*;
use crate::value::Value;

/// An effect list as direct writes into dense slots.
pub(crate) struct Writes(Box<[(usize, Val)]>);

/// What one write writes.
enum Val {
    /// An integer operand, with the bounds of the fluent's range domain (the whole `int`
    /// range without one).
    Int(Term, i64, i64),
    /// A constant that is not an integer, into a fluent without a range domain.
    Const(Value),
}

/// `effs` as direct writes, when they have that form (and are not empty).
pub(crate) fn writes(p: &Program, effs: &[Eff]) -> Option<Writes> {
    if effs.is_empty() {
        return None;
    }
    let list = effs
        .iter()
        .map(|e| write(p, e))
        .collect::<Option<Vec<_>>>()?;
    Some(Writes(list.into()))
}

/// One effect as a write.
fn write(p: &Program, e: &Eff) -> Option<(usize, Val)> {
    let Eff::Assign(f, args, v) = e else {
        return None;
    };
    if !args.is_empty() {
        return None;
    }
    let slot = super::dense0(p, *f)?;
    let range = p.fluents[*f as usize].range;
    let val = match (v, range) {
        (Ex::Const(k), None) if !matches!(k, Value::Int(_)) => Val::Const(k.clone()),
        (v, None) => Val::Int(term(p, v, None)?, i64::MIN, i64::MAX),
        (v, Some(d)) => {
            let (lo, hi) = p.domains[d as usize].bounds()?;
            Val::Int(term(p, v, None)?, lo, hi)
        }
    };
    Some((slot, val))
}

impl Writes {
    /// Writes into `out` (the dense values of the state being made) the values computed in
    /// `c`'s state with the locals in `fr`; false when an operand is not an `int`, a sum
    /// overflows or a value lies outside its range domain (then the ordinary effects must
    /// run).
    #[inline]
    pub(crate) fn apply(&self, c: &Ctx<'_>, fr: &[Value], out: &mut [Value]) -> bool {
        for (slot, v) in &self.0 {
            let Some(o) = out.get_mut(*slot) else {
                return false;
            };
            match v {
                Val::Const(k) => o.clone_from(k),
                Val::Int(t, lo, hi) => match value(*t, c, |i| local(fr, i)) {
                    Some(x) if *lo <= x && x <= *hi => match o {
                        Value::Int(y) => *y = x,
                        o => *o = Value::Int(x),
                    },
                    _ => return false,
                },
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use crate::ir::*;
    use crate::state::State;
    use crate::test_program as program;
    use crate::value::Value;

    /// The state after action `a` (outcome 0 when stochastic) by the effects interpreter
    /// and by the compiled code (with its writes).
    fn both(prog: &Program, s: &State, a: &str, args: &[Value]) -> [Result<State, String>; 2] {
        let Some(Named::Action(id)) = prog.names.get(a).copied() else {
            panic!("no action {a}");
        };
        let act = &prog.actions[id as usize];
        let outcome = (!act.outcomes.is_empty()).then_some(0);
        let msg = |r: Result<State, crate::error::RunError>| r.map_err(|e| e.message);
        let compiled = msg(crate::act::apply(prog, s, id, args, outcome));
        let mut f = args.to_vec();
        f.resize(usize::from(act.locals).max(act.arity), Value::None);
        let walked = msg(crate::act::apply_walked(prog, s, id, outcome, &mut f));
        [walked, compiled]
    }

    #[test]
    fn writes_give_the_interpreters_states_and_errors() {
        let prog = program(
            "domain Floor = 1..3
             fluent at: Floor = 2
             fluent n: int = 9223372036854775806
             fluent on: bool = false
             fluent r: real = 0.5
             action up(k: int) { effect { at := at + 1; n := n + 1; on := true; } }
             action set(k: int) { effect { at := k; r := 2.5; } }
             action swap { effect { n := at; at := 1; } }
             action coin {
               outcome heads prob 0.5 { n := n - 2; on := false; }
               outcome tails prob 0.5 { }
             }
             proc main() { up(1); set(3); }",
        );
        let s0 = crate::act::initial_state(&prog).unwrap();
        let int = |i: i64| [Value::Int(i)];
        let up = crate::act::apply(&prog, &s0, 0, &int(1), None).unwrap();
        for s in [&s0, &up] {
            for (a, args) in [
                ("up", &int(1)[..]),
                ("set", &int(3)[..]),
                ("set", &int(0)[..]),
                ("set", &int(4)[..]),
                ("swap", &[][..]),
                ("coin", &[][..]),
            ] {
                let [w, c] = both(&prog, s, a, args);
                assert_eq!(w, c, "{a}({args:?}) in {s:?}");
            }
        }
        // From `up`: `at` is 3 and `n` is i64::MAX, so `up` fails either way.
        assert!(both(&prog, &up, "up", &int(1))[1].is_err());
        assert!(both(&prog, &s0, "up", &int(1))[1].is_ok());
        assert!(both(&prog, &s0, "set", &int(4))[1].is_err());
        // The constant calls are compiled as writes.
        let code = prog.code().action(&prog, 0, &int(1)).unwrap();
        assert!(code.writes.is_some());
    }
}
