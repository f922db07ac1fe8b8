//! Conditions that are chains of integer comparisons (`x >= 1 and x <= 4 and ...`), and
//! calls of functions whose bodies are such chains over their parameters
//! (`inside(rx + dx, ry + dy)`), evaluated in one closure over unboxed integers.
//!
//! An operand is a local, a dense fluent without parameters or a constant, plus or minus
//! a constant. The chain runs while every operand is an `int` and no sum overflows;
//! otherwise the whole condition is handed to its ordinary compiled form, which gives the
//! value or the error (conditions read the state without changing it, so running it from
//! the start again gives what it would have given).

use super::{Cond, int_cmp};
use crate::eval::Ctx;
use crate::ir::*;
use crate::value::Value;
use readylog_lang::ast::BinOp;

/// Where an operand's integer is read.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Src {
    /// A local of the frame (relative to the frame's base), or an argument of the call.
    Local(usize),
    /// A dense slot of the state.
    Slot(usize),
    /// A constant.
    Const(i64),
}

/// An operand: its source plus a constant.
#[derive(Clone, Copy, Debug)]
pub(super) struct Term {
    src: Src,
    add: i64,
}

/// One part of the chain.
#[derive(Clone, Copy, Debug)]
enum Part {
    /// A comparison of two operands.
    Cmp(BinOp, Term, Term),
    /// An operand's source, without a constant added, within `lo..=hi`: a comparison with
    /// a constant (other than `!=`), or adjacent ones over the same source
    /// (`x >= 1 and x <= 4`).
    Within(Src, i64, i64),
    /// A dense `bool` fluent without parameters (`holding`), or its negation (`false`).
    Flag(usize, bool),
}

/// The most arguments a compiled call takes.
const MAX_ARGS: usize = 4;

/// `e` as a chain of integer comparisons, with `plain` (its ordinary compiled form) for
/// what the chain cannot do; `None` when `e` is not such a chain.
pub(super) fn chain(p: &Program, e: &Ex, plain: impl FnOnce() -> Cond) -> Option<Cond> {
    let parts = comparisons(p, e, None)?;
    let plain = plain();
    Some(Box::new(move |c, fr, base| {
        match run(&parts, c, |i| local(fr, base + i)) {
            Some(t) => Ok(t),
            None => plain(c, fr, base),
        }
    }))
}

/// A call of `f` with `args` as a chain over the arguments' integers, with `plain` (the
/// call's ordinary compiled form) for what it cannot do; `None` when `f`'s body is not a
/// chain over its parameters or an argument is not an operand.
pub(super) fn call(
    p: &Program,
    f: FnId,
    args: &[Ex],
    plain: impl FnOnce() -> Cond,
) -> Option<Cond> {
    let func = &p.fns[f as usize];
    let simple = func.native.is_none() && func.ranged.is_empty() && func.ret_range.is_none();
    if !simple
        || args.len() != func.arity
        || args.len() > MAX_ARGS
        || func.locals as usize > func.arity
    {
        return None;
    }
    let parts = comparisons(p, func.body.as_ref()?, Some(func.arity))?;
    let terms: Vec<Term> = args
        .iter()
        .map(|a| term(p, a, None))
        .collect::<Option<_>>()?;
    let plain = plain();
    Some(Box::new(move |c, fr, base| {
        let mut vals = [0i64; MAX_ARGS];
        for (v, t) in vals.iter_mut().zip(&terms) {
            match value(*t, c, |i| local(fr, base + i)) {
                Some(x) => *v = x,
                None => return plain(c, fr, base),
            }
        }
        match run(&parts, c, |i| vals.get(i).copied()) {
            Some(t) => Ok(t),
            None => plain(c, fr, base),
        }
    }))
}

/// The integer in local `i` of `fr`.
#[inline]
pub(super) fn local(fr: &[Value], i: usize) -> Option<i64> {
    match fr.get(i) {
        Some(Value::Int(x)) => Some(*x),
        _ => None,
    }
}

