//! Command-line parsing and dispatch: one module per subcommand.

mod bench;
mod bench_continuous;
mod bench_grid;
mod check;
mod env_process;
mod eval;
mod fmt;
mod limits;
mod output;
mod plan;
mod plan_continuous;
mod plan_grid;
mod policy;
mod recorder;
mod repl;
mod run;
mod run_world;
mod solve;
mod status;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Exit code for success.
pub const EXIT_OK: u8 = 0;
/// Exit code when the program failed (no legal execution, no path, budget exhausted).
pub const EXIT_FAILED: u8 = 1;
/// Exit code for bad input: syntax, type, scenario, map or argument errors.
pub const EXIT_BAD_INPUT: u8 = 2;
/// Exit code for an internal error (a bug in readylog).
pub const EXIT_INTERNAL: u8 = 3;

/// readylog: a runtime for READYLOG-style Golog behaviour programs.
///
/// Write what a robot should do in `.rlg` programs (choose, plan, react, wait);
/// readylog checks them, formats them and plans paths for them.
#[derive(Parser, Debug)]
#[command(name = "readylog", version, about, long_about = None)]
#[command(
    after_help = "Exit codes: 0 success, 1 the program failed, 2 bad input, 3 internal error."
)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Parse and check .rlg programs; print every error with its place and a hint.
    ///
    /// Exits 0 when every file is clean, 2 when any file has an error.
    Check(check::CheckArgs),
    /// Rewrite .rlg programs in the canonical style, keeping their comments.
    ///
    /// Two-space indentation, one statement per line, spaces around operators, parentheses
    /// only where written or needed (docs/formatting.md has the rules). A file is rewritten in
    /// place only when it changes. With --check nothing is written: the files not yet
    /// formatted are listed and the exit code is 1. A file with a syntax error is reported as
    /// `check` reports it and left untouched (exit 2).
    Fmt(fmt::FmtArgs),
    /// Run a program online against the symbolic environment (its own action models), or a
    /// scenario (.toml): robots running their programs in a simulated world.
    ///
    /// Prints the trace (time, action, outcome, exogenous events, reports, search and
    /// replanning) and a summary. Exits 1 when the program has no legal execution.
    Run(run::RunArgs),
    /// Run a scenario over seeds 1..N in parallel and print each metric's mean, standard
    /// deviation and 95% interval (the table does not depend on --jobs).
    Eval(eval::EvalArgs),
    /// Plan a procedure offline as the body of a `solve`: print the value, the success
    /// probability, the policy as a tree, and the planner's statistics.
    Solve(solve::SolveArgs),
    /// Write, run, inspect and debug a program interactively (docs/repl.md).
    ///
    /// Declarations, statements (run now, with their trace) and expressions (evaluated, with
    /// their type), and `:commands` (`:help`). Without a terminal it reads standard input and
    /// prints the results without prompts; it then exits 1 if any input failed.
    Repl(repl::ReplArgs),
    /// Plan a path on a grid map (.map) or in a continuous world (.toml).
    Plan(plan::PlanArgs),
    /// Benchmarks that check every answer while they time it.
    Bench(bench::BenchArgs),
}

/// Parses the arguments and runs the chosen subcommand.
pub fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() {
                EXIT_BAD_INPUT
            } else {
                EXIT_OK
            };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match &cli.command {
        Command::Check(a) => check::run(a),
        Command::Run(a) => run::run(a),
        Command::Eval(a) => eval::run(a),
        Command::Solve(a) => solve::run(a),
        Command::Repl(a) => repl::run(a),
        Command::Fmt(a) => fmt::run(a),
        Command::Plan(a) => plan::run(a),
        Command::Bench(a) => bench::run(a),
    }
}

/// Prints `readylog: error: MSG` to standard error and returns exit code 2 (bad input).
pub fn bad_input(msg: impl std::fmt::Display) -> ExitCode {
    eprintln!("readylog: error: {msg}");
    ExitCode::from(EXIT_BAD_INPUT)
}

/// Prints `readylog: MSG` to standard error and returns exit code 1 (the run failed).
pub fn failed(msg: impl std::fmt::Display) -> ExitCode {
    eprintln!("readylog: {msg}");
    ExitCode::from(EXIT_FAILED)
}

/// Makes a panic print "internal error" and exit with code 3, closing the trace being
/// written (if any) with an `internal error` line.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        // A reader that went away (`readylog run ... | head`) is not a bug: stop quietly.
        if info.to_string().contains("Broken pipe") {
            output::trace::close_open(&output::interrupt::exit(None));
            std::process::exit(i32::from(EXIT_OK));
        }
        output::trace::close_open(&readylog_runtime::event::Exit {
            ended: "internal error".into(),
            time: None,
            error: Some(info.to_string()),
        });
        eprintln!("readylog: internal error: {info}");
        eprintln!("This is a bug in readylog; please report it with the input that caused it.");
        std::process::exit(i32::from(EXIT_INTERNAL));
    }));
}
