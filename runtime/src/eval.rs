//! The projector: what an expression's value is in a state.

use crate::code::{Code, Cond};
use crate::error::RunError;
use crate::ir::*;
use crate::state::State;
use crate::value::{Traj, Value};
use readylog_lang::ast::{BinOp, QuantKind};
use std::sync::Arc;

/// Evaluates expressions of one program in one state.
#[derive(Clone, Copy)]
pub struct Ctx<'a> {
    /// The program.
    pub prog: &'a Program,
    /// The state.
    pub state: &'a State,
}

/// Inside the evaluator errors are boxed, so a result is no larger than a value and
/// returns in registers; the public functions unbox them.
pub(crate) type E = Box<RunError>;
pub(crate) type R = Result<Value, E>;

#[cold]
fn err(msg: impl Into<String>) -> E {
    Box::new(RunError::new(msg))
}

/// Spare slots a frame is given so that calls of defined functions, whose frames go on top
/// of it, do not reallocate it.
const FRAME_SLACK: usize = 8;

/// A frame holding `values`, with room for the frames of nested calls.
#[must_use]
pub fn frame_of(values: &[Value]) -> Vec<Value> {
    let mut f = Vec::with_capacity(values.len() + FRAME_SLACK);
    f.extend_from_slice(values);
    f
}

