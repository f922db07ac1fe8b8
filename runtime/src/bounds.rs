//! Integer-range domains at run time. An `int` may be given where a range domain such as
//! `domain Floor = 1..10` is expected (a fluent's value, an argument, a function's result);
//! the checker rejects constants outside the range, and these checks catch the rest when
//! the value is computed. The compiler records which fluents and parameters need them, so
//! nothing else pays for them.

use crate::error::RunError;
use crate::ir::{DomainId, FluentId, FnId, Program};
use crate::value::Value;

/// A parameter whose type is an integer-range domain (or an optional of one).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RangedParam {
    /// Its position among the parameters.
    pub index: usize,
    /// Its name.
    pub name: String,
    /// Its domain.
    pub domain: DomainId,
}

/// Whether `v` fits range domain `d`: a member, or not an integer (`none` for an optional;
/// the checker rules out the other types).
#[must_use]
pub fn fits(prog: &Program, d: DomainId, v: &Value) -> bool {
    !matches!(v, Value::Int(_)) || prog.domains[d as usize].contains(v)
}

/// Ok when every argument of a ranged parameter fits its domain; else the error naming
/// `callee` (such as "action `go`"), the parameter and the value.
pub fn check_args(
    prog: &Program,
    callee: impl FnOnce() -> String,
    params: &[RangedParam],
    args: &[Value],
) -> Result<(), RunError> {
    let Some((p, v)) = params
        .iter()
        .filter_map(|p| Some((p, args.get(p.index)?)))
        .find(|(p, v)| !fits(prog, p.domain, v))
    else {
        return Ok(());
    };
    Err(RunError::new(format!(
        "{} is called with `{}` = {}, outside its domain {}",
        callee(),
        p.name,
        shown(v),
        prog.domains[p.domain as usize].describe()
    )))
}

/// The error of action `action` setting fluent `f` to `v`, outside the fluent's domain.
#[cold]
#[must_use]
pub fn assign_error(prog: &Program, action: &str, f: FluentId, v: &Value) -> RunError {
    let fl = &prog.fluents[f as usize];
    RunError::new(format!(
        "`{action}` sets `{}` to {}, outside its domain {}",
        fl.name,
        shown(v),
        fl.range
            .map_or(String::new(), |d| prog.domains[d as usize].describe())
    ))
}

/// The error of fluent `f` starting at `v`, outside its domain.
#[cold]
#[must_use]
pub fn init_error(prog: &Program, f: FluentId, v: &Value) -> RunError {
    let fl = &prog.fluents[f as usize];
    RunError::new(format!(
        "the initial value of `{}` is {}, outside its domain {}",
        fl.name,
        shown(v),
        fl.range
            .map_or(String::new(), |d| prog.domains[d as usize].describe())
    ))
}

/// Ok when the result `v` of function `f` fits its declared range domain.
pub fn check_result(prog: &Program, f: FnId, v: &Value) -> Result<(), RunError> {
    let func = &prog.fns[f as usize];
    match func.ret_range {
        Some(d) if !fits(prog, d, v) => Err(RunError::new(format!(
            "`{}` returns {}, outside its domain {}",
            func.name,
            shown(v),
            prog.domains[d as usize].describe()
        ))),
        _ => Ok(()),
    }
}

/// An integer as the message shows it (other values do not fail these checks).
fn shown(v: &Value) -> String {
    match v {
        Value::Int(i) => i.to_string(),
        v => format!("{v:?}"),
    }
}
