//! `wait_for` over continuous fluents: the earliest time a condition holds, in closed form
//! on the linear pieces of the trajectories.

use crate::error::RunError;
use crate::eval::Ctx;
use crate::ir::*;
use crate::state::State;
use crate::value::{Traj, Value};
use readylog_lang::ast::{BinOp, FluentKind};

/// The earliest time at or after `s.time` and at most `limit` when `c` holds, assuming the
/// state changes only with time (no actions or events). `None` when it never holds by then.
pub fn earliest(
    prog: &Program,
    s: &State,
    c: &Ex,
    frame: &[Value],
    limit: f64,
) -> Result<Option<f64>, RunError> {
    let holds = |t: f64| -> Result<bool, RunError> {
        let mut st = s.clone();
        st.time = t;
        Ctx::new(prog, &st).truth(c, &mut frame.to_vec())
    };
    if holds(s.time)? {
        return Ok(Some(s.time));
    }
    let mut breaks = vec![s.time];
    for_each_traj(prog, s, &mut |t| {
        for (start, _, _) in t.pieces(s.time) {
            if start > s.time && start <= limit {
                breaks.push(start);
            }
        }
    });
    breaks.sort_by(f64::total_cmp);
    breaks.dedup();
    let mut comparisons = Vec::new();
    collect_comparisons(prog, c, &mut comparisons, 0);
    let mut candidates = breaks.clone();
    for (i, b) in breaks.iter().enumerate() {
        let end = breaks.get(i + 1).copied().unwrap_or(limit);
        for (l, r) in &comparisons {
            if let Some(t) = crossing(prog, s, l, r, frame, *b, end) {
                candidates.push(t);
                candidates.push(next_up(t));
            }
        }
    }
    candidates.retain(|t| *t >= s.time && *t <= limit);
    candidates.sort_by(f64::total_cmp);
    candidates.dedup();
    for t in candidates {
        if holds(t)? {
            return Ok(Some(t));
        }
    }
    Ok(None)
}

/// Where `l - r`, linear on `[from, to)`, crosses zero.
fn crossing(
    prog: &Program,
    s: &State,
    l: &Ex,
    r: &Ex,
    frame: &[Value],
    from: f64,
    to: f64,
) -> Option<f64> {
    let diff = |t: f64| -> Option<f64> {
        let mut st = s.clone();
        st.time = t;
        let ctx = Ctx::new(prog, &st);
        let a = ctx.eval(l, &mut frame.to_vec()).ok()?.as_f64()?;
        let b = ctx.eval(r, &mut frame.to_vec()).ok()?.as_f64()?;
        Some(a - b)
    };
    let d0 = diff(from)?;
    let probe = if to.is_finite() && to > from {
        ((to - from) / 2.0).min(1.0)
    } else {
        1.0
    };
    let k = (diff(from + probe)? - d0) / probe;
    if k == 0.0 {
        return None;
    }
    let t = from - d0 / k;
    (t >= from && t <= to).then_some(t)
}

/// The comparisons in `e`, and in the bodies of the parameterless functions it calls
/// (their locals are their own, so only those bodies can be evaluated in the caller's frame).
fn collect_comparisons<'a>(
    prog: &'a Program,
    e: &'a Ex,
    out: &mut Vec<(&'a Ex, &'a Ex)>,
    depth: u32,
) {
    let rec = |x: &'a Ex, out: &mut Vec<(&'a Ex, &'a Ex)>| collect_comparisons(prog, x, out, depth);
    match e {
        Ex::Bin(op, l, r) => {
            if matches!(
                op,
                BinOp::Lt | BinOp::Le | BinOp::Gt | BinOp::Ge | BinOp::Eq | BinOp::Ne
            ) {
                out.push((l, r));
            }
            rec(l, out);
            rec(r, out);
        }
        Ex::And(a, b) | Ex::Or(a, b) | Ex::Coalesce(a, b) => {
            rec(a, out);
            rec(b, out);
        }
        Ex::Not(a) | Ex::Neg(a) => rec(a, out),
        Ex::If(c, a, b) => {
            rec(c, out);
            rec(a, out);
            rec(b, out);
        }
        Ex::Fn(f, args) if args.is_empty() && depth < 16 => {
            if let Some(b) = &prog.fns[*f as usize].body {
                collect_comparisons(prog, b, out, depth + 1);
            }
        }
        _ => {}
    }
}

