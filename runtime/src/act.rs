//! Doing an action in a model: preconditions, outcomes and simultaneous effects.

use crate::code::{ActionCode, CEff};
use crate::error::RunError;
use crate::eval::Ctx;
use crate::ir::*;
use crate::state::State;
use crate::value::Value;

/// Runs `k` on the frame of an action's body with its arguments bound.
fn frame<T>(a: &Action, args: &[Value], k: impl FnOnce(&mut Vec<Value>) -> T) -> T {
    crate::eval::with_frame(args, a.locals.max(a.arity as u16) as usize, k)
}

/// An action with its arguments and its code, looked up once for the several questions
/// planning asks of one call (possible? which outcomes? the state after each?).
pub(crate) struct Call<'a> {
    prog: &'a Program,
    act: &'a Action,
    args: &'a [Value],
    code: Option<&'a ActionCode>,
}

impl<'a> Call<'a> {
    /// Action `a` with arguments `args`.
    pub(crate) fn new(prog: &'a Program, a: ActionId, args: &'a [Value]) -> Self {
        Call::with_code(prog, a, args, code_of(prog, a, args))
    }

    /// Action `a` with arguments `args` and its code, as [`code_of`] gave it.
    pub(crate) fn with_code(
        prog: &'a Program,
        a: ActionId,
        args: &'a [Value],
        code: Option<&'a ActionCode>,
    ) -> Self {
        Call {
            prog,
            act: &prog.actions[a as usize],
            args,
            code,
        }
    }

    /// Whether the action has no outcomes (its effects always happen).
    pub(crate) fn deterministic(&self) -> bool {
        self.act.outcomes.is_empty()
    }

    /// Whether `requires` holds in `s`.
    pub(crate) fn possible(&self, s: &State) -> Result<bool, RunError> {
        match &self.act.requires {
            Some(_) => frame(self.act, self.args, |f| self.requires_in(s, f)),
            None => Ok(true),
        }
    }

    /// [`Call::possible`], with `f` (any contents) as the frame.
    pub(crate) fn possible_in(&self, s: &State, f: &mut Vec<Value>) -> Result<bool, RunError> {
        match &self.act.requires {
            Some(_) => {
                if !self.frame_free() {
                    self.fill(f);
                }
                self.requires_in(s, f)
            }
            None => Ok(true),
        }
    }

    /// Whether the action can be done in `s`: `requires` holds and, for a stochastic action,
    /// some outcome is possible; `f` (any contents) is the frame.
    pub(crate) fn can_do_in(&self, s: &State, f: &mut Vec<Value>) -> Result<bool, RunError> {
        if !self.possible_in(s, f)? {
            return Ok(false);
        }
        if self.act.outcomes.is_empty() {
            return Ok(true);
        }
        let mut some = false;
        self.each_outcome(s, |_, _| some = true)?;
        Ok(some)
    }

    /// `requires` (which the action has) in `s`, with the action's frame in `f`.
    fn requires_in(&self, s: &State, f: &mut Vec<Value>) -> Result<bool, RunError> {
        let ctx = Ctx::new(self.prog, s);
        match (
            &self.act.requires,
            self.code.and_then(|c| c.requires.as_ref()),
        ) {
            (_, Some(c)) => ctx.run_cond(c, f),
            (Some(c), None) => ctx.truth(c, f),
            (None, None) => Ok(true),
        }
    }

    /// Whether the call's code reads nothing of its frame ([`ActionCode::frame_free`]).
    fn frame_free(&self) -> bool {
        self.code.is_some_and(|c| c.frame_free)
    }

    /// Makes `f` the frame of the call: the arguments, then `none` for the locals (what
    /// [`frame`] gives).
    fn fill(&self, f: &mut Vec<Value>) {
        f.clear();
        f.extend_from_slice(self.args);
        self.pad(f);
    }

    /// Pads the frame `f` with `none` to the action's locals.
    fn pad(&self, f: &mut Vec<Value>) {
        let size = self.act.locals.max(self.act.arity as u16) as usize;
        if f.len() < size {
            f.resize(size, Value::None);
        }
    }

    /// Hands each possible outcome with its probability to `k`, after checking them all.
    pub(crate) fn each_outcome(
        &self,
        s: &State,
        mut k: impl FnMut(usize, f64),
    ) -> Result<(), RunError> {
        if let Some(fixed) = self.code.and_then(|c| c.fixed.as_deref()) {
            fixed.iter().for_each(|(i, p)| k(*i, *p));
            return Ok(());
        }
        let mut out = [(0usize, 0.0f64); 8];
        let mut n = 0;
        let mut more = Vec::new();
        frame(self.act, self.args, |f| {
            outcomes_in(self.prog, s, self.act, self.code, f, &mut |i, p| {
                if n < out.len() {
                    out[n] = (i, p);
                    n += 1;
                } else {
                    more.push((i, p));
                }
            })
        })?;
        out[..n].iter().chain(&more).for_each(|(i, p)| k(*i, *p));
        Ok(())
    }

