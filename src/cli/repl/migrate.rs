//! Carrying the state over to a new program: every fluent whose declaration still fits
//! (same name, parameter types and type) keeps its values; the rest start from their
//! declarations.

use readylog_lang::check::Env;
use readylog_lang::check::env::NameKind;
use readylog_runtime::State;
use readylog_runtime::ir::{FluentId, Program};
use readylog_runtime::value::Value;
use std::collections::HashMap;
use std::fmt;
use std::sync::Arc;

/// What was carried over.
#[derive(Debug, Default)]
pub struct Carried {
    /// Fluents that kept their values.
    pub kept: usize,
    /// Fluents that start from their declarations (new, changed, or redeclared).
    pub reset: Vec<String>,
}

impl fmt::Display for Carried {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.kept {
            1 => write!(f, "1 fluent kept its value")?,
            n => write!(f, "{n} fluents kept their values")?,
        }
        if !self.reset.is_empty() {
            write!(f, "; from their declarations: {}", self.reset.join(", "))?;
        }
        Ok(())
    }
}

/// `into` (the new program's initial state) with the values of `old`'s fluents that fit,
/// except those named in `fresh`, and `old`'s time.
pub fn carry(
    old: (&Program, &Env, &State),
    new: (&Program, &Env),
    mut into: State,
    fresh: &[String],
) -> (State, Carried) {
    let (op, oenv, os) = old;
    let (np, nenv) = new;
    let symbols: HashMap<&str, u32> = np
        .symbols
        .iter()
        .enumerate()
        .map(|(i, s)| (s.as_str(), i as u32))
        .collect();
    let remap = |v: &Value| remap(v, &op.symbols, &symbols);
    let mut carried = Carried::default();
    for (i, fl) in np.fluents.iter().enumerate() {
        let g = i as FluentId;
        let Some(f) = op.fluents.iter().position(|o| o.name == fl.name) else {
            carried.reset.push(fl.name.clone());
            continue;
        };
        if fresh.contains(&fl.name) || signature(oenv, &fl.name) != signature(nenv, &fl.name) {
            carried.reset.push(fl.name.clone());
            continue;
        }
        carried.kept += 1;
        for (args, v) in instances(op, os, f as FluentId) {
            let args: Option<Vec<Value>> = args.iter().map(remap).collect();
            if let (Some(args), Some(v)) = (args, remap(&v)) {
                into.set(np, g, &args, v);
            }
        }
    }
    into.time = os.time;
    (into, carried)
}

/// The stored instances of fluent `f`: arguments and value.
pub fn instances(p: &Program, s: &State, f: FluentId) -> Vec<(Vec<Value>, Value)> {
    let fl = &p.fluents[f as usize];
    let Some(doms) = &fl.dense else {
        return s
            .sparse_entries()
            .filter(|(g, _, _)| *g == f)
            .map(|(_, a, v)| (a.to_vec(), v.clone()))
            .collect();
    };
    let mut out = Vec::new();
    let mut tuple = vec![0usize; doms.len()];
    let sizes: Vec<usize> = doms
        .iter()
        .map(|d| p.domains[*d as usize].len() as usize)
        .collect();
    if sizes.contains(&0) {
        return out;
    }
    loop {
        let args: Vec<Value> = tuple
            .iter()
            .zip(doms)
            .filter_map(|(k, d)| p.domains[*d as usize].get(*k))
            .collect();
        if let Some(v) = s.get(p, f, &args) {
            out.push((args, v.clone()));
        }
        let Some(pos) = (0..tuple.len()).rev().find(|&j| tuple[j] + 1 < sizes[j]) else {
            return out;
        };
        tuple[pos] += 1;
        for t in &mut tuple[pos + 1..] {
            *t = 0;
        }
    }
}

/// A fluent's parameter types and type, in words.
fn signature(env: &Env, name: &str) -> Option<String> {
    let Some(NameKind::Fluent(i)) = env.lookup(name) else {
        return None;
    };
    let f = &env.fluents[i];
    let params: Vec<String> = f.params.iter().map(|(_, t)| t.to_string()).collect();
    Some(format!("{:?} ({}): {}", f.kind, params.join(", "), f.ty))
}

