//! Expressions compiled once into closures, for the evaluations `solve` repeats millions of
//! times (preconditions, outcome probabilities, effects, conditions, rewards, function
//! bodies).
//!
//! A closure does what [`Ctx`]'s tree walker does for its expression, with the same values
//! and the same errors: the common forms (constants, locals, fluents, operators, `if`, calls
//! of defined functions, connectives) are compiled; every other form keeps its IR and is
//! handed to the tree walker.

use crate::deep;
use crate::eval::{Ctx, E, R, as_truth, binary_in, compare_fast, int_fast};
use crate::ir::*;
use crate::value::Value;
use readylog_lang::ast::BinOp;

mod ints;
mod num;
mod writes;

pub(crate) use num::{Num, num};
pub(crate) use writes::Writes;

/// A compiled expression: its value in a context, with locals in the frame at `fr[base]`.
pub(crate) type Code = Box<dyn Fn(&Ctx<'_>, &mut Vec<Value>, usize) -> R + Send + Sync>;
/// Compiled code giving a `T`: `Code` and `Cond` are its two kinds.
type Compiled<T> = Box<dyn Fn(&Ctx<'_>, &mut Vec<Value>, usize) -> Result<T, E> + Send + Sync>;
/// A compiled condition.
pub(crate) type Cond =
    Box<dyn Fn(&Ctx<'_>, &mut Vec<Value>, usize) -> Result<bool, E> + Send + Sync>;

/// Compiles an expression.
pub(crate) fn code(p: &Program, e: &Ex) -> Code {
    match deep::level(|| code_node(p, e)) {
        (c, true) => Box::new(move |x, fr, base| deep::grow(|| c(x, fr, base))),
        (c, false) => c,
    }
}

/// Compiles one node of an expression (its operands through [`code`]).
fn code_node(p: &Program, e: &Ex) -> Code {
    match e {
        Ex::Const(v) => {
            let v = v.clone();
            Box::new(move |_, _, _| Ok(v.clone()))
        }
        Ex::Local(s) => {
            let s = *s as usize;
            Box::new(move |_, fr, base| Ok(fr.get(base + s).cloned().unwrap_or(Value::None)))
        }
        Ex::Fluent(f, args) if args.is_empty() => match dense0(p, *f) {
            Some(slot) => Box::new(move |c, _, _| Ok(c.dense0(slot))),
            None => {
                let f = *f;
                Box::new(move |c, _, _| c.fluent0(f))
            }
        },
        Ex::Bin(op, a, b) if matches!((&**a, &**b), (Ex::Fluent(f, xs), Ex::Const(_)) if xs.is_empty() && dense0(p, *f).is_some()) =>
        {
            // A dense fluent without parameters and a constant: both read in place.
            let (Ex::Fluent(f, _), Ex::Const(k)) = (&**a, &**b) else {
                unreachable!()
            };
            let (op, slot, k) = (*op, dense0(p, *f).expect("dense"), k.clone());
            Box::new(move |c, _, _| {
                if let (Value::Int(x), Value::Int(q)) = (c.state.dense_slot(slot), &k) {
                    if let Some(v) = int_fast(op, *x, *q) {
                        return Ok(v);
                    }
                }
                binary_in(op, &c.dense0(slot), &k)
            })
        }
        Ex::Bin(op, a, b) if matches!(**b, Ex::Const(_)) => {
            // A constant right operand is used in place, not cloned.
            let Ex::Const(k) = &**b else { unreachable!() };
            let (op, a, k) = (*op, code(p, a), k.clone());
            Box::new(move |c, fr, base| {
                let x = a(c, fr, base)?;
                if let (Value::Int(p), Value::Int(q)) = (&x, &k) {
                    if let Some(v) = int_fast(op, *p, *q) {
                        return Ok(v);
                    }
                }
                binary_in(op, &x, &k)
            })
        }
        Ex::Bin(op, a, b) => {
            let (op, a, b) = (*op, code(p, a), code(p, b));
            Box::new(move |c, fr, base| {
                let x = a(c, fr, base)?;
                let y = b(c, fr, base)?;
                if let (Value::Int(p), Value::Int(q)) = (&x, &y) {
                    if let Some(v) = int_fast(op, *p, *q) {
                        return Ok(v);
                    }
                }
                binary_in(op, &x, &y)
            })
        }
        Ex::If(k, a, b) => {
            let (k, a, b) = (cond(p, k), code(p, a), code(p, b));
            Box::new(move |c, fr, base| {
                if k(c, fr, base)? {
                    a(c, fr, base)
                } else {
                    b(c, fr, base)
                }
            })
        }
        Ex::Fn(f, args) => call(p, *f, args),
        Ex::Fluent(f, args) if args.len() <= 2 => fluent(p, *f, args),
        Ex::Neg(x) => neg(p, x),
        Ex::Not(_) | Ex::And(..) | Ex::Or(..) => {
            let t = cond(p, e);
            Box::new(move |c, fr, base| Ok(Value::Bool(t(c, fr, base)?)))
        }
        _ => {
            let e = e.clone();
            Box::new(move |c, fr, base| c.ev(&e, fr, base))
        }
    }
}

/// Compiles a condition: a chain of integer comparisons (or a call of a function whose
/// body is one) as such ([`ints`]), anything else by its form.
pub(crate) fn cond(p: &Program, e: &Ex) -> Cond {
    match deep::level(|| cond_node(p, e)) {
        (c, true) => Box::new(move |x, fr, base| deep::grow(|| c(x, fr, base))),
        (c, false) => c,
    }
}

/// Compiles one node of a condition (its operands through [`cond`] and [`code`]).
fn cond_node(p: &Program, e: &Ex) -> Cond {
    let fast = match e {
        Ex::Fn(f, args) => ints::call(p, *f, args, || call_cond(p, *f, args)),
        Ex::And(..) => ints::chain(p, e, || cond_plain(p, e)),
        _ => None,
    };
    fast.unwrap_or_else(|| cond_plain(p, e))
}

/// Compiles a condition by its form.
fn cond_plain(p: &Program, e: &Ex) -> Cond {
    match e {
        Ex::Not(x) => {
            let x = cond(p, x);
            Box::new(move |c, fr, base| Ok(!x(c, fr, base)?))
        }
        Ex::And(..) => {
            // `a and b and c ...` as one loop over its parts, in order.
            let mut parts = Vec::new();
            conjuncts(e, &mut parts);
            let parts: Vec<Cond> = parts.into_iter().map(|x| cond(p, x)).collect();
            Box::new(move |c, fr, base| {
                for p in &parts {
                    if !p(c, fr, base)? {
                        return Ok(false);
                    }
                }
                Ok(true)
            })
        }
        Ex::Fn(f, args) => call_cond(p, *f, args),
        Ex::Or(a, b) => {
            let (a, b) = (cond(p, a), cond(p, b));
            Box::new(move |c, fr, base| Ok(a(c, fr, base)? || b(c, fr, base)?))
        }
        Ex::Bin(op, x, y) => compare(p, *op, x, y),
        e => {
            let v = code(p, e);
            Box::new(move |c, fr, base| as_truth(v(c, fr, base)?))
        }
    }
}

/// The dense slot of fluent `f` when it has no parameters.
fn dense0(p: &Program, f: FluentId) -> Option<usize> {
    let fl = &p.fluents[f as usize];
    fl.dense.as_ref().filter(|d| d.is_empty()).map(|_| fl.base)
}

/// The first slot and the bounds of a dense fluent of one integer-range parameter (its
/// instance for `i` is at the first slot plus `i - lo`).
fn dense1(p: &Program, f: FluentId) -> Option<(usize, i64, i64)> {
    let fl = &p.fluents[f as usize];
    match fl.dense.as_deref() {
        Some(&[d]) => p.domains[d as usize]
            .bounds()
            .map(|(lo, hi)| (fl.base, lo, hi)),
        _ => None,
    }
}

/// The parts of `a and b and ...`, left to right.
fn conjuncts<'e>(e: &'e Ex, out: &mut Vec<&'e Ex>) {
    match e {
        Ex::And(a, b) => {
            conjuncts(a, out);
            conjuncts(b, out);
        }
        e => out.push(e),
    }
}

/// A call of function `f` as a condition: as [`call`], with the body run as a condition
/// (see [`Ctx::call_cond`]).
fn call_cond(p: &Program, f: FnId, args: &[Ex]) -> Cond {
    if !p.fns[f as usize].ranged.is_empty() {
        // Arguments of range domains are checked first (only for such functions).
        return call_with(p, f, args, |c: &Ctx<'_>, f, a: &mut [Value], fr| {
            c.args_fit(f, a)?;
            c.call_cond(f, a, fr)
        });
    }
    call_with(
        p,
        f,
        args,
        |c: &Ctx<'_>, f, a: &mut [Value], fr: &mut Vec<Value>| c.call_cond(f, a, fr),
    )
}

/// A comparison (or any binary operator) as a condition; a local compared with a constant
/// is read in place.
fn compare(p: &Program, op: BinOp, x: &Ex, y: &Ex) -> Cond {
    match (x, y) {
        (Ex::Local(i), Ex::Const(Value::Int(k))) if int_cmp(op, 0, 0).is_some() => {
            // A local integer compared with an integer: the comparison in place, anything
            // else out of line.
            let (i, k) = (*i as usize, *k);
            Box::new(move |_, fr, base| match fr.get(base + i) {
                Some(Value::Int(x)) => Ok(int_cmp(op, *x, k).unwrap_or_default()),
                x => compare_slow(op, x.cloned().unwrap_or(Value::None), &Value::Int(k)),
            })
        }
        (Ex::Local(i), Ex::Const(k)) => {
            let (i, k) = (*i as usize, k.clone());
            Box::new(move |_, fr, base| {
                if let Some(t) = fr.get(base + i).and_then(|x| compare_fast(op, x, &k)) {
                    return Ok(t);
                }
                let x = fr.get(base + i).cloned().unwrap_or(Value::None);
                compare_slow(op, x, &k)
            })
        }
        (Ex::Fluent(f, xs), Ex::Const(k)) if xs.is_empty() && dense0(p, *f).is_some() => {
            let (slot, k) = (dense0(p, *f).expect("dense"), k.clone());
            Box::new(move |c, _, _| {
                if let Some(t) = compare_fast(op, c.state.dense_slot(slot), &k) {
                    return Ok(t);
                }
                compare_slow(op, c.dense0(slot), &k)
            })
        }
        (a, Ex::Const(k)) => {
            let (a, k) = (code(p, a), k.clone());
            Box::new(move |c, fr, base| {
                let x = a(c, fr, base)?;
                if let Some(t) = compare_fast(op, &x, &k) {
                    return Ok(t);
                }
                as_truth(binary_in(op, &x, &k)?)
            })
        }
        (a, b) => {
            let (a, b) = (code(p, a), code(p, b));
            Box::new(move |c, fr, base| {
                let x = a(c, fr, base)?;
                let y = b(c, fr, base)?;
                if let Some(t) = compare_fast(op, &x, &y) {
                    return Ok(t);
                }
                as_truth(binary_in(op, &x, &y)?)
            })
        }
    }
}

/// A comparison of two integers, for the comparison operators (`None` for the others).
#[inline]
fn int_cmp(op: BinOp, a: i64, b: i64) -> Option<bool> {
    Some(match op {
        BinOp::Eq => a == b,
        BinOp::Ne => a != b,
        BinOp::Lt => a < b,
        BinOp::Le => a <= b,
        BinOp::Gt => a > b,
        BinOp::Ge => a >= b,
        _ => return None,
    })
}

/// What a comparison's fast paths leave: the operator's value as a condition.
#[cold]
#[inline(never)]
fn compare_slow(op: BinOp, x: Value, k: &Value) -> Result<bool, E> {
    as_truth(binary_in(op, &x, k)?)
}

/// `-x`: a constant's negation is worked out here when it cannot fail.
fn neg(p: &Program, x: &Ex) -> Code {
    match x {
        Ex::Const(Value::Int(i)) if i.checked_neg().is_some() => {
            code(p, &Ex::Const(Value::Int(-i)))
        }
        Ex::Const(Value::Real(r)) => code(p, &Ex::Const(Value::Real(-r))),
        x => {
            let e = Ex::Neg(Box::new(x.clone()));
            Box::new(move |c, fr, base| c.ev(&e, fr, base))
        }
    }
}

/// A fluent instance with one or two arguments, evaluated in order.
fn fluent(p: &Program, f: FluentId, args: &[Ex]) -> Code {
    let mut args: Vec<Code> = args.iter().map(|x| code(p, x)).collect();
    let b = if args.len() == 2 { args.pop() } else { None };
    let a = args.pop().expect("one or two arguments");
    if let (None, Some((first, lo, hi))) = (&b, dense1(p, f)) {
        return Box::new(move |c, fr, base| match a(c, fr, base)? {
            // In the domain: read in place (a trajectory, or anything else, the usual way).
            Value::Int(i) if i >= lo && i <= hi => {
                match c.state.dense_slot(first + i.abs_diff(lo) as usize) {
                    Value::Traj(_) => c.fluent_in(f, &[Value::Int(i)]),
                    v => Ok(v.clone()),
                }
            }
            x => c.fluent_in(f, &[x]),
        });
    }
    match b {
        None => Box::new(move |c, fr, base| c.fluent_in(f, &[a(c, fr, base)?])),
        Some(b) => Box::new(move |c, fr, base| {
            let x = a(c, fr, base)?;
            c.fluent_in(f, &[x, b(c, fr, base)?])
        }),
    }
}

/// A call of function `f`: the arguments in order, then the call (see [`Ctx::call_code`]).
fn call(p: &Program, f: FnId, args: &[Ex]) -> Code {
    if !p.fns[f as usize].ranged.is_empty() {
        // Arguments of range domains are checked first (only for such functions).
        return call_with(p, f, args, |c: &Ctx<'_>, f, a: &mut [Value], fr| {
            c.args_fit(f, a)?;
            c.call_code(f, a, fr)
        });
    }
    call_with(
        p,
        f,
        args,
        |c: &Ctx<'_>, f, a: &mut [Value], fr: &mut Vec<Value>| c.call_code(f, a, fr),
    )
}