/// The chain's value, or `None` when an operand is not an integer or a sum overflows.
#[inline]
fn run(parts: &[Part], c: &Ctx<'_>, local: impl Fn(usize) -> Option<i64>) -> Option<bool> {
    for k in parts {
        let holds = match *k {
            Part::Cmp(op, a, b) => int_cmp(op, value(a, c, &local)?, value(b, c, &local)?)?,
            Part::Within(src, lo, hi) => {
                let x = source(src, c, &local)?;
                lo <= x && x <= hi
            }
            Part::Flag(s, want) => match c.state.dense_slot(s) {
                Value::Bool(b) => *b == want,
                _ => return None,
            },
        };
        if !holds {
            return Some(false);
        }
    }
    Some(true)
}

/// An operand's integer.
#[inline]
pub(super) fn value(t: Term, c: &Ctx<'_>, local: impl Fn(usize) -> Option<i64>) -> Option<i64> {
    source(t.src, c, local)?.checked_add(t.add)
}

/// A source's integer.
#[inline]
fn source(src: Src, c: &Ctx<'_>, local: impl Fn(usize) -> Option<i64>) -> Option<i64> {
    match src {
        Src::Local(i) => local(i),
        Src::Slot(s) => match c.state.dense_slot(s) {
            Value::Int(x) => Some(*x),
            _ => None,
        },
        Src::Const(k) => Some(k),
    }
}

/// The parts of an `and` chain of integer comparisons and flags; `params`: the locals are
/// a call's parameters, fewer than this.
fn comparisons(p: &Program, e: &Ex, params: Option<usize>) -> Option<Vec<Part>> {
    let mut parts = Vec::new();
    super::conjuncts(e, &mut parts);
    let parts = parts.into_iter().map(|x| part(p, x, params));
    let mut out: Vec<Part> = Vec::new();
    for k in parts {
        match (out.last_mut(), k?) {
            (Some(Part::Within(s, lo, hi)), Part::Within(t, a, b)) if *s == t => {
                (*lo, *hi) = ((*lo).max(a), (*hi).min(b));
            }
            (_, k) => out.push(k),
        }
    }
    Some(out)
}

/// `a op b` as a range of the source of `a`, when `a` adds nothing and `b` is a constant.
fn within(op: BinOp, a: Term, b: Term) -> Option<Part> {
    let (Src::Local(_) | Src::Slot(_), 0, Src::Const(k), 0) = (a.src, a.add, b.src, b.add) else {
        return None;
    };
    let (lo, hi) = match op {
        BinOp::Eq => (k, k),
        BinOp::Le => (i64::MIN, k),
        BinOp::Ge => (k, i64::MAX),
        // Nothing is below i64::MIN or above i64::MAX: an empty range.
        BinOp::Lt => k.checked_sub(1).map_or((1, 0), |k| (i64::MIN, k)),
        BinOp::Gt => k.checked_add(1).map_or((1, 0), |k| (k, i64::MAX)),
        _ => return None,
    };
    Some(Part::Within(a.src, lo, hi))
}

/// One part of a chain.
fn part(p: &Program, e: &Ex, params: Option<usize>) -> Option<Part> {
    match e {
        Ex::Bin(op, a, b) if int_cmp(*op, 0, 0).is_some() => {
            let (a, b) = (term(p, a, params)?, term(p, b, params)?);
            Some(within(*op, a, b).unwrap_or(Part::Cmp(*op, a, b)))
        }
        Ex::Fluent(f, xs) if xs.is_empty() => Some(Part::Flag(super::dense0(p, *f)?, true)),
        Ex::Not(x) => match &**x {
            Ex::Fluent(f, xs) if xs.is_empty() => Some(Part::Flag(super::dense0(p, *f)?, false)),
            _ => None,
        },
        _ => None,
    }
}

