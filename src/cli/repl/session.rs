//! A REPL session: the declarations (from a file and typed), the compiled program, the
//! current state and the settings; checking and installing a new set of declarations.

use super::input::{self, Kind};
use super::live::Live;
use super::{ReplArgs, migrate, show};
use readylog_lang::check::{Env, Program as Loaded, check, load, read_from_disk};
use readylog_lang::{Diagnostic, FileId, Severity, SourceMap};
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

/// The transition budget of a statement without a scenario or `--max-steps`.
const DEFAULT_MAX_STEPS: u64 = 1_000_000;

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
            limits: (args.until, args.max_steps.unwrap_or(DEFAULT_MAX_STEPS)),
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
            .filter(|f| super::super::kind::of(f) == super::super::kind::Kind::Scenario)
        {
            let (attached, program, binding) =
                super::world::open(path, args.robot.as_deref()).map_err(super::super::bad_input)?;
            s.limits.1 = args.max_steps.unwrap_or(attached.scenario.max_steps);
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