/// The compiled body of function `f`, its result checked against the function's range
/// domain when it has one.
fn body(p: &Program, f: FnId, body: &Ex) -> Code {
    let code = code(p, body);
    if p.fns[f as usize].ret_range.is_none() {
        return code;
    }
    Box::new(move |c, fr, base| {
        let v = code(c, fr, base)?;
        crate::bounds::check_result(c.prog, f, &v).map_err(Box::new)?;
        Ok(v)
    })
}

/// A compiled call: the arguments in order (on the stack when there are one or two), then
/// `k` with them ([`Ctx::call_code`], or [`Ctx::call_cond`] in a condition).
fn call_with<T: 'static>(
    p: &Program,
    f: FnId,
    args: &[Ex],
    k: impl Fn(&Ctx<'_>, FnId, &mut [Value], &mut Vec<Value>) -> Result<T, E>
    + Copy
    + Send
    + Sync
    + 'static,
) -> Compiled<T> {
    let mut args: Vec<Code> = args.iter().map(|x| code(p, x)).collect();
    match args.len() {
        0 => Box::new(move |c, fr, _| k(c, f, &mut [], fr)),
        1 => {
            let a = args.pop().expect("one argument");
            Box::new(move |c, fr, base| {
                let mut buf = [a(c, fr, base)?];
                k(c, f, &mut buf, fr)
            })
        }
        2 => {
            let b = args.pop().expect("two arguments");
            let a = args.pop().expect("two arguments");
            Box::new(move |c, fr, base| {
                let x = a(c, fr, base)?;
                let mut buf = [x, b(c, fr, base)?];
                k(c, f, &mut buf, fr)
            })
        }
        _ => Box::new(move |c, fr, base| {
            let mut vals = Vec::with_capacity(args.len());
            for a in &args {
                vals.push(a(c, fr, base)?);
            }
            k(c, f, &mut vals, fr)
        }),
    }
}