    /// The state after doing the action with `outcome` (an index into its outcomes) in `s`.
    pub(crate) fn apply(&self, s: &State, outcome: Option<usize>) -> Result<State, RunError> {
        let (prog, act, code) = (self.prog, self.act, self.code);
        frame(act, self.args, |f| {
            apply_in(prog, s, act, code, outcome, f, None)
        })
    }

    /// [`Call::apply`] with `f` as the frame, writing the new state into the allocation of
    /// one of the `spare` dense vectors (from `State::into_spare`) when it writes any. `f` has any contents when `fresh`,
    /// else it is the frame of an earlier `apply_reusing` of this call (effects write only
    /// the locals after the arguments, which are reset).
    pub(crate) fn apply_reusing(
        &self,
        s: &State,
        outcome: Option<usize>,
        (f, fresh): (&mut Vec<Value>, bool),
        spare: &mut Vec<std::sync::Arc<[Value]>>,
    ) -> Result<State, RunError> {
        if self.frame_free() {
            // Nothing reads the frame.
        } else if fresh || f.len() < self.args.len() {
            self.fill(f);
        } else {
            f.truncate(self.args.len());
            self.pad(f);
        }
        apply_in(self.prog, s, self.act, self.code, outcome, f, Some(spare))
    }
}

/// The code of action `a` called with `args` (specialised to them when they are the
/// constant arguments of an action statement).
pub(crate) fn code_of<'p>(
    prog: &'p Program,
    a: ActionId,
    args: &[Value],
) -> Option<&'p ActionCode> {
    prog.code().action(prog, a, args)
}

/// Whether `requires` holds.
pub fn possible(prog: &Program, s: &State, a: ActionId, args: &[Value]) -> Result<bool, RunError> {
    Call::new(prog, a, args).possible(s)
}

/// The possible outcomes with their probabilities (checked to lie in [0, 1] and to sum to 1
/// within 1e-9 over all outcomes, possible or not). Empty for a deterministic action.
pub fn outcomes(
    prog: &Program,
    s: &State,
    a: ActionId,
    args: &[Value],
) -> Result<Vec<(usize, f64)>, RunError> {
    let mut out = Vec::new();
    Call::new(prog, a, args).each_outcome(s, |i, p| out.push((i, p)))?;
    Ok(out)
}

fn outcomes_in(
    prog: &Program,
    s: &State,
    act: &Action,
    code: Option<&ActionCode>,
    f: &mut Vec<Value>,
    out: &mut dyn FnMut(usize, f64),
) -> Result<(), RunError> {
    let ctx = Ctx::new(prog, s);
    let mut total = 0.0;
    for (i, o) in act.outcomes.iter().enumerate() {
        let oc = code.and_then(|c| c.outcomes.get(i));
        let p = match oc {
            Some((p, _, _)) => ctx.run(p, f)?,
            None => ctx.eval(&o.prob, f)?,
        };
        let p = p.as_f64().unwrap_or(f64::NAN);
        if !(0.0..=1.0).contains(&p) {
            return Err(RunError::new(format!(
                "the probability of outcome `{}` of `{}` is {p}, outside [0, 1] in this state",
                o.name, act.name
            )));
        }
        total += p;
        let ok = match (&o.requires, oc.and_then(|c| c.1.as_ref())) {
            (Some(_), Some(r)) => ctx.run_cond(r, f)?,
            (Some(r), None) => ctx.truth(r, f)?,
            (None, _) => true,
        };
        if ok && p > 0.0 {
            out(i, p);
        }
    }
    if !act.outcomes.is_empty() && (total - 1.0).abs() > 1e-9 {
        return Err(RunError::new(format!(
            "the outcome probabilities of `{}` sum to {total} in this state, not 1",
            act.name
        )));
    }
    Ok(())
}

/// The state after doing `a` with `outcome` (an index into its outcomes) in `s`.
pub fn apply(
    prog: &Program,
    s: &State,
    a: ActionId,
    args: &[Value],
    outcome: Option<usize>,
) -> Result<State, RunError> {
    Call::new(prog, a, args).apply(s, outcome)
}

