//! Calls of functions without parameters (`delivered()`) replaced by their bodies before
//! compiling, so a hot condition or reward reads its fluents without a call frame.
//!
//! Only bodies that use no frame slot are inlined (no parameters, no locals, no bound
//! variables), and never recursively: such a call and its body have the same value and the
//! same error in every state.

use crate::ir::*;

/// `e` with the calls of inlinable functions replaced by their (inlined) bodies.
pub(crate) fn inline(prog: &Program, e: &Ex) -> Ex {
    Inliner {
        prog,
        open: Vec::new(),
    }
    .ex(e)
}

/// Effects with their expressions inlined.
pub(crate) fn inline_effs(prog: &Program, effs: &[Eff]) -> Vec<Eff> {
    effs.iter()
        .map(|e| match e {
            Eff::Assign(f, args, v) => Eff::Assign(
                *f,
                args.iter().map(|x| inline(prog, x)).collect(),
                inline(prog, v),
            ),
            Eff::If(c, t, o) => {
                Eff::If(inline(prog, c), inline_effs(prog, t), inline_effs(prog, o))
            }
            e => e.clone(),
        })
        .collect()
}

/// An action with its `requires`, outcomes and effects inlined.
pub(crate) fn inline_action(prog: &Program, a: &Action) -> Action {
    let mut a = a.clone();
    a.requires = a.requires.as_ref().map(|e| inline(prog, e));
    a.effects = inline_effs(prog, &a.effects);
    for o in &mut a.outcomes {
        o.prob = inline(prog, &o.prob);
        o.requires = o.requires.as_ref().map(|e| inline(prog, e));
        o.effects = inline_effs(prog, &o.effects);
    }
    a
}

struct Inliner<'a> {
    prog: &'a Program,
    /// The functions being inlined (a call of one of them stays a call).
    open: Vec<FnId>,
}

impl Inliner<'_> {
    fn ex(&mut self, e: &Ex) -> Ex {
        match e {
            Ex::Fn(f, xs) if xs.is_empty() => match inlinable(self.prog, &self.open, *f) {
                Some(body) => {
                    self.open.push(*f);
                    let inlined = self.ex(body);
                    self.open.pop();
                    inlined
                }
                None => e.clone(),
            },
            Ex::Fn(f, xs) => Ex::Fn(*f, self.all(xs)),
            Ex::Fluent(f, xs) => Ex::Fluent(*f, self.all(xs)),
            Ex::Builtin(b, xs) => Ex::Builtin(*b, self.all(xs)),
            Ex::List(xs) => Ex::List(self.all(xs)),
            Ex::Not(x) => Ex::Not(self.boxed(x)),
            Ex::Neg(x) => Ex::Neg(self.boxed(x)),
            Ex::And(x, y) => Ex::And(self.boxed(x), self.boxed(y)),
            Ex::Or(x, y) => Ex::Or(self.boxed(x), self.boxed(y)),
            Ex::Bin(op, x, y) => Ex::Bin(*op, self.boxed(x), self.boxed(y)),
            Ex::If(k, x, y) => Ex::If(self.boxed(k), self.boxed(x), self.boxed(y)),
            _ => e.clone(),
        }
    }

    fn all(&mut self, xs: &[Ex]) -> Vec<Ex> {
        xs.iter().map(|x| self.ex(x)).collect()
    }

    fn boxed(&mut self, x: &Ex) -> Box<Ex> {
        Box::new(self.ex(x))
    }
}

/// The body of `f` when a call of it may be replaced by it (`open`: the functions being
/// inlined).
fn inlinable<'p>(prog: &'p Program, open: &[FnId], f: FnId) -> Option<&'p Ex> {
    let func = &prog.fns[f as usize];
    if func.arity != 0 || func.locals != 0 || func.native.is_some() || open.contains(&f) {
        return None;
    }
    func.body.as_ref().filter(|b| slot_free(b))
}

/// Whether `e` uses no frame slot (no local, no bound variable) in the forms the inliner
/// looks into, and has no other form.
pub(crate) fn slot_free(e: &Ex) -> bool {
    match e {
        Ex::Const(_) => true,
        Ex::Fn(_, xs) | Ex::Fluent(_, xs) | Ex::Builtin(_, xs) | Ex::List(xs) => {
            xs.iter().all(slot_free)
        }
        Ex::Not(x) | Ex::Neg(x) => slot_free(x),
        Ex::And(x, y) | Ex::Or(x, y) | Ex::Bin(_, x, y) => slot_free(x) && slot_free(y),
        Ex::If(k, x, y) => slot_free(k) && slot_free(x) && slot_free(y),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::Ctx;
    use crate::value::Value;

    use crate::test_program as program;

    #[test]
    fn calls_without_parameters_are_inlined_with_the_same_values_and_errors() {
        let prog = program(
            "fluent n: int = 9223372036854775807
             fn big(): bool = n > 0
             fn next(): int = n + 1
             fn both(): bool = big() and next() > 0
             fn uses(k: int): int = k + 1
             reward = 0;",
        );
        let s = crate::act::initial_state(&prog).unwrap();
        let call = |f: FnId| Ex::Fn(f, vec![]);
        for f in 0..3 {
            let e = inline(&prog, &call(f));
            assert!(!matches!(e, Ex::Fn(..)), "{f} inlined: {e:?}");
            let ctx = Ctx::new(&prog, &s);
            assert_eq!(
                ctx.eval(&e, &mut vec![]),
                ctx.eval(&call(f), &mut vec![]),
                "{f}"
            );
        }
        // `next()` overflows: the inlined body gives the call's error.
        assert!(Ctx::new(&prog, &s).eval(&call(1), &mut vec![]).is_err());
        // A call with arguments stays a call.
        let with_arg = Ex::Fn(3, vec![Ex::Const(Value::Int(1))]);
        assert!(matches!(inline(&prog, &with_arg), Ex::Fn(3, _)));
    }
}