thread_local! {
    /// Frames kept for reuse by [`with_frame`], so evaluating allocates no frame.
    static FRAMES: std::cell::RefCell<Vec<Vec<Value>>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Runs `k` on a frame holding `values` padded with `none` to `size` slots, taken from a
/// pool of frames kept for reuse (nested uses take different frames).
pub fn with_frame<T>(values: &[Value], size: usize, k: impl FnOnce(&mut Vec<Value>) -> T) -> T {
    let mut f = FRAMES
        .with(|p| p.borrow_mut().pop())
        .unwrap_or_else(|| Vec::with_capacity(4 * FRAME_SLACK));
    f.extend_from_slice(values);
    if f.len() < size {
        f.resize(size, Value::None);
    }
    let r = k(&mut f);
    f.clear();
    FRAMES.with(|p| p.borrow_mut().push(f));
    r
}

/// Runs `k` on the frame of a call of `func` pushed on `fr` (its arguments moved in, its
/// locals after them), given the frame's start; the frame is popped after.
fn in_frame<T>(
    func: &Func,
    args: &mut [Value],
    fr: &mut Vec<Value>,
    k: impl FnOnce(&mut Vec<Value>, usize) -> T,
) -> T {
    let start = fr.len();
    fr.extend(args.iter_mut().map(std::mem::take));
    if fr.len() < start + func.locals as usize {
        fr.resize(start + func.locals as usize, Value::None);
    }
    let r = k(fr, start);
    fr.truncate(start);
    r
}

/// Makes room on `frame` for the frames of nested calls.
fn room(frame: &mut Vec<Value>) {
    if frame.capacity() - frame.len() < FRAME_SLACK / 2 {
        frame.reserve(FRAME_SLACK);
    }
}

impl<'a> Ctx<'a> {
    /// A context.
    #[must_use]
    pub fn new(prog: &'a Program, state: &'a State) -> Self {
        Ctx { prog, state }
    }

    /// Evaluates `e` with locals in `frame`.
    ///
    /// Calls of defined functions keep their frames on `frame` itself, above the caller's
    /// locals, and take them off again before returning: `frame` ends as long as it started
    /// unless a quantifier had to grow it to reach its slot.
    pub fn eval(&self, e: &Ex, frame: &mut Vec<Value>) -> Result<Value, RunError> {
        room(frame);
        self.ev(e, frame, 0).map_err(|e| *e)
    }

    /// Evaluates a condition.
    pub fn truth(&self, e: &Ex, frame: &mut Vec<Value>) -> Result<bool, RunError> {
        room(frame);
        self.test(e, frame, 0).map_err(|e| *e)
    }

    /// `e` in the frame that starts at `fr[base]`. The common forms are handled here, in a
    /// small function; the others in [`Ctx::ev_other`].
    pub(crate) fn ev(&self, e: &Ex, fr: &mut Vec<Value>, base: usize) -> R {
        match e {
            Ex::Const(v) => Ok(v.clone()),
            Ex::Local(s) => Ok(fr.get(base + *s as usize).cloned().unwrap_or(Value::None)),
            Ex::Fluent(f, args) if args.is_empty() => self.fluent_in(*f, &[]),
            Ex::Bin(op, a, b) => {
                let x = self.ev(a, fr, base)?;
                let y = self.ev(b, fr, base)?;
                if let (Value::Int(p), Value::Int(q)) = (&x, &y) {
                    if let Some(v) = int_fast(*op, *p, *q) {
                        return Ok(v);
                    }
                }
                binary_in(*op, &x, &y)
            }
            Ex::If(c, a, b) => {
                if self.test(c, fr, base)? {
                    self.ev(a, fr, base)
                } else {
                    self.ev(b, fr, base)
                }
            }
            Ex::Fn(f, args) => self.call_fn(*f, args, fr, base),
            Ex::Not(_) | Ex::And(..) | Ex::Or(..) => Ok(Value::Bool(self.test(e, fr, base)?)),
            _ => self.ev_other(e, fr, base),
        }
    }

    /// A call of a defined function.
    #[inline(never)]
    fn call_fn(&self, f: FnId, args: &[Ex], fr: &mut Vec<Value>, base: usize) -> R {
        self.with_args(args, fr, base, |c, a, fr| {
            c.args_fit(f, a)?;
            c.call_code(f, a, fr)
        })
    }

    /// Ok when the arguments of function `f` fit the range domains of its parameters.
    pub(crate) fn args_fit(&self, f: FnId, args: &[Value]) -> Result<(), E> {
        let func = &self.prog.fns[f as usize];
        if func.ranged.is_empty() {
            return Ok(());
        }
        let callee = || format!("function `{}`", func.name);
        crate::bounds::check_args(self.prog, callee, &func.ranged, args).map_err(Box::new)
    }

    /// The forms [`Ctx::ev`] leaves out.
    #[inline(never)]
    fn ev_other(&self, e: &Ex, fr: &mut Vec<Value>, base: usize) -> R {
        match e {
            Ex::Fluent(f, args) => self.with_args(args, fr, base, |c, a, _| c.fluent_in(*f, a)),
            Ex::Builtin(b, args) => self.with_args(args, fr, base, |_, a, _| builtin(*b, a)),
            Ex::Neg(x) => match self.ev(x, fr, base)? {
                Value::Int(i) => i
                    .checked_neg()
                    .map(Value::Int)
                    .ok_or_else(|| err("integer overflow in `-`")),
                Value::Real(r) => Ok(Value::Real(-r)),
                Value::Vec2(x, y) => Ok(Value::Vec2(-x, -y)),
                Value::Vec3(x, y, z) => Ok(Value::Vec3(-x, -y, -z)),
                v => Err(err(format!("cannot negate {v:?}"))),
            },
            Ex::Quant(kind, slot, range, body) => self.quant(*kind, *slot, range, body, fr, base),
            Ex::List(items) => self.with_args(items, fr, base, |_, a, _| {
                Ok(Value::List(a.iter_mut().map(std::mem::take).collect()))
            }),
            Ex::Field(x, f) => field(self.ev(x, fr, base)?, *f),
            Ex::Index(l, i) => {
                let l = self.ev(l, fr, base)?;
                let i = self.ev(i, fr, base)?;
                index(l, i)
            }
            Ex::Unwrap(x, loc) => match self.ev(x, fr, base)? {
                Value::None => Err(Box::new(RunError::new("`!` found `none`").at(*loc))),
                v => Ok(v),
            },
            Ex::Coalesce(a, b) => match self.ev(a, fr, base)? {
                Value::None => self.ev(b, fr, base),
                v => Ok(v),
            },
            Ex::Now => Ok(Value::Real(self.state.time)),
            Ex::SelfRef => Ok(self.prog.self_value.clone()),
            Ex::Traj(linear, args) => self.with_args(args, fr, base, |c, a, _| c.traj(*linear, a)),
            _ => self.ev(e, fr, base),
        }
    }

    /// A condition in the frame at `fr[base]`, without building `Value::Bool`s for the
    /// connectives and comparisons.
    fn test(&self, e: &Ex, fr: &mut Vec<Value>, base: usize) -> Result<bool, E> {
        match e {
            Ex::Not(x) => Ok(!self.test(x, fr, base)?),
            Ex::And(a, b) => Ok(self.test(a, fr, base)? && self.test(b, fr, base)?),
            Ex::Or(a, b) => Ok(self.test(a, fr, base)? || self.test(b, fr, base)?),
            Ex::Bin(op, a, b) => {
                let x = self.ev(a, fr, base)?;
                let y = self.ev(b, fr, base)?;
                if let Some(t) = compare_fast(*op, &x, &y) {
                    return Ok(t);
                }
                as_truth(binary_in(*op, &x, &y)?)
            }
            e => as_truth(self.ev(e, fr, base)?),
        }
    }

    /// Evaluates `args` (in the frame at `fr[base]`) and hands them to `k`, in a buffer on
    /// the stack sized to them when there are few; `k` may move them out.
    fn with_args(
        &self,
        args: &[Ex],
        fr: &mut Vec<Value>,
        base: usize,
        k: impl FnOnce(&Self, &mut [Value], &mut Vec<Value>) -> R,
    ) -> R {
        match args {
            [] => k(self, &mut [], fr),
            [a] => {
                let mut buf = [self.ev(a, fr, base)?];
                k(self, &mut buf, fr)
            }
            [a, b] => {
                let x = self.ev(a, fr, base)?;
                let mut buf = [x, self.ev(b, fr, base)?];
                k(self, &mut buf, fr)
            }
            _ => {
                let mut vals = Vec::with_capacity(args.len());
                for a in args {
                    vals.push(self.ev(a, fr, base)?);
                }
                k(self, &mut vals, fr)
            }
        }
    }

    /// Evaluates a list of arguments.
    pub fn args(&self, args: &[Ex], frame: &mut Vec<Value>) -> Result<Vec<Value>, RunError> {
        room(frame);
        args.iter()
            .map(|a| self.ev(a, frame, 0).map_err(|e| *e))
            .collect()
    }

    /// [`Ctx::fluent_in`] for a fluent without parameters.
    #[inline]
    pub(crate) fn fluent0(&self, f: FluentId) -> R {
        let fl = &self.prog.fluents[f as usize];
        if fl.dense.is_some() {
            return Ok(self.dense0(fl.base));
        }
        self.fluent_in(f, &[])
    }

    /// The value now of the fluent in dense slot `slot` (a continuous one at the current
    /// time).
    #[inline]
    pub(crate) fn dense0(&self, slot: usize) -> Value {
        match self.state.dense_slot(slot) {
            Value::Traj(t) => Value::Real(t.at(self.state.time)),
            v => v.clone(),
        }
    }

    /// [`Ctx::args`] appending the values to `out`.
    pub(crate) fn args_into(
        &self,
        args: &[Ex],
        frame: &mut Vec<Value>,
        out: &mut Vec<Value>,
    ) -> Result<(), RunError> {
        room(frame);
        for a in args {
            out.push(self.ev(a, frame, 0).map_err(|e| *e)?);
        }
        Ok(())
    }

    /// The value of a fluent instance now (continuous fluents at the current time).
    pub fn fluent(&self, f: FluentId, args: &[Value]) -> Result<Value, RunError> {
        self.fluent_in(f, args).map_err(|e| *e)
    }

    #[inline]
    pub(crate) fn fluent_in(&self, f: FluentId, args: &[Value]) -> R {
        let fl = &self.prog.fluents[f as usize];
        let v = match self.state.get(self.prog, f, args) {
            Some(Value::Traj(t)) => return Ok(Value::Real(t.at(self.state.time))),
            Some(v) => return Ok(v.clone()),
            // A sparse instance never assigned has the declared default.
            None if fl.dense.is_none() => self.default_in(f, args)?,
            None => {
                return Err(err(format!(
                    "`{}` has no instance for these arguments",
                    fl.name
                )));
            }
        };
        Ok(match v {
            Value::Traj(t) => Value::Real(t.at(self.state.time)),
            v => v,
        })
    }

    /// The declared default of a fluent instance.
    pub fn default(&self, f: FluentId, args: &[Value]) -> Result<Value, RunError> {
        self.default_in(f, args).map_err(|e| *e)
    }

    /// The declared default, checked against the fluent's range domain if it has one.
    fn default_in(&self, f: FluentId, args: &[Value]) -> R {
        let fl = &self.prog.fluents[f as usize];
        let Some(init) = &fl.init else {
            return Ok(Value::None);
        };
        let mut frame = Vec::with_capacity(fl.locals as usize + FRAME_SLACK);
        frame.extend_from_slice(args);
        frame.resize(fl.locals as usize, Value::None);
        let v = self.ev(init, &mut frame, 0)?;
        match fl.range {
            Some(d) if !crate::bounds::fits(self.prog, d, &v) => {
                Err(Box::new(crate::bounds::init_error(self.prog, f, &v)))
            }
            _ => Ok(v),
        }
    }

    /// Calls a function.
    pub fn call(&self, f: FnId, args: Vec<Value>) -> Result<Value, RunError> {
        let func = &self.prog.fns[f as usize];
        self.args_fit(f, &args).map_err(|e| *e)?;
        if let Some(native) = &func.native {
            let v =
                (native.0)(&args).map_err(|m| RunError::new(format!("`{}`: {m}", func.name)))?;
            crate::bounds::check_result(self.prog, f, &v)?;
            return Ok(v);
        }
        let body = self.body(func).map_err(|e| *e)?;
        let mut frame = args;
        frame.resize(func.locals as usize, Value::None);
        let v = self.eval(body, &mut frame)?;
        crate::bounds::check_result(self.prog, f, &v)?;
        Ok(v)
    }

    /// What native function `f` gives for `args`, its result checked.
    #[inline(never)]
    fn call_native(&self, f: FnId, native: &Native, args: &[Value]) -> R {
        let v = (native.0)(args)
            .map_err(|m| err(format!("`{}`: {m}", self.prog.fns[f as usize].name)))?;
        crate::bounds::check_result(self.prog, f, &v).map_err(Box::new)?;
        Ok(v)
    }

    /// Calls a function whose frame goes on top of `fr` (and comes off again); the
    /// arguments are moved out of `args`.
    fn call_in(&self, f: FnId, args: &mut [Value], fr: &mut Vec<Value>) -> R {
        let func = &self.prog.fns[f as usize];
        if let Some(native) = &func.native {
            return self.call_native(f, native, args);
        }
        let body = self.body(func)?;
        let v = in_frame(func, args, fr, |fr, start| self.ev(body, fr, start))?;
        crate::bounds::check_result(self.prog, f, &v).map_err(Box::new)?;
        Ok(v)
    }

    /// [`Ctx::call_in`] with the function's compiled body.
    pub(crate) fn call_code(&self, f: FnId, args: &mut [Value], fr: &mut Vec<Value>) -> R {
        let func = &self.prog.fns[f as usize];
        if let Some(native) = &func.native {
            return self.call_native(f, native, args);
        }
        self.body(func)?;
        let Some(body) = &self.prog.code().fns[f as usize] else {
            return self.call_in(f, args, fr);
        };
        in_frame(func, args, fr, |fr, start| body(self, fr, start))
    }

    /// [`Ctx::call_code`] for a call in a condition: the body's compiled condition gives the
    /// truth value (and the error when the body's value is not a bool) that the call's value
    /// would give.
    pub(crate) fn call_cond(
        &self,
        f: FnId,
        args: &mut [Value],
        fr: &mut Vec<Value>,
    ) -> Result<bool, E> {
        let func = &self.prog.fns[f as usize];
        let Some(body) = self.prog.code().fn_conds[f as usize]
            .as_ref()
            .filter(|_| func.native.is_none())
        else {
            return as_truth(self.call_code(f, args, fr)?);
        };
        in_frame(func, args, fr, |fr, start| body(self, fr, start))
    }

    /// Evaluates compiled code with locals in `frame`, as [`Ctx::eval`] its expression.
    pub(crate) fn run(&self, c: &Code, frame: &mut Vec<Value>) -> Result<Value, RunError> {
        room(frame);
        c(self, frame, 0).map_err(|e| *e)
    }

    /// Evaluates a compiled condition, as [`Ctx::truth`] its expression.
    pub(crate) fn run_cond(&self, c: &Cond, frame: &mut Vec<Value>) -> Result<bool, RunError> {
        room(frame);
        c(self, frame, 0).map_err(|e| *e)
    }

    /// The definition of a function, or the error of an extern one without any.
    fn body(&self, func: &'a Func) -> Result<&'a Ex, E> {
        func.body.as_ref().ok_or_else(|| {
            err(format!(
                "extern fn `{}` has no definition here: give it one (`extern fn {}(...): T = e`) for the symbolic environment, or run it in a world that provides it",
                func.name, func.name
            ))
        })
    }

    /// The members of a range, one at a time; a domain larger than the enumeration limit
    /// ([`crate::limits::Limits::enumerate`]) is an error.
    pub fn range(&self, r: &Range, frame: &mut Vec<Value>) -> Result<Items<'a>, RunError> {
        room(frame);
        self.items(r, frame, 0).map_err(|e| *e)
    }

    /// [`Ctx::range`] in the frame at `fr[base]`.
    fn items(&self, r: &Range, fr: &mut Vec<Value>, base: usize) -> Result<Items<'a>, E> {
        match r {
            Range::Domain(d) => {
                let dom = &self.prog.domains[*d as usize];
                self.prog.limits.enumerable(dom).map_err(Box::new)?;
                Ok(Items::Domain(dom.iter()))
            }
            Range::List(e) => match self.ev(e, fr, base)? {
                Value::List(items) => Ok(Items::List(items, 0)),
                v => Err(err(format!("cannot range over {v:?}"))),
            },
        }
    }

    fn quant(
        &self,
        kind: QuantKind,
        slot: u16,
        range: &Range,
        body: &Ex,
        fr: &mut Vec<Value>,
        base: usize,
    ) -> R {
        let items = self.items(range, fr, base)?;
        let s = base + slot as usize;
        if fr.len() <= s {
            fr.resize(s + 1, Value::None);
        }
        let mut acc: Option<(Value, Value)> = None;
        let mut count = 0i64;
        let mut sum = Value::Int(0);
        for item in items {
            fr[s] = item;
            match kind {
                QuantKind::Exists if self.test(body, fr, base)? => return Ok(Value::Bool(true)),
                QuantKind::Forall if !self.test(body, fr, base)? => {
                    return Ok(Value::Bool(false));
                }
                QuantKind::Exists | QuantKind::Forall => {}
                QuantKind::Count => count += i64::from(self.test(body, fr, base)?),
                QuantKind::Sum => sum = binary_in(BinOp::Add, &sum, &self.ev(body, fr, base)?)?,
                _ => {
                    let v = self.ev(body, fr, base)?;
                    let better = match &acc {
                        None => true,
                        Some((best, _)) => {
                            let lt = binary_in(BinOp::Lt, &v, best)? == Value::Bool(true);
                            let gt = binary_in(BinOp::Gt, &v, best)? == Value::Bool(true);
                            if matches!(kind, QuantKind::Min | QuantKind::Argmin) {
                                lt
                            } else {
                                gt
                            }
                        }
                    };
                    if better {
                        acc = Some((v, fr[s].clone()));
                    }
                }
            }
        }
        Ok(match kind {
            QuantKind::Exists => Value::Bool(false),
            QuantKind::Forall => Value::Bool(true),
            QuantKind::Count => Value::Int(count),
            QuantKind::Sum => sum,
            QuantKind::Min | QuantKind::Max => acc.map_or(Value::None, |(v, _)| v),
            QuantKind::Argmin | QuantKind::Argmax => acc.map_or(Value::None, |(_, i)| i),
        })
    }

    fn traj(&self, linear: bool, vals: &[Value]) -> R {
        let num = |i: usize| {
            vals.get(i)
                .and_then(Value::as_f64)
                .ok_or_else(|| err("a trajectory needs numbers"))
        };
        let t0 = self.state.time;
        Ok(Value::Traj(if linear {
            Traj::Linear {
                v0: num(0)?,
                rate: num(1)?,
                t0,
            }
        } else {
            Traj::Toward {
                from: num(0)?,
                to: num(1)?,
                speed: num(2)?.abs(),
                t0,
            }
        }))
    }
}