/// A compiled effect.
pub(crate) enum CEff {
    /// `f := value` for a dense fluent without parameters: its slot.
    Slot(usize, Code),
    /// `f(args) := value`
    Assign(FluentId, Vec<Code>, Code),
    /// `if c { } else { }`
    If(Cond, Vec<CEff>, Vec<CEff>),
    /// Any other effect, left to the effects interpreter.
    Other(Eff),
}

/// Compiles the effects of action `action`.
pub(crate) fn effects(p: &Program, effs: &[Eff], action: &str) -> Vec<CEff> {
    effs.iter()
        .map(|e| match e {
            Eff::Assign(f, args, v) => {
                let v = in_range(p, *f, code(p, v), action);
                match dense0(p, *f) {
                    Some(slot) if args.is_empty() => CEff::Slot(slot, v),
                    _ => CEff::Assign(*f, args.iter().map(|x| code(p, x)).collect(), v),
                }
            }
            Eff::If(c, t, o) => CEff::If(cond(p, c), effects(p, t, action), effects(p, o, action)),
            e => CEff::Other(e.clone()),
        })
        .collect()
}

/// The value `v` assigned to fluent `f` by `action`, checked against the fluent's range
/// domain when it has one (decided here, so other fluents pay nothing).
fn in_range(p: &Program, f: FluentId, v: Code, action: &str) -> Code {
    let Some((lo, hi)) = p.fluents[f as usize]
        .range
        .and_then(|d| p.domains[d as usize].bounds())
    else {
        return v;
    };
    let action = action.to_string();
    Box::new(move |c, fr, base| match v(c, fr, base)? {
        Value::Int(i) if i < lo || i > hi => Err(Box::new(crate::bounds::assign_error(
            c.prog,
            &action,
            f,
            &Value::Int(i),
        ))),
        x => Ok(x),
    })
}