fn apply_in(
    prog: &Program,
    s: &State,
    act: &Action,
    code: Option<&ActionCode>,
    outcome: Option<usize>,
    f: &mut Vec<Value>,
    spare: Option<&mut Vec<std::sync::Arc<[Value]>>>,
) -> Result<State, RunError> {
    let ctx = Ctx::new(prog, s);
    let effs = match outcome {
        Some(i) => &act.outcomes[i].effects,
        None => &act.effects,
    };
    let compiled = code.and_then(|c| match outcome {
        Some(i) => c.outcomes.get(i).map(|o| &o.2),
        None => Some(&c.effects),
    });
    if effs.is_empty() {
        let mut next = s.clone();
        next.time += duration_in(&ctx, act, f)?;
        return Ok(next);
    }
    let spare = spare.and_then(Vec::pop);
    let mut next = match code.and_then(|c| c.writes_of(outcome)) {
        Some(w) => match s.copy_writing(spare, |d| w.apply(&ctx, f, d)) {
            (mut next, true) => {
                next.time += duration_in(&ctx, act, f)?;
                return Ok(next);
            }
            (next, false) => next,
        },
        None => s.copy_for_write_into(spare),
    };
    // Effects are simultaneous: every value is computed in `s`, so each write can go into
    // `next` at once; the first write outside its fluent's domains is reported, after any
    // error computing the writes, as when the writes were collected first.
    let mut outside = None;
    let mut write = |to: To<'_>, v: Value| match to {
        To::Slot(i) => next.set_slot(i, v),
        To::Fluent(fl, fargs) => {
            if !next.set(prog, fl, fargs, v) && outside.is_none() {
                outside = Some((fl, fargs.to_vec()));
            }
        }
    };
    match compiled {
        Some(ces) => collect_code(&ctx, act, ces, f, &mut write)?,
        None => {
            let mut writes = Vec::new();
            collect(&ctx, act, effs, f, &mut writes)?;
            for (fl, fargs, v) in writes {
                write(To::Fluent(fl, &fargs), v);
            }
        }
    }
    if let Some((fl, fargs)) = outside {
        return Err(outside_domains(prog, &act.name, fl, &fargs));
    }
    next.time += duration_in(&ctx, act, f)?;
    Ok(next)
}

/// The state after doing `a` with `outcome` in `s` by the effects interpreter alone, with
/// the action's frame in `f`.
#[cfg(test)]
pub(crate) fn apply_walked(
    prog: &Program,
    s: &State,
    a: ActionId,
    outcome: Option<usize>,
    f: &mut Vec<Value>,
) -> Result<State, RunError> {
    apply_in(prog, s, &prog.actions[a as usize], None, outcome, f, None)
}

/// The duration of `a` in `s` (0 without a `duration`); a duration that is negative,
/// infinite or NaN is an error naming the action.
pub fn duration(prog: &Program, s: &State, a: ActionId, args: &[Value]) -> Result<f64, RunError> {
    let act = &prog.actions[a as usize];
    frame(act, args, |f| duration_in(&Ctx::new(prog, s), act, f))
}

/// [`duration`] with the action's frame in `f`.
#[inline]
fn duration_in(ctx: &Ctx<'_>, act: &Action, f: &mut Vec<Value>) -> Result<f64, RunError> {
    match &act.duration {
        Some(d) => duration_of(ctx, act, d, f),
        None => Ok(0.0),
    }
}

/// The duration `d` of `act`, checked.
fn duration_of(ctx: &Ctx<'_>, act: &Action, d: &Ex, f: &mut Vec<Value>) -> Result<f64, RunError> {
    let secs = ctx.eval(d, f)?.as_f64().unwrap_or(0.0);
    if secs.is_finite() && secs >= 0.0 {
        return Ok(secs);
    }
    let what = if secs.is_nan() {
        "is not a number (NaN)".to_string()
    } else if secs.is_infinite() {
        format!("is infinite ({secs})")
    } else {
        format!("is negative ({secs})")
    };
    Err(
        RunError::new(format!("the duration of `{}` {what}", act.name))
            .with_hint("a `duration` must be a finite number of seconds, 0 or more"),
    )
}

type Write = (FluentId, Vec<Value>, Value);

/// Where a compiled effect writes.
enum To<'a> {
    /// A dense slot.
    Slot(usize),
    /// A fluent instance.
    Fluent(FluentId, &'a [Value]),
}