/// The values a `pick`, quantifier or `for` ranges over, made one at a time.
pub enum Items<'a> {
    /// A domain's members.
    Domain(crate::domain::Iter<'a>),
    /// A list's items, from this position.
    List(Arc<[Value]>, usize),
}

impl Iterator for Items<'_> {
    type Item = Value;

    fn next(&mut self) -> Option<Value> {
        match self {
            Items::Domain(members) => members.next(),
            Items::List(items, i) => {
                let v = items.get(*i).cloned();
                *i += 1;
                v
            }
        }
    }
}

/// A condition's value as a bool.
pub(crate) fn as_truth(v: Value) -> Result<bool, E> {
    match v {
        Value::Bool(b) => Ok(b),
        v => Err(err(format!("a condition evaluated to {v:?}, not a bool"))),
    }
}

/// What [`binary_in`] gives for two integers, for the operators that cannot fail (and for
/// `+`, `-`, `*` without overflow); `None` sends the others to [`binary_in`].
#[inline]
pub(crate) fn int_fast(op: BinOp, a: i64, b: i64) -> Option<Value> {
    Some(match op {
        BinOp::Add => Value::Int(a.checked_add(b)?),
        BinOp::Sub => Value::Int(a.checked_sub(b)?),
        BinOp::Mul => Value::Int(a.checked_mul(b)?),
        BinOp::Eq => Value::Bool(a == b),
        BinOp::Ne => Value::Bool(a != b),
        BinOp::Lt => Value::Bool(a < b),
        BinOp::Le => Value::Bool(a <= b),
        BinOp::Gt => Value::Bool(a > b),
        BinOp::Ge => Value::Bool(a >= b),
        _ => return None,
    })
}

