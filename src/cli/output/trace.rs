//! The trace as the run goes: buffered JSON lines, flushed at least every [`FLUSH_EVERY`] of
//! wall time and at the end, closed by an `exit` line saying how the run ended
//! (docs/trace.md). A trace is complete only when it has that line; a crash or a kill leaves
//! every line up to it.
//!
//! The open trace is also known process-wide, so that the panic hook and a second Ctrl-C can
//! close it ([`close_open`]).

use readylog_runtime::event::Exit;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::{Arc, Mutex, MutexGuard, TryLockError, Weak};
use std::time::Duration;

/// The longest a written line waits in the buffer (a thread flushes at this period).
pub const FLUSH_EVERY: Duration = Duration::from_millis(500);

/// How long [`close_open`] waits for a trace another thread is writing.
const CLOSE_PATIENCE: Duration = Duration::from_millis(500);

/// The trace open in this process, for [`close_open`].
static OPEN: Mutex<Option<Weak<Mutex<Sink>>>> = Mutex::new(None);

/// A trace file being written; cheap to share between the run and the hooks.
#[derive(Clone)]
pub struct Trace {
    sink: Arc<Mutex<Sink>>,
}

/// The file, and what became of it.
struct Sink {
    out: BufWriter<File>,
    path: PathBuf,
    /// The `exit` line is written: nothing more goes in.
    closed: bool,
    /// The first write that failed (later lines are dropped).
    error: Option<std::io::Error>,
}

impl Trace {
    /// Creates (or empties) the `--trace` file at `path` and starts its flushing thread.
    pub fn create(path: &Path) -> Result<Trace, ExitCode> {
        let file = super::create("--trace", path)?;
        let sink = Arc::new(Mutex::new(Sink {
            out: BufWriter::with_capacity(1 << 16, file),
            path: path.to_path_buf(),
            closed: false,
            error: None,
        }));
        if let Ok(mut open) = OPEN.lock() {
            *open = Some(Arc::downgrade(&sink));
        }
        spawn_flusher(Arc::downgrade(&sink));
        Ok(Trace { sink })
    }

    /// Appends one line (a JSON object without its newline).
    pub fn line(&self, text: &str) {
        lock(&self.sink).write(text);
    }

    /// Writes the `exit` line and flushes; a write that failed during the run is reported
    /// now (exit code 2, as a path that cannot be written).
    pub fn close(&self, exit: &Exit) -> Result<(), ExitCode> {
        let mut s = lock(&self.sink);
        s.close(exit);
        match &s.error {
            None => Ok(()),
            Some(e) => Err(super::super::bad_input(format!(
                "cannot write the trace to `{}`: {e}",
                s.path.display()
            ))),
        }
    }
}

impl Sink {
    fn write(&mut self, text: &str) {
        if self.closed || self.error.is_some() {
            return;
        }
        let r = self
            .out
            .write_all(text.as_bytes())
            .and_then(|()| self.out.write_all(b"\n"));
        if let Err(e) = r {
            self.error = Some(e);
        }
    }

    fn flush(&mut self) {
        if self.error.is_none() {
            if let Err(e) = self.out.flush() {
                self.error = Some(e);
            }
        }
    }

    fn close(&mut self, exit: &Exit) {
        if self.closed {
            return;
        }
        self.write(&exit.to_json().to_string());
        self.flush();
        self.closed = true;
    }
}

/// The `exit` line of a run that ended `ended` (`final`, `time limit`, `interrupted`) at
/// simulated time `time`.
#[must_use]
pub fn ended(ended: &str, time: f64) -> Exit {
    Exit {
        ended: ended.into(),
        time: Some(time),
        error: None,
    }
}

/// The `exit` line of a run that failed with `error` (at `time`, when known).
#[must_use]
pub fn failed(time: Option<f64>, error: String) -> Exit {
    Exit {
        ended: "failed".into(),
        time,
        error: Some(error),
    }
}

/// Closes the trace open in this process, if any, with `exit`: for the panic hook and the
/// second Ctrl-C, which end the process at once. Gives up after [`CLOSE_PATIENCE`] if the
/// trace stays locked (the thread that panicked was writing it).
pub fn close_open(exit: &Exit) {
    let weak = match OPEN.try_lock() {
        Ok(open) => open.clone(),
        Err(TryLockError::Poisoned(p)) => p.into_inner().clone(),
        Err(TryLockError::WouldBlock) => None,
    };
    let Some(sink) = weak.and_then(|w| w.upgrade()) else {
        return;
    };
    let tries = CLOSE_PATIENCE.as_millis() / 10;
    for _ in 0..tries {
        match sink.try_lock() {
            Ok(mut s) => return s.close(exit),
            Err(TryLockError::Poisoned(p)) => return p.into_inner().close(exit),
            Err(TryLockError::WouldBlock) => std::thread::sleep(Duration::from_millis(10)),
        }
    }
}

/// Flushes the trace every [`FLUSH_EVERY`] until it is closed or dropped.
fn spawn_flusher(sink: Weak<Mutex<Sink>>) {
    let _ = std::thread::Builder::new()
        .name("trace-flush".into())
        .spawn(move || {
            loop {
                std::thread::sleep(FLUSH_EVERY);
                let Some(sink) = sink.upgrade() else {
                    return;
                };
                let mut s = lock(&sink);
                if s.closed {
                    return;
                }
                s.flush();
            }
        });
}

/// Locks the sink; a poisoned lock (a panic elsewhere) still gives it.
fn lock(sink: &Mutex<Sink>) -> MutexGuard<'_, Sink> {
    sink.lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tests share the process-wide open trace: one at a time.
    static ONE_AT_A_TIME: Mutex<()> = Mutex::new(());

    fn serial() -> MutexGuard<'static, ()> {
        ONE_AT_A_TIME
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
    }

    fn exit(ended: &str) -> Exit {
        Exit {
            ended: ended.into(),
            time: Some(1.0),
            error: None,
        }
    }

    #[test]
    fn lines_reach_the_file_without_the_end_of_the_run() {
        let _one = serial();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.jsonl");
        let trace = Trace::create(&path).unwrap();
        trace.line(r#"{"kind":"start"}"#);
        // The flushing thread writes it out; poll instead of assuming a time.
        let mut text = String::new();
        for _ in 0..200 {
            text = std::fs::read_to_string(&path).unwrap();
            if !text.is_empty() {
                break;
            }
            std::thread::sleep(Duration::from_millis(25));
        }
        assert_eq!(text, "{\"kind\":\"start\"}\n");
        drop(trace);
    }

    #[test]
    fn the_exit_line_is_the_last_and_nothing_follows_it() {
        let _one = serial();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.jsonl");
        let trace = Trace::create(&path).unwrap();
        trace.line("{}");
        assert!(trace.close(&exit("final")).is_ok());
        trace.line(r#"{"late":true}"#);
        assert!(trace.close(&exit("interrupted")).is_ok());
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(
            text,
            "{}\n{\"ended\":\"final\",\"kind\":\"exit\",\"t\":1.0,\"v\":1}\n"
        );
    }

    #[test]
    fn close_open_closes_the_trace_the_process_has_open() {
        let _one = serial();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.jsonl");
        let trace = Trace::create(&path).unwrap();
        trace.line("{}");
        close_open(&exit("internal error"));
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.ends_with("\"ended\":\"internal error\",\"kind\":\"exit\",\"t\":1.0,\"v\":1}\n"),
            "{text}"
        );
        drop(trace);
    }
}
