//! The `--env` process: a child speaking the protocol (docs/protocol.md) on its standard
//! input and output, written and read by threads of their own so that silences can be
//! timed and a child that stops reading cannot block the engine.
//!
//! The wall clock is read here, in the binary, never in the runtime (ARCHITECTURE.md,
//! invariants): it only bounds how long the engine waits for a line; what the lines say,
//! and so the trace, does not depend on it.

use readylog_runtime::external::link::{ADVANCE_SILENCE_S, HELLO_SILENCE_S, read_line};
use readylog_runtime::external::{Awaiting, Link, LinkError, MAX_LINE_BYTES};
use std::collections::VecDeque;
use std::io::{BufReader, Write};
use std::process::{Child, ChildStdin, ChildStdout, Command, Stdio};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError, Sender, SyncSender};
use std::sync::{Arc, Mutex};
use std::thread;
use std::time::{Duration, Instant};

/// How long a child that was told `bye` may take to exit before it is killed.
const EXIT_GRACE: Duration = Duration::from_secs(1);

/// Batches of lines read ahead of the engine (the reader waits while this many are unread).
const READ_AHEAD: usize = 8;

/// A batch of lines ends when it holds this many bytes, or when no whole line is buffered.
/// With [`READ_AHEAD`] and the 1 MiB line limit, at most about 9 MiB are read ahead.
const BATCH_BYTES: usize = 64 * 1024;

/// Lines as the reader thread hands them over: a batch, so that a stream of short lines
/// does not wake the engine's thread once per line.
type Batch = Vec<Result<String, LinkError>>;

/// A limit on silence, from `--env-timeout SECONDS` (`inf`: none).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Silence(pub Option<Duration>);

/// Parses `--env-timeout`: a positive number of seconds, or `inf`.
pub fn parse_silence(text: &str) -> Result<Silence, String> {
    if text == "inf" {
        return Ok(Silence(None));
    }
    let s: f64 = text
        .parse()
        .map_err(|_| format!("`{text}` is not a number of seconds or `inf`"))?;
    if s.is_nan() || s <= 0.0 {
        return Err("the timeout must be positive (or `inf`)".into());
    }
    Duration::try_from_secs_f64(s)
        .map(|d| Silence(Some(d)))
        .map_err(|_| format!("`{text}` seconds is too long; `inf` waits forever"))
}

/// The silence limits of one run: for the handshake and while an `advance` is pending.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limits {
    hello: Option<Duration>,
    advance: Option<Duration>,
}

impl Limits {
    /// `--env-timeout` for both when given, else 10 s and 30 s (docs/protocol.md, T5, T6).
    #[must_use]
    pub fn new(given: Option<Silence>) -> Self {
        match given {
            Some(Silence(d)) => Limits {
                hello: d,
                advance: d,
            },
            None => Limits {
                hello: Some(Duration::from_secs_f64(HELLO_SILENCE_S)),
                advance: Some(Duration::from_secs_f64(ADVANCE_SILENCE_S)),
            },
        }
    }
}

/// A running environment process.
pub struct Process {
    child: Child,
    writer: Option<Sender<String>>,
    /// Why writing failed, once it did.
    write_error: Arc<Mutex<Option<String>>>,
    lines: Receiver<Batch>,
    /// Lines received and not yet taken, first first.
    pending: VecDeque<Result<String, LinkError>>,
    limits: Limits,
}

impl Process {
    /// Starts `command` (split on whitespace into program and arguments); its standard
    /// error is passed through. Fails with a message when it cannot be started.
    pub fn spawn(command: &str, limits: Limits) -> Result<Self, String> {
        let mut parts = command.split_whitespace();
        let exe = parts
            .next()
            .ok_or("--env needs a command: the environment program and its arguments")?;
        let mut child = Command::new(exe)
            .args(parts)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| format!("cannot start the environment `{command}`: {e}"))?;
        let (Some(stdin), Some(stdout)) = (child.stdin.take(), child.stdout.take()) else {
            let _ = child.kill();
            return Err(format!("`{command}` started without pipes"));
        };
        let write_error = Arc::new(Mutex::new(None));
        Ok(Process {
            child,
            writer: Some(writer(stdin, Arc::clone(&write_error))),
            write_error,
            lines: reader(stdout),
            pending: VecDeque::new(),
            limits,
        })
    }

    /// How the child ended, for a closed output.
    fn status(&mut self) -> String {
        match self.child.try_wait() {
            Ok(Some(s)) => s.to_string(),
            _ => "still running".to_string(),
        }
    }
}

