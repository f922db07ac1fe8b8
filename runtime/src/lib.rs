//! readylog-runtime: the interpreter.
//!
//! [`compile()`] turns a checked program into the IR ([`ir::Program`]); [`trans::Semantics`]
//! gives every configuration's transitions and finality (ConGolog/IndiGolog); `search`
//! plans offline ([`plan`]); [`online::Runner`] executes online against an
//! [`env::Environment`], such as the [`symbolic::Symbolic`] environment that executes the
//! program's own action models.
//!
//! What an embedder uses: [`compile()`] (or [`compile_bound`] for a program bound to a
//! world), [`Runner`] with its [`RunOptions`] and the trace [`event`]s it reports, the
//! [`Environment`] trait (a world of one's own; [`symbolic`] and [`external`] are the two
//! built in), [`State`] and [`Value`], [`trans::Semantics`] for `search`/`solve` outside a
//! run ([`dt`], [`plan`]), [`RunError`].
//!
//! ```
//! use readylog_lang::check::{check, load};
//! use readylog_runtime::ir::Named;
//! use readylog_runtime::symbolic::Symbolic;
//! use readylog_runtime::{RunOptions, Runner, Value, act, compile};
//!
//! let text = "fluent at: int = 0\n\naction step {\n  effect { at := at + 1; }\n}\n\nproc main() {\n  step;\n  step;\n}\n";
//! let (loaded, diags) = load("walk.rlg", text.to_string(), &mut |_| Err("none".into()));
//! assert!(diags.is_empty());
//! let (names, diags) = check(&loaded);
//! assert!(diags.is_empty());
//! let prog = compile(&loaded, &names);
//! let s0 = act::initial_state(&prog).unwrap();
//! let mut world = Symbolic::new(s0.clone(), 1, Vec::new());
//! let main = prog.proc_named("main").unwrap();
//! let mut runner = Runner::new(&prog, &loaded.sources, main, s0, RunOptions::default());
//! let summary = runner.run(&mut world, &mut |_| {}).unwrap();
//! assert_eq!((summary.actions, summary.ended.as_str()), (2, "final"));
//! let Some(Named::Fluent(at)) = prog.names.get("at").copied() else { panic!() };
//! assert_eq!(runner.state().get(&prog, at, &[]), Some(&Value::Int(2)));
//! ```

#![warn(unnameable_types)]

pub mod act;
pub(crate) mod bounds;
pub(crate) mod code;
mod collect;
pub mod compile;
mod deep;
pub mod domain;
pub mod dt;
pub mod env;
pub(crate) mod error;
pub mod eval;
pub mod event;
pub mod external;
mod final_;
mod inline;
pub mod ir;
pub mod limits;
pub mod node;
pub mod online;
pub mod plan;
pub(crate) mod solve_exec;
mod special;
pub(crate) mod state;
pub mod symbolic;
pub mod trans;
pub mod value;
pub(crate) mod wait;

pub use compile::{Binding, compile, compile_bound};
pub use env::{ActionCall, Environment, Report};
pub use error::RunError;
pub use online::{RunOptions, Runner, Summary};
pub use state::State;
pub use value::Value;

/// A checked and compiled program from its text, for the unit tests.
#[cfg(test)]
pub(crate) fn test_program(text: &str) -> ir::Program {
    use readylog_lang::check::{check, load};
    let (loaded, d) = load("t.rlg", text.to_string(), &mut |_| Err("none".into()));
    assert!(d.is_empty(), "{d:?}");
    let (env, d) = check(&loaded);
    assert!(d.is_empty(), "{d:?}");
    compile(&loaded, &env)
}
