//! Actions specialised to the constant arguments a program calls them with (`move(north)`):
//! the parameters become constants, and what then depends on constants only (calls of
//! functions that read no fluents, operators, `if` with a known condition) is worked out
//! once, so `solve` does not recompute `dx(north)` in every state.
//!
//! A specialised expression has the value and the error of the original in every state: a
//! part is replaced by its value only when computing it succeeded and reads nothing of the
//! state; anything else is kept (with the parameters still in the frame).

use crate::code::{ActionCode, action_code};
use crate::eval::Ctx;
use crate::ir::*;
use crate::state::State;
use crate::value::Value;
use std::sync::Arc;

/// Per action, the specialised code for each list of constant arguments it is called with
/// somewhere in the program (actions without parameters need none).
/// The lists are short (one entry per literal call), so they are searched in order.
/// The argument lists are the ones the action statements share (`ProgramCode::const_args`),
/// so a call from such a statement is found by address.
pub(crate) type Specialised = Vec<Vec<(Arc<[Value]>, ActionCode)>>;

/// The specialised code of every action called with constant arguments in `prog`.
pub(crate) fn specialise_all(prog: &Program) -> Specialised {
    let mut out: Specialised = prog.actions.iter().map(|_| Vec::new()).collect();
    let s = State::empty(prog);
    for (sid, (stmt, _)) in prog.stmts.iter().enumerate() {
        let (Stmt::Action(a, _), Some(vals)) = (stmt, &prog.code().const_args[sid]) else {
            continue;
        };
        if vals.is_empty() || out[*a as usize].iter().any(|(v, _)| v == vals) {
            continue;
        }
        let fold = Folder {
            prog,
            args: vals,
            s: &s,
        };
        let act = fold.action(&crate::inline::inline_action(
            prog,
            &prog.actions[*a as usize],
        ));
        out[*a as usize].push((vals.clone(), action_code(prog, &act)));
    }
    out
}

/// Specialises expressions to the arguments `args` of an action.
struct Folder<'a> {
    prog: &'a Program,
    args: &'a [Value],
    /// A state to work out state-independent parts in.
    s: &'a State,
}

impl Folder<'_> {
    /// The action with its `requires`, outcomes and effects specialised.
    fn action(&self, a: &Action) -> Action {
        let mut a = a.clone();
        a.requires = a.requires.as_ref().map(|e| self.ex(e));
        a.effects = self.effs(&a.effects);
        for o in &mut a.outcomes {
            o.prob = self.ex(&o.prob);
            o.requires = o.requires.as_ref().map(|e| self.ex(e));
            o.effects = self.effs(&o.effects);
        }
        a
    }

    fn effs(&self, effs: &[Eff]) -> Vec<Eff> {
        effs.iter()
            .map(|e| match e {
                Eff::Assign(f, args, v) => {
                    Eff::Assign(*f, args.iter().map(|x| self.ex(x)).collect(), self.ex(v))
                }
                Eff::If(c, t, o) => Eff::If(self.ex(c), self.effs(t), self.effs(o)),
                e => e.clone(),
            })
            .collect()
    }

    /// `e` specialised.
    fn ex(&self, e: &Ex) -> Ex {
        let b = |x: &Ex| Box::new(self.ex(x));
        let folded = match e {
            Ex::Local(i) => match self.args.get(*i as usize) {
                Some(v) => return Ex::Const(v.clone()),
                None => return e.clone(),
            },
            Ex::Fn(f, xs) => Ex::Fn(*f, xs.iter().map(|x| self.ex(x)).collect()),
            Ex::Fluent(f, xs) => {
                return Ex::Fluent(*f, xs.iter().map(|x| self.ex(x)).collect());
            }
            Ex::Bin(op, x, y) => Ex::Bin(*op, b(x), b(y)),
            Ex::Not(x) => Ex::Not(b(x)),
            Ex::Neg(x) => Ex::Neg(b(x)),
            Ex::And(x, y) => Ex::And(b(x), b(y)),
            Ex::Or(x, y) => Ex::Or(b(x), b(y)),
            Ex::If(k, x, y) => match self.ex(k) {
                Ex::Const(Value::Bool(t)) => return self.ex(if t { x } else { y }),
                k => Ex::If(Box::new(k), b(x), b(y)),
            },
            _ => return e.clone(),
        };
        self.value_of(folded)
    }

    /// `e` replaced by its value when its parts are constants, it reads nothing of the
    /// state, and computing it succeeds.
    fn value_of(&self, e: Ex) -> Ex {
        let parts: Vec<&Ex> = match &e {
            Ex::Fn(f, xs) if pure_fn(self.prog, *f, &mut Vec::new()) => xs.iter().collect(),
            Ex::Bin(_, x, y) | Ex::And(x, y) | Ex::Or(x, y) => vec![&**x, &**y],
            Ex::Not(x) | Ex::Neg(x) => vec![&**x],
            _ => return e,
        };
        if !parts.iter().all(|x| matches!(x, Ex::Const(_))) {
            return e;
        }
        match Ctx::new(self.prog, self.s).eval(&e, &mut Vec::new()) {
            Ok(v) => Ex::Const(v),
            Err(_) => e,
        }
    }
}