/// An action's compiled precondition, outcomes and effects.
pub(crate) struct ActionCode {
    /// `requires`.
    pub requires: Option<Cond>,
    /// Deterministic effects.
    pub effects: Vec<CEff>,
    /// Per outcome: probability, `requires`, effects.
    pub outcomes: Vec<(Code, Option<Cond>, Vec<CEff>)>,
    /// The possible outcomes with their probabilities, worked out once when every
    /// probability is a constant (valid: in [0, 1], summing to 1) and no outcome has a
    /// `requires`, so no state changes them.
    pub fixed: Option<Box<[(usize, f64)]>>,
    /// The deterministic effects as direct writes, when they have that form.
    pub writes: Option<Writes>,
    /// Per outcome, its effects as direct writes, when they have that form.
    pub outcome_writes: Vec<Option<Writes>>,
    /// Nothing of this code reads the action's frame (its parameters are constants here,
    /// nothing uses another slot, and it has no `duration`), so the frame need not hold
    /// the arguments.
    pub frame_free: bool,
}

impl ActionCode {
    /// The direct writes of the effects of `outcome` (the deterministic effects for `None`).
    pub(crate) fn writes_of(&self, outcome: Option<usize>) -> Option<&Writes> {
        match outcome {
            Some(i) => self.outcome_writes.get(i)?.as_ref(),
            None => self.writes.as_ref(),
        }
    }
}

