//! readylog-runtime: the interpreter.
//!
//! [`compile()`] turns a checked program into the IR ([`ir::Program`]); [`trans::Semantics`]
//! gives every configuration's transitions and finality (ConGolog/IndiGolog); `search`
//! plans offline ([`plan`]); [`online::Runner`] executes online against an
//! [`env::Environment`], such as the [`symbolic::Symbolic`] environment that executes the
//! program's own action models.

pub mod act;
pub mod bounds;
pub mod code;
mod collect;
pub mod compile;
mod deep;
pub mod domain;
pub mod dt;
pub mod env;
pub mod error;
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
pub mod solve_exec;
mod special;
pub mod state;
pub mod symbolic;
pub mod trans;
pub mod value;
pub mod wait;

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
