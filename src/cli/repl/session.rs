//! A REPL session: the declarations (from a file and typed), the compiled program, the
//! current state, and the settings; declarations are added, replaced and reloaded here.

use super::input::{self, Kind};
use super::live::Live;
use super::{ReplArgs, migrate, show};
use readylog_lang::ast::{Decl, DeclKind};
use readylog_lang::check::{Env, Program as Loaded, check, load, read_from_disk};
use readylog_lang::{Diagnostic, FileId, Severity, SourceFile, SourceMap};
use readylog_runtime::event::Event;
use readylog_runtime::ir::{Ex, Program};
use readylog_runtime::value::Value;
use readylog_runtime::{Binding, State, act, compile_bound};
use readylog_world::bind::check::check_against;
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// A compiled program with the sources its places point into.
#[derive(Clone)]
pub struct Gen {
    /// The program.
    pub prog: Program,
    /// Every file and input the program's places point into.
    pub sources: SourceMap,
}

/// An expression printed whenever its value changes.
pub struct Watch {
    /// What was typed.
    pub text: String,
    /// Compiled against the current program.
    pub ex: Ex,
    /// Its frame size.
    pub locals: u16,
    /// The value last printed.
    pub last: Option<Value>,
}

/// One REPL session.
pub struct Session {
    /// The file the session was started from (`:reload` reads it again).
    pub base: Option<PathBuf>,
    /// Every file's text and AST: the base file, its imports, the declarations typed.
    pub loaded: Loaded,
    /// The files holding declarations typed in the session.
    pub typed: Vec<FileId>,
    /// The checker's name table of `loaded`.
    pub env: Env,
    /// The compiled program (shared with a paused run).
    pub compiled: Arc<Gen>,
    /// The current state.
    pub state: State,
    /// The seed set last, and how many runs have used seeds since.
    pub seed: (u64, u64),
    /// Print the trace of statements.
    pub trace: bool,
    /// Actions and events so far.
    pub history: Vec<Event>,
    /// Breakpoints: action and procedure names.
    pub breaks: Vec<String>,
    /// Watched expressions.
    pub watches: Vec<Watch>,
    /// A statement paused at a breakpoint or by `:step`.
    pub live: Option<Live>,
    /// Set by Ctrl-C.
    pub cancel: Arc<AtomicBool>,
    /// Seconds one statement may run, and its transition budget.
    pub limits: (f64, u64),
    /// Colour in diagnostics.
    pub color: bool,
    /// Some input failed.
    pub failed: bool,
    /// The scenario's world, when one is loaded.
    pub world: Option<super::world::Attached>,
    /// The world's domains and `self` (empty without a world).
    pub binding: Binding,
    /// Diagnostics go to standard error (while the session starts, before any input).
    starting: bool,
    inputs: usize,
}

impl Session {
    /// A session from the arguments: the file loaded and checked, or empty.
    pub fn open(args: &ReplArgs, color: bool) -> Result<Session, ExitCode> {
        let mut s = Session {
            base: None,
            loaded: Loaded::default(),
            typed: Vec::new(),
            env: Env::default(),
            compiled: Arc::new(Gen {
                prog: Program::default(),
                sources: SourceMap::new(),
            }),
            state: State::empty(&Program::default()),
            seed: (args.seed, 0),
            trace: true,
            history: Vec::new(),
            breaks: Vec::new(),
            watches: Vec::new(),
            live: None,
            cancel: Arc::new(AtomicBool::new(false)),
            limits: (args.until, args.max_steps),
            color,
            failed: false,
            starting: true,
            world: None,
            binding: Binding::default(),
            inputs: 0,
        };
        let mut base = args.file.clone();
        if let Some(path) = args
            .file
            .as_ref()
            .filter(|f| f.extension().is_some_and(|e| e == "toml"))
        {
            let (attached, program, binding) =
                super::world::open(path, args.robot.as_deref()).map_err(super::super::bad_input)?;
            s.world = Some(attached);
            s.binding = binding;
            base = Some(program);
        }
        let loaded = match &base {
            Some(path) => s
                .read_base(path)
                .ok_or(ExitCode::from(super::super::EXIT_BAD_INPUT))?,
            None => Loaded::default(),
        };
        s.base = base;
        if s.install(loaded, &[]).is_none() {
            return Err(ExitCode::from(super::super::EXIT_BAD_INPUT));
        }
        if let Err(e) = s.sense() {
            show::failure(&e, &s.compiled.sources);
            return Err(ExitCode::from(super::super::EXIT_BAD_INPUT));
        }
        s.starting = false;
        Ok(s)
    }