/// The compiled form of a program's hot expressions, built on first use (see
/// [`Program::code`]).
pub struct ProgramCode {
    /// Function bodies (`None` for an extern function without one).
    pub(crate) fns: Vec<Option<Code>>,
    /// Function bodies compiled as conditions, for calls in conditions.
    pub(crate) fn_conds: Vec<Option<Cond>>,
    /// Actions.
    pub(crate) actions: Vec<ActionCode>,
    /// The condition of each statement that has one (`test`, `if`, `while`, `whenever`,
    /// `with_ctrl`, `wait_for`, the filter of `pick`).
    pub(crate) conds: Vec<Option<Cond>>,
    /// The value of each `let` statement.
    pub(crate) lets: Vec<Option<Code>>,
    /// The arguments of each action statement whose arguments are all constants (one list
    /// shared by the statements that call an action with the same ones).
    pub(crate) const_args: Vec<Option<std::sync::Arc<[Value]>>>,
    /// Actions specialised to the constant arguments the program calls them with.
    special: std::sync::OnceLock<crate::special::Specialised>,
}

impl std::fmt::Debug for ProgramCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("ProgramCode(..)")
    }
}

impl ProgramCode {
    /// Compiles `prog`'s function bodies, actions and statement conditions.
    #[must_use]
    pub fn of(prog: &Program) -> Self {
        let inline = |e: &Ex| crate::inline::inline(prog, e);
        let fns = prog
            .fns
            .iter()
            .enumerate()
            .map(|(i, f)| f.body.as_ref().map(|b| body(prog, i as FnId, &inline(b))))
            .collect();
        let fn_conds = prog
            .fns
            .iter()
            .map(|f| f.body.as_ref().map(|b| cond(prog, &inline(b))))
            .collect();
        let actions = prog
            .actions
            .iter()
            .map(|a| action_code(prog, &crate::inline::inline_action(prog, a)))
            .collect();
        let conds = prog
            .stmts
            .iter()
            .map(|(s, _)| match s {
                Stmt::Test(c)
                | Stmt::If(c, ..)
                | Stmt::While(c, _)
                | Stmt::Whenever(c, _)
                | Stmt::WithCtrl(c, _)
                | Stmt::WaitFor(c)
                | Stmt::Pick(_, _, Some(c), _) => Some(cond(prog, &inline(c))),
                _ => None,
            })
            .collect();
        let lets = prog
            .stmts
            .iter()
            .map(|(s, _)| match s {
                Stmt::Let(_, e) => Some(code(prog, &inline(e))),
                _ => None,
            })
            .collect();
        let mut shared: Vec<(ActionId, std::sync::Arc<[Value]>)> = Vec::new();
        let const_args = prog
            .stmts
            .iter()
            .map(|(s, _)| {
                let Stmt::Action(a, args) = s else {
                    return None;
                };
                let vals = const_values(args)?;
                // Arguments outside a range domain go the general way, which reports them.
                let act = &prog.actions[*a as usize];
                crate::bounds::check_args(prog, String::new, &act.ranged, &vals).ok()?;
                if let Some((_, v)) = shared.iter().find(|(b, v)| b == a && **v == *vals) {
                    return Some(v.clone());
                }
                shared.push((*a, std::sync::Arc::from(vals)));
                shared.last().map(|(_, v)| v.clone())
            })
            .collect();
        ProgramCode {
            fns,
            fn_conds,
            actions,
            conds,
            lets,
            const_args,
            special: std::sync::OnceLock::new(),
        }
    }