/// `v` with its symbols renumbered for the new program; `None` when one no longer exists.
fn remap(v: &Value, old: &[String], new: &HashMap<&str, u32>) -> Option<Value> {
    Some(match v {
        Value::Sym(s) => Value::Sym(*new.get(old.get(*s as usize)?.as_str())?),
        Value::List(items) => {
            let items: Option<Vec<Value>> = items.iter().map(|x| remap(x, old, new)).collect();
            Value::List(Arc::from(items?))
        }
        v => v.clone(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use readylog_lang::check::{check, load};
    use readylog_runtime::{act, compile};

    fn program(text: &str) -> (Program, Env) {
        let (loaded, diags) = load("t.rlg", text.to_string(), &mut |_| Err("no".into()));
        assert!(diags.is_empty(), "{diags:?}");
        let (env, diags) = check(&loaded);
        assert!(diags.is_empty(), "{diags:?}");
        (compile(&loaded, &env), env)
    }

    fn value(p: &Program, s: &State, name: &str, args: &[Value]) -> Value {
        let Some(readylog_runtime::ir::Named::Fluent(f)) = p.names.get(name) else {
            panic!("no fluent {name}");
        };
        readylog_runtime::eval::Ctx::new(p, s)
            .fluent(*f, args)
            .unwrap()
    }

    #[test]
    fn fitting_fluents_keep_their_values_and_symbols_are_renumbered() {
        let (op, oenv) = program(
            "domain R = { a, b }\nfluent at: R = a\nfluent n(r: R): int = 0\n\
             fluent k(i: int): int = 0\nfluent m: int = 1\n",
        );
        let mut s = act::initial_state(&op).unwrap();
        let sym_b = Value::Sym(op.symbols.iter().position(|x| x == "b").unwrap() as u32);
        let f = |n: &str| match op.names[n] {
            readylog_runtime::ir::Named::Fluent(f) => f,
            _ => unreachable!(),
        };
        s.set(&op, f("at"), &[], sym_b.clone());
        s.set(&op, f("n"), std::slice::from_ref(&sym_b), Value::Int(4));
        s.set(&op, f("k"), &[Value::Int(7)], Value::Int(9));
        s.set(&op, f("m"), &[], Value::Int(5));
        s.time = 3.0;
        // A new symbol first renumbers `b`; `m` changes type; `fresh` is new.
        let (np, nenv) = program(
            "domain Z = { z }\ndomain R = { a, b }\nfluent at: R = a\nfluent n(r: R): int = 0\n\
             fluent k(i: int): int = 0\nfluent m: bool = false\nfluent fresh: int = 2\n",
        );
        let init = act::initial_state(&np).unwrap();
        let (got, carried) = carry((&op, &oenv, &s), (&np, &nenv), init, &[]);
        let new_b = Value::Sym(np.symbols.iter().position(|x| x == "b").unwrap() as u32);
        assert_ne!(new_b, sym_b, "the test needs `b` renumbered");
        assert_eq!(value(&np, &got, "at", &[]), new_b);
        assert_eq!(value(&np, &got, "n", &[new_b]), Value::Int(4));
        assert_eq!(value(&np, &got, "k", &[Value::Int(7)]), Value::Int(9));
        assert_eq!(value(&np, &got, "m", &[]), Value::Bool(false));
        assert_eq!(value(&np, &got, "fresh", &[]), Value::Int(2));
        assert_eq!(got.time, 3.0);
        assert_eq!(carried.kept, 3);
        assert_eq!(carried.reset, ["m", "fresh"]);
    }

    #[test]
    fn a_redeclared_fluent_starts_from_its_declaration() {
        let (op, oenv) = program("fluent x: int = 0\n");
        let mut s = act::initial_state(&op).unwrap();
        s.set(&op, 0, &[], Value::Int(8));
        let (np, nenv) = program("fluent x: int = 3\n");
        let init = act::initial_state(&np).unwrap();
        let (got, _) = carry((&op, &oenv, &s), (&np, &nenv), init.clone(), &["x".into()]);
        assert_eq!(value(&np, &got, "x", &[]), Value::Int(3));
        let (got, _) = carry((&op, &oenv, &s), (&np, &nenv), init, &[]);
        assert_eq!(value(&np, &got, "x", &[]), Value::Int(8));
    }
}
