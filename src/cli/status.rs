//! A live status line on a terminal (standard error): simulated time and the world's status,
//! redrawn at most ten times a wall-clock second; nothing when standard error is not a
//! terminal.

use std::io::{IsTerminal, Write};
use std::time::{Duration, Instant};

/// The status line.
pub struct StatusLine {
    on: bool,
    shown: bool,
    last: Option<Instant>,
}

impl StatusLine {
    /// A status line, live only on a terminal.
    #[must_use]
    pub fn new() -> Self {
        StatusLine {
            on: std::io::stderr().is_terminal() && std::env::var_os("NO_STATUS").is_none(),
            shown: false,
            last: None,
        }
    }

    /// Redraws it, unless it was redrawn less than 100 ms ago.
    pub fn show(&mut self, time: f64, status: &str) {
        if !self.on
            || self
                .last
                .is_some_and(|l| l.elapsed() < Duration::from_millis(100))
        {
            return;
        }
        self.last = Some(Instant::now());
        let mut e = std::io::stderr().lock();
        let _ = write!(e, "\r\x1b[2K  t = {time:8.1} s   {status}");
        let _ = e.flush();
        self.shown = true;
    }

    /// Removes it (before other output, and at the end).
    pub fn clear(&mut self) {
        if self.shown {
            let _ = write!(std::io::stderr().lock(), "\r\x1b[2K");
            self.shown = false;
        }
    }
}