/// What [`binary_in`] gives as a bool for comparisons of two integers and (in)equality of
/// two symbols or two bools; `None` sends the others to [`binary_in`].
#[inline]
pub(crate) fn compare_fast(op: BinOp, x: &Value, y: &Value) -> Option<bool> {
    match (x, y) {
        (Value::Int(a), Value::Int(b)) => match op {
            BinOp::Eq => Some(a == b),
            BinOp::Ne => Some(a != b),
            BinOp::Lt => Some(a < b),
            BinOp::Le => Some(a <= b),
            BinOp::Gt => Some(a > b),
            BinOp::Ge => Some(a >= b),
            _ => None,
        },
        (Value::Sym(a), Value::Sym(b)) => match op {
            BinOp::Eq => Some(a == b),
            BinOp::Ne => Some(a != b),
            _ => None,
        },
        (Value::Bool(a), Value::Bool(b)) => match op {
            BinOp::Eq => Some(a == b),
            BinOp::Ne => Some(a != b),
            _ => None,
        },
        _ => None,
    }
}

fn index(l: Value, i: Value) -> R {
    match (l, i) {
        (Value::List(items), Value::Int(i)) => usize::try_from(i)
            .ok()
            .and_then(|i| items.get(i).cloned())
            .ok_or_else(|| {
                err(format!(
                    "list index {i} is out of range (length {})",
                    items.len()
                ))
            }),
        _ => Err(err("indexing needs a list and an integer")),
    }
}