    /// Handles one input; false when the session should end.
    pub fn handle(&mut self, text: &str) -> bool {
        match input::kind(text) {
            Kind::Command => return self.command(text),
            Kind::Decls => self.declare(text),
            Kind::Code => self.code(text),
        }
        true
    }

    /// Prints diagnostics as `check` does; true when one of them is an error.
    pub fn report(&mut self, diags: &[Diagnostic], sources: &SourceMap) -> bool {
        for d in diags {
            if self.starting {
                eprint!("{}", d.render(sources, super::super::check::use_color()));
            } else {
                print!("{}", d.render(sources, self.color));
            }
        }
        let error = diags.iter().any(|d| d.severity == Severity::Error);
        self.failed |= error;
        error
    }

    /// Prints a message about a mistake in a command.
    pub fn complain(&mut self, msg: impl std::fmt::Display) {
        println!("error: {msg}");
        self.failed = true;
    }

    /// The name of the next input, as diagnostics show it.
    pub fn input_name(&mut self) -> String {
        self.inputs += 1;
        format!("<input {}>", self.inputs)
    }

    /// Reads and checks the base file; prints what is wrong.
    pub fn read_base(&mut self, path: &std::path::Path) -> Option<Loaded> {
        let (sources, diags) = super::super::check::check_path(path);
        if self.report(&diags, &sources) {
            return None;
        }
        let text = read_from_disk(path).ok()?;
        Some(load(&path.display().to_string(), text, &mut read_from_disk).0)
    }

    /// Adds (or replaces) the declarations typed in `text`.
    fn declare(&mut self, text: &str) {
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

    /// Checks `next`; when clean, compiles it and carries the state over (the fluents named
    /// in `fresh` start again from their declarations). False, with the errors printed, when
    /// `next` does not check.
    pub fn install(&mut self, next: Loaded, fresh: &[String]) -> Option<migrate::Carried> {
        let (env, mut diags) = check(&next);
        if let Some(w) = self.world.as_ref().filter(|_| diags.is_empty()) {
            diags = check_against(&next, &env, &w.sig, w.scenario.kind());
        }
        if self.report(&diags, &next.sources) {
            return None;
        }
        let mut prog = compile_bound(&next, &env, &self.binding);
        if let Some(w) = &mut self.world {
            w.bind(&mut prog, &env);
        }
        let initial = match act::initial_state(&prog) {
            Ok(s) => s,
            Err(e) => {
                show::failure(&e, &next.sources);
                self.failed = true;
                return None;
            }
        };
        let (state, carried) = migrate::carry(
            (&self.compiled.prog, &self.env, &self.state),
            (&prog, &env),
            initial,
            fresh,
        );
        self.abandon();
        self.compiled = Arc::new(Gen {
            prog,
            sources: next.sources.clone(),
        });
        self.loaded = next;
        self.env = env;
        self.state = state;
        self.recompile_watches();
        Some(carried)
    }

    /// With a world: what the robot senses now, written into the state.
    fn sense(&mut self) -> Result<(), readylog_runtime::RunError> {
        match &mut self.world {
            Some(w) => w.sense(&self.compiled.prog, &mut self.state),
            None => Ok(()),
        }
    }

    /// Drops a paused run, saying so.
    pub fn abandon(&mut self) {
        if let Some(l) = self.live.take() {
            println!("(the paused run of `{}` is abandoned)", l.what);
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
            (self.compiled, self.env, self.state, self.world, self.binding) = old;
        }
    }

    /// `:reset`: the initial state of the current declarations.
    pub fn reset(&mut self) {
        if let Some(w) = &mut self.world {
            if let Err(e) = w.rebuild() {
                return self.complain(e);
            }
            let prog = &mut Arc::make_mut(&mut self.compiled).prog;
            w.bind(prog, &self.env);
        }
        match act::initial_state(&self.compiled.prog) {
            Ok(mut s) => {
                if let Some(w) = &mut self.world {
                    if let Err(e) = w.sense(&self.compiled.prog, &mut s) {
                        show::failure(&e, &self.compiled.sources);
                        self.failed = true;
                        return;
                    }
                }
                self.abandon();
                self.state = s;
                self.history.clear();
                for w in &mut self.watches {
                    w.last = None;
                }
                println!(
                    "state reset to the initial state, t = {}",
                    readylog_runtime::value::real(self.state.time)
                );
            }
            Err(e) => {
                show::failure(&e, &self.compiled.sources);
                self.failed = true;
            }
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