/// Whether calling `f` reads nothing of the state: a defined function (not provided by an
/// environment) whose body has only constants, its parameters, operators, `if` and calls of
/// such functions, without recursion.
fn pure_fn(prog: &Program, f: FnId, seen: &mut Vec<FnId>) -> bool {
    let func = &prog.fns[f as usize];
    if func.native.is_some() || seen.contains(&f) {
        return false;
    }
    let Some(body) = &func.body else {
        return false;
    };
    seen.push(f);
    let pure = pure_ex(prog, body, seen);
    seen.pop();
    pure
}

fn pure_ex(prog: &Program, e: &Ex, seen: &mut Vec<FnId>) -> bool {
    match e {
        Ex::Const(_) | Ex::Local(_) => true,
        Ex::Fn(g, xs) => pure_fn(prog, *g, seen) && xs.iter().all(|x| pure_ex(prog, x, seen)),
        Ex::Bin(_, x, y) | Ex::And(x, y) | Ex::Or(x, y) => {
            pure_ex(prog, x, seen) && pure_ex(prog, y, seen)
        }
        Ex::Not(x) | Ex::Neg(x) => pure_ex(prog, x, seen),
        Ex::If(k, x, y) => {
            pure_ex(prog, k, seen) && pure_ex(prog, x, seen) && pure_ex(prog, y, seen)
        }
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use crate::error::RunError;
    use crate::eval::Ctx;
    use crate::ir::Program;
    use crate::value::Value;

    use crate::test_program as program;

    /// `requires` of action 0 by the tree walker, on the unspecialised expression.
    fn walked(prog: &Program, s: &crate::State, args: &[Value]) -> Result<bool, RunError> {
        let req = prog.actions[0].requires.as_ref().expect("a precondition");
        let mut f = args.to_vec();
        f.resize(4, Value::None);
        Ctx::new(prog, s).truth(req, &mut f)
    }

    #[test]
    fn specialised_actions_keep_values_and_errors() {
        let prog = program(
            "domain D = { east, west, stay }
             fluent x: int = 9223372036854775807
             fn dx(d: D): int = if d == east then 1 else if d == west then -1 else 0
             fn huge(d: D): int = 9223372036854775807 + dx(d)
             action step(d: D) {
               requires huge(d) > 0 and x + dx(d) > 0;
               effect { x := x + dx(d); }
             }
             proc main() { step(east); step(west); step(stay); }",
        );
        let d = prog.domains.iter().find(|d| d.name == "D").unwrap();
        let sym = |i: usize| d.get(i).unwrap();
        let s0 = crate::act::initial_state(&prog).unwrap();
        for i in 0..3 {
            let args = [sym(i)];
            let code = prog.code().action(&prog, 0, &args).unwrap();
            assert!(!std::ptr::eq(code, &prog.code().actions[0]), "specialised");
            // `huge(east)` overflows: not folded, the same error as the tree walker's.
            let got = crate::act::possible(&prog, &s0, 0, &args);
            assert_eq!(got, walked(&prog, &s0, &args), "{i}");
            assert_eq!(got.is_err(), i == 0);
            // From x = i64::MAX, `east` overflows in the effect; the others do not.
            let next = crate::act::apply(&prog, &s0, 0, &args, None);
            assert_eq!(next.is_err(), i == 0, "{i}");
        }
        let s1 = crate::act::apply(&prog, &s0, 0, &[sym(1)], None).unwrap();
        assert_eq!(
            Ctx::new(&prog, &s1).eval(&crate::ir::Ex::Fluent(0, vec![]), &mut vec![]),
            Ok(Value::Int(9_223_372_036_854_775_806))
        );
    }
}
