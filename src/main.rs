//! The `readylog` command-line tool: check, format, plan and (later) run readylog programs.

mod cli;

use std::process::ExitCode;

/// The stack the command runs on. The checker bounds programs (128 levels of nesting, 10,000
/// operators in an expression), and the passes that follow an expression's tree (compiling,
/// cloning, evaluating, dropping) recurse once per level: at the limits they need a few
/// megabytes in a release build and tens in a debug build. The stack is reserved, not
/// committed, so a run uses only what it touches.
const STACK: usize = 256 * 1024 * 1024;

fn main() -> ExitCode {
    cli::install_panic_hook();
    let worker = std::thread::Builder::new()
        .name("main".into())
        .stack_size(STACK)
        .spawn(cli::main);
    match worker {
        // A panic has already ended the process from the hook (exit 3).
        Ok(handle) => handle.join().unwrap_or(ExitCode::from(3)),
        Err(e) => {
            eprintln!("readylog: internal error: cannot start the main thread: {e}");
            ExitCode::from(3)
        }
    }
}