fn field(v: Value, f: Field) -> R {
    match (v, f) {
        (Value::Vec2(x, _) | Value::Vec3(x, _, _) | Value::Pose(x, _, _), Field::X) => {
            Ok(Value::Real(x))
        }
        (Value::Vec2(_, y) | Value::Vec3(_, y, _) | Value::Pose(_, y, _), Field::Y) => {
            Ok(Value::Real(y))
        }
        (Value::Vec3(_, _, z), Field::Z) => Ok(Value::Real(z)),
        (Value::Pose(_, _, t), Field::Theta) => Ok(Value::Real(t)),
        (Value::Pose(x, y, _), Field::Pos) => Ok(Value::Vec2(x, y)),
        (Value::None, _) => Err(err("field of `none`")),
        (v, f) => Err(err(format!("{v:?} has no field {f:?}"))),
    }
}

fn nums(args: &[Value]) -> Result<Vec<f64>, E> {
    args.iter()
        .map(|a| {
            a.as_f64()
                .ok_or_else(|| err(format!("expected a number, found {a:?}")))
        })
        .collect()
}

fn builtin(b: Builtin, args: &[Value]) -> R {
    use Builtin::*;
    let all_int = args.iter().all(|a| matches!(a, Value::Int(_)));
    match b {
        Vec2 | Vec3 | Pose | Sqrt | Sin | Cos | Exp | Log | Atan2 | Floor | Ceil | Round => {
            let n = nums(args)?;
            Ok(match b {
                Vec2 => Value::Vec2(n[0], n[1]),
                Vec3 => Value::Vec3(n[0], n[1], n[2]),
                Pose => Value::Pose(n[0], n[1], n[2]),
                Sqrt => Value::Real(n[0].sqrt()),
                Sin => Value::Real(n[0].sin()),
                Cos => Value::Real(n[0].cos()),
                Exp => Value::Real(n[0].exp()),
                Log => Value::Real(n[0].ln()),
                Atan2 => Value::Real(n[0].atan2(n[1])),
                Floor => Value::Int(to_int("floor", n[0], n[0].floor())?),
                Ceil => Value::Int(to_int("ceil", n[0], n[0].ceil())?),
                _ => Value::Int(to_int("round", n[0], n[0].round())?),
            })
        }
        Abs => match &args[0] {
            Value::Int(i) => i
                .checked_abs()
                .map(Value::Int)
                .ok_or_else(|| err(format!("integer overflow in `abs({i})`"))),
            v => Ok(Value::Real(nums(std::slice::from_ref(v))?[0].abs())),
        },
        Min | Max | Clamp if all_int => {
            let i: Vec<i64> = args
                .iter()
                .filter_map(|a| {
                    if let Value::Int(i) = a {
                        Some(*i)
                    } else {
                        None
                    }
                })
                .collect();
            Ok(Value::Int(match b {
                Min => i[0].min(i[1]),
                Max => i[0].max(i[1]),
                _ => i[0].max(i[1]).min(i[2]),
            }))
        }
        Min | Max | Clamp => {
            let n = nums(args)?;
            // A NaN argument gives NaN (f64::min and max would drop it), so that a NaN
            // reaches the reward or duration that can report it.
            if n.iter().any(|x| x.is_nan()) {
                return Ok(Value::Real(f64::NAN));
            }
            Ok(Value::Real(match b {
                Min => n[0].min(n[1]),
                Max => n[0].max(n[1]),
                _ => n[0].max(n[1]).min(n[2]),
            }))
        }
        Len => match &args[0] {
            Value::List(l) => Ok(Value::Int(l.len() as i64)),
            Value::Text(t) => Ok(Value::Int(t.chars().count() as i64)),
            v => Err(err(format!("len of {v:?}"))),
        },
        Dist | Dot | Norm | Angle => vector(b, args),
    }
}

