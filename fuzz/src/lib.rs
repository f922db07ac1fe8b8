//! readylog-fuzz: a seeded, deterministic mutation harness that keeps the exit-code
//! contract fixed (issue 16).
//!
//! Every case is a pure function of (seed, target, index): [`case::input`] builds it from
//! the [`corpus::Corpus`] (every `.rlg` file under `programs/`, every `readylog` block of
//! `docs/`, the scenarios, protocol scripts) with the [`mutate`] operators, large inputs
//! included (deep nesting, long operator chains, huge literals). Each [`Target`] is an
//! oracle over one entry point: no panic, spans inside the text, `fmt` idempotent and
//! meaning-preserving, errors located. The [`watchdog`] runs each case on a worker thread
//! with a deadline and catches its panic; [`campaign`] counts executions and saves what
//! fails; the `readylog-fuzz` binary supervises a campaign in a child process so that an
//! abort or a stack overflow is found and saved too, and samples the `readylog` binary's
//! exit codes ([`cli`]).

pub mod campaign;
pub mod case;
pub mod cli;
pub mod corpus;
pub mod mutate;
pub mod targets;
pub mod watchdog;

pub use corpus::Corpus;
pub use targets::Target;
