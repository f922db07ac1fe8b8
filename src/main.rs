//! The `readylog` command-line tool: check, format, plan and (later) run readylog programs.

mod cli;

use std::process::ExitCode;

fn main() -> ExitCode {
    cli::install_panic_hook();
    cli::main()
}
