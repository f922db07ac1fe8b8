//! The handshake's answer against the program: the actions the environment executes, the
//! fluents it senses, the members of extern domains (rules H4 to H6 of docs/protocol.md).

use super::hello::Hello;
use super::message::{Violation, broken};
use crate::compile::Binding;
use crate::error::RunError;
use crate::ir::Program;
use readylog_lang::ast::FluentKind;
use readylog_lang::check::env::Members;
use readylog_lang::check::{Env, Ty};

/// What the handshake settles for a run.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Offers {
    /// By action: the environment executes it (it declared it).
    pub remote: Vec<bool>,
    /// By fluent: the environment senses it (it declared it).
    pub sensed: Vec<bool>,
}

impl Hello {
    /// The members the environment declares for the program's `extern domain`s, to compile
    /// the program with (empty when it declares none); rule H6.
    pub fn binding(&self, env: &Env) -> Result<Binding, RunError> {
        let mut b = Binding::default();
        for (name, members) in &self.domains {
            let Some(d) = env.domains.iter().find(|d| d.is_extern && d.name == *name) else {
                continue;
            };
            domain_members(name, members, &d.members).map_err(|v| self.broken(&v))?;
            b.domains.insert(name.clone(), members.clone());
        }
        Ok(b)
    }

    /// The program's actions and sensed fluents against what the environment offers (rules
    /// H4 and H5).
    pub(crate) fn offers(&self, prog: &Program, env: &Env) -> Result<Offers, RunError> {
        let remote = actions(self, prog, env).map_err(|v| self.broken(&v))?;
        let sensed = sensed(self, prog, env).map_err(|v| self.broken(&v))?;
        Ok(Offers { remote, sensed })
    }
}

fn domain_members(name: &str, members: &[String], declared: &Members) -> Result<(), Violation> {
    for (i, m) in members.iter().enumerate() {
        if !is_identifier(m) || members[..i].contains(m) {
            return Err(broken(
                "H6",
                format!("the members of `{name}` must be distinct names; `{m}` is not"),
            ));
        }
    }
    if let Members::Symbols(listed) = declared {
        if let Some(m) = listed.iter().find(|m| !members.contains(m)) {
            return Err(broken(
                "H6",
                format!(
                    "the program's `extern domain {name}` has `{m}`, which the environment does not declare"
                ),
            ));
        }
    }
    Ok(())
}

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn actions(hello: &Hello, prog: &Program, env: &Env) -> Result<Vec<bool>, Violation> {
    let mut remote = vec![false; prog.actions.len()];
    for (a, decl) in env.actions.iter().enumerate() {
        let name = &prog.actions[a].name;
        let offered = hello.signature.actions.iter().find(|(n, _)| n == name);
        match offered {
            _ if decl.is_exogenous => {}
            None if decl.is_extern => {
                return Err(broken(
                    "H4",
                    format!("the environment does not offer `extern action {name}`"),
                ));
            }
            None => {}
            Some((_, params)) => {
                let types: Vec<&Ty> = decl.params.iter().map(|p| &p.1).collect();
                params_fit(env, &format!("action `{name}`"), &types, params)?;
                remote[a] = true;
            }
        }
    }
    Ok(remote)
}

fn sensed(hello: &Hello, prog: &Program, env: &Env) -> Result<Vec<bool>, Violation> {
    let mut sensed = vec![false; prog.fluents.len()];
    for (name, params, ty) in &hello.signature.sensed {
        let Some(f) = prog.fluents.iter().position(|f| f.name == *name) else {
            continue;
        };
        let decl = &env.fluents[f];
        if decl.kind != FluentKind::Sensed {
            return Err(broken(
                "H5",
                format!(
                    "the environment senses `{name}`, which the program does not declare `sensed`"
                ),
            ));
        }
        let what = format!("sensed fluent `{name}`");
        let types: Vec<&Ty> = decl.params.iter().map(|p| &p.1).collect();
        params_fit(env, &what, &types, params)?;
        if !fits(env, &decl.ty, ty) {
            return Err(broken(
                "H5",
                format!(
                    "{what} is a `{}` in the program but a `{ty}` in the environment",
                    decl.ty
                ),
            ));
        }
        sensed[f] = true;
    }
    Ok(sensed)
}

fn params_fit(env: &Env, what: &str, types: &[&Ty], params: &[String]) -> Result<(), Violation> {
    let rule = if what.starts_with("action") {
        "H4"
    } else {
        "H5"
    };
    if types.len() != params.len() {
        return Err(broken(
            rule,
            format!(
                "{what} takes {} arguments in the program but {} in the environment",
                types.len(),
                params.len()
            ),
        ));
    }
    for (i, (ty, p)) in types.iter().zip(params).enumerate() {
        if !fits(env, ty, p) {
            return Err(broken(
                rule,
                format!(
                    "argument {} of {what} is a `{ty}` in the program but a `{p}` in the environment",
                    i + 1
                ),
            ));
        }
    }
    Ok(())
}

/// Whether the type the environment names (`list<int>`, `Room?`) is the program's `ty`;
/// `int` fits an integer-range domain.
fn fits(env: &Env, ty: &Ty, text: &str) -> bool {
    let text = text.trim();
    if let Some(inner) = text.strip_suffix('?') {
        return matches!(ty, Ty::Opt(t) if fits(env, t, inner));
    }
    if let Some(inner) = text.strip_prefix("list<").and_then(|t| t.strip_suffix('>')) {
        return matches!(ty, Ty::List(t) if fits(env, t, inner));
    }
    match ty {
        Ty::Opt(_) | Ty::List(_) => false,
        Ty::Domain(d, name) => name == text || (text == "int" && env.is_range(*d)),
        _ => ty.to_string() == text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use readylog_lang::check::{check, load};

    fn env_of(text: &str) -> Env {
        let (loaded, d) = load("t.rlg", text.to_string(), &mut |_| Err("none".into()));
        assert!(d.is_empty(), "{d:?}");
        check(&loaded).0
    }

    #[test]
    fn type_names_fit_the_program_types() {
        let env = env_of("domain Floor = 1..3\ndomain Room = { hall }\nproc main() { nil; }");
        let floor = Ty::Domain(0, "Floor".into());
        let room = Ty::Domain(1, "Room".into());
        let list = |t: Ty| Ty::List(Box::new(t));
        let opt = |t: Ty| Ty::Opt(Box::new(t));
        assert!(fits(&env, &Ty::Int, "int"));
        assert!(fits(&env, &floor, "int"));
        assert!(fits(&env, &floor, "Floor"));
        assert!(!fits(&env, &room, "int"));
        assert!(fits(&env, &list(opt(room.clone())), "list<Room?>"));
        assert!(!fits(&env, &list(Ty::Int), "list<real>"));
        assert!(!fits(&env, &opt(Ty::Int), "int"));
        assert!(!fits(&env, &Ty::Int, "int?"));
        assert!(!fits(&env, &Ty::Vec2, "vec3"));
    }

    #[test]
    fn domain_members_are_names_that_include_the_programs() {
        let listed = Members::Symbols(vec!["hall".into()]);
        let ok = ["hall".to_string(), "kitchen_2".to_string()];
        assert_eq!(domain_members("Room", &ok, &listed), Ok(()));
        let missing = ["kitchen".to_string()];
        assert!(domain_members("Room", &missing, &listed).is_err());
        let twice = ["hall".to_string(), "hall".to_string()];
        assert!(domain_members("Room", &twice, &Members::Unknown).is_err());
        let spaced = ["big hall".to_string()];
        assert!(domain_members("Room", &spaced, &Members::Unknown).is_err());
    }
}
