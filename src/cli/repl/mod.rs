//! `readylog repl`: write, run, inspect and debug programs interactively.
//!
//! Each input is a command (`:help`), declarations (added to the session or replacing the
//! ones of the same name), statements (run online against the symbolic environment from the
//! session's state) or an expression (evaluated in the current state, printed with its
//! type). On a terminal the line editor keeps a history and completes names; otherwise the
//! inputs come from standard input and the results are printed without prompts or colour.

mod commands;
mod decls;
mod editor;
mod input;
mod live;
mod migrate;
mod plan;
mod query;
mod session;
mod show;
mod world;

use clap::Args;
use session::Session;
use std::io::{BufRead, IsTerminal};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Arguments of `readylog repl`.
#[derive(Args, Debug)]
pub struct ReplArgs {
    /// A program (.rlg) to start from, or a scenario (.toml): then statements run in its
    /// world, driven by one robot's program.
    pub file: Option<PathBuf>,
    /// With a scenario: the robot whose program the session runs (the first by default).
    #[arg(long, value_name = "NAME")]
    pub robot: Option<String>,
    /// Seed of the first run's random choices; each later run uses the next seed.
    #[arg(long, default_value_t = super::run::DEFAULT_SEED)]
    pub seed: u64,
    /// How many simulated seconds one statement may run.
    #[arg(long, default_value_t = 3600.0, value_name = "T")]
    pub until: f64,
    /// Stop a statement with an error after this many transitions (default: a scenario's
    /// `max_steps`, else 1,000,000).
    #[arg(long, value_name = "N")]
    pub max_steps: Option<u64>,
    /// Print each input (after `> `) before its results: a transcript of a script.
    #[arg(long)]
    pub echo: bool,
}

/// Runs `readylog repl`.
pub fn run(args: &ReplArgs) -> ExitCode {
    if args.until.is_nan() || args.until <= 0.0 {
        return super::bad_input("--until must be a positive number of seconds");
    }
    if args.max_steps == Some(0) {
        return super::bad_input("--max-steps must be at least 1");
    }
    let terminal = std::io::stdin().is_terminal() && std::io::stdout().is_terminal();
    let color = super::color_for(terminal);
    let mut s = match Session::open(args, color) {
        Ok(s) => s,
        Err(code) => return code,
    };
    install_interrupt(s.cancel.clone());
    if terminal {
        editor::interactive(&mut s);
    } else {
        scripted(&mut s, args.echo);
    }
    if s.failed && !terminal {
        return ExitCode::from(super::EXIT_FAILED);
    }
    ExitCode::from(super::EXIT_OK)
}

/// Reads inputs from standard input: a line, or several while braces are open.
fn scripted(s: &mut Session, echo: bool) {
    let mut pending = String::new();
    for line in std::io::stdin().lock().lines() {
        let Ok(line) = line else { break };
        pending.push_str(&line);
        pending.push('\n');
        if input::open_braces(&pending) > 0 {
            continue;
        }
        let text = std::mem::take(&mut pending);
        if input::is_blank(&text) {
            continue;
        }
        if echo {
            for (i, l) in text.trim_end().lines().enumerate() {
                println!("{} {l}", if i == 0 { ">" } else { "." });
            }
        }
        if !s.handle(text.trim_end()) {
            return;
        }
    }
    if !input::is_blank(&pending) {
        s.handle(pending.trim_end());
    }
}

/// Ctrl-C sets `cancel`, which a running statement checks before every transition. A second
/// Ctrl-C before the first was noticed (a long plan) leaves the REPL.
fn install_interrupt(cancel: Arc<AtomicBool>) {
    let _ = ctrlc::set_handler(move || {
        if cancel.swap(true, Ordering::SeqCst) {
            eprintln!("\ninterrupted twice: leaving the REPL");
            std::process::exit(130);
        }
    });
}