/// [`collect`] for compiled effects, handing each write to `out`.
fn collect_code(
    ctx: &Ctx<'_>,
    act: &Action,
    effs: &[CEff],
    f: &mut Vec<Value>,
    out: &mut dyn FnMut(To<'_>, Value),
) -> Result<(), RunError> {
    for e in effs {
        match e {
            CEff::Slot(i, v) => {
                let v = ctx.run(v, f)?;
                out(To::Slot(*i), v);
            }
            CEff::Assign(fl, args, v) if args.is_empty() => {
                let v = ctx.run(v, f)?;
                out(To::Fluent(*fl, &[]), v);
            }
            CEff::Assign(fl, args, v) => {
                let args = args
                    .iter()
                    .map(|a| ctx.run(a, f))
                    .collect::<Result<Vec<_>, _>>()?;
                let v = ctx.run(v, f)?;
                out(To::Fluent(*fl, &args), v);
            }
            CEff::If(c, t, o) => {
                let branch = if ctx.run_cond(c, f)? { t } else { o };
                collect_code(ctx, act, branch, f, out)?;
            }
            CEff::Other(e) => {
                let mut writes = Vec::new();
                collect(ctx, act, std::slice::from_ref(e), f, &mut writes)?;
                for (fl, fargs, v) in writes {
                    out(To::Fluent(fl, &fargs), v);
                }
            }
        }
    }
    Ok(())
}

/// The writes of effects `effs` of action `act` (checked against the fluents' range
/// domains), appended to `out`.
fn collect(
    ctx: &Ctx<'_>,
    act: &Action,
    effs: &[Eff],
    f: &mut Vec<Value>,
    out: &mut Vec<Write>,
) -> Result<(), RunError> {
    for e in effs {
        match e {
            Eff::Assign(fl, args, v) => {
                let args = ctx.args(args, f)?;
                let v = ctx.eval(v, f)?;
                match ctx.prog.fluents[*fl as usize].range {
                    Some(d) if !crate::bounds::fits(ctx.prog, d, &v) => {
                        return Err(crate::bounds::assign_error(ctx.prog, &act.name, *fl, &v));
                    }
                    _ => out.push((*fl, args, v)),
                }
            }
            Eff::If(c, t, o) => {
                let branch = if ctx.truth(c, f)? { t } else { o };
                collect(ctx, act, branch, f, out)?;
            }
            Eff::For(slot, range, cond, body) => {
                let s = *slot as usize;
                if f.len() <= s {
                    f.resize(s + 1, Value::None);
                }
                for item in ctx.range(range, f)? {
                    f[s] = item;
                    let ok = match cond {
                        Some(c) => ctx.truth(c, f)?,
                        None => true,
                    };
                    if ok {
                        collect(ctx, act, body, f, out)?;
                    }
                }
            }
        }
    }
    Ok(())
}

/// The initial state: every fluent's default, then the `init` overrides.
pub fn initial_state(prog: &Program) -> Result<State, RunError> {
    let mut s = State::empty(prog);
    for (i, fl) in prog.fluents.iter().enumerate() {
        let Some(doms) = &fl.dense else { continue };
        let lists: Vec<&Domain> = doms.iter().map(|d| &prog.domains[*d as usize]).collect();
        let mut args = Vec::with_capacity(lists.len());
        for_each_tuple(&lists, &mut args, &mut |args| {
            let v = Ctx::new(prog, &s.clone()).default(i as FluentId, args)?;
            s.set(prog, i as FluentId, args, v);
            Ok(())
        })?;
    }
    for (f, args, v) in &prog.inits {
        let ctx_state = s.clone();
        let ctx = Ctx::new(prog, &ctx_state);
        let a = ctx.args(args, &mut Vec::new())?;
        let v = ctx.eval(v, &mut Vec::new())?;
        initial_fits(prog, *f, &v)?;
        s.set(prog, *f, &a, v);
    }
    Ok(s)
}

/// Ok when `v` fits the range domain of fluent `f`, if it has one.
fn initial_fits(prog: &Program, f: FluentId, v: &Value) -> Result<(), RunError> {
    match prog.fluents[f as usize].range {
        Some(d) if !crate::bounds::fits(prog, d, v) => Err(crate::bounds::init_error(prog, f, v)),
        _ => Ok(()),
    }
}

fn for_each_tuple(
    lists: &[&Domain],
    args: &mut Vec<Value>,
    k: &mut dyn FnMut(&[Value]) -> Result<(), RunError>,
) -> Result<(), RunError> {
    if args.len() == lists.len() {
        return k(args);
    }
    for v in lists[args.len()].iter() {
        args.push(v);
        for_each_tuple(lists, args, k)?;
        args.pop();
    }
    Ok(())
}

/// The error of an effect writing fluent `fl` at `args` outside its parameters' domains,
/// with a hint when a domain is empty (an `extern domain` outside a world).
fn outside_domains(prog: &Program, action: &str, fl: FluentId, args: &[Value]) -> RunError {
    let f = &prog.fluents[fl as usize];
    let at = crate::event::call_text(&f.name, args, prog);
    let e = RunError::new(format!(
        "`{action}` assigns `{at}`, outside the domains of `{}`'s parameters",
        f.name
    ));
    let empty = f
        .dense
        .iter()
        .flatten()
        .map(|d| &prog.domains[*d as usize])
        .find(|d| d.is_empty());
    match empty {
        Some(d) => e.with_hint(format!(
            "`{}` has no members: an `extern domain` gets them from a world; run the program \
             in a scenario (`readylog run SCENARIO.toml`), or give it members to run alone \
             (`extern domain {} = {{ ... }}`)",
            d.name, d.name
        )),
        None => e,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_program as program;

    /// The state after action `a` by the effects interpreter and by the compiled effects.
    fn both(prog: &Program, s: &State, a: &str, args: &[Value]) -> [Result<State, RunError>; 2] {
        let Some(Named::Action(a)) = prog.names.get(a).copied() else {
            panic!("no action {a}");
        };
        let act = &prog.actions[a as usize];
        let code = prog.code().action(prog, a, args);
        let outcome = (!act.outcomes.is_empty()).then_some(0);
        let walked = frame(act, args, |f| {
            apply_in(prog, s, act, None, outcome, f, None)
        });
        let compiled = frame(act, args, |f| {
            apply_in(prog, s, act, code, outcome, f, None)
        });
        [walked, compiled]
    }

    #[test]
    fn frame_free_calls_give_the_same_whatever_the_frame_holds() {
        let prog = program(
            "fluent n: int = 0
             action step(k: int) { requires n + k < 5; effect { n := n + k; } }
             action slow(k: int) { requires n < 5; duration k; effect { n := n + 1; } }
             proc main() { step(2); slow(1); }",
        );
        let s = initial_state(&prog).unwrap();
        let int = |i: i64| [Value::Int(i)];
        let free = |a: ActionId, args: &[Value]| code_of(&prog, a, args).unwrap().frame_free;
        // Constant arguments without a duration; a duration reads the frame; the general
        // code reads its parameters.
        assert!(free(0, &int(2)));
        assert!(!free(1, &int(1)));
        assert!(!free(0, &int(3)));
        for (a, k) in [(0, 2), (1, 1), (0, 3)] {
            let args = int(k);
            let call = Call::new(&prog, a, &args);
            let mut junk = vec![Value::Int(99); 3];
            let got = call.possible_in(&s, &mut junk);
            assert_eq!(got, possible(&prog, &s, a, &args), "{a}({k})");
            // A frame-free call is applied on the junk as it is; the others refill it.
            let mut junk = vec![Value::Int(99); 3];
            let fresh = !free(a, &args);
            let got = call.apply_reusing(&s, None, (&mut junk, fresh), &mut Vec::new());
            assert_eq!(got, apply(&prog, &s, a, &args, None), "{a}({k})");
        }
    }

    #[test]
    fn range_checks_of_effects_are_the_same_interpreted_and_compiled() {
        let prog = program(
            "domain Floor = 1..3
             fluent at: Floor = 2
             fluent light(f: Floor): Floor? = none
             fluent n: int = 0
             action up(k: int) { effect { at := at + k; } }
             action mark(k: int) { effect { light(at) := at + k; } }
             action both_bad { effect { n := 1 div n; at := n + 9; } }
             action late(k: int) { effect { if k > 0 { at := k; } else { n := k; } } }
             action coin(k: int) {
               outcome heads prob 0.5 { at := k; }
               outcome tails prob 0.5 { }
             }",
        );
        let s = initial_state(&prog).unwrap();
        let int = |i: i64| [Value::Int(i)];
        for (a, args, fails) in [
            ("up", int(1), false),
            ("up", int(2), true),
            ("up", int(-2), true),
            ("mark", int(0), false),
            ("mark", int(5), true),
            ("both_bad", int(0), true),
            ("late", int(3), false),
            ("late", int(4), true),
            ("late", int(-9), false),
            ("coin", int(0), true),
        ] {
            let [w, c] = both(&prog, &s, a, &args[..if a == "both_bad" { 0 } else { 1 }]);
            assert_eq!(w.is_err(), fails, "{a}({args:?}): {w:?}");
            assert_eq!(w, c, "{a}({args:?})");
        }
        // The first failing effect is reported: the division, not the range.
        let [w, _] = both(&prog, &s, "both_bad", &[]);
        assert_eq!(w.unwrap_err().message, "integer division by zero");
    }
}
