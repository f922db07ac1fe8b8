//! Ctrl-C (SIGINT), SIGTERM and SIGHUP during a run. The first sets the run's cancel flag,
//! which the run loops check at every step: the run stops cleanly (the summary so far, the
//! trace closed with its `interrupted` line, exit code 1). A second one before the run
//! noticed (a long plan) closes the trace the same way and ends the process at once.

use super::trace;
use readylog_runtime::event::Exit;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// How an interrupted run ended, in its summary and trace.
pub const INTERRUPTED: &str = "interrupted";

/// Installs the handler; returns the flag it sets.
pub fn install() -> Arc<AtomicBool> {
    let flag = Arc::new(AtomicBool::new(false));
    let seen = Arc::clone(&flag);
    let _ = ctrlc::set_handler(move || {
        if seen.swap(true, Ordering::SeqCst) {
            trace::close_open(&exit(None));
            eprintln!("\nreadylog: interrupted again: stopping at once");
            std::process::exit(i32::from(super::super::EXIT_FAILED));
        }
    });
    flag
}

/// The `exit` line of a run interrupted at simulated time `time`.
#[must_use]
pub fn exit(time: Option<f64>) -> Exit {
    Exit {
        ended: INTERRUPTED.into(),
        time,
        error: None,
    }
}