/// The thread writing the engine's lines; a failure is kept for the next send.
fn writer(mut stdin: ChildStdin, failed: Arc<Mutex<Option<String>>>) -> Sender<String> {
    let (tx, rx) = mpsc::channel::<String>();
    thread::spawn(move || {
        for line in rx {
            if let Err(e) = writeln!(stdin, "{line}").and_then(|()| stdin.flush()) {
                if let Ok(mut slot) = failed.lock() {
                    *slot = Some(e.to_string());
                }
                return;
            }
        }
    });
    tx
}

/// The thread reading the child's lines, each at most [`MAX_LINE_BYTES`], in batches of the
/// lines already buffered; it ends at the end of the output or the first bad line.
fn reader(stdout: ChildStdout) -> Receiver<Batch> {
    let (tx, rx): (SyncSender<Batch>, _) = mpsc::sync_channel(READ_AHEAD);
    thread::spawn(move || {
        let mut r = BufReader::with_capacity(BATCH_BYTES, stdout);
        loop {
            let (batch, last) = batch(&mut r);
            if tx.send(batch).is_err() || last {
                return;
            }
        }
    });
    rx
}

/// Reads one line, then more while whole lines are buffered (so it blocks only for the
/// first); true when the batch ends with the end of the output or an error.
fn batch(r: &mut BufReader<ChildStdout>) -> (Batch, bool) {
    let mut out = Vec::new();
    let mut bytes = 0;
    loop {
        match read_line(r, MAX_LINE_BYTES) {
            Ok(Some(line)) => {
                bytes += line.len() + 1;
                out.push(Ok(line));
            }
            Ok(None) => out.push(Err(LinkError::Closed(String::new()))),
            Err(e) => out.push(Err(e)),
        }
        if out.last().is_some_and(Result::is_err) {
            return (out, true);
        }
        if bytes >= BATCH_BYTES || !r.buffer().contains(&b'\n') {
            return (out, false);
        }
    }
}

impl Link for Process {
    fn send(&mut self, line: &str) -> Result<(), LinkError> {
        if let Some(e) = self.write_error.lock().ok().and_then(|s| s.clone()) {
            return Err(LinkError::Io(e));
        }
        let sent = self.writer.as_ref().map(|w| w.send(line.to_string()));
        match sent {
            Some(Ok(())) => Ok(()),
            _ => Err(LinkError::Io("the writer stopped".into())),
        }
    }

    fn recv(&mut self, awaiting: Awaiting) -> Result<String, LinkError> {
        let limit = match awaiting {
            Awaiting::Hello => self.limits.hello,
            Awaiting::Advance => self.limits.advance,
        };
        if self.pending.is_empty() {
            let got = match limit {
                None => self
                    .lines
                    .recv()
                    .map_err(|_| RecvTimeoutError::Disconnected),
                Some(d) => self.lines.recv_timeout(d),
            };
            match got {
                Ok(batch) => self.pending.extend(batch),
                Err(RecvTimeoutError::Disconnected) => {
                    return Err(LinkError::Closed(self.status()));
                }
                Err(RecvTimeoutError::Timeout) => {
                    return Err(LinkError::Silent(limit.map_or(0.0, |d| d.as_secs_f64())));
                }
            }
        }
        match self.pending.pop_front() {
            Some(Ok(line)) => Ok(line),
            Some(Err(LinkError::Closed(_))) | None => Err(LinkError::Closed(self.status())),
            Some(Err(e)) => Err(e),
        }
    }
}

impl Drop for Process {
    /// Closes the child's input (after the lines sent, `bye` last) and gives it
    /// [`EXIT_GRACE`] to exit before killing it.
    fn drop(&mut self) {
        self.writer = None;
        let deadline = Instant::now() + EXIT_GRACE;
        while Instant::now() < deadline {
            if !matches!(self.child.try_wait(), Ok(None)) {
                return;
            }
            thread::sleep(Duration::from_millis(5));
        }
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_timeout_is_positive_seconds_or_inf() {
        assert_eq!(parse_silence("inf"), Ok(Silence(None)));
        assert_eq!(
            parse_silence("0.5"),
            Ok(Silence(Some(Duration::from_millis(500))))
        );
        for bad in ["0", "-1", "NaN", "soon", "1e400", ""] {
            assert!(parse_silence(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn one_timeout_sets_both_limits() {
        let half = Some(Duration::from_millis(500));
        assert_eq!(
            Limits::new(Some(Silence(half))),
            Limits {
                hello: half,
                advance: half
            }
        );
        assert_eq!(Limits::new(None).hello, Some(Duration::from_secs(10)));
        assert_eq!(Limits::new(None).advance, Some(Duration::from_secs(30)));
    }
}