/// `r` (the value of `f(x)`, a whole number) as an integer; a NaN or a value outside the
/// 64-bit range is an error, never a saturated integer.
fn to_int(f: &str, x: f64, r: f64) -> Result<i64, E> {
    // 2^63 is exactly representable; every whole real in [-2^63, 2^63) fits an i64.
    const LIMIT: f64 = 9_223_372_036_854_775_808.0;
    if (-LIMIT..LIMIT).contains(&r) {
        return Ok(r as i64);
    }
    let why = if r.is_nan() {
        "NaN is not a number"
    } else {
        "it is outside the int range (64 bits)"
    };
    Err(err(format!("`{f}({x:?})` has no int value: {why}")))
}

fn comps(v: &Value) -> Option<[f64; 3]> {
    match v {
        Value::Vec2(x, y) => Some([*x, *y, 0.0]),
        Value::Vec3(x, y, z) => Some([*x, *y, *z]),
        _ => None,
    }
}

fn vector(b: Builtin, args: &[Value]) -> R {
    let a = comps(&args[0]).ok_or_else(|| err("expected a vector"))?;
    let second = args
        .get(1)
        .map(|v| comps(v).ok_or_else(|| err("expected a vector")))
        .transpose()?;
    let dot = |p: [f64; 3], q: [f64; 3]| p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
    Ok(Value::Real(match (b, second) {
        (Builtin::Dist, Some(c)) => {
            let d = [a[0] - c[0], a[1] - c[1], a[2] - c[2]];
            dot(d, d).sqrt()
        }
        (Builtin::Dot, Some(c)) => dot(a, c),
        (Builtin::Angle, Some(c)) => (c[1] - a[1]).atan2(c[0] - a[0]),
        (Builtin::Angle, None) => a[1].atan2(a[0]),
        _ => dot(a, a).sqrt(),
    }))
}