fn for_each_traj(prog: &Program, s: &State, k: &mut dyn FnMut(&crate::value::Traj)) {
    for f in 0..prog.fluents.len() {
        if prog.fluents[f].kind != readylog_lang::ast::FluentKind::Continuous {
            continue;
        }
        if let Some(Value::Traj(t)) = s.get(prog, f as FluentId, &[]) {
            k(t);
        }
    }
}

fn next_up(t: f64) -> f64 {
    if t == 0.0 {
        f64::MIN_POSITIVE
    } else {
        f64::from_bits(if t > 0.0 {
            t.to_bits() + 1
        } else {
            t.to_bits() - 1
        })
    }
}

/// Whether time alone can change the value of `c` in `s`: it reads `now`, or a continuous
/// fluent whose trajectory is still moving, directly or in the functions it calls (a world's
/// function may read anything, so a call of one counts too). When it cannot, and no event
/// is due, a `wait_for c` that does not hold never will.
#[must_use]
pub fn changes_with_time(prog: &Program, s: &State, c: &Ex) -> bool {
    let mut todo = vec![(c, 0u32)];
    while let Some((e, depth)) = todo.pop() {
        if depth > 64 || reads_time(prog, s, e) {
            return true;
        }
        if let Ex::Fn(f, _) = e {
            if let Some(body) = &prog.fns[*f as usize].body {
                todo.push((body, depth + 1));
            }
        }
        for x in children(e) {
            todo.push((x, depth));
        }
    }
    false
}

/// Whether `e` itself (not its parts) reads the time: `now`, a moving continuous fluent, or
/// a function the environment provides.
fn reads_time(prog: &Program, s: &State, e: &Ex) -> bool {
    match e {
        Ex::Now => true,
        Ex::Fluent(f, args) if prog.fluents[*f as usize].kind == FluentKind::Continuous => {
            !args.is_empty() || s.get(prog, *f, &[]).is_some_and(|v| moving(v, s.time))
        }
        Ex::Fn(f, _) => prog.fns[*f as usize].native.is_some(),
        _ => false,
    }
}

/// Whether a continuous fluent's value changes after time `now`.
fn moving(v: &Value, now: f64) -> bool {
    match v {
        Value::Traj(Traj::Linear { rate, .. }) => *rate != 0.0,
        Value::Traj(t @ Traj::Toward { to, speed, .. }) => *speed > 0.0 && t.at(now) != *to,
        _ => false,
    }
}

/// The sub-expressions of `e`.
fn children(e: &Ex) -> Vec<&Ex> {
    match e {
        Ex::Fluent(_, xs) | Ex::Fn(_, xs) | Ex::Builtin(_, xs) | Ex::List(xs) | Ex::Traj(_, xs) => {
            xs.iter().collect()
        }
        Ex::Not(x) | Ex::Neg(x) | Ex::Field(x, _) | Ex::Unwrap(x, _) => vec![&**x],
        Ex::And(a, b) | Ex::Or(a, b) | Ex::Bin(_, a, b) | Ex::Index(a, b) | Ex::Coalesce(a, b) => {
            vec![&**a, &**b]
        }
        Ex::If(k, a, b) => vec![&**k, &**a, &**b],
        Ex::Quant(_, _, range, body) => match range {
            Range::List(l) => vec![&**l, &**body],
            Range::Domain(_) => vec![&**body],
        },
        Ex::Const(_) | Ex::Local(_) | Ex::Now | Ex::SelfRef => Vec::new(),
    }
}
