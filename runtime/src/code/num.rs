//! Numeric expressions compiled to closures that give an `f64` directly, for the reward
//! `solve` evaluates in every state it reaches.
//!
//! The forms are constants, dense fluents without parameters holding an `int` or a `real`,
//! and `if` over a compiled condition. A closure gives `None` where it decides nothing (a
//! fluent holding another value, a condition that fails): the expression's ordinary
//! compiled form then runs and gives the value or the error (expressions read the state
//! without changing it, so running it from the start gives what it would have given).

use super::{cond, dense0};
use crate::eval::Ctx;
use crate::ir::*;
use crate::value::Value;

/// A compiled number: its value as an `f64` (what `Value::as_f64` gives of the value), or
/// `None` when the ordinary form must run.
pub(crate) type Num = Box<dyn Fn(&Ctx<'_>, &mut Vec<Value>, usize) -> Option<f64> + Send + Sync>;

/// `e` as a compiled number, when it has one of the forms.
pub(crate) fn num(p: &Program, e: &Ex) -> Option<Num> {
    match e {
        Ex::Const(v) => constant(v),
        Ex::Neg(x) => match &**x {
            Ex::Const(Value::Int(i)) => constant(&Value::Int(i.checked_neg()?)),
            Ex::Const(Value::Real(r)) => constant(&Value::Real(-r)),
            _ => None,
        },
        Ex::Fluent(f, xs) if xs.is_empty() => {
            let slot = dense0(p, *f)?;
            Some(Box::new(move |c, _, _| match c.state.dense_slot(slot) {
                Value::Int(i) => Some(*i as f64),
                Value::Real(r) => Some(*r),
                _ => None,
            }))
        }
        Ex::If(k, a, b) => {
            if let (Some(x), Some(y)) = (constant_of(a), constant_of(b)) {
                // Both sides constants: one closure.
                let k = cond(p, k);
                return Some(Box::new(move |c, fr, base| match k(c, fr, base) {
                    Ok(t) => Some(if t { x } else { y }),
                    Err(_) => None,
                }));
            }
            let (k, a, b) = (cond(p, k), num(p, a)?, num(p, b)?);
            Some(Box::new(move |c, fr, base| match k(c, fr, base) {
                Ok(true) => a(c, fr, base),
                Ok(false) => b(c, fr, base),
                Err(_) => None,
            }))
        }
        _ => None,
    }
}

/// A constant's number.
fn constant(v: &Value) -> Option<Num> {
    let x = v.as_f64()?;
    Some(Box::new(move |_, _, _| Some(x)))
}

/// The number of `e` when it is a constant (or a constant's negation).
fn constant_of(e: &Ex) -> Option<f64> {
    match e {
        Ex::Const(v) => v.as_f64(),
        Ex::Neg(x) => match &**x {
            Ex::Const(Value::Int(i)) => Some(i.checked_neg()? as f64),
            Ex::Const(Value::Real(r)) => Some(-r),
            _ => None,
        },
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use crate::eval::Ctx;
    use crate::test_program as program;
    use crate::value::Value;

    #[test]
    fn numbers_are_the_values_of_the_ordinary_code() {
        let prog = program(
            "fluent n: int = 3
             fluent r: real = 0.5
             fluent on: bool = false
             fn big(): bool = n + 1 > 2
             reward = if on then (if big() then n else -1) else if n > 2 then r
               else if n == 0 then 7 else -2.5;",
        );
        let (_, reward) = prog.reward.clone().unwrap();
        let num = super::num(&prog, &reward).expect("a number");
        let plain = crate::code::code(&prog, &reward);
        let s0 = crate::act::initial_state(&prog).unwrap();
        for n in [0, 3, i64::MAX] {
            for on in [false, true] {
                let mut s = s0.clone();
                s.set(&prog, 0, &[], Value::Int(n));
                s.set(&prog, 2, &[], Value::Bool(on));
                let ctx = Ctx::new(&prog, &s);
                let want = ctx.run(&plain, &mut Vec::new()).map(|v| v.as_f64());
                let got = num(&ctx, &mut Vec::new(), 0);
                match want {
                    Ok(v) => assert_eq!(got, v, "{n}, {on}"),
                    // `n + 1` overflows: the number decides nothing.
                    Err(_) => assert_eq!((got, n, on), (None, i64::MAX, true)),
                }
            }
        }
    }
}