/// `e` as an operand.
pub(super) fn term(p: &Program, e: &Ex, params: Option<usize>) -> Option<Term> {
    let src = |src| Some(Term { src, add: 0 });
    match e {
        Ex::Const(Value::Int(k)) => src(Src::Const(*k)),
        Ex::Local(i) if params.is_none_or(|n| (*i as usize) < n) => src(Src::Local(*i as usize)),
        Ex::Fluent(f, xs) if xs.is_empty() => src(Src::Slot(super::dense0(p, *f)?)),
        Ex::Bin(op @ (BinOp::Add | BinOp::Sub), a, b) => {
            let Ex::Const(Value::Int(k)) = **b else {
                return None;
            };
            let t = term(p, a, params)?;
            let k = if *op == BinOp::Add {
                k
            } else {
                k.checked_neg()?
            };
            (t.add == 0).then_some(Term { src: t.src, add: k })
        }
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::super::{cond, cond_plain};
    use crate::eval::Ctx;
    use crate::ir::*;
    use crate::state::State;
    use crate::test_program as program;
    use crate::value::Value;

    /// The condition of the `test` statement of procedure `main`.
    fn test_cond(prog: &Program) -> &Ex {
        let body = prog.procs[prog.proc_named("main").unwrap() as usize].body;
        let sid = prog.lists[body as usize][0];
        match &prog.stmts[sid as usize].0 {
            Stmt::Test(c) => c,
            s => panic!("not a test: {s:?}"),
        }
    }

    /// The condition's truth by the tree walker, its plain compiled form and `cond`.
    fn three(prog: &Program, e: &Ex, s: &State) -> [Result<bool, String>; 3] {
        let ctx = Ctx::new(prog, s);
        let msg = |r: Result<bool, crate::error::RunError>| r.map_err(|e| e.message);
        [
            msg(ctx.truth(e, &mut Vec::new())),
            msg(ctx.run_cond(&cond_plain(prog, e), &mut Vec::new())),
            msg(ctx.run_cond(&cond(prog, e), &mut Vec::new())),
        ]
    }

    #[test]
    fn chains_and_calls_give_the_walkers_values_and_errors() {
        let src = |c: &str| {
            format!(
                "fluent x: int = 0
                 fluent y: int = 0
                 fluent on: bool = false
                 fluent r: real = 0.0
                 fn inside(a: int, b: int): bool = a >= 1 and a <= 4 and b >= 1 and b <= 4
                 fn near(a: real): bool = a >= 1 and a <= 4
                 proc main() {{ test({c}); }}"
            )
        };
        let conds = [
            "x >= 1 and x <= 4 and y - 1 == 2 and not on",
            "inside(x + 1, y - 1)",
            "inside(x, 3) and on",
            "x + 1 > 0 and not on and y < 3",
            "near(r + 1)",
            "x >= 1 and x <= 4 and x != 3 and y < 3 and y > 1 and x >= 2",
            "x > 9223372036854775807 and not on",
            "x <= 9223372036854775807 and y >= 0 - 9223372036854775807",
        ];
        let big = i64::MAX;
        let ints = [
            (0, 0),
            (1, 2),
            (3, 4),
            (2, 3),
            (4, 5),
            (big, 2),
            (2, i64::MIN),
        ];
        for c in conds {
            let prog = program(&src(c));
            let e = test_cond(&prog);
            let fast = match e {
                Ex::Fn(f, args) => super::call(&prog, *f, args, || cond_plain(&prog, e)),
                _ => super::chain(&prog, e, || cond_plain(&prog, e)),
            };
            // A call among other parts is not a chain (the call is compiled as one).
            assert_eq!(
                fast.is_some(),
                !c.contains(") and"),
                "{c}: compiled as a chain"
            );
            let s0 = crate::act::initial_state(&prog).unwrap();
            for (x, y) in ints {
                for on in [false, true] {
                    let mut s = s0.clone();
                    s.set(&prog, 0, &[], Value::Int(x));
                    s.set(&prog, 1, &[], Value::Int(y));
                    s.set(&prog, 2, &[], Value::Bool(on));
                    s.set(&prog, 3, &[], Value::Real(x as f64));
                    let [walked, plain, got] = three(&prog, e, &s);
                    assert_eq!(walked, plain, "{c} at {x}, {y}, {on}");
                    assert_eq!(walked, got, "{c} at {x}, {y}, {on}");
                }
            }
        }
    }
}