/// Applies a binary operator (not `and`, `or`, `??`).
pub fn binary(op: BinOp, x: &Value, y: &Value) -> Result<Value, RunError> {
    binary_in(op, x, y).map_err(|e| *e)
}

pub(crate) fn binary_in(op: BinOp, x: &Value, y: &Value) -> R {
    use Value::*;
    if let (Int(a), Int(b)) = (x, y) {
        match op {
            BinOp::Eq => return Ok(Bool(a == b)),
            BinOp::Ne => return Ok(Bool(a != b)),
            BinOp::In => {}
            _ => return int_op(op, *a, *b),
        }
    }
    match op {
        BinOp::Eq => return Ok(Bool(equal(x, y))),
        BinOp::Ne => return Ok(Bool(!equal(x, y))),
        BinOp::In => {
            return match y {
                List(items) => Ok(Bool(items.iter().any(|i| equal(i, x)))),
                _ => Err(err("`in` needs a list")),
            };
        }
        _ => {}
    }
    match (x, y) {
        (Int(a), Int(b)) => int_op(op, *a, *b),
        (Text(a), Text(b)) if op == BinOp::Add => Ok(Text(Arc::from(format!("{a}{b}").as_str()))),
        (Vec2(a, b), Vec2(c, d)) => match op {
            BinOp::Add => Ok(Vec2(a + c, b + d)),
            BinOp::Sub => Ok(Vec2(a - c, b - d)),
            _ => Err(err("vectors add and subtract")),
        },
        (Vec3(a, b, c), Vec3(d, e, f)) => match op {
            BinOp::Add => Ok(Vec3(a + d, b + e, c + f)),
            BinOp::Sub => Ok(Vec3(a - d, b - e, c - f)),
            _ => Err(err("vectors add and subtract")),
        },
        (Vec2(..) | Vec3(..), s) | (s, Vec2(..) | Vec3(..)) if s.as_f64().is_some() => {
            scale(op, x, y)
        }
        _ => {
            let (a, b) = (x.as_f64(), y.as_f64());
            let (Some(a), Some(b)) = (a, b) else {
                return Err(err(format!(
                    "`{}` cannot combine {x:?} and {y:?}",
                    op.symbol()
                )));
            };
            real_op(op, a, b)
        }
    }
}