    /// The code of action `a` for arguments `args`: specialised to them when the program
    /// calls `a` with these constant arguments (built on first use, once the program's
    /// functions are compiled), else the action's own.
    pub(crate) fn action(
        &self,
        prog: &Program,
        a: ActionId,
        args: &[Value],
    ) -> Option<&ActionCode> {
        if !args.is_empty() {
            let special = self
                .special
                .get_or_init(|| crate::special::specialise_all(prog));
            if let Some(list) = special.get(a as usize) {
                // By address first: the lists of action statements with constant arguments
                // are the table's own.
                let same = |v: &std::sync::Arc<[Value]>| std::ptr::eq(v.as_ptr(), args.as_ptr());
                if let Some((_, c)) = list.iter().find(|(v, _)| v.len() == args.len() && same(v)) {
                    return Some(c);
                }
                if let Some((_, c)) = list.iter().find(|(v, _)| same_args(v, args)) {
                    return Some(c);
                }
            }
        }
        self.actions.get(a as usize)
    }
}

/// `a == b` for argument lists, comparing symbols and integers directly.
fn same_args(a: &[Value], b: &[Value]) -> bool {
    a.len() == b.len()
        && a.iter().zip(b).all(|(x, y)| match (x, y) {
            (Value::Sym(p), Value::Sym(q)) => p == q,
            (Value::Int(p), Value::Int(q)) => p == q,
            _ => x == y,
        })
}

/// The values of expressions that are all constants.
pub(crate) fn const_values(es: &[Ex]) -> Option<Vec<Value>> {
    es.iter()
        .map(|e| match e {
            Ex::Const(v) => Some(v.clone()),
            _ => None,
        })
        .collect()
}

/// The possible outcomes of `a`, when constants decide them (see [`ActionCode::fixed`]).
fn fixed_outcomes(a: &Action) -> Option<Box<[(usize, f64)]>> {
    let mut total = 0.0;
    let mut out = Vec::new();
    for (i, o) in a.outcomes.iter().enumerate() {
        let (Ex::Const(v), None) = (&o.prob, &o.requires) else {
            return None;
        };
        let p = v.as_f64().filter(|p| (0.0..=1.0).contains(p))?;
        total += p;
        if p > 0.0 {
            out.push((i, p));
        }
    }
    ((total - 1.0).abs() <= 1e-9 && !a.outcomes.is_empty()).then(|| out.into())
}

/// Whether action `a` reads no frame slot (see [`ActionCode::frame_free`]).
fn frame_free(a: &Action) -> bool {
    use crate::inline::slot_free;
    a.duration.is_none()
        && a.requires.as_ref().is_none_or(slot_free)
        && effects_slot_free(&a.effects)
        && a.outcomes.iter().all(|o| {
            slot_free(&o.prob)
                && o.requires.as_ref().is_none_or(slot_free)
                && effects_slot_free(&o.effects)
        })
}

/// Whether effects read no frame slot.
fn effects_slot_free(effs: &[Eff]) -> bool {
    use crate::inline::slot_free;
    effs.iter().all(|e| match e {
        Eff::Assign(_, args, v) => args.iter().all(slot_free) && slot_free(v),
        Eff::If(c, t, o) => slot_free(c) && effects_slot_free(t) && effects_slot_free(o),
        Eff::For(..) => false,
    })
}

