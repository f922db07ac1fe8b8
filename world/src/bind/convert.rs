//! Values across the border: a world's named [`WVal`]s and a program's [`Value`]s.

use crate::model::WVal;
use readylog_runtime::ir::{FluentId, Named, Program};
use readylog_runtime::{ActionCall, Report, Value};
use std::collections::HashMap;

/// A program's symbol table, by name.
#[derive(Clone, Debug)]
pub struct Symbols {
    ids: HashMap<String, u32>,
    names: Vec<String>,
}

impl Symbols {
    /// The symbols of `prog`.
    #[must_use]
    pub fn of(prog: &Program) -> Self {
        let ids = prog
            .symbols
            .iter()
            .enumerate()
            .map(|(i, s)| (s.clone(), i as u32))
            .collect();
        Symbols {
            ids,
            names: prog.symbols.clone(),
        }
    }

    /// A world value as a program value; an error names a symbol the program does not know.
    pub fn value(&self, v: &WVal) -> Result<Value, String> {
        Ok(match v {
            WVal::Bool(b) => Value::Bool(*b),
            WVal::Int(i) => Value::Int(*i),
            WVal::Real(r) => Value::Real(*r),
            WVal::Text(t) => Value::Text(t.as_str().into()),
            WVal::Sym(s) => match self.ids.get(s) {
                Some(id) => Value::Sym(*id),
                None => return Err(format!("the program has no symbol `{s}`")),
            },
            WVal::Vec2(x, y) => Value::Vec2(*x, *y),
            WVal::Pose(x, y, t) => Value::Pose(*x, *y, *t),
            WVal::None => Value::None,
            WVal::List(items) => Value::List(
                items
                    .iter()
                    .map(|i| self.value(i))
                    .collect::<Result<Vec<_>, _>>()?
                    .into(),
            ),
        })
    }

    /// A program value as a world value.
    #[must_use]
    pub(crate) fn wval(&self, v: &Value) -> WVal {
        match v {
            Value::Bool(b) => WVal::Bool(*b),
            Value::Int(i) => WVal::Int(*i),
            Value::Real(r) => WVal::Real(*r),
            Value::Text(t) => WVal::Text(t.to_string()),
            Value::Sym(s) => WVal::Sym(self.names.get(*s as usize).cloned().unwrap_or_default()),
            Value::Vec2(x, y) => WVal::Vec2(*x, *y),
            Value::Vec3(x, y, _) => WVal::Vec2(*x, *y),
            Value::Pose(x, y, t) => WVal::Pose(*x, *y, *t),
            Value::List(items) => WVal::List(items.iter().map(|i| self.wval(i)).collect()),
            Value::None => WVal::None,
            Value::Traj(t) => WVal::Real(t.at(0.0)),
        }
    }

    /// Several program values as world values.
    #[must_use]
    pub fn wvals(&self, vs: &[Value]) -> Vec<WVal> {
        vs.iter().map(|v| self.wval(v)).collect()
    }

    /// Several world values as program values.
    pub(crate) fn values(&self, vs: &[WVal]) -> Result<Vec<Value>, String> {
        vs.iter().map(|v| self.value(v)).collect()
    }

    /// A sensed value from the world as a report for `prog`; `None` when the program does
    /// not declare the fluent.
    pub(crate) fn sensed(
        &self,
        prog: &Program,
        name: &str,
        args: &[WVal],
        v: &WVal,
    ) -> Result<Option<Report>, String> {
        let Some(f) = fluent_named(prog, name) else {
            return Ok(None);
        };
        Ok(Some(Report::Sensed(f, self.values(args)?, self.value(v)?)))
    }

    /// An exogenous event from the world as a report for `prog`; `None` when the program does
    /// not declare that exogenous action.
    pub(crate) fn exog(
        &self,
        prog: &Program,
        name: &str,
        args: &[WVal],
    ) -> Result<Option<Report>, String> {
        match prog.names.get(name) {
            Some(Named::Action(a)) if prog.actions[*a as usize].is_exogenous => {
                Ok(Some(Report::Exog(ActionCall {
                    action: *a,
                    args: self.values(args)?.into(),
                })))
            }
            _ => Ok(None),
        }
    }
}

/// The fluent named `name` in `prog`, if it declares one.
#[must_use]
pub(crate) fn fluent_named(prog: &Program, name: &str) -> Option<FluentId> {
    match prog.names.get(name) {
        Some(Named::Fluent(f)) => Some(*f),
        _ => None,
    }
}

/// A key for one fluent instance, for tables of values by instance.
#[must_use]
pub(crate) fn instance_key(name: &str, args: &[WVal]) -> String {
    if args.is_empty() {
        return name.to_string();
    }
    format!("{name}{args:?}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbols_round_trip_by_name() {
        let mut prog = Program::default();
        prog.symbols = vec!["mailroom".into(), "lab".into()];
        let s = Symbols::of(&prog);
        let w = WVal::List(vec![WVal::Sym("lab".into()), WVal::Int(3), WVal::None]);
        let v = s.value(&w).unwrap();
        assert_eq!(s.wval(&v), w);
        assert!(s.value(&WVal::Sym("kitchen".into())).is_err());
    }
}