fn scale(op: BinOp, x: &Value, y: &Value) -> R {
    let (v, s) = if comps(x).is_some() { (x, y) } else { (y, x) };
    let s = s.as_f64().unwrap_or(0.0);
    let k = match op {
        BinOp::Mul => s,
        BinOp::Div if comps(x).is_some() => 1.0 / s,
        _ => return Err(err("a vector scales by `*` and `/`")),
    };
    Ok(match v {
        Value::Vec2(a, b) => Value::Vec2(a * k, b * k),
        Value::Vec3(a, b, c) => Value::Vec3(a * k, b * k, c * k),
        _ => Value::None,
    })
}

fn int_op(op: BinOp, a: i64, b: i64) -> R {
    let overflow = || err(format!("integer overflow in `{a} {} {b}`", op.symbol()));
    Ok(match op {
        BinOp::Add => Value::Int(a.checked_add(b).ok_or_else(overflow)?),
        BinOp::Sub => Value::Int(a.checked_sub(b).ok_or_else(overflow)?),
        BinOp::Mul => Value::Int(a.checked_mul(b).ok_or_else(overflow)?),
        BinOp::IntDiv | BinOp::Rem if b == 0 => return Err(err("integer division by zero")),
        BinOp::IntDiv => Value::Int(a.checked_div_euclid(b).ok_or_else(overflow)?),
        BinOp::Rem => Value::Int(a.checked_rem_euclid(b).ok_or_else(overflow)?),
        BinOp::Lt => Value::Bool(a < b),
        BinOp::Le => Value::Bool(a <= b),
        BinOp::Gt => Value::Bool(a > b),
        BinOp::Ge => Value::Bool(a >= b),
        _ => return real_op(op, a as f64, b as f64),
    })
}

fn real_op(op: BinOp, a: f64, b: f64) -> R {
    Ok(match op {
        BinOp::Add => Value::Real(a + b),
        BinOp::Sub => Value::Real(a - b),
        BinOp::Mul => Value::Real(a * b),
        BinOp::Div => Value::Real(a / b),
        BinOp::Lt => Value::Bool(a < b),
        BinOp::Le => Value::Bool(a <= b),
        BinOp::Gt => Value::Bool(a > b),
        BinOp::Ge => Value::Bool(a >= b),
        _ => return Err(err(format!("`{}` needs integers", op.symbol()))),
    })
}

/// Equality as the language defines it: numbers by value, `int` and `real` alike.
#[must_use]
pub fn equal(x: &Value, y: &Value) -> bool {
    match (x, y) {
        (Value::Int(a), Value::Int(b)) => a == b,
        (Value::Sym(a), Value::Sym(b)) => a == b,
        (Value::Bool(a), Value::Bool(b)) => a == b,
        (Value::Int(a), Value::Real(b)) | (Value::Real(b), Value::Int(a)) => (*a as f64) == *b,
        (Value::Real(a), Value::Real(b)) => a == b,
        _ => x == y,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::test_program as program;

    #[test]
    fn call_frames_on_the_frame_vector_keep_arguments_and_quantifier_slots_apart() {
        // The reward is evaluated with an empty frame: the quantifiers grow it to reach
        // their slots while other arguments of the same call are already evaluated.
        let prog = program(
            "domain D = 1..3
             fn g(x: int): bool = x == 2
             fn f(a: int, b: bool): int = if b then a else 0
             fn h(a: int, b: int): int = a * 10 + b
             fn five(a: int, b: int, c: int, d: int, e: int): int = a + b + c + d + e
             reward = f(7, exists x in D: g(x)) + h(sum y in D: y, count z in D: z > 1)
               + (sum w in D: h(w, w)) + five(1, 2, 3, 4, sum v in D: f(v, g(v)));",
        );
        let s = crate::act::initial_state(&prog).unwrap();
        let (_, r) = prog.reward.as_ref().unwrap();
        let mut frame = Vec::new();
        let v = Ctx::new(&prog, &s).eval(r, &mut frame).unwrap();
        assert_eq!(v, Value::Int(7 + 62 + 66 + 12));
        // A frame long enough for the quantifiers comes back as long as it was: the calls'
        // frames are taken off again.
        let mut frame = vec![Value::Int(5); 8];
        let again = Ctx::new(&prog, &s).eval(r, &mut frame).unwrap();
        assert_eq!((again, frame.len()), (Value::Int(7 + 62 + 66 + 12), 8));
    }
}