/// An action's precondition, outcomes and effects, compiled.
pub(crate) fn action_code(p: &Program, a: &Action) -> ActionCode {
    ActionCode {
        frame_free: frame_free(a),
        fixed: fixed_outcomes(a),
        requires: a.requires.as_ref().map(|x| cond(p, x)),
        effects: effects(p, &a.effects, &a.name),
        writes: writes::writes(p, &a.effects),
        outcome_writes: a
            .outcomes
            .iter()
            .map(|o| writes::writes(p, &o.effects))
            .collect(),
        outcomes: a
            .outcomes
            .iter()
            .map(|o| {
                (
                    code(p, &o.prob),
                    o.requires.as_ref().map(|x| cond(p, x)),
                    effects(p, &o.effects, &a.name),
                )
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::error::RunError;

    use crate::test_program as program;

    /// The value (or error) of the tree walker and of the compiled closure, for `e` in `s`.
    fn both(prog: &Program, e: &Ex, s: &crate::State) -> [Result<Value, RunError>; 2] {
        let ctx = Ctx::new(prog, s);
        let walked = ctx.eval(e, &mut vec![Value::None; 4]);
        let compiled = ctx.run(&code(prog, e), &mut vec![Value::None; 4]);
        [walked, compiled]
    }

    #[test]
    fn a_fluent_of_one_range_parameter_is_read_compiled_as_the_walker_reads_it() {
        let prog = program(
            "domain F = 3..6
             fluent lit(x: F): bool = false
             init lit(4) = true;",
        );
        let s = crate::act::initial_state(&prog).unwrap();
        let lit = prog.fluents.iter().position(|f| f.name == "lit").unwrap() as FluentId;
        let args = [2, 3, 4, 6, 7].map(Value::Int);
        for (i, x) in args.into_iter().chain([Value::Bool(true)]).enumerate() {
            let [w, c] = both(&prog, &Ex::Fluent(lit, vec![Ex::Const(x)]), &s);
            assert_eq!(w, c);
            // Outside the domain (2, 7, a bool) an error; lit(4) true, the others false.
            let want = [None, Some(false), Some(true), Some(false), None, None][i];
            assert_eq!(c.ok(), want.map(Value::Bool), "{i}");
        }
    }

    #[test]
    fn compiled_expressions_give_the_tree_walkers_values_and_errors() {
        let prog = program(
            "domain D = { a, b, c }
             fluent n: int = 9223372036854775807
             fluent d: D = b
             fluent t(x: D): int = 3
             fn sel(x: D): int = if x == a then 1 else if x == b then -1 else 0
             fn two(x: int, y: int): bool = x < y and not (x == y)
             fn many(p: int, q: int, r: int): int = p * q - r
             fn num(x: int): int = x + 1
             fn small(x: int): bool = x >= 0 and x <= 4
             action bump { effect { n := n - 1; } }
             reward = sel(d) + t(d) + many(2, 3, 4) + (if two(1, 2) then 10 else 20)
               + (if n + 1 > 0 then 1 else 0) + (sum y in D: t(y));",
        );
        let s0 = crate::act::initial_state(&prog).unwrap();
        let (_, reward) = prog.reward.clone().unwrap();
        // The reward overflows in `n + 1` in the initial state; one action later it does not.
        let [w, c] = both(&prog, &reward, &s0);
        assert!(w.is_err(), "{w:?}");
        assert_eq!(w, c);
        let s1 = crate::act::apply(&prog, &s0, 0, &[], None).unwrap();
        let [w, c] = both(&prog, &reward, &s1);
        assert!(w.is_ok(), "{w:?}");
        assert_eq!(w, c);
        // A local compared with a constant it cannot be compared with (`none < 1`), as a
        // condition and as a value.
        let lt = Ex::Bin(
            BinOp::Lt,
            Box::new(Ex::Local(3)),
            Box::new(Ex::Const(Value::Int(1))),
        );
        for e in [Ex::Not(Box::new(lt.clone())), lt] {
            let [w, c] = both(&prog, &e, &s0);
            assert!(w.is_err(), "{w:?}");
            assert_eq!(w, c);
        }
        // A call in a condition runs the body as a condition: a body that is not a bool
        // (`not num(1)`) and one that overflows (`two(n + 1, 1) and ...`) are the errors
        // of the call's value; an `and` chain stops at its first false part.
        let num = prog.fns.iter().position(|f| f.name == "num").unwrap() as FnId;
        let two = prog.fns.iter().position(|f| f.name == "two").unwrap() as FnId;
        let int = |i: i64| Ex::Const(Value::Int(i));
        let n = Ex::Fluent(0, vec![]);
        let n1 = Ex::Bin(BinOp::Add, Box::new(n.clone()), Box::new(int(1)));
        let call_two = |x: Ex| Ex::Fn(two, vec![x, int(1)]);
        let small = prog.fns.iter().position(|f| f.name == "small").unwrap() as FnId;
        let call_small = |x: Ex| Ex::Not(Box::new(Ex::Fn(small, vec![x])));
        for (e, fails) in [
            (Ex::Not(Box::new(Ex::Fn(num, vec![int(1)]))), true),
            (
                Ex::And(Box::new(call_two(n1.clone())), Box::new(call_two(int(0)))),
                true,
            ),
            (
                Ex::And(Box::new(call_two(int(3))), Box::new(call_two(n1))),
                false,
            ),
            (Ex::Not(Box::new(call_two(int(0)))), false),
            // Integer locals compared with integer constants, in and out of range, and a
            // local that is not an integer (`none`): the walker's values and error.
            (call_small(int(3)), false),
            (call_small(n.clone()), false),
            (call_small(Ex::Const(Value::None)), true),
        ] {
            let [w, c] = both(&prog, &e, &s0);
            assert_eq!(w.is_err(), fails, "{e:?}: {w:?}");
            assert_eq!(w, c, "{e:?}");
        }
        // A condition that is not a bool is the same error both ways.
        let not_bool = Ex::Not(Box::new(Ex::Const(Value::Int(1))));
        let [w, c] = both(&prog, &not_bool, &s0);
        assert!(w.is_err(), "{w:?}");
        assert_eq!(w, c);
    }

    #[test]
    fn range_checks_of_calls_are_the_same_compiled() {
        let prog = program(
            "domain Floor = 1..3
             fluent at: int = 2
             fn lit(f: Floor): bool = f > 1
             fn up(k: int): Floor = at + k
             fn two(f: Floor, g: Floor): int = f + g",
        );
        let s = crate::act::initial_state(&prog).unwrap();
        let f = |name: &str| prog.fns.iter().position(|f| f.name == name).unwrap() as FnId;
        let int = |i: i64| Ex::Const(Value::Int(i));
        let at = || {
            Ex::Bin(
                BinOp::Add,
                Box::new(Ex::Fluent(0, vec![])),
                Box::new(int(0)),
            )
        };
        for (e, fails) in [
            (Ex::Fn(f("lit"), vec![at()]), false),
            (Ex::Not(Box::new(Ex::Fn(f("lit"), vec![at()]))), false),
            (Ex::Fn(f("lit"), vec![int(4)]), true),
            (Ex::Not(Box::new(Ex::Fn(f("lit"), vec![int(0)]))), true),
            (Ex::Fn(f("up"), vec![int(1)]), false),
            (Ex::Fn(f("up"), vec![int(2)]), true),
            (Ex::Fn(f("two"), vec![at(), int(3)]), false),
            (Ex::Fn(f("two"), vec![at(), int(7)]), true),
        ] {
            let [w, c] = both(&prog, &e, &s);
            assert_eq!(w.is_err(), fails, "{e:?}: {w:?}");
            assert_eq!(w, c, "{e:?}");
        }
    }

    #[test]
    fn overflow_and_conversions_to_int_are_the_same_errors_compiled() {
        let prog = program("fluent m: int = -9223372036854775807\nfluent z: real = 0.0");
        let s = crate::act::initial_state(&prog).unwrap();
        let int = |i: i64| Box::new(Ex::Const(Value::Int(i)));
        let real = |r: f64| Ex::Const(Value::Real(r));
        // `m - 1` is i64::MIN, computed from a fluent so that nothing folds it.
        let min = || Box::new(Ex::Bin(BinOp::Sub, Box::new(Ex::Fluent(0, vec![])), int(1)));
        let nan = || {
            Ex::Bin(
                BinOp::Div,
                Box::new(Ex::Fluent(1, vec![])),
                Box::new(real(0.0)),
            )
        };
        let call = |b: Builtin, x: Ex| Ex::Builtin(b, vec![x]);
        for (e, wanted) in [
            (Ex::Bin(BinOp::IntDiv, min(), int(-1)), "integer overflow"),
            (Ex::Bin(BinOp::Rem, min(), int(-1)), "integer overflow"),
            (Ex::Neg(min()), "integer overflow"),
            (
                call(Builtin::Abs, *min()),
                "integer overflow in `abs(-9223372036854775808)`",
            ),
            (
                call(Builtin::Floor, real(1.0e300)),
                "`floor(1e300)` has no int value",
            ),
            (call(Builtin::Ceil, real(-9.3e18)), "outside the int range"),
            (
                call(Builtin::Round, nan()),
                "`round(NaN)` has no int value: NaN",
            ),
        ] {
            let [w, c] = both(&prog, &e, &s);
            let msg = w.as_ref().map_err(|e| e.message.clone()).unwrap_err();
            assert!(msg.contains(wanted), "{e:?}: {msg}");
            assert_eq!(w, c, "{e:?}");
        }
        // In range: the value, both ways; the largest and smallest whole reals that fit.
        for (e, v) in [
            (Ex::Bin(BinOp::IntDiv, min(), int(1)), i64::MIN),
            (Ex::Bin(BinOp::Rem, min(), int(3)), 1),
            (call(Builtin::Abs, Ex::Const(Value::Int(-5))), 5),
            (
                call(Builtin::Floor, real(-9_223_372_036_854_775_808.0)),
                i64::MIN,
            ),
            (
                call(Builtin::Round, real(9.2e18)),
                9_200_000_000_000_000_000,
            ),
        ] {
            assert_eq!(
                both(&prog, &e, &s),
                [Ok(Value::Int(v)), Ok(Value::Int(v))],
                "{e:?}"
            );
        }
        // min, max and clamp keep a NaN (f64::min would drop it).
        let max = Ex::Builtin(Builtin::Max, vec![nan(), real(1.0)]);
        let [w, c] = both(&prog, &max, &s);
        assert!(matches!(w, Ok(Value::Real(r)) if r.is_nan()), "{w:?}");
        assert_eq!(w, c);
    }
}
