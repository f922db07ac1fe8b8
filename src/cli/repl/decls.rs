//! Declarations typed in a session (added, or replacing those of the same name), `:reload`
//! and `:load`.

use super::session::{Gen, Session};
use readylog_lang::ast::{Decl, DeclKind};
use readylog_lang::check::{Program as Loaded, load, read_from_disk};
use readylog_lang::{SourceFile, SourceMap};
use readylog_runtime::State;
use readylog_runtime::ir::Program;
use std::path::PathBuf;
use std::sync::Arc;

impl Session {
    /// Adds (or replaces) the declarations typed in `text`.
    pub fn declare(&mut self, text: &str) {
        let name = self.input_name();
        let (typed, diags) = load(&name, text.to_string(), &mut read_from_disk);
        if self.report(&diags, &typed.sources) {
            return;
        }
        let mut next = Loaded {
            sources: self.loaded.sources.clone(),
            files: self.loaded.files.clone(),
        };
        let mut names = Vec::new();
        let mut added = Vec::new();
        for (id, file) in typed.files {
            let src = typed.sources.get(id);
            if id != 0 && next.sources.find(&src.path).is_some() {
                continue;
            }
            for d in &file.decls {
                remove_same(&mut next, d);
                names.push(describe(d));
            }
            let new_id = next
                .sources
                .add(SourceFile::new(src.path.clone(), src.text.clone()));
            next.files.push((new_id, file));
            added.push(new_id);
        }
        let fresh: Vec<String> = names.iter().map(|(_, n)| n.clone()).collect();
        let known: Vec<bool> = names
            .iter()
            .map(|(_, n)| self.env.lookup(n).is_some())
            .collect();
        if self.install(next, &fresh).is_some() {
            self.typed.extend(added);
            for ((what, n), known) in names.into_iter().zip(known) {
                let again = if known && what != "init" {
                    " (replaced)"
                } else {
                    ""
                };
                println!("{what} {n}{again}");
            }
        }
    }

    /// `:reload`: the base file read again, the typed declarations on top, the state kept
    /// where the declarations still fit.
    pub fn reload(&mut self) {
        let Some(path) = self.base.clone() else {
            return self.complain(
                "no file to reload: start with `readylog repl FILE.rlg` or `:load FILE`",
            );
        };
        let Some(mut next) = self.read_base(&path) else {
            return;
        };
        let typed: Vec<(SourceFile, readylog_lang::ast::File)> = self
            .loaded
            .files
            .iter()
            .filter(|(id, _)| self.typed.contains(id))
            .map(|(id, f)| (self.loaded.sources.get(*id).clone(), f.clone()))
            .collect();
        let mut ids = Vec::new();
        for (src, file) in typed {
            for d in &file.decls {
                remove_same(&mut next, d);
            }
            let id = next.sources.add(src);
            next.files.push((id, file));
            ids.push(id);
        }
        if let Some(carried) = self.install(next, &[]) {
            self.typed = ids;
            println!("reloaded `{}`: {carried}", path.display());
        }
    }

    /// `:load FILE`: a new session from the file (typed declarations and state dropped).
    /// A scenario's world is left: the program runs against its own action models again.
    pub fn load_file(&mut self, path: PathBuf) {
        if path.extension().is_some_and(|e| e == "toml") {
            return self.complain(format!(
                "`:load` takes a program; start `readylog repl {}` for a scenario",
                path.display()
            ));
        }
        let Some(next) = self.read_base(&path) else {
            return;
        };
        let empty = Arc::new(Gen {
            prog: Program::default(),
            sources: SourceMap::new(),
        });
        let old = (
            std::mem::replace(&mut self.compiled, empty),
            std::mem::take(&mut self.env),
            std::mem::replace(&mut self.state, State::empty(&Program::default())),
            self.world.take(),
            std::mem::take(&mut self.binding),
        );
        if self.install(next, &[]).is_some() {
            self.base = Some(path.clone());
            self.typed.clear();
            self.history.clear();
            println!("loaded `{}`", path.display());
        } else {
            (
                self.compiled,
                self.env,
                self.state,
                self.world,
                self.binding,
            ) = old;
        }
    }
}

/// The name a declaration introduces, with its kind (`fluent x`, `init at(r1)`, `reward`).
fn describe(d: &Decl) -> (&'static str, String) {
    match &d.node {
        DeclKind::Import(p) => ("imported", format!("\"{}\"", p.node)),
        DeclKind::Domain(x) => ("domain", x.name.node.clone()),
        DeclKind::Fluent(x) => ("fluent", x.name.node.clone()),
        DeclKind::Init(x) => ("init", x.fluent.node.clone()),
        DeclKind::Fn(x) => ("fn", x.name.node.clone()),
        DeclKind::Action(x) => ("action", x.name.node.clone()),
        DeclKind::Reward(_) => ("reward", String::new()),
        DeclKind::Proc(x) => ("proc", x.name.node.clone()),
    }
}

/// Removes from `p` the declarations that `d` replaces: those of the same name (an `init`
/// replaces the `init` of the same fluent and arguments; a `reward` the reward).
fn remove_same(p: &mut Loaded, d: &Decl) {
    for (_, f) in &mut p.files {
        f.decls.retain(|x| !replaces(d, x));
    }
}

fn replaces(d: &Decl, x: &Decl) -> bool {
    match (&d.node, &x.node) {
        (DeclKind::Import(_), _) | (_, DeclKind::Import(_)) => false,
        (DeclKind::Init(a), DeclKind::Init(b)) => {
            a.fluent.node == b.fluent.node && a.args == b.args
        }
        (DeclKind::Init(_), _) | (_, DeclKind::Init(_)) => false,
        (DeclKind::Reward(_), DeclKind::Reward(_)) => true,
        (DeclKind::Reward(_), _) | (_, DeclKind::Reward(_)) => false,
        _ => describe(d).1 == describe(x).1,
    }
}
